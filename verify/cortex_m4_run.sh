#!/usr/bin/env bash
# cortex_m4_run.sh - `make cortex-m4-run`: the core on an emulated Cortex-M4 board, bare metal.
# Builds a firmware image of our own (verify/port/mps2/: vector table and startup code, linker
# script, semihosting output, no C runtime; newlib only for memcpy and sqrt) around the core
# built for the Cortex-M4 (mk/port.mk), runs one golden scene on qemu-system-arm's mps2-an386
# board (Cortex-M4 with FPv4-SP) under -icount shift=0, and checks that the summary it prints
# over semihosting, hash included, is golden/NAME.expected line for line. Reports flash, RAM,
# workspace, stack high-water mark and the instructions per node-update (docs/porting.md).
# Environment (set by mk/port.mk): CM4_CC CM4_CFLAGS CM4_ARCH CM4_B CM4_RUN_SCENE CM4_TIMEOUT
set -euo pipefail
cc=${CM4_CC:-arm-none-eabi-gcc}
b=${CM4_B:-build/cortex-m4}/mps2
scene=${CM4_RUN_SCENE:-golden/small_coarse.scene}
expected=${scene%.scene}.expected
timeout_s=${CM4_TIMEOUT:-1800}
src=verify/port/mps2
size=${cc%gcc}size
qemu=qemu-system-arm
command -v "$qemu" >/dev/null 2>&1 ||
    { echo "cortex-m4-run: $qemu not found (apt-get install qemu-system-arm)"; exit 1; }
[ -f "$expected" ] || { echo "cortex-m4-run: $expected not found"; exit 1; }
mkdir -p "$b"

