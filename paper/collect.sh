#!/bin/sh
# collect.sh - make paper's top-level ledger: OUT/ledger.md and OUT/ledger.csv hold the ledger of
# every preset made (OUT/NAME/ledger.md, .csv), in the order given:
#   sh paper/collect.sh OUT NAME...
set -eu
out=$1; shift
tmp="$out/ledger.md.tmp.$$"
: > "$tmp"
for n in "$@"; do cat "$out/$n/ledger.md" >> "$tmp"; echo >> "$tmp"; done
mv "$tmp" "$out/ledger.md"
tmp="$out/ledger.csv.tmp.$$"
first=1
for n in "$@"; do
  if [ $first = 1 ]; then cat "$out/$n/ledger.csv"; first=0; else tail -n +2 "$out/$n/ledger.csv"; fi
done > "$tmp"
mv "$tmp" "$out/ledger.csv"
echo "paper: wrote $out/ledger.md and $out/ledger.csv ($*)"
