#!/bin/sh
# Symbol policy of the core library: external references only from an allowlist (so no
# allocator, no stdio, no libm transcendental), and only cf_-prefixed exports.
# Usage: check_symbols.sh LIB.a [NM]   (prints what it checked; exits 1 on a violation)
lib=$1; nm=${2:-nm}
[ -f "$lib" ] || { echo "check_symbols: $lib not found"; exit 1; }
defined=$($nm -g --defined-only "$lib" 2>/dev/null | awk 'NF==3{print $3}' | sort -u)
# references between the library's own objects are not external
undef=$($nm -u "$lib" 2>/dev/null | awk 'NF{print $NF}' | grep -v ':$' | sort -u | comm -23 - "$(printf '%s\n' "$defined" > "${TMPDIR:-/tmp}/cf_syms.$$"; echo "${TMPDIR:-/tmp}/cf_syms.$$")")
rm -f "${TMPDIR:-/tmp}/cf_syms.$$"
# allowlist: IEEE-exact sqrt/fabs (libm may be called where not inlined) and the memory
# routines a compiler emits for struct copies even in freestanding code; anything else (an
# allocator, stdio, a libm transcendental such as exp or pow) breaks the core's contract
bad_undef=$(printf '%s\n' "$undef" | grep -v -E '^(sqrt|fabs|memcpy|memset|memmove)$' | grep -v '^$')
bad_def=$(printf '%s\n' "$defined" | grep -v -E '^cf_' | grep -v '^$')
status=0
if [ -n "$bad_undef" ]; then echo "check_symbols: core references symbols outside the allowlist:"; echo "$bad_undef"; status=1; fi
if [ -n "$bad_def" ]; then echo "check_symbols: core exports names without the cf_ prefix:"; echo "$bad_def"; status=1; fi
n_undef=$(printf '%s\n' "$undef" | grep -c .)
n_def=$(printf '%s\n' "$defined" | grep -c .)
[ $status -eq 0 ] && echo "check_symbols: ok ($n_def exported cf_ symbols; $n_undef external references: $(printf '%s ' $undef))"
exit $status
