#!/bin/sh
# coverage.sh - run a tier (COV_TIER, default full) of a --coverage build, write the lcov/genhtml report, print the
# line and branch coverage of src/core and fail when they are below the thresholds, or when a
# branch of src/core not taken is not listed in docs/verification.md with its reason.
# Usage: verify/coverage.sh BUILD_DIR OUT_DIR   (from the repository root; `make coverage`)
# Environment: COV_LINE_MIN (default 95), COV_BRANCH_MIN (default 85), in percent; COV_TIER.
set -u
b=${1:?usage: coverage.sh BUILD_DIR OUT_DIR}
out=${2:?usage: coverage.sh BUILD_DIR OUT_DIR}
line_min=${COV_LINE_MIN:-95}
branch_min=${COV_BRANCH_MIN:-85}
tier=${COV_TIER:-full}

for t in lcov genhtml gcov; do
    command -v $t >/dev/null 2>&1 || { echo "coverage: $t not found (apt-get install lcov)"; exit 1; }
done
[ -x "$b/cftest" ] || { echo "coverage: $b/cftest not built"; exit 1; }

# lcov 1.x spells the branch switch lcov_branch_coverage, 2.x branch_coverage.
v=$(lcov --version 2>/dev/null | sed -n 's/.*version \([0-9][0-9]*\).*/\1/p' | head -n 1)
if [ "${v:-1}" -ge 2 ]; then
    rc="--rc branch_coverage=1 --ignore-errors unused,empty"
else
    rc="--rc lcov_branch_coverage=1"
fi

rm -rf "$out"
mkdir -p "$out"
lcov --quiet $rc --zerocounters --directory "$b" >/dev/null 2>&1

echo "coverage: $b/cftest --tier $tier"
"$b/cftest" --tier "$tier" >"$out/cftest.log" 2>&1
test_rc=$?
tail -n 1 "$out/cftest.log"
if [ $test_rc -ne 0 ]; then
    echo "coverage: the $tier tier failed under the coverage build (log $out/cftest.log):"
    grep -E '^FAIL|^    ' "$out/cftest.log" | head -n 40
fi

# Capture everything of the project, then the core alone.
lcov --quiet $rc --capture --directory "$b" --base-directory . --output-file "$out/all.info" \
    >"$out/lcov.log" 2>&1 || { cat "$out/lcov.log"; echo "coverage: lcov --capture failed"; exit 1; }
lcov --quiet $rc --extract "$out/all.info" "$(pwd)/src/*" "$(pwd)/verify/*" "$(pwd)/include/*" \
    --output-file "$out/project.info" >>"$out/lcov.log" 2>&1
lcov --quiet $rc --extract "$out/all.info" '*/src/core/*' --output-file "$out/core.info" \
    >>"$out/lcov.log" 2>&1 || { cat "$out/lcov.log"; echo "coverage: no src/core data"; exit 1; }
genhtml --quiet --branch-coverage --title "clayfilm" --output-directory "$out" "$out/project.info" \
    >>"$out/lcov.log" 2>&1 || echo "coverage: genhtml failed (see $out/lcov.log)"

echo "coverage: per file (src/core):"
lcov $rc --list "$out/core.info" 2>/dev/null | sed 's/^/  /'

# Totals from the tracefile itself (LF/LH lines, BRF/BRH branches): independent of lcov's
# summary format, which changed between versions.
awk -F: -v lmin="$line_min" -v bmin="$branch_min" -v html="$out/index.html" '
    $1 == "LF" { lf += $2 } $1 == "LH" { lh += $2 }
    $1 == "BRF" { bf += $2 } $1 == "BRH" { bh += $2 }
    END {
        lp = lf ? 100 * lh / lf : 0; bp = bf ? 100 * bh / bf : 100
        printf "coverage: src/core lines    %6.2f%% (%d of %d), minimum %s%%\n", lp, lh, lf, lmin
        printf "coverage: src/core branches %6.2f%% (%d of %d), minimum %s%%\n", bp, bh, bf, bmin
        printf "coverage: html report %s\n", html
        bad = 0
        if (lf == 0) { print "coverage: FAILED: no src/core lines recorded"; bad = 1 }
        else if (lp < lmin) { printf "coverage: FAILED: line coverage below %s%%\n", lmin; bad = 1 }
        if (bp < bmin) { printf "coverage: FAILED: branch coverage below %s%%\n", bmin; bad = 1 }
        exit bad
    }' "$out/core.info"
