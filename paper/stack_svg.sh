#!/bin/sh
# stack_svg.sh - several SVG pictures in one, in columns (Fig. 1 of make paper: successive
# stages of two films, one column each):
#   sh paper/stack_svg.sh OUT.svg TITLE FILE... [-- FILE...]...
# Each `--` starts a new column; the pictures of a column are stacked top to bottom, each
# nested as an <svg> at its place (its own width and height kept). Written to a temporary
# file, then renamed.
set -eu
out=$1 title=$2; shift 2
tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT
for f in "$@"; do [ "$f" = "--" ] || [ -r "$f" ] || { echo "stack_svg.sh: cannot read $f" >&2; exit 2; }; done
awk -v title="$title" -v files="$*" '
function attr(line, name,   s) {
  s = line; if (!sub(".*[ ]" name "=\"", "", s)) return 0; sub("\".*", "", s); return s + 0
}
BEGIN {
  n = split(files, f, " "); col = 0; x = 0; y = 40; colw = 0; maxh = 0
  for (i = 1; i <= n; i++) {
    if (f[i] == "--") { x += colw + 20; y = 40; colw = 0; continue }
    body = ""; w = 0; h = 0
    while ((getline line < f[i]) > 0) {
      if (line ~ /^<\?xml/) continue
      if (!w && line ~ /^<svg /) {
        w = attr(line, "width"); h = attr(line, "height")
        sub(/^<svg /, "<svg x=\"" x "\" y=\"" y "\" ", line)
      }
      body = body line "\n"
    }
    close(f[i])
    part[++parts] = body
    if (w > colw) colw = w
    y += h + 10; if (y > maxh) maxh = y
    if (x + colw > maxw) maxw = x + colw
  }
  printf "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
  printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\">\n", maxw, maxh
  printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
  gsub(/&/, "\\&amp;", title); gsub(/</, "\\&lt;", title)
  printf "<text x=\"10\" y=\"26\" font-size=\"18\">%s</text>\n", title
  for (i = 1; i <= parts; i++) printf "%s", part[i]
  printf "</svg>\n"
}' > "$tmp"
mv "$tmp" "$out"
