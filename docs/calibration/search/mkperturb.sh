#!/bin/sh
# mkperturb.sh NAME K FTOL: write the perturbation specs of one search point (k = K, ftol =
# FTOL, the slip-table rules) into docs/calibration/search/perturb_NAME/: the table's two
# deciding rows (S2 = 0.05, 0.06; t_d = 1..80, slip and not: 320 cells; the CPU at hand did not
# allow all 640) once unperturbed and once for each small change of an unstated quantity: k +-5%, ftol
# times and over 2, tie_tol 1e-12 and 1e-6 (default 1e-9), every S2 one ulp down and up
# (nextafter, written with 17 digits). flow_m = 100 (the flow_m = 10 table of the point is
# one more sample, copied in as base_m10). Run each with runsweep; calib_probmap reads them.
set -eu
name=$1; k=$2; ftol=$3
d=docs/calibration/search/perturb_$name
mkdir -p "$d"
spec() { # FILE TITLE K FTOL TIE S2
    cat > "$d/$1.spec" <<EOS
# perturb_$name/$1 - $2 (the point k = $k, ftol = $ftol; docs/calibration/search/README.md).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 100
k = $3
ftol = $4
tie_tol = $5
vth = 1e-4, inf
S2 = $6
td = 1..80
EOS
}
kk() { awk -v k="$k" -v f="$1" 'BEGIN { printf "%.6g", k * f }'; }
ff() { awk -v x="$ftol" -v f="$1" 'BEGIN { printf "%.6g", x * f }'; }
s2='0.05, 0.06'
s2lo='0.049999999999999996, 0.059999999999999991'
s2hi='0.05000000000000001, 0.060000000000000005'
spec base "unperturbed, flow_m = 100" "$k" "$ftol" 1e-9 "$s2"
spec k_up "k + 5%" "$(kk 1.05)" "$ftol" 1e-9 "$s2"
spec k_down "k - 5%" "$(kk 0.95)" "$ftol" 1e-9 "$s2"
spec ftol_up "ftol x 2" "$k" "$(ff 2)" 1e-9 "$s2"
spec ftol_down "ftol / 2" "$k" "$(ff 0.5)" 1e-9 "$s2"
spec tie_lo "tie_tol 1e-12" "$k" "$ftol" 1e-12 "$s2"
spec tie_hi "tie_tol 1e-6" "$k" "$ftol" 1e-6 "$s2"
spec s2_down "every S2 one ulp down" "$k" "$ftol" 1e-9 "$s2lo"
spec s2_up "every S2 one ulp up" "$k" "$ftol" 1e-9 "$s2hi"
ls "$d"
