#!/bin/sh
# compare_check.sh CHECK.results.csv FLOW.results.csv [S2]: for every run of a paper-scheme check,
# the flow run of the same cell (vth, S2, td): one line per cell with both histories'
# outcome, t_crack, t_peel, t_hcrack, breaks, pieces and crack counts, "same" or "DIFFERS", and
# a closing tally. Both files are results.csv of `clayfilm merge` (columns found by name); S2 is
# the value of a file that does not sweep it.
set -eu
awk -F, -v S2="${3:-}" '
function col(name,   i) { for (i = 1; i <= NF; i++) if ($i == name) return i; return 0 }
FNR == 1 { nf++; v = col("vth"); s = col("S2"); t = col("td"); o = col("outcome");
           if (!v || !t || !o || (!s && S2 == "")) { print FILENAME ": no vth, S2, td or outcome column"; exit 2 }
           next }
{ key = $v "," (s ? $s + 0 : S2 + 0) "," $t; hist = $o; for (i = o + 1; i <= o + 9; i++) hist = hist " " $i }
nf == 1 { check[key] = hist; order[++n] = key; next }
{ flow[key] = hist }
END { same = 0
      for (i = 1; i <= n; i++) { k = order[i]
          ok = (k in flow) && flow[k] == check[k]; same += ok
          printf "%s | paper %s | flow %s | %s\n", k, check[k], (k in flow) ? flow[k] : "missing", ok ? "same" : "DIFFERS" }
      printf "%d of %d cells: the same history (outcome t_crack t_peel t_hcrack breaks pieces cracks_top through half pieces)\n", same, n }
' "$1" "$2"
