#!/bin/sh
# sweep.sh - one sweep of make paper (mk/paper.mk) with a progress line:
#   sh paper/sweep.sh CLAYFILM SPEC DIR JOBS PLAN
# runs `clayfilm sweep SPEC --out DIR -j JOBS` (a rerun resumes: the runs already done are
# kept), then `clayfilm merge`. Every 10 s it prints to stderr the runs done of this sweep and
# of all the runs of PLAN (one line "DIR RUNS" per sweep of the preset), the elapsed time and an
# estimate of the time left from this sweep's rate. A sweep whose runs failed numerically (exit
# 3) still merges: the ledger reports its failed cells; any other failure stops make.
set -u
exe=$1 spec=$2 dir=$3 jobs=$4 plan=$5
mkdir -p "$dir/runs"
done_in() { ls "$1/runs" 2>/dev/null | grep -c '^[0-9]*\.csv$'; }
total=$("$exe" sweep "$spec" --out "$dir.plan-probe" --list | wc -l)
start_done=$(done_in "$dir")
start=$(date +%s)
progress() {
  now=$(date +%s); d=$(done_in "$dir")
  all_done=0; all=0
  while read -r sdir sruns; do
    all=$((all + sruns)); all_done=$((all_done + $(done_in "$sdir")))
  done < "$plan"
  el=$((now - start)); ran=$((d - start_done)); left="?"
  [ "$ran" -gt 0 ] && left=$(( (total - d) * el / ran ))
  printf 'paper: %s: %d/%d runs; all sweeps %d/%d; %ds elapsed, about %ss left\n' \
    "$(basename "$dir")" "$d" "$total" "$all_done" "$all" "$el" "$left" >&2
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
