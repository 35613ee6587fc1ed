#!/bin/sh
# compose.sh - one scene or sweep spec from a preset, the solver file and a figure file of
# paper/ (make paper, mk/paper.mk):
#   sh paper/compose.sh OUT [KEY=VALUE ...] -- FILE...
# The KEY=VALUE pairs and then the FILEs are given highest precedence first: a key is taken from
# the first place that sets it, so a figure file's key wins over the solver's, which wins over
# the preset's. Comments are dropped; each key keeps the line it was given on. OUT is replaced
# only when its content changes (so that make reruns only what a changed preset touches), and
# through a temporary file (an interrupted compose leaves the old OUT).
set -eu
out=$1; shift
tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT
mkdir -p "$(dirname "$out")"
{
  echo "# composed by paper/compose.sh from (highest precedence first): $*"
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    printf '%s\n' "$1" | sed 's/=/ = /'
    shift
  done
  [ $# -gt 0 ] && shift
  for f in "$@"; do
    [ -r "$f" ] || { echo "compose.sh: cannot read $f" >&2; exit 2; }
    cat "$f"
    echo
  done
} | awk '
  /^[ \t]*#/ || /^[ \t]*$/ { if (NR == 1) print; next }
  {
    line = $0; sub(/#.*/, "", line)
    key = line; sub(/[ \t]*=.*/, "", key); gsub(/[ \t]/, "", key)
    if (key == "" || (key in seen)) next
    seen[key] = 1; print line
  }' > "$tmp"
if [ -f "$out" ] && cmp -s "$tmp" "$out"; then exit 0; fi
mv "$tmp" "$out"
