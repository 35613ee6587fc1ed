#!/bin/sh
# split_points.sh RESULTS.csv DIR: cut a search stage's results.csv into one CSV per point, the
# header kept: DIR/t.POINT.csv, POINT being the values of the keys swept before vth (k, ftol,
# ...) joined by '_' ("all" when there are none). score_points.sh and score_crossover.sh
# score each point's file alone.
set -eu
awk -F, -v out="$2/t" 'NR == 1 { h = $0; for (i = 1; i <= NF; i++) if ($i == "vth") v = i; next }
    { n = ""; for (i = 2; i < v; i++) n = n (i > 2 ? "_" : "") $i; if (n == "") n = "all";
      f = out "." n ".csv"; if (!(f in seen)) { print h > f; seen[f] = 1 } print > f }' "$1"