cov_rc=$?

# Every branch of src/core that no test took must be listed, with the reason, in
# docs/verification.md ("Branches of src/core not taken"). A row names the file, the line, how
# many of the line's branches are not taken and the line's code (a fixed string, `\|` for |):
# the line is the one with that code nearest to the number given, so edits elsewhere in the
# file do not stale the list (a note says where the line went).
list_doc=docs/verification.md
list_rc=0
if [ -f "$list_doc" ]; then
    sed -n '/^## Branches of src\/core not taken/,/^## /p' "$list_doc" |
        sed -n 's/^| `\(src\/core\/[a-z_]*\.c\):\([0-9]*\)` | \([0-9][0-9]*\) | `\([^`]*\)` |.*/\1\t\2\t\3\t\4/p' \
        >"$out/not_taken_listed.tsv"
    awk -F'\t' -v listed="$out/not_taken_listed.tsv" -v root="$(pwd)/" '
        # the listed rows: file, line in the doc, count, code (\| read as |)
        BEGIN {
            while ((getline row < listed) > 0) {
                split(row, f, "\t"); nl++
                lf[nl] = f[1]; ll[nl] = f[2]; lc[nl] = f[3]; code = f[4]
                gsub(/\\[|]/, "|", code); lcode[nl] = code; lat[nl] = 0
            }
        }
        $0 ~ /^SF:/ { file = substr($0, 4); sub(".*/src/core/", "src/core/", file) }
        $0 ~ /^BRDA:/ {
            split(substr($0, 6), b, ",")
            if (b[4] == "-" || b[4] == "0") { key = file ":" b[1]; if (!(key in miss)) order[++nm] = key; miss[key]++; total++ }
        }
        END {
            # find each listed line by its code in the file as it is now
            for (i = 1; i <= nl; i++) {
                path = root lf[i]; n = 0; best = -1
                while ((getline text < path) > 0) {
                    n++
                    if (index(text, lcode[i])) {
                        d = n - ll[i]; if (d < 0) d = -d
                        if (best < 0 || d < best) { best = d; lat[i] = n }
                    }
                }
                close(path)
                if (best < 0) { printf "coverage: FAILED: listed %s:%s: its code is on no line of %s: %s\n", lf[i], ll[i], lf[i], lcode[i]; bad = 1; continue }
                if (lat[i] != ll[i]) printf "coverage: note: listed %s:%s is now line %d (update the list)\n", lf[i], ll[i], lat[i]
                cover[lf[i] ":" lat[i]] += lc[i]; listed_n += lc[i]
            }
            for (k = 1; k <= nm; k++) {
                key = order[k]
                if (!(key in cover)) { printf "coverage: FAILED: %s: %d branch(es) not taken and not listed in %s\n", key, miss[key], doc; bad = 1 }
                else if (miss[key] > cover[key]) { printf "coverage: FAILED: %s: %d branches not taken, %d listed\n", key, miss[key], cover[key]; bad = 1 }
            }
            for (key in cover) if (!(key in miss)) printf "coverage: note: %s is listed as not taken but was taken (tier %s)\n", key, tier
            printf "coverage: src/core branches not taken: %d; listed in %s: %d (lines %d)\n", total, doc, listed_n, nl
            exit bad
        }' doc="$list_doc" tier="$tier" "$out/core.info"
    list_rc=$?
fi
[ $test_rc -eq 0 ] || { echo "coverage: FAILED: tests failed"; exit 1; }
[ $cov_rc -eq 0 ] || exit 1
[ $list_rc -eq 0 ] || { echo "coverage: FAILED: a branch not taken is not listed (docs/verification.md, Branches of src/core not taken)"; exit 1; }
echo "coverage: ok"
