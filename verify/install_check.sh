#!/bin/sh
# install_check.sh - `make install-check`: a staged install into a fresh temporary DESTDIR, then
# a program built only from the installed files (via pkg-config), the installed CLI, the man
# page, and an uninstall that leaves no file behind. Needs B, CC and MAKE from mk/install.mk.
set -eu
stage=$(mktemp -d "${TMPDIR:-/tmp}/clayfilm-install.XXXXXX")
trap 'rm -rf "$stage"' EXIT
prefix=/opt/clayfilm-test
$MAKE --no-print-directory B="$B" PREFIX="$prefix" DESTDIR="$stage" install >/dev/null
root="$stage$prefix"
for f in bin/clayfilm lib/libclayfilm.a include/clayfilm.h lib/pkgconfig/clayfilm.pc \
         share/man/man1/clayfilm.1; do
    [ -f "$root/$f" ] || { echo "install-check: $f was not installed"; exit 1; }
done
grep -q "^prefix=$prefix\$" "$root/lib/pkgconfig/clayfilm.pc" ||
    { echo "install-check: clayfilm.pc does not hold PREFIX=$prefix"; exit 1; }
# pkg-config finds the staged .pc and prefixes its paths with the staging directory.
export PKG_CONFIG_PATH="$root/lib/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$stage"
cat > "$stage/tiny.c" <<'C'
#include <stdio.h>
#include <clayfilm.h>
int main(void)
{
    static unsigned char mem[1 << 20];
    cf_scene s;
    cf_sim *sim;
    cf_result r;
    size_t n;
    cf_scene_default(&s);
    s.L = 8;
    s.H = 2;
    if (cf_workspace_bytes(&s, &n) != CF_OK || n > sizeof mem) return 1;
    if (cf_init(&s, mem, n, &sim) != CF_OK || cf_run(sim) != CF_OK) return 1;
    cf_result_get(sim, &r);
    printf("%s %s %d\n", CF_VERSION_STRING, cf_outcome_name(r.outcome), r.steps);
    return 0;
}
C
$CC -std=c99 -pedantic -Wall -Werror $(pkg-config --cflags clayfilm) "$stage/tiny.c" -o "$stage/tiny" \
    $(pkg-config --libs clayfilm)
out=$("$stage/tiny")
echo "install-check: a program built against the installed header and library printed: $out"
[ "$("$root/bin/clayfilm" --version)" = "clayfilm $(pkg-config --modversion clayfilm)" ] ||
    { echo "install-check: the installed CLI and clayfilm.pc disagree on the version"; exit 1; }
if command -v man >/dev/null 2>&1; then
    warn=$(MANWIDTH=80 man --warnings -l "$root/share/man/man1/clayfilm.1" 2>&1 >/dev/null || true)
    [ -z "$warn" ] || { echo "install-check: man -l warns: $warn"; exit 1; }
    MANWIDTH=80 man -l "$root/share/man/man1/clayfilm.1" 2>/dev/null | grep -q "EXIT STATUS" ||
        { echo "install-check: the man page has no EXIT STATUS section"; exit 1; }
fi
$MAKE --no-print-directory B="$B" PREFIX="$prefix" DESTDIR="$stage" uninstall >/dev/null
left=$(find "$stage" -type f ! -name 'tiny*')
[ -z "$left" ] || { echo "install-check: uninstall left: $left"; exit 1; }
echo "install-check: ok (install, pkg-config build, CLI, man page, uninstall)"