# The scene as C assignments onto cf_scene_default(): keys are cf_scene field names (golden/
# README.md). Only numbers (and inf) are taken: an enum value would need the CLI's name table.
awk -v f="$scene" '
    BEGIN { print "/* written by verify/cortex_m4_run.sh from " f " */"
            print "static void cm4_scene_set(cf_scene *s)"; print "{" }
    { sub(/#.*/, ""); gsub(/^[ \t]+|[ \t\r]+$/, "") }
    $0 == "" { next }
    {
        k = $0; sub(/[ \t]*=.*/, "", k); v = $0; sub(/^[^=]*=[ \t]*/, "", v)
        if (k !~ /^[A-Za-z_][A-Za-z0-9_]*$/ || index($0, "=") == 0) {
            printf "%s:%d: not a key = value line\n", f, NR > "/dev/stderr"; bad = 1; next }
        if (v ~ /^[-+]?inf$/) v = (v ~ /^-/ ? "-" : "") "__builtin_inf()"
        else if (v !~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) {
            printf "%s:%d: %s = %s: the bare-metal run takes numeric values only\n", f, NR, k, v > "/dev/stderr"
            bad = 1; next }
        printf "    s->%s = %s;\n", k, v
    }
    END { print "}"; exit bad }' "$scene" >"$b/scene_set.h"

build() { # output.elf extra-cflags...
    local out=$1 o
    shift
    for o in startup semihost counter run_scene; do
        # shellcheck disable=SC2086
        $cc $CM4_CFLAGS -I"$src" -I"$b" "$@" -c "$src/$o.c" -o "$b/$o.o"
    done
    # shellcheck disable=SC2086
    $cc $CM4_ARCH -Os -nostartfiles --specs=nano.specs -Wl,--gc-sections -T "$src/mps2_an386.ld" \
        -Wl,-Map="${out%.elf}.map" -o "$out" "$b/startup.o" "$b/semihost.o" "$b/counter.o" \
        "$b/run_scene.o" "${CM4_B:-build/cortex-m4}/libclayfilm.a" -lm
}
board() { # elf extra-qemu-args...
    local elf=$1
    shift
    # Semihosting output to stdout (a chardev of its own), qemu's own messages to stderr.
    timeout "$timeout_s" "$qemu" -M mps2-an386 -nographic -monitor none -serial none \
        -chardev stdio,id=semihost -semihosting-config enable=on,target=native,chardev=semihost \
        "$@" -kernel "$elf"
}

# The workspace, measured by the firmware itself on this ABI, then the real image.
build "$b/probe.elf" -DCM4_PROBE
ws=$(board "$b/probe.elf" | sed -n 's/^cm4: workspace_bytes: \([0-9]*\)$/\1/p')
[ -n "$ws" ] || { echo "cortex-m4-run: the probe firmware printed no workspace size"; exit 1; }
build "$b/run.elf" -DCM4_WORKSPACE_BYTES="${ws}u"

echo "cortex-m4-run: firmware $b/run.elf for $scene (mps2-an386, Cortex-M4, soft double):"
"$size" -A "$b/run.elf" | awk '$1 ~ /^\./ && $1 !~ /^\.(debug|comment|ARM\.attributes)/ && $2 > 0 {
    printf "  %-12s %7d bytes\n", $1, $2 }'
read -r text data bss _ < <("$size" "$b/run.elf" | tail -n 1)
stack=$(awk '/^ *STACK_BYTES *=/ { v = $3; sub(/;/, "", v); sub(/K$/, "", v); print v * 1024 }' "$src/mps2_an386.ld")
echo "  flash (text+data) $((text + data)) bytes; RAM (data+bss) $((data + bss)) bytes =" \
     "workspace $ws + stack region $stack + $((data + bss - ws - stack)) other"

echo "  by origin (linker map):"
awk -f verify/port/map_origins.awk "$b/run.map" | sort

echo "cortex-m4-run: running on qemu-system-arm -M mps2-an386 -icount shift=0 ..."
t0=$(date +%s.%N)
set +e
board "$b/run.elf" -icount shift=0 >"$b/run.out" 2>"$b/run.err"
rc=$?
set -e
t1=$(date +%s.%N)
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
if [ $rc -ne 0 ]; then
    echo "cortex-m4-run: the firmware exited with $rc after ${wall}s:"
    sed 's/^/  /' "$b/run.out" "$b/run.err" | tail -n 5
    exit 1
fi
grep -v '^cm4: ' "$b/run.out" >"$b/summary.txt"
val() { sed -n "s/^cm4: $1: //p" "$b/run.out"; }
updates=$(sed -n 's/^updates: //p' "$b/summary.txt")
awk -v ws="$(val workspace_bytes)" -v L="$(val L)" -v H="$(val H)" -v nodes="$(val nodes)" \
    -v springs="$(val springs)" -v su="$(val stack_used)" -v ss="$(val stack_size)" \
    -v si="$(val spin_instructions)" -v st="$(val spin_ticks)" -v rt="$(val run_ticks)" \
    -v up="$updates" -v wall="$wall" 'BEGIN {
    ipt = si / st; ins = rt * ipt
    printf "  L = %d, H = %d: %d nodes, %d springs; workspace %d bytes; stack high-water %d of %d bytes\n", L, H, nodes, springs, ws, su, ss
    printf "  calibration: %d instructions = %d timer ticks (%.3f instructions per tick)\n", si, st, ipt
    printf "  run: %d ticks = %.4g instructions for %d updates: %.0f instructions per update, %.1f per node-update\n", rt, ins, up, ins / up, ins / up / nodes
    printf "  emulation took %s s wall\n", wall
}'
echo "  summary over semihosting:"
sed 's/^/    /' "$b/summary.txt"
if diff -u "$expected" "$b/summary.txt" >"$b/summary.diff"; then
    echo "cortex-m4-run: identical to $expected (hash $(sed -n 's/^hash: //p' "$b/summary.txt"))"
else
    echo "cortex-m4-run: DIFFERENT from $expected:"
    sed 's/^/  /' "$b/summary.diff"
    exit 1
fi
