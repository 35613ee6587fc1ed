#!/bin/sh
# golden_sweeps.sh - the sweep goldens: each golden/sweeps/NAME.spec is run from scratch with
# `clayfilm sweep` and merged; its results table and phase table must equal
# golden/sweeps/NAME.results.csv and NAME.phase byte for byte.
# Usage: golden_sweeps.sh check|update [NAME ...]   (CLAYFILM, JOBS from the environment)
set -u
mode=${1:-check}; [ $# -gt 0 ] && shift
exe=${CLAYFILM:-build/clayfilm}
jobs=${JOBS:-2}
names=${*:-$(for f in golden/sweeps/*.spec; do basename "$f" .spec; done)}
fail=0; pass=0
for n in $names; do
    spec=golden/sweeps/$n.spec
    out=build/golden-sweeps/$n
    [ -f "$spec" ] || { echo "golden_sweeps: no $spec"; fail=$((fail + 1)); continue; }
    rm -rf "$out"
    mkdir -p "$out"
    start=$(date +%s)
    if ! "$exe" sweep "$spec" --out "$out" -j "$jobs" || ! "$exe" merge "$spec" --out "$out"; then
        echo "FAIL $n: the sweep or its merge failed"; fail=$((fail + 1)); continue
    fi
    secs=$(( $(date +%s) - start ))
    if [ "$mode" = update ]; then
        cp "$out/results.csv" "golden/sweeps/$n.results.csv"
        cp "$out/phase.txt" "golden/sweeps/$n.phase"
        echo "updated $n (${secs} s)"
        continue
    fi
    ok=1
    for pair in "results.csv:$n.results.csv" "phase.txt:$n.phase"; do
        got=$out/${pair%%:*}; want=golden/sweeps/${pair#*:}
        if ! cmp -s "$got" "$want"; then
            ok=0
            echo "FAIL $n: $got differs from $want; actual:"
            cat "$got"
            diff "$want" "$got"
        fi
    done
    if [ $ok = 1 ]; then echo "ok   $n (${secs} s)"; pass=$((pass + 1)); else fail=$((fail + 1)); fi
done
if [ "$mode" = update ]; then
    git --no-pager diff --stat -- golden/sweeps
    git --no-pager diff -- golden/sweeps
    [ $fail -eq 0 ] # a sweep that failed updated nothing: say so in the exit code
    exit
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
