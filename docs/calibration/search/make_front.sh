#!/bin/sh
# make_front.sh SCORE: docs/calibration/search/front.csv, the input of bench/calib_front, from
# the stage results here: for every point (k, ftol) of a table stage, its slip-table agreement
# (cells of its grid) and the smallest L = 80 count error over the film choices measured for it
# (slip or not; in s3_l80 also the films' S2 and t_d). Reduced-grid tables (128 cells, stages
# s1, s4, s6) and whole tables (640, stage s5) are separate series.
set -eu
cf=$1; d=docs/calibration/search
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for s in s1 s4 s6; do
    # s6 sweeps k alone at ftol = 1e-7: its point names get the ftol
    t=${s}_table; fix=; [ $s = s6 ] && { t=s6_kline; fix='s/^\([0-9.]*\)\([_ ]\)/\1_1e-7\2/'; }
    sh $d/score_points.sh "$cf" $d/$t.results.csv $d/$t.spec | sed "$fix" >> "$tmp/table"
    sh $d/score_counts.sh "$cf" $d/${s}_l80.results.csv $d/${s}_l80.spec | sed "$fix" >> "$tmp/counts"
done
for f in $d/s5_full_*.results.csv; do
    [ -f "$f" ] || continue
    spec=${f%.results.csv}.spec # k and ftol are fixed there: name the point by them
    p=$(awk '$1 == "k" { k = $3 } $1 == "ftol" { t = $3 } END { print k "_" t }' "$spec")
    sh $d/score_points.sh "$cf" "$f" "$spec" | sed "s/^all/full:$p/" >> "$tmp/table"
done
# s3_l80's points are S2_td_k_ftol_vth: the film choice is S2, td, vth; the point k_ftol.
if [ -f $d/s3_l80.results.csv ]; then
    sh $d/score_counts.sh "$cf" $d/s3_l80.results.csv $d/s3_l80.spec |
        awk '{ split($1, a, "_"); print a[3] "_" a[4] "_" a[5], $2, $3, $4, $5 }' >> "$tmp/counts"
fi
# counts lines: k_ftol_vth error ...; keep the smallest error per k_ftol
awk '{ n = split($1, a, "_"); p = a[1] "_" a[2]; if (!(p in e) || $2 < e[p]) e[p] = $2 }
     END { for (p in e) print p, e[p] }' "$tmp/counts" > "$tmp/best"
{
    echo "# name,agree,cells,count_error - made by docs/calibration/search/make_front.sh"
    awk 'NR == FNR { e[$1] = $2; next }
         { p = $1; full = sub(/^full:/, "", p); if (p in e) { split(p, kf, "_"); printf "%sk=%s ftol=%s,%d,%d,%d\n", full ? "full " : "", kf[1], kf[2], $2, full ? 640 : $3, e[p] } }' \
        "$tmp/best" "$tmp/table" | sort -u
} > $d/front.csv
