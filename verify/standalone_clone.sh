#!/bin/sh
# standalone_clone.sh - the repository stands alone: clone HEAD into a new empty temporary
# directory (nothing beside it) and run there the test command that README.md's first screen
# gives a new user, verbatim. Exits with that command's status. Uncommitted changes are not in
# the clone: this checks what a user would get.
# Usage: verify/standalone_clone.sh [KEEP_DIR]   (KEEP_DIR: clone there and keep it)
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
command -v git >/dev/null 2>&1 || { echo "standalone: git not found: apt-get install git"; exit 2; }

# The README's test command: the line of its first sh block that runs `make check`, without
# its trailing comment.
cmd=$(awk '/^```sh/ {inblock = 1; next} /^```/ {if (inblock) exit} inblock && /make check/' \
      "$root/README.md" | sed 's/[[:space:]]*#.*$//')
[ -n "$cmd" ] || { echo "standalone: README.md's first sh block has no 'make check' line"; exit 2; }

if [ $# -ge 1 ]; then
    parent=$1
    mkdir -p "$parent"
else
    parent=$(mktemp -d "${TMPDIR:-/tmp}/clayfilm-standalone.XXXXXX")
    trap 'rm -rf "$parent"' EXIT
fi
[ -z "$(ls -A "$parent")" ] || { echo "standalone: $parent is not empty"; exit 2; }
git clone --quiet "$root" "$parent/clayfilm"
echo "standalone: cloned $(git -C "$parent/clayfilm" rev-parse --short HEAD) into $parent/clayfilm (nothing beside it: $(ls -A "$parent" | tr '\n' ' '))"
echo "standalone: running the README's test command: $cmd"
cd "$parent/clayfilm"
set +e
sh -c "$cmd"
rc=$?
set -e
echo "standalone: the README's test command exited $rc in a clone with nothing beside it"
exit $rc
