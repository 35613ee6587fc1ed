#!/bin/sh
# score_crossover.sh CLAYFILM RESULTS.csv SPEC: score the t_d = 1 cross-overs in S2 of every
# point of a search stage with `clayfilm score --crossover` (points cut out as in
# score_points.sh, by the keys swept before vth). One line per point on stdout:
#   POINT inside(slip) crossovers(slip) inside(no slip) crossovers(no slip) letters...
set -eu
cf=$1; res=$2; spec=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sh "$(dirname "$0")/split_points.sh" "$res" "$tmp"
for f in "$tmp"/t.*.csv; do
    p=${f#"$tmp"/t.}; p=${p%.csv}
    "$cf" score --crossover "$f" --spec "$spec" --json |
        awk -v p="$p" '/"td": 1, "S2"/ {
            match($0, /"ours": "[a-zA-Z?]*"/); o = substr($0, RSTART + 9, RLENGTH - 10);
            match($0, /"crossovers": \[[^]]*\]*\]/); c = substr($0, RSTART + 14, RLENGTH - 14); gsub(/ /, "", c);
            match($0, /"inside": [a-z]*/); in_ = substr($0, RSTART + 10, RLENGTH - 10);
            line = line " " in_ " " c " " o }
            END { print p line }'
done
