#!/usr/bin/env bash
# repro.sh - "bit-reproducible everywhere": build the CLI with several compilers, optimisation
# levels and targets (through the project Makefile, so every build gets the same strict flags),
# run the same scenes with each, and print the `hash:` of every run in one table. Fails when any
# conforming build's hash differs from the first build's (or from a golden/*.expected hash).
# Deliberately non-conforming builds (FMA contraction, x87 extended precision) are run too and
# must be seen to DIFFER: that shows the hash is sharp enough to catch a bad port. A checkpoint
# written part way by each big-endian build must resume on x86-64 to the same end, and the
# reverse (verify/repro_checkpoint.sh).
#
# Usage: verify/repro.sh [--quick] [--build-only] [--list]   (from the repository root, or anywhere)
#   --quick        a CI-sized subset on scenes/small.scene
#   --build-only   build the CLI and the test runner in every configuration of the matrix
#                  (conforming or not; x86-64-v3 too on a CPU without it) and run nothing:
#                  fails when one does not build. No emulator is needed.
#   --list         print the build matrix and exit
# Environment:
#   REPRO_SCENES   space-separated scene files to run (default: the scenes named in golden/QUICK,
#                  else scenes/small.scene and scenes/default.scene; --quick: scenes/small.scene)
#   REPRO_NC_SCENES  scenes for the non-conforming builds (default: the first scene whose name
#                  starts with "small", else the first scene; "all" = every scene). One differing
#                  hash is all they need to show, and x87 under qemu-i386 is very slow.
#   REPRO_BUILDS   space-separated build names to run (overrides the matrix; see --list)
#   REPRO_DIR      where the builds go (default build/repro; each build in REPRO_DIR/<name>)
#   REPRO_TIMEOUT  seconds allowed for one run of one scene (default 1800)
#   REPRO_ALLOW_MISSING=1  skip builds whose compiler or emulator is missing instead of failing
#   REPRO_CKPT_SCENE  scene of the checkpoint test (default golden/small_stagnation.scene);
#                  REPRO_CKPT=0 skips the test
#   REPRO_WHERE=0  do not locate differences: by default, for each build whose hash differs from
#                  the reference build's, its first differing scene is rerun by both with
#                  verify/where.sh, which prints where they part (timestep, update, node, field,
#                  ulps; the traces and dumps in REPRO_DIR/where-<build>)
#   MAKE           the make to use (set by mk/repro.mk so the jobserver is shared)
set -u

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root" || exit 2
MAKE=${MAKE:-make}
dir=${REPRO_DIR:-build/repro}
timeout_s=${REPRO_TIMEOUT:-1800}
quick=0
list=0
build_only=0
for a in "$@"; do
    case $a in
        --quick) quick=1 ;;
        --build-only) build_only=1 ;;
        --list) list=1 ;;
        -h|--help) sed -n '2,33p' "$0"; exit 0 ;;
        *) echo "repro: unknown argument '$a'" >&2; exit 2 ;;
    esac
done

