#!/bin/sh
# Symbol policy of the core library:
#  - the public functions it exports (cf_ names) are exactly the functions declared in
#    include/clayfilm.h: an export the header does not declare fails, and so does a declaration
#    the library does not define;
#  - every other global name is internal (cfi_: global only so that the archive's objects can
#    call each other; no program may use them); any other name fails;
#  - external references only from an allowlist (so no allocator, no stdio, no libm
#    transcendental).
# Usage: check_symbols.sh LIB.a [NM [libgcc]]   (prints what it checked; exits 1 on a violation)
# CF_HEADER names the header to compare with (default: include/clayfilm.h beside verify/).
# With "libgcc" (targets without a double-precision FPU, e.g. the Cortex-M4) the compiler's own
# run-time helpers are allowed too: the ARM EABI soft-double arithmetic, comparisons and
# conversions (__aeabi_d*, __aeabi_i2d, ...; IEEE correctly rounded, so they change no bit) and
# integer division. They are code the compiler emits for + - * / and casts, not library calls.
lib=$1; nm=${2:-nm}; runtime=${3:-}
header=${CF_HEADER:-$(dirname "$0")/../include/clayfilm.h}
[ -f "$lib" ] || { echo "check_symbols: $lib not found"; exit 1; }
[ -f "$header" ] || { echo "check_symbols: $header not found"; exit 1; }
tmp=${TMPDIR:-/tmp}/cf_syms.$$
trap 'rm -f "$tmp".*' EXIT
$nm -g --defined-only "$lib" 2>/dev/null | awk 'NF==3{print $3}' | sort -u > "$tmp.def"
# references between the library's own objects are not external
undef=$($nm -u "$lib" 2>/dev/null | awk 'NF{print $NF}' | grep -v ':$' | sort -u | comm -23 - "$tmp.def")
# The functions the header declares: comments and preprocessor lines removed, every cf_ name
# that a parenthesis follows.
awk '
{
    line = $0; out = ""
    while (line != "") {
        if (in_comment) {
            i = index(line, "*/"); if (!i) { line = ""; break }
            line = substr(line, i + 2); in_comment = 0
        } else {
            i = index(line, "/*"); if (!i) { out = out line; line = ""; break }
            out = out substr(line, 1, i - 1); line = substr(line, i + 2); in_comment = 1
        }
    }
    if (continued || out ~ /^[ \t]*#/) { continued = out ~ /\\$/; next }
    print out
}' "$header" | grep -oE 'cf_[A-Za-z0-9_]+[[:space:]]*\(' | tr -d ' \t(' | sort -u > "$tmp.hdr"
grep -E '^cf_' "$tmp.def" > "$tmp.pub"
# allowlist: IEEE-exact sqrt/fabs (libm may be called where not inlined) and the memory
# routines a compiler emits for struct copies even in freestanding code; anything else (an
# allocator, stdio, a libm transcendental such as exp or pow) breaks the core's contract
allow='^(sqrt|fabs|memcpy|memset|memmove)$'
[ "$runtime" = libgcc ] && allow='^(sqrt|fabs|memcpy|memset|memmove|__aeabi_(d(add|sub|mul|div|neg|cmp(eq|lt|le|ge|gt|un))|d2iz|d2uiz|d2lz|d2ulz|i2d|ui2d|l2d|ul2d|f2d|d2f|idiv|uidiv|idivmod|uidivmod|ldivmod|uldivmod|lmul|llsl|llsr|lasr|mem(cpy|cpy4|cpy8|set|set4|set8|move|move4|move8|clr|clr4|clr8)))$'
bad_undef=$(printf '%s\n' "$undef" | grep -v -E "$allow" | grep -v '^$')
bad_name=$(grep -v -E '^cfi?_' "$tmp.def")
not_declared=$(comm -23 "$tmp.pub" "$tmp.hdr")
not_defined=$(comm -13 "$tmp.pub" "$tmp.hdr")
status=0
if [ -n "$bad_undef" ]; then echo "check_symbols: core references symbols outside the allowlist:"; echo "$bad_undef"; status=1; fi
if [ -n "$bad_name" ]; then echo "check_symbols: core exports names that are neither cf_ (public) nor cfi_ (internal):"; echo "$bad_name"; status=1; fi
if [ -n "$not_declared" ]; then echo "check_symbols: core exports cf_ functions that $header does not declare (make them static, or cfi_ if other core files use them):"; echo "$not_declared"; status=1; fi
if [ -n "$not_defined" ]; then echo "check_symbols: $header declares functions that the core does not define:"; echo "$not_defined"; status=1; fi
n_undef=$(printf '%s\n' "$undef" | grep -c .)
n_pub=$(grep -c . "$tmp.pub")
n_int=$(grep -c '^cfi_' "$tmp.def")
[ $status -eq 0 ] && echo "check_symbols: ok ($n_pub exported cf_ functions, exactly those of $(basename "$header"); $n_int internal cfi_; $n_undef external references: $(printf '%s ' $undef))"
exit $status
