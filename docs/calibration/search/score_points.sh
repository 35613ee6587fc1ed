#!/bin/sh
# score_points.sh CLAYFILM RESULTS.csv SPEC [COUNTS.csv COUNTS_SPEC]: score every point of a
# search stage with `clayfilm score`. A stage's results.csv holds one table per combination of
# the keys swept before vth (k, ftol, ...): each is cut out into its own CSV (header kept) and
# scored alone. With COUNTS.csv (an L = 80 stage whose keys before vth, S2, td, H are the same),
# the films of each point are scored too: one line per point (and film choice)
#   POINT agree present [crack-count error and counts]
# on stdout, POINT being the values of those keys joined by '_'.
set -eu
cf=$1; res=$2; spec=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sh "$(dirname "$0")/split_points.sh" "$res" "$tmp"
for f in "$tmp"/t.*.csv; do
    p=${f#"$tmp"/t.}; p=${p%.csv}
    "$cf" score --table "$f" --spec "$spec" --json |
        awk -v p="$p" '/"table":/ { match($0, /"present": [0-9]+/); pr = substr($0, RSTART + 11, RLENGTH - 11);
                                   match($0, /"agree": [0-9]+/); ag = substr($0, RSTART + 9, RLENGTH - 9);
                                   print p, ag, pr; exit }'
done
