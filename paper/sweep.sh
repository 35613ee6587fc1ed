#!/bin/sh
# sweep.sh - one sweep of make paper (mk/paper.mk) with a progress line:
#   sh paper/sweep.sh CLAYFILM SPEC DIR JOBS PLAN
# runs `clayfilm sweep SPEC --out DIR -j JOBS` (a rerun resumes: the runs already done are
# kept), then `clayfilm merge`. Every 10 s it prints to stderr the runs done of this sweep and
# of all the sweeps of PLAN (one line "DIR SPEC RUNS" per sweep of the preset), the elapsed
# time and an estimate of the time left for all of them at this sweep's rate so far. A run is
# done when `clayfilm sweep --list` no longer lists it (its row is there and is of this spec).
# A sweep whose runs failed numerically (exit 3) still merges: the ledger reports its failed
# cells; any other failure stops make.
set -u
exe=$1 spec=$2 dir=${3%/} jobs=$4 plan=$5
mkdir -p "$dir/runs"
todo() { "$exe" sweep "$1" --out "$2" --list | wc -l; }
total=$("$exe" sweep "$spec" --out "$dir/.plan-probe" --list | wc -l)
start_left=$(todo "$spec" "$dir")
start=$(date +%s)
progress() {
  left=$(todo "$spec" "$dir")
  all=0; all_left=0
  while read -r sdir sspec sruns; do
    all=$((all + sruns))
    if [ -d "$sdir/runs" ]; then all_left=$((all_left + $(todo "$sspec" "$sdir")))
    else all_left=$((all_left + sruns)); fi
  done < "$plan"
  el=$(($(date +%s) - start)); ran=$((start_left - left)); eta="?"
  [ "$ran" -gt 0 ] && eta="$((all_left * el / ran))s"
  printf 'paper: %s: %d/%d runs done; all sweeps %d/%d; %ds elapsed, about %s left\n' \
    "$(basename "$dir")" "$((total - left))" "$total" "$((all - all_left))" "$all" "$el" "$eta" >&2
}
"$exe" sweep "$spec" --out "$dir" -j "$jobs" 2>"$dir/sweep.log" &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
  progress
  i=0; while [ $i -lt 10 ] && kill -0 "$pid" 2>/dev/null; do sleep 1; i=$((i + 1)); done
done
wait "$pid"; rc=$?
progress
cat "$dir/sweep.log" >&2
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi
"$exe" merge "$spec" --out "$dir" 2>>"$dir/sweep.log" || { cat "$dir/sweep.log" >&2; exit 2; }