# The matrix. name|compiler|OPT|CFLAGS|LDFLAGS|AR|runner|conforming|what
#   runner: native, qemu-aarch64, qemu-arm, i386 (native when the kernel runs 32-bit x86
#   binaries, else qemu-i386), v3 (native, only when the CPU has AVX2+FMA).
# Cross builds link statically so qemu-user runs them without a sysroot.
# Non-conforming builds append their bad flag to CFLAGS, which the Makefile puts after its own
# -ffp-contract=off, so the bad flag wins.
matrix=(
  "gcc-O0|gcc|-O0|||ar|native|yes|x86-64 gcc"
  "gcc-O2|gcc|-O2|||ar|native|yes|x86-64 gcc"
  "gcc-O3|gcc|-O3|||ar|native|yes|x86-64 gcc"
  "gcc-O3-v3|gcc|-O3|-march=x86-64-v3||ar|v3|yes|x86-64-v3 (AVX2+FMA ISA) gcc"
  "clang-O0|clang|-O0|||ar|native|yes|x86-64 clang"
  "clang-O2|clang|-O2|||ar|native|yes|x86-64 clang"
  "clang-O3|clang|-O3|||ar|native|yes|x86-64 clang"
  "clang-O3-v3|clang|-O3|-march=x86-64-v3||ar|v3|yes|x86-64-v3 (AVX2+FMA ISA) clang"
  "i686-sse2|i686-linux-gnu-gcc|-O2|-msse2 -mfpmath=sse|-static|i686-linux-gnu-ar|i386|yes|i686 SSE2 gcc"
  "aarch64-O2|aarch64-linux-gnu-gcc|-O2||-static|aarch64-linux-gnu-ar|qemu-aarch64|yes|aarch64 gcc"
  "aarch64-O3|aarch64-linux-gnu-gcc|-O3||-static|aarch64-linux-gnu-ar|qemu-aarch64|yes|aarch64 gcc"
  "armhf-O2|arm-linux-gnueabihf-gcc|-O2||-static|arm-linux-gnueabihf-ar|qemu-arm|yes|armv7 VFP gcc"
  "s390x-O2|s390x-linux-gnu-gcc|-O2||-static|s390x-linux-gnu-ar|qemu-s390x|yes|s390x big-endian gcc"
  "ppc64le-O2|powerpc64le-linux-gnu-gcc|-O2||-static|powerpc64le-linux-gnu-ar|qemu-ppc64le|yes|ppc64le gcc"
  "riscv64-O2|riscv64-linux-gnu-gcc|-O2||-static|riscv64-linux-gnu-ar|qemu-riscv64|yes|riscv64 gcc"
  "mips-O2|mips-linux-gnu-gcc|-O2||-static|mips-linux-gnu-ar|qemu-mips|yes|mips32r2 big-endian gcc"
  "aarch64-fma|aarch64-linux-gnu-gcc|-O2|-ffp-contract=fast|-static|aarch64-linux-gnu-ar|qemu-aarch64|no|aarch64 -ffp-contract=fast"
  "gcc-v3-fma|gcc|-O2|-march=x86-64-v3 -ffp-contract=fast||ar|v3|no|x86-64-v3 -ffp-contract=fast"
  "s390x-fma|s390x-linux-gnu-gcc|-O2|-ffp-contract=fast|-static|s390x-linux-gnu-ar|qemu-s390x|no|s390x -ffp-contract=fast"
  "ppc64le-fma|powerpc64le-linux-gnu-gcc|-O2|-ffp-contract=fast|-static|powerpc64le-linux-gnu-ar|qemu-ppc64le|no|ppc64le -ffp-contract=fast"
  "riscv64-fma|riscv64-linux-gnu-gcc|-O2|-ffp-contract=fast|-static|riscv64-linux-gnu-ar|qemu-riscv64|no|riscv64 -ffp-contract=fast"
  "i686-x87|i686-linux-gnu-gcc|-O2|-mfpmath=387|-static|i686-linux-gnu-ar|i386|no|i686 x87 -mfpmath=387"
)
quick_names="gcc-O0 gcc-O3 clang-O2 i686-sse2 aarch64-O2 aarch64-fma s390x-O2"
# Big-endian builds: each is paired with a native build in the checkpoint test.
big_endian="s390x-O2 mips-O2"

if [ -n "${REPRO_BUILDS:-}" ]; then want=$REPRO_BUILDS
elif [ $quick -eq 1 ]; then want=$quick_names
else want=""
fi
builds=()
for row in "${matrix[@]}"; do
    n=${row%%|*}
    if [ -z "$want" ] || [[ " $want " == *" $n "* ]]; then builds+=("$row"); fi
done
if [ $list -eq 1 ]; then
    printf '%-12s %-26s %-4s %-38s %-8s %s\n' build compiler OPT CFLAGS LDFLAGS runner
    for row in "${builds[@]}"; do
        IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
        printf '%-12s %-26s %-4s %-38s %-8s %s%s\n' "$n" "$cc" "$opt" "${cfl:--}" "${ldf:--}" "$run" \
            "$([ "$conf" = no ] && echo '  (non-conforming)')"
    done
    exit 0
