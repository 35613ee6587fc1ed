#!/bin/sh
# make_reference.sh - regenerate the LAMMPS reference equilibria of this directory
# (pos_L*_H*.csv, bonds_L*_H*.csv; README.md says what they are). For each L H it writes the
# LAMMPS data and input files of the film after one drying step (the top row's horizontal
# springs at d_1, every other spring at 1, the substrate row fixed), minimises it with LAMMPS
# (conjugate gradient until the largest force component is below FTOL) and converts the dump
# into the two CSV files.
#
# Usage: verify/data/make_reference.sh [--lmp PATH] [--keep] OUTDIR [L H FTOL ...]
#   OUTDIR  where pos_L*_H*.csv and bonds_L*_H*.csv go (created if missing); give a scratch
#           directory to compare with the committed files, verify/data to replace them
#   L H FTOL  film size and force tolerance (default: 20 8 1e-13 and 80 12 1e-12, the
#           committed pair)
#   --lmp   the LAMMPS binary (default: lmp on the PATH; Debian package lammps)
#   --keep  keep LAMMPS's data, input, log and dump files in OUTDIR/lammps_L*_H*/
# Needs a POSIX shell, awk and LAMMPS; nothing else. Exit status 0 when every film was made,
# 1 when LAMMPS failed or its output is not what was expected, 2 for bad usage.
set -eu

D1=0.9534281832640076 # d_1 = exp(b (1/r - 1) / ln r) at b = 0.05, r = 1.1 (cf_dry_length)

usage() {
    echo "usage: $0 [--lmp PATH] [--keep] OUTDIR [L H FTOL ...]" >&2
    exit 2
}

lmp=lmp
keep=0
while [ $# -gt 0 ]; do
    case $1 in
    --lmp) [ $# -ge 2 ] || usage; lmp=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    -h | --help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) usage ;;
    *) break ;;
    esac
