#!/usr/bin/env bash
# cortex_m4.sh - second half of `make cortex-m4` (mk/port.mk builds the core objects for the
# Cortex-M4 and its ABI twin first): measure the workspace on the bare-metal EABI under qemu-arm,
# link verify/port/cortex_m4_main.c with that exact static buffer, print flash/RAM figures and
# the deepest stack through the core, which must fit the firmware's stack region.
# Environment (set by mk/port.mk): CM4_CC CM4_CFLAGS CM4_LDFLAGS CM4_B HOST_WS PORT_SIZES
set -euo pipefail
cc=${CM4_CC:-arm-none-eabi-gcc}
b=${CM4_B:-build/cortex-m4}
sizes=${PORT_SIZES:-20 8 80 12}
tool=${cc%gcc}
size=${tool}size
nm=${tool}nm
readelf=${tool}readelf

echo "cortex-m4: workspace (cf_workspace_bytes) by ABI:"
if command -v qemu-arm >/dev/null 2>&1; then
    # shellcheck disable=SC2086
    eabi=$(qemu-arm -cpu max "$b/eabi/workspace_bytes" $sizes)
else
    echo "cortex-m4: qemu-arm not found (apt-get install qemu-user): cannot measure the EABI workspace"
    exit 1
fi
# shellcheck disable=SC2086
host=$("${HOST_WS:-build/workspace_bytes}" $sizes)
printf '  bare-metal ARM EABI (Cortex-M4 layout): %s\n' "$(printf '%s\n' "$eabi" | head -n 1)"
printf '%s\n' "$eabi" | tail -n +2 | sed 's/^/    /'
printf '  host %s: %s\n' "$(uname -m)" "$(printf '%s\n' "$host" | head -n 1)"
printf '%s\n' "$host" | tail -n +2 | sed 's/^/    /'
ws=$(printf '%s\n' "$eabi" | sed -n 's/^L=20 H=8 workspace_bytes=\([0-9]*\)$/\1/p')
[ -n "$ws" ] || { echo "cortex-m4: no L=20 H=8 figure from the EABI run"; exit 1; }
sim_size=$(printf '%s\n' "$eabi" | sed -n 's/.*sizeof(struct cf_sim) = \([0-9]*\).*/\1/p')

# The program, with the workspace measured above as its static buffer. The layout check makes
# the compiler confirm that the Cortex-M4 build has the same struct cf_sim as the ABI twin.
cat >"$b/layout_check.c" <<EOF
#include "sim.h"
typedef char cm4_layout_check[(sizeof(struct cf_sim) == ${sim_size}u) ? 1 : -1];
extern cm4_layout_check cm4_layout_ok;
EOF
# shellcheck disable=SC2086
$cc $CM4_CFLAGS -c "$b/layout_check.c" -o "$b/layout_check.o" ||
    { echo "cortex-m4: struct cf_sim differs between the Cortex-M4 and its ABI twin"; exit 1; }
# shellcheck disable=SC2086
$cc $CM4_CFLAGS -DCM4_WORKSPACE_BYTES="${ws}u" -c verify/port/cortex_m4_main.c -o "$b/cortex_m4_main.o"
# shellcheck disable=SC2086
$cc $CM4_LDFLAGS -Wl,-Map="$b/cortex_m4.map" -o "$b/cortex_m4.elf" "$b/cortex_m4_main.o" \
    "$b/libclayfilm.a" -lm