fi
[ ${#builds[@]} -gt 0 ] || { echo "repro: no build selected"; exit 2; }

# The scenes.
if [ -n "${REPRO_SCENES:-}" ]; then
    read -r -a scenes <<<"$REPRO_SCENES"
elif [ $quick -eq 1 ]; then
    scenes=(scenes/small.scene)
else
    # The quick golden set (golden/QUICK): the long paper scenes (minutes each natively, hours
    # under qemu) would make the matrix unaffordable; REPRO_SCENES adds them by name.
    scenes=()
    while read -r n; do
        case $n in ''|'#'*) continue ;; esac
        [ -f "golden/$n.scene" ] && scenes+=("golden/$n.scene")
    done < golden/QUICK
    if [ ${#scenes[@]} -eq 0 ]; then scenes=(scenes/small.scene scenes/default.scene); fi
fi
for s in "${scenes[@]}"; do
    [ -f "$s" ] || { echo "repro: scene $s not found"; exit 2; }
done

# Scenes of the non-conforming builds.
if [ "${REPRO_NC_SCENES:-}" = all ]; then nc_scenes=("${scenes[@]}")
elif [ -n "${REPRO_NC_SCENES:-}" ]; then read -r -a nc_scenes <<<"$REPRO_NC_SCENES"
else
    nc_scenes=("${scenes[0]}")
    for s in "${scenes[@]}"; do
        case $(basename "$s") in small*) nc_scenes=("$s"); break ;; esac
    done
fi
conf_of() { local row; for row in "${builds[@]}"; do [ "${row%%|*}" = "$1" ] && { IFS='|' read -r _ _ _ _ _ _ _ c _ <<<"$row"; echo "$c"; return; }; done; }

now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
has_v3() { grep -qw fma /proc/cpuinfo 2>/dev/null && grep -qw avx2 /proc/cpuinfo 2>/dev/null; }
norm_hash() { tr 'A-F' 'a-f' | sed -e 's/^0x//'; }
# The hash a run printed: the first `hash:` line on stdout, else one in the files it wrote.
hash_of() { # log outdir
    local h
    h=$(sed -n 's/^.*hash:[[:space:]]*\(0[xX]\)\{0,1\}\([0-9a-fA-F]\{1,16\}\).*$/\2/p' "$1" | head -n 1)
    if [ -z "$h" ] && [ -d "$2" ]; then
        h=$(cat "$2"/* 2>/dev/null | sed -n 's/^.*hash[:=[:space:]]*\(0[xX]\)\{0,1\}\([0-9a-fA-F]\{16\}\).*$/\2/p' | head -n 1)
    fi
    printf '%s' "$h" | norm_hash
}
# The hash a golden/NAME.expected file records, if it has one we can read.
golden_hash() { # scene
    local e=${1%.scene}.expected
    [ -f "$e" ] || return 0
    sed -n 's/^.*hash[:=[:space:]]*\(0[xX]\)\{0,1\}\([0-9a-fA-F]\{16\}\).*$/\2/p' "$e" | head -n 1 | norm_hash
}

if [ $build_only -eq 1 ]; then echo "repro: build only: ${#builds[@]} builds; logs in $dir/<build>/"
else echo "repro: ${#builds[@]} builds x ${#scenes[@]} scenes (${scenes[*]}); logs in $dir/<build>/"; fi
t_all=$(now)
mkdir -p "$dir"
declare -A cell time_b time_r note pre_of
# Phase 1: build each configuration (one after another; each build uses make's jobserver).
nb=0
for row in "${builds[@]}"; do
    IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
    nb=$((nb + 1))
    bdir=$dir/$n
    note[$n]=""
    # Toolchain and emulator present?
    miss=""
    command -v "$cc" >/dev/null 2>&1 || miss="$cc"
    # Building needs neither the emulator nor the CPU that runs the result.
    [ $build_only -eq 1 ] || case $run in
        qemu-*) command -v "$run" >/dev/null 2>&1 || miss="${miss:+$miss, }$run" ;;
        v3) has_v3 || { note[$n]="skipped: this CPU has no AVX2+FMA"; continue; } ;;
    esac
    if [ -n "$miss" ]; then note[$n]="missing: $miss"; continue; fi
    # Fresh directory when the flags changed (the Makefile does not track flags).
    stamp="CC=$cc OPT=$opt CFLAGS=$cfl LDFLAGS=$ldf AR=$ar"
    if [ -f "$bdir/flags" ] && [ "$(cat "$bdir/flags")" != "$stamp" ]; then rm -rf "$bdir"; fi
    mkdir -p "$bdir"
    printf '%s\n' "$stamp" >"$bdir/flags"
    printf 'repro: build [%d/%d] %-12s ... ' "$nb" "${#builds[@]}" "$n"
    t0=$(now)
    if ! $MAKE --no-print-directory -C "$root" B="$bdir" CC="$cc" OPT="$opt" CFLAGS="$cfl" \
            LDFLAGS="$ldf" AR="$ar" "$bdir/clayfilm" "$bdir/cftest" >"$bdir/build.log" 2>&1; then
        echo "FAILED (see $bdir/build.log):"
        grep -E 'error:|Error [0-9]|undefined reference' "$bdir/build.log" | sort -u | head -n 8 | sed 's/^/    /'
        note[$n]="build failed"
        continue
    fi
    time_b[$n]=$(secs "$t0" "$(now)")
    echo "${time_b[$n]}s"
    [ $build_only -eq 0 ] || continue
    bin=$bdir/clayfilm
    pre_of[$n]=""
    case $run in
        qemu-*) pre_of[$n]=$run ;;
        i386)
            "$bin" --help </dev/null >/dev/null 2>&1
            if [ $? -eq 126 ]; then
                if command -v qemu-i386 >/dev/null 2>&1; then pre_of[$n]=qemu-i386; note[$n]="under qemu-i386"
                else note[$n]="missing: qemu-i386 (this kernel cannot run 32-bit x86)"; unset 'time_b[$n]'; fi
            fi ;;
    esac
done

if [ $build_only -eq 1 ]; then
    fail=0
    nok=0
    for row in "${builds[@]}"; do
        IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
        if [ -n "${time_b[$n]:-}" ]; then nok=$((nok + 1)); continue; fi
        case ${note[$n]} in
            missing:*) [ "${REPRO_ALLOW_MISSING:-0}" = 1 ] && { echo "repro: $n not built (${note[$n]})"; continue; } ;;
        esac
        echo "repro: $n: ${note[$n]}"
        fail=1
    done
    echo "repro: built $nok of ${#builds[@]} configurations in $(secs "$t_all" "$(now)")s"
    if [ $fail -eq 0 ]; then echo "repro: OK: every configuration builds"; else echo "repro: FAILED: see above"; fi
    exit $fail
fi

# The checkpoint test pairs each big-endian build with a native conforming one, the first not
# at -O0 (its straight runs are the cheap side).
ckpt_native=""
for row in "${builds[@]}"; do
    IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
    [ "$run" = native ] && [ "$conf" = yes ] && [ -n "${time_b[$n]:-}" ] || continue
    [ -n "$ckpt_native" ] || ckpt_native=$n
    if [ "$opt" != -O0 ]; then ckpt_native=$n; break; fi
done
ckpt_scene=${REPRO_CKPT_SCENE:-golden/small_stagnation.scene}
ckpt_builds=()
if [ "${REPRO_CKPT:-1}" != 0 ] && [ -n "$ckpt_native" ]; then
    for n in $big_endian; do [ -n "${time_b[$n]:-}" ] && ckpt_builds+=("$n"); done
fi
run_ckpt() { # big-endian build
    local out=$dir/checkpoint-$1
    timeout "$timeout_s" bash verify/repro_checkpoint.sh "$out" "$ckpt_scene" \
        "$1" "${pre_of[$1]} $dir/$1/clayfilm" "$ckpt_native" "$dir/$ckpt_native/clayfilm" \
        >"$out.log" 2>&1
    echo $? >"$out.rc"
}

# Phase 2: run every (build, scene), REPRO_JOBS at a time (default: the number of cores),
# emulated runs first since they are the slow ones.
run_one() { # build scene
    local bdir=$dir/$1 sn out ts
    sn=$(basename "$2" .scene)
    out=$bdir/out/$sn
    rm -rf "$out" "$bdir/$sn.rc"
    mkdir -p "$out"
    ts=$(now)
    # shellcheck disable=SC2086
    timeout "$timeout_s" ${pre_of[$1]} "$bdir/clayfilm" run "$2" --out "$out" >"$bdir/$sn.log" 2>&1
    echo $? >"$bdir/$sn.rc"
    secs "$ts" "$(now)" >"$bdir/$sn.secs"
}
jobs_max=${REPRO_JOBS:-$(nproc 2>/dev/null || echo 2)}
queue=()
for n in "${ckpt_builds[@]}"; do queue+=("@checkpoint|$n"); done
for pass in emulated native; do
    for row in "${builds[@]}"; do
        n=${row%%|*}
        [ -n "${time_b[$n]:-}" ] || continue
        if [ -n "${pre_of[$n]}" ] && [ $pass = native ]; then continue; fi
        if [ -z "${pre_of[$n]}" ] && [ $pass = emulated ]; then continue; fi
        if [ "$(conf_of "$n")" = no ]; then
            for s in "${nc_scenes[@]}"; do queue+=("$n|$s"); done
        else
            for s in "${scenes[@]}"; do queue+=("$n|$s"); done
        fi
    done
done
echo "repro: ${#queue[@]} runs, $jobs_max at a time"
t_runs=$(now)
running=0
for job in "${queue[@]}"; do
    if [ $running -ge "$jobs_max" ]; then wait -n; running=$((running - 1)); fi
    if [ "${job%%|*}" = @checkpoint ]; then run_ckpt "${job#*|}" &
    else run_one "${job%%|*}" "${job#*|}" &
    fi
    running=$((running + 1))
done
wait
echo "repro: runs took $(secs "$t_runs" "$(now)")s"
for job in "${queue[@]}"; do
    n=${job%%|*}; s=${job#*|}; sn=$(basename "$s" .scene); bdir=$dir/$n
    [ "$n" != @checkpoint ] || continue
    rc=$(cat "$bdir/$sn.rc" 2>/dev/null || echo 255)
    h=$(hash_of "$bdir/$sn.log" "$bdir/out/$sn")
    if [ "$rc" -eq 124 ]; then cell[$n,$sn]="TIMEOUT"
    elif [ "$rc" -ne 0 ] || [ -z "$h" ]; then cell[$n,$sn]="ERROR(rc=$rc)"
    else cell[$n,$sn]=$h; fi
    time_r[$n]=$(awk -v a="${time_r[$n]:-0}" -v d="$(cat "$bdir/$sn.secs" 2>/dev/null || echo 0)" \
        'BEGIN { printf "%.1f", a + d }')
done

# The reference: the first conforming build that produced hashes.
ref=""
for row in "${builds[@]}"; do
    IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
    if [ "$conf" = yes ] && [ -n "${time_r[$n]:-}" ]; then ref=$n; break; fi
done

fail=0
reasons=()
hw=18
echo
echo "Reproducibility table (hash: of each run; '=' same as ${ref:-?}, '!' differs):"
printf '%-12s %-34s' build target
for s in "${scenes[@]}"; do printf ' %-*s' $hw "$(basename "$s" .scene | cut -c1-$hw)"; done
printf ' %7s %7s  %s\n' build_s run_s note
for row in "${builds[@]}"; do
    IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
    printf '%-12s %-34s' "$n" "$(printf '%s %s' "$what" "$opt" | cut -c1-34)"
    ndiff=0
    nres=0
    for s in "${scenes[@]}"; do
        sn=$(basename "$s" .scene)
        v=${cell[$n,$sn]:-}
        r=${cell[$ref,$sn]:-}
        if [ -z "$v" ]; then printf ' %-*s' $hw "-"; continue; fi
        mark=" "
        case $v in
            ERROR*|TIMEOUT) mark=" " ;;
            *) nres=$((nres + 1))
               if [ -n "$ref" ] && [ "$n" != "$ref" ]; then
                   if [ "$v" = "$r" ]; then mark="="; else mark="!"; ndiff=$((ndiff + 1)); fi
               fi ;;
        esac
        printf ' %-*s' $hw "$v$mark"
        case $v in ERROR*|TIMEOUT) [ "$conf" = yes ] && { fail=1; reasons+=("$n on $sn: $v (log $dir/$n/$sn.log: $(tail -n 2 "$dir/$n/$sn.log" | tr "\n" " "))"); } ;; esac
    done
    nt="${note[$n]:-}"
    if [ "$conf" = no ]; then
        nt="non-conforming (expected to differ)${nt:+; $nt}"
        if [ $nres -gt 0 ]; then
            if [ $ndiff -gt 0 ]; then nt="$nt: DIFFERED on $ndiff/$nres"
            else nt="$nt: did NOT differ on any of $nres scenes"; fi
        fi
    elif [ $ndiff -gt 0 ]; then
        fail=1; reasons+=("$n: hash differs from $ref on $ndiff scene(s)")
    fi
    printf ' %7s %7s  %s\n' "${time_b[$n]:--}" "${time_r[$n]:--}" "$nt"
    if [ "$conf" = yes ]; then
        case "${note[$n]:-}" in
            missing:*) if [ "${REPRO_ALLOW_MISSING:-0}" != 1 ]; then fail=1; reasons+=("$n: ${note[$n]}"); fi ;;
            "build failed") fail=1; reasons+=("$n: build failed (log $dir/$n/build.log)") ;;
        esac
    fi
done

# Goldens.
for s in "${scenes[@]}"; do
    sn=$(basename "$s" .scene)
    g=$(golden_hash "$s")
    [ -n "$g" ] || continue
    v=${cell[$ref,$sn]:-}
    if [ "$v" = "$g" ]; then echo "golden: $sn matches ${s%.scene}.expected ($g)"
    else fail=1; reasons+=("$sn: $ref gives ${v:-nothing}, ${s%.scene}.expected says $g"); fi
done

# Checkpoints across byte order.
for n in "${ckpt_builds[@]}"; do
    out=$dir/checkpoint-$n
    echo
    sed 's/^/  /' "$out.log" 2>/dev/null | sed "1i checkpoint test, $n against $ckpt_native on $ckpt_scene (log $out.log):"
    rc=$(cat "$out.rc" 2>/dev/null || echo 255)
    if [ "$rc" -ne 0 ]; then fail=1; reasons+=("checkpoint test $n against $ckpt_native: rc $rc (log $out.log)"); fi
done
if [ "${REPRO_CKPT:-1}" != 0 ] && [ ${#ckpt_builds[@]} -eq 0 ]; then
    echo; echo "checkpoint test: not run (no big-endian build and native build both built)"
fi

echo
if [ -z "$ref" ]; then fail=1; reasons+=("no conforming build produced a hash"); fi
ncd=0
for row in "${builds[@]}"; do
    IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
    [ "$conf" = no ] || continue
    case ${note[$n]:-} in missing:*|skipped:*|"build failed") echo "non-conforming $n: not run (${note[$n]})"; continue ;; esac
    d=0; m=0
    for s in "${scenes[@]}"; do
        sn=$(basename "$s" .scene); v=${cell[$n,$sn]:-}; r=${cell[$ref,$sn]:-}
        case $v in ""|ERROR*|TIMEOUT) continue ;; esac
        if [ "$v" != "$r" ]; then d=$((d + 1)); else m=$((m + 1)); fi
    done
    if [ $d -gt 0 ]; then
        ncd=$((ncd + 1))
        echo "non-conforming $n: differed on $d of $((d + m)) scenes, as expected (the hash catches it)"
    else
        echo "non-conforming $n: matched on all $m scenes: NOT detected by these scenes (not a failure)"
    fi
done
# Where each differing build parts from the reference, on its first differing scene.
if [ "${REPRO_WHERE:-1}" != 0 ] && [ -n "$ref" ]; then
    for row in "${builds[@]}"; do
        IFS='|' read -r n cc opt cfl ldf ar run conf what <<<"$row"
        [ "$n" != "$ref" ] || continue
        for s in "${scenes[@]}"; do
            sn=$(basename "$s" .scene); v=${cell[$n,$sn]:-}; r=${cell[$ref,$sn]:-}
            case $v in ""|ERROR*|TIMEOUT) continue ;; esac
            [ "$v" != "$r" ] || continue
            echo
            echo "where $n parts from $ref ($what $opt):"
            timeout "$timeout_s" sh verify/where.sh "$s" "${pre_of[$ref]} $dir/$ref/clayfilm" \
                "${pre_of[$n]} $dir/$n/clayfilm" "$dir/where-$n" | sed 's/^/  /'
            break
        done
    done
fi

if [ $fail -eq 0 ]; then
    echo "repro: OK: every conforming build gave the same hash as $ref on every scene"
else
    echo "repro: FAILED:"
    for r in "${reasons[@]}"; do echo "  - $r"; done
fi
exit $fail
