#!/bin/sh
# check_standalone.sh - the repository stands alone: the model is stated in docs/model.md, so no
# tracked file may point outside it, to the shared directory beside a checkout or to a
# specification document by its section numbers. Prints file:line:text for every line that does
# and fails; `make check` runs it.
#
# Usage: verify/check_standalone.sh [EXCLUDE...]
#   EXCLUDE  a path relative to the repository root (a file, a directory, or a shell pattern
#            such as 'verify/*.c') whose files are not checked
# Exit status 0 when no checked file has such a line, 1 when one has, 2 when the files cannot
# be listed.
set -eu

# What counts as an outside reference (extended regular expressions, matched without regard to
# case). Each is written so that it does not match its own text here.
patterns='[.][.]/shared|shared/(spec|reference)|spec[ ]section|[(]spec[ ]|spec[ ]8([^0-9]|$)'

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

list=$(mktemp "${TMPDIR:-/tmp}/check_standalone.XXXXXX")
trap 'rm -f "$list" "$list.all"' EXIT

# Tracked files (every file of a clone), or, outside a git checkout, every file but .git/ and
# build/.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -z | tr '\0' '\n' >"$list.all" ||
        { echo "check_standalone: git ls-files failed" >&2; exit 2; }
else
    find . -type f ! -path './.git/*' ! -path './build/*' | sed 's|^\./||' >"$list.all"
fi

while IFS= read -r f; do
    [ -f "$f" ] || continue # deleted in the work tree
    skip=0
    for x in "$@"; do
        x=${x%/}
        case $f in $x | $x/*) skip=1; break ;; esac # unquoted: x may be a pattern
    done
    [ "$skip" -eq 1 ] && continue
    printf '%s\n' "$f"
done <"$list.all" >"$list"
checked=$(wc -l <"$list" | tr -d ' ')

hits=$(tr '\n' '\0' <"$list" | xargs -0 grep -H -n -I -i -E "$patterns" -- 2>/dev/null || true)
if [ -n "$hits" ]; then
    printf '%s\n' "$hits"
    n=$(printf '%s\n' "$hits" | wc -l | tr -d ' ')
    echo "check_standalone: $n line(s) refer outside the repository (cite docs/model.md by" \
        "section name or open choice number instead)" >&2
    exit 1
fi
echo "check_standalone: $checked files stand alone${*:+ (not checked: $*)}"
