#!/bin/sh
# score_counts.sh CLAYFILM RESULTS.csv SPEC: score the L = 80 films of every point of a search
# stage with `clayfilm score --counts`. The films of one point are the rows that share the
# values of the keys swept before H (H must be the last swept key); each point is cut out into
# its own CSV (header kept) and scored alone. One line per point on stdout:
#   POINT error count_H4 count_H8 count_H12
# POINT being those values joined by '_', error the sum over H of |count - paper|.
set -eu
cf=$1; res=$2; spec=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
awk -F, -v out="$tmp/t" 'NR == 1 { h = $0; for (i = 1; i <= NF; i++) if ($i == "H") v = i; next }
    { n = ""; for (i = 2; i < v; i++) n = n (i > 2 ? "_" : "") $i; if (n == "") n = "all";
      f = out "." n ".csv"; if (!(f in seen)) { print h > f; seen[f] = 1 } print > f }' "$res"
for f in "$tmp"/t.*.csv; do
    p=${f#"$tmp"/t.}; p=${p%.csv}
    "$cf" score --counts "$f" --spec "$spec" --json |
        awk -v p="$p" '/"H": / { match($0, /"ours": -?[0-9]+/); c = c " " substr($0, RSTART + 8, RLENGTH - 8) }
                       /"total_abs_error"/ { match($0, /"total_abs_error": [0-9]+/); e = substr($0, RSTART + 19, RLENGTH - 19) }
                       END { print p, e c }'
done