echo
echo "cortex-m4: core objects (arm-none-eabi-gcc -mcpu=cortex-m4 -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os):"
"$size" -t "$b"/core/*.o | sed 's/^/  /'
echo
echo "cortex-m4: program verify/port/cortex_m4_main.c (L=20 H=8, static workspace of $ws bytes):"
"$size" "$b/cortex_m4.elf" | sed 's/^/  /'
read -r text data bss _ < <("$size" "$b/cortex_m4.elf" | tail -n 1)
echo "  flash (text+data) = $((text + data)) bytes, static RAM (data+bss) = $((data + bss)) bytes" \
     "(of which workspace $ws), plus stack"
# Where the flash and RAM go, from the linker map (input sections kept after --gc-sections).
echo "  by origin (linker map):"
awk -f verify/port/map_origins.awk "$b/cortex_m4.map" | sort
"$nm" -g --defined-only "$b/libclayfilm.a" | awk 'NF == 3 { print $3 }' | sort -u >"$b/defined.txt"
"$nm" -u "$b/libclayfilm.a" | awk 'NF { print $NF }' | grep -v ':$' | sort -u >"$b/undefined.txt"
echo "  the core needs from outside: $(comm -23 "$b/undefined.txt" "$b/defined.txt" | tr '\n' ' ')"
echo
echo "cortex-m4: largest stack frames (-fstack-usage, bytes per function):"
cat "$b"/core/*.su | sort -t$'\t' -k2 -n -r | head -n 5 | sed 's/^/  /'
# Worst-case stack depth through the core's call graph (-fcallgraph-info=su): the frame of each
# function plus its deepest callee. libgcc's soft-double routines are leaves with small frames
# and are counted as 0 here. gcc writes an indirect call (relax.c's solver table) as a call to
# __indirect_call; it stands here for a call to every function whose address the core takes,
# found in the objects' relocations: any reference to a function that is not a call or a branch
# (debug and unwind sections aside). A static function is referenced through its section.
taken=$(for o in "$b"/core/*.o; do
    "$readelf" -rW "$o" | awk -v src="src/core/$(basename "$o" .o).c" '
        /^Relocation section/ { skip = ($3 ~ /debug|exidx|extab/) }
        !skip && /^[0-9a-f]+ / && NF >= 5 && $3 !~ /_(CALL|JUMP[0-9]*|PC2[24]|V4BX|NONE)$/ {
            s = $5; sub(/^\.text\./, "", s); print s; print src ":" s
        }'
done | sort -u | tr '\n' ' ')
# The firmware's stack region (verify/port/mps2/mps2_an386.ld): the deepest path must fit in it.
budget=$(awk '/^ *STACK_BYTES *=/ { v = $3; sub(/;/, "", v); sub(/K$/, "", v); print v * 1024 }' \
    verify/port/mps2/mps2_an386.ld)
echo "cortex-m4: deepest stack through the core (call graph, core frames only; >* an indirect call):"
cat "$b"/core/*.ci | awk -v taken="$taken" -v budget="$budget" '
    /^node:/ {
        t = $0; sub(/.*title: "/, "", t); sub(/".*/, "", t)
        l = $0; by = 0
        if (match(l, /[0-9]+ bytes/)) { by = substr(l, RSTART, RLENGTH) + 0; defined[t] = 1 }
        if (!(t in size) || by > 0) size[t] = by
    }
    /^edge:/ {
        a = $0; sub(/.*sourcename: "/, "", a); sub(/".*/, "", a)
        c = $0; sub(/.*targetname: "/, "", c); sub(/".*/, "", c)
        if (!((a, c) in seen)) { seen[a, c] = 1; kids[a] = kids[a] " " c }
        if (c == "__indirect_call" && !(a in callers)) { callers[a] = 1; sites = sites " " a }
    }
    function deep(n,    k, i, m, d, best, ks) {
        if (n in memo) return memo[n]
        if (n in busy) { recursive = recursive " " n; return 0 }
        busy[n] = 1; m = 0; best = ""
        k = split(kids[n], ks, " ")
        for (i = 1; i <= k; i++) { d = deep(ks[i]); if (d > m) { m = d; best = ks[i] } }
        delete busy[n]; via[n] = best
        return memo[n] = size[n] + m
    }
    function path(n,    p) {
        p = n; while (via[n] != "") { n = via[n]; p = p " > " n }
        gsub(/ > __indirect_call > /, " >* ", p); gsub(/[^ ]*:/, "", p); return p
    }
    END {
        k = split(taken, ts, " ")
        for (i = 1; i <= k; i++)
            if (ts[i] in defined) { targets = targets " " ts[i]; kids["__indirect_call"] = targets }
        if (sites != "") {
            if (targets == "") {
                print "  indirect calls in" sites ", but no function whose address the core takes"
                exit 1
            }
            printf "  indirect calls (in%s) may reach, with the deepest stack below each:\n   ", sites
            k = split(targets, ts, " ")
            for (i = 1; i <= k; i++) { t = ts[i]; d = deep(t); sub(/.*:/, "", t); printf " %s %d", t, d }
            printf "\n"
        }
        split("cf_init cf_step cf_run cf_result_get", e, " ")
        for (i = 1; i <= 4; i++)
            if (e[i] in size) {
                d = deep(e[i]); if (d > worst) worst = d
                printf "  %-14s %5d bytes  (%s)\n", e[i], d, path(e[i])
            }
        if (recursive != "") print "  recursion through:" recursive " (not bounded by this figure)"
        if (budget + 0 <= 0) { print "  no STACK_BYTES in verify/port/mps2/mps2_an386.ld"; exit 1 }
        if (worst > budget) {
            printf "  %d bytes do not fit the firmware'"'"'s stack region of %d\n", worst, budget; exit 1
        }
    }'
