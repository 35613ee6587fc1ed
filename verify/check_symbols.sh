#!/bin/sh
# Symbol policy of the core library: external references only from an allowlist (so no
# allocator, no stdio, no libm transcendental), and only cf_-prefixed exports.
# Usage: check_symbols.sh LIB.a [NM [libgcc]]   (prints what it checked; exits 1 on a violation)
# With "libgcc" (targets without a double-precision FPU, e.g. the Cortex-M4) the compiler's own
# run-time helpers are allowed too: the ARM EABI soft-double arithmetic, comparisons and
# conversions (__aeabi_d*, __aeabi_i2d, ...; IEEE correctly rounded, so they change no bit) and
# integer division. They are code the compiler emits for + - * / and casts, not library calls.
lib=$1; nm=${2:-nm}; runtime=${3:-}
[ -f "$lib" ] || { echo "check_symbols: $lib not found"; exit 1; }
defined=$($nm -g --defined-only "$lib" 2>/dev/null | awk 'NF==3{print $3}' | sort -u)
# references between the library's own objects are not external
undef=$($nm -u "$lib" 2>/dev/null | awk 'NF{print $NF}' | grep -v ':$' | sort -u | comm -23 - "$(printf '%s\n' "$defined" > "${TMPDIR:-/tmp}/cf_syms.$$"; echo "${TMPDIR:-/tmp}/cf_syms.$$")")
rm -f "${TMPDIR:-/tmp}/cf_syms.$$"
# allowlist: IEEE-exact sqrt/fabs (libm may be called where not inlined) and the memory
# routines a compiler emits for struct copies even in freestanding code; anything else (an
# allocator, stdio, a libm transcendental such as exp or pow) breaks the core's contract
allow='^(sqrt|fabs|memcpy|memset|memmove)$'
[ "$runtime" = libgcc ] && allow='^(sqrt|fabs|memcpy|memset|memmove|__aeabi_(d(add|sub|mul|div|neg|cmp(eq|lt|le|ge|gt|un))|d2iz|d2uiz|d2lz|d2ulz|i2d|ui2d|l2d|ul2d|f2d|d2f|idiv|uidiv|idivmod|uidivmod|ldivmod|uldivmod|lmul|llsl|llsr|lasr|mem(cpy|cpy4|cpy8|set|set4|set8|move|move4|move8|clr|clr4|clr8)))$'
bad_undef=$(printf '%s\n' "$undef" | grep -v -E "$allow" | grep -v '^$')
bad_def=$(printf '%s\n' "$defined" | grep -v -E '^cf_' | grep -v '^$')
status=0
if [ -n "$bad_undef" ]; then echo "check_symbols: core references symbols outside the allowlist:"; echo "$bad_undef"; status=1; fi
if [ -n "$bad_def" ]; then echo "check_symbols: core exports names without the cf_ prefix:"; echo "$bad_def"; status=1; fi
n_undef=$(printf '%s\n' "$undef" | grep -c .)
n_def=$(printf '%s\n' "$defined" | grep -c .)
[ $status -eq 0 ] && echo "check_symbols: ok ($n_def exported cf_ symbols; $n_undef external references: $(printf '%s ' $undef))"
exit $status
