#!/bin/sh
# covmap.sh - which lines of src/core each quick golden and each quick test executes, for
# verify/mutate/mutate.sh: a mutant of line L can be killed only by a stage that executes L (a
# stage that never reaches L runs exactly as it does on the unmutated code), so the mutant runs
# only those stages.
#
# Usage: verify/mutate/covmap.sh OUT [SLOTS]  (from the repository root; OUT an absolute
# directory; SLOTS stages run side by side, default 1)
# Builds the quick tier with gcc --coverage -O0 in OUT/cov, runs each stage alone (a golden as
# `clayfilm run`, a test as `cftest --tier quick --test NAME`) and keeps its executed lines in
# OUT/hits/ (one file a stage, so an interrupted map resumes), then writes the index
# OUT/lines: "FILE:LINE<TAB>STAGE STAGE ..." for every line gcov counts as executable (an empty
# list: no stage executes it), a stage being golden:NAME or test:NAME. A line gcov does not
# count (declarations, tables, macros, a continuation line) is not in the index: its mutants
# run every stage. The map is made again when a source, a test or a golden changed since.
# Exit 0 with the index written; non-zero when the build fails or a stage fails alone.
set -u
out=$1
slots=${2:-1}
cov=$out/cov
golden_names() { sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' golden/QUICK; }

if [ -f "$out/lines" ] && [ -z "$(find src include verify golden Makefile mk -newer "$out/lines" -type f ! -path 'verify/mutate/*' | head -1)" ]; then
    exit 0
fi
# the hits kept are of the sources as they were when the map was begun ($out/begun)
if [ ! -f "$out/begun" ] || [ -n "$(find src include verify golden Makefile mk -newer "$out/begun" -type f ! -path 'verify/mutate/*' | head -1)" ]; then
    rm -rf "$out/hits"
fi
if [ ! -d "$out/hits" ]; then mkdir -p "$out/hits" && : >"$out/begun" || exit 2; fi
rm -f "$out/lines"
make -s B="$cov" CC=gcc OPT=-O0 CFLAGS='--coverage -Wno-error' LDFLAGS= AR=ar \
    "$cov/cftest" "$cov/clayfilm" >"$out/build.log" 2>&1 || { cat "$out/build.log"; exit 2; }
# counters left by an older build of the objects: gcov would warn on each and merge nothing
find "$cov" "$out"/slot* -name '*.gcda' -exec rm -f {} + 2>/dev/null

# The stages, goldens first (the order does not matter: each runs alone).
{ for g in $(golden_names); do echo "golden:$g"; done
  "$cov/cftest" --list --tier quick | awk '{ print "test:" $2 }'; } >"$out/stages"

# hits DIR STAGE: "1 FILE:LINE" for each executed line of src/core, "0 FILE:LINE" for each
# executable one not executed, from gcov's text output of the counters the stage left in DIR (a
# header's lines come once for each file that includes it: a stage executes the line if any
# copy says so).
hits() {
    gcov -t -o "$1" src/core/*.c 2>/dev/null | awk -v stage="$2" '
        BEGIN { print "# " stage }
        { c = $0; sub(/:.*/, "", c); gsub(/ /, "", c)
          rest = $0; sub(/^[^:]*:/, "", rest); n = rest; sub(/:.*/, "", n); gsub(/ /, "", n)
          if (n == "0") { if (rest ~ /^ *0:Source:/) { src = rest; sub(/^ *0:Source:/, "", src) } next }
          if (c == "-") next
          print (c ~ /^[0-9]/ ? 1 : 0), src ":" n }'
}

# slot K: the stages of the suites given to slot K (a suite's tests share their scratch
# directory, so they run one after the other), its counters written under OUT/slotK
# (GCOV_PREFIX), so that slots run side by side.
slot() {
    d=$out/slot$1
    obj=$d$cov/obj/src/core
    mkdir -p "$obj" || return 2
    for g in "$cov"/obj/src/core/*.gcno; do ln -sf "$g" "$obj/"; done
    awk -v k="$1" -v slots="$slots" '{ s = $0; sub(/^[^:]*:/, "", s); sub(/\/.*/, "", s)
        if ($0 ~ /^golden:/) s = "golden"
        if (!(s in slot)) slot[s] = n++ % slots + 1
        if (slot[s] == k) print }' "$out/stages" >"$d/stages"
    while read -r stage; do
        f=$out/hits/$(printf '%s' "$stage" | tr '/:' '%=')
        [ -f "$f" ] && continue
        rm -f "$obj"/*.gcda
        name=${stage#*:}
        case $stage in
            golden:*) GCOV_PREFIX=$d "$cov/clayfilm" run "golden/$name.scene" </dev/null >"$d/stage.log" 2>&1 &&
                      grep -v '^scene:' "$d/stage.log" | cmp -s - "golden/$name.expected" ;;
            *) GCOV_PREFIX=$d "$cov/cftest" --tier quick --test "$name" </dev/null >"$d/stage.log" 2>&1 ;;
        esac || { cat "$d/stage.log"; echo "covmap: $stage fails when run alone in $cov"; return 1; }
        hits "$obj" "$stage" >"$f.tmp" && mv "$f.tmp" "$f"
    done <"$d/stages"
}

k=1
while [ $k -le "$slots" ]; do slot $k >"$out/slot$k.log" 2>&1 & k=$((k + 1)); done
wait
k=1
while [ $k -le "$slots" ]; do
    [ -s "$out/slot$k.log" ] && { cat "$out/slot$k.log"; exit 1; }
    k=$((k + 1))
done

awk 'FNR == 1 { stage = $2; next }
     { if (!($2 in list)) { list[$2] = ""; order[++n] = $2 }
       if ($1 == 1) list[$2] = list[$2] (list[$2] == "" ? "" : " ") stage }
     END { for (i = 1; i <= n; i++) printf "%s\t%s\n", order[i], list[order[i]] }' \
    "$out"/hits/* >"$out/lines.tmp" && mv "$out/lines.tmp" "$out/lines"
