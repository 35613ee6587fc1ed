#!/bin/sh
# golden.sh - golden scenes: every golden/NAME.scene has golden/NAME.expected, the CLI's stdout
# for `clayfilm run golden/NAME.scene` without its `scene:` line (the only line that depends on
# how the CLI was invoked). See golden/README.md.
#
# Usage (from anywhere; works in the repository root):
#   verify/golden.sh check  [--quick | --all | NAME...]   run, compare, exit 1 on any mismatch
#   verify/golden.sh update [--quick | --all | NAME...]   regenerate, then show the git diff
# --quick (the default for check) is the set listed in golden/QUICK; --all (the default for
# update) is every golden/*.scene. On a mismatch, check prints the actual output and a unified
# diff (expected -> actual), then where the run parts from the golden one: the first timestep
# whose hash differs from golden/traces/NAME.trace (each timestep's end, written by update), and
# with GOLDEN_REF also the update, node, field and ulps (verify/where.sh). update writes an
# expected file and its trace only from a run that succeeded.
# Environment: CLAYFILM    the CLI to run (default build/clayfilm)
#              GOLDEN      a space-separated list of names, instead of the arguments
#              GOLDEN_REF  a reference build's clayfilm (one that passes), to locate a mismatch
set -u

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root" || exit 2
cli=${CLAYFILM:-build/clayfilm}
mode=${1:-}
[ $# -gt 0 ] && shift

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }

case $mode in
    check|update) ;;
    -h|--help|help) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
esac

# The scene names to process.
quick_names() { sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' golden/QUICK; }
all_names() { for f in golden/*.scene; do [ -f "$f" ] && basename "$f" .scene; done; }
sel=${GOLDEN:-}
if [ -z "$sel" ]; then
    case ${1:-} in
        --quick) sel=$(quick_names) ;;
        --all) sel=$(all_names) ;;
        "") if [ "$mode" = check ]; then sel=$(quick_names); else sel=$(all_names); fi ;;
        *) sel="$*" ;;
    esac
fi
[ -n "$sel" ] || { echo "golden: no scenes selected"; exit 2; }
[ -x "$cli" ] || { echo "golden: $cli not found or not executable (make $cli, or set CLAYFILM)"; exit 2; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/golden.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

now() { date +%s.%N 2>/dev/null || date +%s; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# where NAME: where the mismatching run of golden/NAME.scene parts from the golden one.
where() {
    if [ -f "golden/traces/$1.trace" ]; then
        "$cli" diff "golden/traces/$1.trace" "$tmp/$1.trace" >"$tmp/$1.where" 2>&1
        echo "  where (clayfilm diff golden/traces/$1.trace -> this run's trace):"
        sed 's/^/    /' "$tmp/$1.where"
    else
        echo "  where: no golden/traces/$1.trace (make golden-update GOLDEN=$1 writes it)"
    fi
    if [ -n "${GOLDEN_REF:-}" ]; then
        verify/where.sh "golden/$1.scene" "$GOLDEN_REF" "$cli" "$tmp/where-$1" | sed 's/^/  /'
    else
        echo "  (GOLDEN_REF=path/to/a/passing/clayfilm also names the update, node, field and ulps)"
    fi
}

# run NAME: run the CLI on golden/NAME.scene; the filtered stdout in $tmp/NAME.out, stderr in
# $tmp/NAME.err, the hash at each timestep's end in $tmp/NAME.trace; returns the CLI's exit code.
run() {
    "$cli" run "golden/$1.scene" --trace "$tmp/$1.trace" </dev/null >"$tmp/$1.raw" 2>"$tmp/$1.err"
    rc=$?
    grep -v '^scene:' "$tmp/$1.raw" >"$tmp/$1.out"
    return $rc
}

pass=0
fail=0
failed=""
for n in $sel; do
    if [ ! -f "golden/$n.scene" ]; then
        echo "golden: $n: golden/$n.scene does not exist"
        fail=$((fail + 1)); failed="$failed $n"; continue
    fi
    t0=$(now)
    run "$n"
    rc=$?
    t1=$(now)
    if [ $rc -ne 0 ]; then
        echo "golden: $n: FAILED to run (exit $rc, $(secs "$t0" "$t1") s): $cli run golden/$n.scene"
        sed 's/^/    /' "$tmp/$n.err"
        # a numerical fault (exit 3) still leaves the trace up to it
        [ "$mode" = check ] && [ $rc -eq 3 ] && where "$n"
        fail=$((fail + 1)); failed="$failed $n"; continue
    fi
    if [ "$mode" = update ]; then
        cp "$tmp/$n.out" "golden/$n.expected"
        mkdir -p golden/traces && cp "$tmp/$n.trace" "golden/traces/$n.trace"
        echo "golden: $n: wrote golden/$n.expected and golden/traces/$n.trace ($(secs "$t0" "$t1") s)"
        pass=$((pass + 1))
        continue
    fi
    if [ ! -f "golden/$n.expected" ]; then
        echo "golden: $n: no golden/$n.expected (make golden-update, then review); actual output:"
        sed 's/^/    /' "$tmp/$n.out"
        fail=$((fail + 1)); failed="$failed $n"; continue
    fi
    if cmp -s "golden/$n.expected" "$tmp/$n.out"; then
        echo "golden: $n: ok ($(secs "$t0" "$t1") s)"
        pass=$((pass + 1))
    else
        echo "golden: $n: MISMATCH ($(secs "$t0" "$t1") s); actual output:"
        sed 's/^/    /' "$tmp/$n.out"
        echo "  diff golden/$n.expected -> actual:"
        diff -u "golden/$n.expected" "$tmp/$n.out" | sed -e '1,2d' -e 's/^/    /'
        where "$n"
        fail=$((fail + 1)); failed="$failed $n"
    fi
done

if [ "$mode" = update ]; then
    echo
    echo "golden: review the changes before committing them:"
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git --no-pager diff --stat -- golden/
        git --no-pager diff -- golden/
        for n in $sel; do
            f=golden/$n.expected
            [ -f "$f" ] || continue
            git ls-files --error-unmatch -- "$f" >/dev/null 2>&1 && continue
            echo "golden: new file $f (not in git yet):"
            sed 's/^/    /' "$f"
        done
    else
        echo "golden: (not a git work tree: no diff to show)"
    fi
fi
echo "golden: $pass passed, $fail failed"
[ $fail -eq 0 ] || { echo "golden: failed:$failed"; exit 1; }
exit 0
