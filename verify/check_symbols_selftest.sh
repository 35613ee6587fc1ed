#!/bin/sh
# check_symbols_selftest.sh - check_symbols.sh must fail on each kind of violation it exists
# for: an exported cf_ function the header does not declare, a header declaration the library
# does not define, and a global name that is neither cf_ nor cfi_. Each is planted into a copy
# of the library or the header (the originals are not touched).
# Usage: check_symbols_selftest.sh LIB.a   (CC and AR from the environment; exits 1 on a miss)
lib=$1; cc=${CC:-cc}; ar=${AR:-ar}
here=$(dirname "$0")
tmp=${TMPDIR:-/tmp}/cf_syms_selftest.$$
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp" || exit 1
status=0
expect_fail() { # what, then the command
    what=$1; shift
    if "$@" > "$tmp/out" 2>&1; then
        echo "check_symbols_selftest: check_symbols.sh passed $what"; status=1
    fi
}
plant() { # name of a function to add to a copy of the library
    printf 'int %s(void);\nint %s(void) { return 0; }\n' "$1" "$1" > "$tmp/$1.c"
    $cc -c "$tmp/$1.c" -o "$tmp/$1.o" || exit 1
    cp "$lib" "$tmp/$1.a" && $ar rcs "$tmp/$1.a" "$tmp/$1.o" || exit 1
}
plant cf_planted
expect_fail "an export the header does not declare (cf_planted)" sh "$here/check_symbols.sh" "$tmp/cf_planted.a"
plant planted_helper
expect_fail "an export without the cf_ or cfi_ prefix (planted_helper)" sh "$here/check_symbols.sh" "$tmp/planted_helper.a"
sed 's/^#endif \/\* CLAYFILM_H \*\//int cf_declared_only(void);\n&/' "$here/../include/clayfilm.h" > "$tmp/clayfilm.h"
grep -q cf_declared_only "$tmp/clayfilm.h" || { echo "check_symbols_selftest: could not plant the declaration"; exit 1; }
expect_fail "a header declaration with no definition (cf_declared_only)" env CF_HEADER="$tmp/clayfilm.h" sh "$here/check_symbols.sh" "$lib"
[ $status -eq 0 ] && echo "check_symbols_selftest: ok (check_symbols.sh fails on a planted export, an unprefixed name and a declaration without definition)"
exit $status