done
[ $# -ge 1 ] || usage
out=$1
shift
[ $# -eq 0 ] && set -- 20 8 1e-13 80 12 1e-12
[ $(($# % 3)) -eq 0 ] || usage

if ! command -v "$lmp" >/dev/null 2>&1; then
    echo "make_reference: LAMMPS ('$lmp') not found: apt-get install lammps, or give --lmp PATH" >&2
    exit 1
fi
command -v awk >/dev/null 2>&1 || { echo "make_reference: awk not found" >&2; exit 1; }
mkdir -p "$out"

# The LAMMPS data file: atom j L + i + 1 at (i, j), type 1 for the substrate row (held fixed),
# type 2 for the sample; bonds row by row, each row's horizontal springs left to right and then
# the vertical springs from the row below into it; bond type 2 (natural length d_1) for the
# top row's horizontal springs, type 1 (natural length 1) for every other.
write_data() { # L H FILE
    awk -v L="$1" -v H="$2" 'BEGIN {
        nb = H * (L - 1) + H * L
        printf "clayfilm reference film, L %d H %d, one drying step\n\n", L, H
        printf "%d atoms\n%d bonds\n2 atom types\n2 bond types\n\n", (H + 1) * L, nb
        printf "-5 %d xlo xhi\n-5 %d ylo yhi\n-0.5 0.5 zlo zhi\n\n", L + 5, H + 5
        printf "Masses\n\n1 1\n2 1\n\nAtoms\n\n"
        for (j = 0; j <= H; j++)
            for (i = 0; i < L; i++)
                printf "%d 1 %d %d %d 0\n", j * L + i + 1, j == 0 ? 1 : 2, i, j
        printf "\nBonds\n\n"
        n = 0
        for (j = 1; j <= H; j++) {
            for (i = 0; i < L - 1; i++)
                printf "%d %d %d %d\n", ++n, j == H ? 2 : 1, j * L + i + 1, j * L + i + 2
            for (i = 0; i < L; i++)
                printf "%d 1 %d %d\n", ++n, (j - 1) * L + i + 1, j * L + i + 1
        }
    }' >"$3"
}

# The input: harmonic bonds E = K (r - r0)^2 with K = 1/2, i.e. a force of 1 (r - r0); no pair
# forces; the substrate atoms' forces zeroed; conjugate gradient until the largest force
# component is below FTOL; positions dumped with 17 significant digits, sorted by atom id.
write_input() { # FTOL FILE
    cat >"$2" <<EOF
units lj
dimension 2
boundary f f p
atom_style bond
read_data data.film
bond_style harmonic
bond_coeff 1 0.5 1
bond_coeff 2 0.5 $D1
pair_style zero 1.0
pair_coeff * *
special_bonds lj 1 1 1
comm_modify cutoff 3.0
group sub type 1
fix hold sub setforce 0.0 0.0 0.0
fix e2d all enforce2d
thermo 100000
min_style cg
min_modify line forcezero norm max dmax 0.1
minimize 0.0 $1 10000000 100000000
write_dump all custom pos.txt id x y modify sort id format float %.17g
EOF
}

# pos.txt (LAMMPS dump: "id x y" after "ITEM: ATOMS") -> i,j,x,y, one line per atom in id order
# (atom j L + i + 1 is node (i, j)); the coordinates are copied as LAMMPS printed them.
dump_to_pos() { # L H DUMP FILE
    awk -v L="$1" -v H="$2" '
        BEGIN { print "i,j,x,y" }
        /^ITEM: ATOMS/ { atoms = 1; next }
        /^ITEM:/ { atoms = 0; next }
        atoms { id = $1 - 1; printf "%d,%d,%s,%s\n", id % L, int(id / L), $2, $3; n++ }
        END { if (n != (H + 1) * L) exit 1 }
    ' "$3" >"$4"
}

# i,j,x,y -> one line per spring in the order of the data file: end nodes, kind (h or v), row
# (of a horizontal spring, or of the upper end of a vertical one), natural length, length
# sqrt(dx dx + dy dy) and strain (len - r0) / r0, each with 17 significant digits.
pos_to_bonds() { # L H POS FILE
    awk -F, -v L="$1" -v H="$2" -v d1="$D1" '
        NR == 1 { next }
        { x[$1 "," $2] = $3; y[$1 "," $2] = $4 }
        function bond(ai, aj, bi, bj, kind, row, r0,   dx, dy, len) {
            dx = x[bi "," bj] - x[ai "," aj]
            dy = y[bi "," bj] - y[ai "," aj]
            len = sqrt(dx * dx + dy * dy)
            printf "%d,%d,%d,%d,%s,%d,%.17g,%.17g,%.17g\n", ai, aj, bi, bj, kind, row, r0, len,
                   (len - r0) / r0
        }
        END {
            print "a_i,a_j,b_i,b_j,kind,row,r0,len,strain"
            for (j = 1; j <= H; j++) {
                for (i = 0; i < L - 1; i++) bond(i, j, i + 1, j, "h", j, j == H ? d1 + 0 : 1)
                for (i = 0; i < L; i++) bond(i, j - 1, i, j, "v", j, 1)
            }
        }
    ' "$3" >"$4"
}

status=0
while [ $# -ge 3 ]; do
    L=$1
    H=$2
    ftol=$3
    shift 3
    case $L$H in *[!0-9]*) usage ;; esac
    case $ftol in '' | *[!0-9eE.+-]*) usage ;; esac
    if [ "$L" -lt 2 ] || [ "$H" -lt 1 ]; then usage; fi
    name=L${L}_H${H}
    work=$out/lammps_$name
    rm -rf "$work"
    mkdir -p "$work"
    write_data "$L" "$H" "$work/data.film"
    write_input "$ftol" "$work/in.film"
    if ! (cd "$work" && "$lmp" -in in.film -log lmp.log -screen none) ||
        [ ! -s "$work/pos.txt" ]; then
        echo "make_reference: LAMMPS failed for $name: see $work/lmp.log" >&2
        status=1
        continue
    fi
    stop=$(sed -n 's/^  Stopping criterion = //p' "$work/lmp.log")
    if [ "$stop" != "force tolerance" ]; then
        echo "make_reference: LAMMPS stopped on '$stop' before the max force fell below" \
            "$ftol for $name: no files written (see $work/lmp.log)" >&2
        status=1
        continue
    fi
    if ! dump_to_pos "$L" "$H" "$work/pos.txt" "$out/pos_$name.csv.tmp"; then
        echo "make_reference: $work/pos.txt does not hold the $(((H + 1) * L)) atoms" >&2
        rm -f "$out/pos_$name.csv.tmp"
        status=1
        continue
    fi
    pos_to_bonds "$L" "$H" "$out/pos_$name.csv.tmp" "$out/bonds_$name.csv.tmp"
    mv "$out/pos_$name.csv.tmp" "$out/pos_$name.csv"
    mv "$out/bonds_$name.csv.tmp" "$out/bonds_$name.csv"
    sed -n 's/^LAMMPS (\(.*\))$/  LAMMPS version: \1/p;
            s/^  Force two-norm initial, final = /  force two-norm initial, final: /p;
            s/^  Force max component initial, final = /  force max component initial, final: /p;
            s/^  Stopping criterion = /  stopped: /p;
            s/^  Iterations, force evaluations = /  iterations, force evaluations: /p' \
        "$work/lmp.log" | sed "s/^/$name/"
    [ "$keep" -eq 1 ] || rm -rf "$work"
done
exit $status
