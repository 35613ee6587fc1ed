#!/bin/sh
# where.sh - where the run of one scene by one build parts from the run by a reference build:
# the first timestep, the first update in it, and the first node and field (and by how many
# ulps) or the first break that differs. Used by golden.sh (GOLDEN_REF) and repro.sh when a hash
# differs; runs on its own too.
#
# Usage: verify/where.sh SCENE REF_CLI CLI DIR
#   REF_CLI, CLI  the two builds' clayfilm, each a command line (a runner first is allowed:
#                 "qemu-aarch64 build/repro/aarch64-fma/clayfilm")
#   DIR           where the traces and dumps go (created; ref.* and run.* in it)
# Three steps, each a pair of runs and a `clayfilm diff` (the reference build's diff):
#   1. both runs traced at the end of every timestep: the first timestep T whose hash differs;
#   2. both rerun to the end of T, tracing every update of T: the first update U that differs;
#   3. both rerun to the point diff names (T:U, or T's end when only its breaks differ) with
#      --dump-at: the first node and field that differ, the ulps, the first break.
# Prints one line `where: SCENE: ...` naming all of it, then each diff's report indented.
# Exit 0 when the location was found or the runs are identical, 2 when a step could not run.
set -u

[ $# -eq 4 ] || { sed -n '7,11p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
scene=$1
ref=$2
cli=$3
dir=$4
mkdir -p "$dir" || exit 2
# The diffs are read with the reference build's own `clayfilm diff` (its last word is the CLI).
differ=$(printf '%s\n' "$ref" | awk '{ print $NF }')

# pair STEP ARGS...: run both builds on the scene with ARGS, in which @ stands for the build's
# name (ref or run); their stderr in DIR/STEP.BUILD.err. 0 when both ran.
pair() {
    step=$1
    shift
    for b in ref run; do
        if [ $b = ref ]; then c=$ref; else c=$cli; fi
        args=$(printf '%s\n' "$*" | sed "s|@|$dir/$b|g")
        # shellcheck disable=SC2086
        $c run "$scene" $args </dev/null >"$dir/$step.$b.out" 2>"$dir/$step.$b.err"
        rc=$?
        # a run that fails numerically still writes its trace (exit 3)
        if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then
            echo "where: $scene: step $step: $c exited $rc:"
            sed 's/^/    /' "$dir/$step.$b.err"
            return 1
        fi
    done
    return 0
}

# report NAME: the diff's report in DIR/NAME.diff, indented.
report() { sed 's/^/    /' "$dir/$1.diff"; }
field() { sed -n "s/^$2 //p" "$dir/$1.diff" | head -n 1; } # NAME KEY: the rest of its line

pair 1 --trace @.steps.trace || exit 2
"$differ" diff "$dir/ref.steps.trace" "$dir/run.steps.trace" >"$dir/steps.diff" 2>&1
rc=$?
if [ $rc -eq 0 ]; then
    echo "where: $scene: the runs are identical at the end of every timestep"
    exit 0
fi
[ $rc -eq 1 ] || { echo "where: $scene: diff of the timestep traces failed:"; report steps; exit 2; }
point=$(field steps "dump at:")
T=${point%%:*}
case $T in
    ''|*[!0-9]*)
        echo "where: $scene: $(field steps "first difference:"); no point to dump at ($point)"
        report steps
        exit 0 ;;
esac

pair 2 --trace @.updates.trace --trace-every 1 --trace-from "$T" --dump-at "$T" @.end.dump || exit 2
"$differ" diff "$dir/ref.updates.trace" "$dir/run.updates.trace" >"$dir/updates.diff" 2>&1
rc=$?
[ $rc -le 1 ] || { echo "where: $scene: diff of timestep $T's traces failed:"; report updates; exit 2; }
at=$(field updates "dump at:")
case $at in ''|none*) at=$T ;; esac

pair 3 --dump-at "$at" @.dump || exit 2
"$differ" diff "$dir/ref.dump" "$dir/run.dump" >"$dir/dump.diff" 2>&1
rc=$?
[ $rc -le 1 ] || { echo "where: $scene: diff of the dumps at $at failed:"; report dump; exit 2; }
first=$(field updates "first difference:")
echo "where: $scene: ${first:-timestep $T}; $(field dump "first difference:");" \
     "first break difference: $(field dump "first break difference:")"
echo "  the timesteps' ends (diff $dir/ref.steps.trace $dir/run.steps.trace):"
report steps
echo "  every update of timestep $T:"
report updates
echo "  the state at $at (diff $dir/ref.dump $dir/run.dump):"
report dump
exit 0
