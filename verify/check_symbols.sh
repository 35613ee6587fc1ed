#!/bin/sh
# Symbol policy of the core library: no allocator, no stdio, only cf_-prefixed exports.
# Usage: check_symbols.sh LIB.a [NM]   (prints what it checked; exits 1 on a violation)
lib=$1; nm=${2:-nm}
[ -f "$lib" ] || { echo "check_symbols: $lib not found"; exit 1; }
defined=$($nm -g --defined-only "$lib" 2>/dev/null | awk 'NF==3{print $3}' | sort -u)
# references between the library's own objects are not external
undef=$($nm -u "$lib" 2>/dev/null | awk 'NF{print $NF}' | grep -v ':$' | sort -u | comm -23 - "$(printf '%s\n' "$defined" > "${TMPDIR:-/tmp}/cf_syms.$$"; echo "${TMPDIR:-/tmp}/cf_syms.$$")")
rm -f "${TMPDIR:-/tmp}/cf_syms.$$"
bad_undef=$(printf '%s\n' "$undef" | grep -E '^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|alloca|printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsnprintf|puts|fputs|fputc|putchar|putc|fopen|fclose|fread|fwrite|fflush|fgets|getc|fgetc|perror|stdout|stderr|stdin|exit|abort)$')
bad_def=$(printf '%s\n' "$defined" | grep -v -E '^cf_' | grep -v '^$')
status=0
if [ -n "$bad_undef" ]; then echo "check_symbols: core references forbidden symbols:"; echo "$bad_undef"; status=1; fi
if [ -n "$bad_def" ]; then echo "check_symbols: core exports names without the cf_ prefix:"; echo "$bad_def"; status=1; fi
n_undef=$(printf '%s\n' "$undef" | grep -c .)
n_def=$(printf '%s\n' "$defined" | grep -c .)
[ $status -eq 0 ] && echo "check_symbols: ok ($n_def exported cf_ symbols; $n_undef external references: $(printf '%s ' $undef))"
exit $status
