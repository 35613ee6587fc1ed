#!/bin/sh
# mutate.sh - mutation testing of src/core: how many wrong programs would the quick suite let
# through? Each mutant (verify/mutate/mutgen.c: one token of one core file changed) is built by
# swapping its objects into a worker's own build and run against the quick goldens
# (golden/QUICK, as `make golden-check` compares them) and the quick tests (build/cftest --tier
# quick), each test alone (--test NAME), cheapest first, stopping at the first failure. With the
# coverage map (verify/mutate/covmap.sh) a mutant runs only the stages that execute its line: a
# stage that never reaches the line runs as on the unmutated code and cannot kill it.
#
# Usage (from anywhere; works in the repository root):
#   verify/mutate/mutate.sh [-j N] [-n COUNT] [-s SEED] [--retry-survivors]   run, then report
#   verify/mutate/mutate.sh --report [-n COUNT] [-s SEED]                     report only
#   verify/mutate/mutate.sh --sanitize-survivors [-j N] [-s SEED]   the survivors under ASan+UBSan
#   verify/mutate/mutate.sh --list                                            every mutant
# The mutants run in a fixed order, a hash of SEED and the mutant id (mutgen order): -n COUNT
# takes the first COUNT of it, so a sample is a uniform draw and a longer run extends it.
# Results are kept per mutant in $MUTATE_DIR/results (default build/mutate): a rerun skips the
# mutants done (--retry-survivors runs the survivors again, after a new test, but not those
# argued equivalent). MUTATE_MAP=1
# always uses the coverage map, 0 never, auto (default) when more than 16 mutants are to run or
# the map is made already. Statuses:
#   killed       a golden differs, the CLI fails on it, or a quick test fails or crashes
#   timeout      a golden or a quick test took more CPU than MUTATE_TIMEOUT_FACTOR (3) x its
#                unmutated CPU + 10 s: counted as killed, as mutation tools count a hang (the
#                report gives the rate with the timeouts counted as survivors too)
#   equivalent   every recompiled object is byte-identical to the unmutated one (no output can
#                differ), or the mutant is argued equivalent in docs/verification.md
#                ("Equivalent mutants": a line starting with - `ID`)
#   survived     everything passed, or no stage executes the line ("not covered")
#   stillborn    does not compile, or is not C99: a constraint violation, which the standard
#                requires a diagnostic for (-pedantic-errors), such as an int assigned to a
#                pointer (not counted)
# The report ends with "killed: N%" = (killed + timeout) / (killed + timeout + survived), with
# its 95% Wilson interval while only a sample of the mutants has run, and the rate were every
# timeout a survivor.
# --sanitize-survivors runs each survivor of that campaign (not argued equivalent) again, built
# as `make sanitize` builds (gcc -O1, ASan + UBSan, no recovery), against the same stages: many
# survivors read or write past an array or shift past a type's width, undefined behaviour that
# the plain build happens to compute alike and the sanitizers stop on. Its own workers, baseline
# and results are in $MUTATE_DIR/san (the coverage map is the campaign's); its report counts
# those stopped as killed, of the survivors. `make mutate-sanitize` passes make sanitize's flags.
set -u

# A mutant's warnings are not errors (a dropped statement may leave a variable unused), but its
# constraint violations are: such a mutant is not a C program.
MUTANT_CFLAGS="-Wno-error -pedantic-errors"

# build_in TREE: the test runner and the CLI in TREE/build, plain or (sanitize = 1) as `make
# sanitize` builds them (its optimisation and flags, from MUTATE_SAN_OPT and MUTATE_SAN_CFLAGS).
build_in() {
    if [ "$sanitize" -eq 1 ]; then
        (cd "$1" && make -s B=build CC=gcc OPT="$MUTATE_SAN_OPT" LDFLAGS= AR=ar \
            CFLAGS="$MUTANT_CFLAGS $MUTATE_SAN_CFLAGS" build/cftest build/clayfilm)
    else
        (cd "$1" && make -s B=build CFLAGS="$MUTANT_CFLAGS" build/cftest build/clayfilm)
    fi
}

result_file() { printf '%s/results/%s\n' "$out" "$(printf '%s' "$1" | tr '/' '_')"; }
now() { date +%s.%N 2>/dev/null || date +%s; }
golden_names() { sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' golden/QUICK; }

# A worker's tree: the repository by symbolic links, src/core copied (the mutants are written
# there), its own build directory. A tree left dirty by an interrupted mutant is rebuilt.
setup_tree() {
    w=$out/w$1
    t=$w/tree
    if [ -f "$w/dirty" ]; then rm -rf "$w"; fi
    mkdir -p "$t/src" || return 1
    for e in "$root"/* "$root"/.ci; do
        n=$(basename "$e")
        case $n in build|src) continue ;; esac
        [ -e "$t/$n" ] || ln -s "$e" "$t/$n"
    done
    for e in "$root"/src/*; do
        n=$(basename "$e")
        [ "$n" = core ] && continue
        [ -e "$t/src/$n" ] || ln -s "$e" "$t/src/$n"
    done
    mkdir -p "$t/src/core"
    for f in "$t"/src/core/*; do [ -f "$root/src/core/$(basename "$f")" ] || rm -f "$f"; done
    for f in src/core/*; do cmp -s "$f" "$t/$f" || cp -p "$f" "$t/$f"; done
    build_in "$t" >"$w/setup.log" 2>&1 ||
        { cat "$w/setup.log"; return 1; }
    rm -rf "$w/pristine"
    mkdir -p "$w/pristine"
    cp -pR "$t/build/obj" "$w/pristine/obj"
    cp -p "$t/build/libclayfilm.a" "$t/build/cftest" "$t/build/clayfilm" "$w/pristine/"
}

# The limits are on CPU time (ulimit -t, each process of a stage), since the wall time of a
# niced run on a shared machine swings with the load; a wall limit ten times wider is the
# backstop for a mutant that sleeps or waits.
# limited "CPU WALL" CMD...: run CMD so limited; its exit code (124, 137 or 152 past a limit).
limited() {
    cpu=${1% *} wall=${1#* }
    shift
    (ulimit -t "$cpu" && exec timeout -k 5 "$wall" "$@")
}
over_limit() { [ "$1" -eq 124 ] || [ "$1" -eq 137 ] || [ "$1" -eq 152 ]; }

# stage "CPU WALL" LOG CMD...: run CMD limited; 0 pass, 1 fail, 2 over the limit.
stage() {
    lim=$1 log=$2
    shift 2
    limited "$lim" "$@" </dev/null >"$log" 2>&1
    rc=$?
    [ $rc -eq 0 ] && return 0
    over_limit $rc && return 2
    return 1
}

# golden_stage TREE NAME "CPU WALL" LOG: the CLI's summary of golden NAME equals its .expected.
golden_stage() {
    (cd "$1" && limited "$3" build/clayfilm run "golden/$2.scene" </dev/null >"$4.raw" 2>"$4")
    rc=$?
    over_limit $rc && return 2
    [ $rc -eq 0 ] || return 1
    grep -v '^scene:' "$4.raw" | cmp -s - "golden/$2.expected" || return 1
    return 0
}

# CPU seconds (user + system) of the shell's children so far into $cpu, from the `times`
# builtin. Called as a plain command, never in $(...) or a pipeline: a subshell starts with no
# children of its own, so its `times` says 0.
child_cpu() {
    times >"$out/times.tmp"
    cpu=$(awk 'NR == 2 { t = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); t += p[1] * 60 + p[2] } printf "%.2f", t }' \
        "$out/times.tmp")
}

# The unmutated time of each stage (wall and CPU seconds), measured in worker 1's tree; the
# limits derive from it. The quick tier runs once, as a whole ("quick cftest"); the time of each
# test ("test NAME") is the time the runner prints for it, its CPU estimated at the tier's ratio
# of CPU to wall.
baseline() {
    t=$out/w1/tree
    : >"$out/baseline.tmp"
    for g in $(golden_names); do
        t0=$(now); child_cpu; c0=$cpu
        golden_stage "$t" "$g" "36000 36000" "$out/w1/base.log" ||
            { echo "mutate: golden $g fails without any mutant"; return 1; }
        child_cpu
        echo "golden $g $(awk -v a="$t0" -v b="$(now)" -v c="$c0" -v d="$cpu" \
            'BEGIN { printf "%.2f %.2f", b - a, d - c }')" >>"$out/baseline.tmp"
    done
    t0=$(now); child_cpu; c0=$cpu
    (cd "$t" && build/cftest --tier quick --fail-fast) >"$out/w1/base.log" 2>&1 ||
        { tail -5 "$out/w1/base.log"; echo "mutate: the quick tier fails without any mutant"; return 1; }
    child_cpu
    q=$(awk -v a="$t0" -v b="$(now)" -v c="$c0" -v d="$cpu" 'BEGIN { printf "%.2f %.2f", b - a, d - c }')
    echo "quick cftest $q" >>"$out/baseline.tmp"
    awk -v q="$q" 'BEGIN { split(q, w, " "); r = w[1] > 0 ? w[2] / w[1] : 1 }
        $1 == "ok" { printf "test %s %.3f %.3f\n", $2, $3, $3 * r }' "$out/w1/base.log" >>"$out/baseline.tmp"
    # cheapest stage first: most mutants change a hash or fail a test, and the cheapest shows it
    sort -k4 -n "$out/baseline.tmp" -o "$out/baseline"
    rm -f "$out/baseline.tmp"
}

# "CPU WALL" limits of a stage of unmutated wall and CPU seconds $1 $2.
limit_of() {
    awk -v w="$1" -v c="$2" -v f="$factor" 'BEGIN { printf "%d %d", f * c + 10.999, 10 * (f * w + 10) }'
}

# stages_of FILE LINE: into $w/stages the stages mutant of FILE:LINE runs, cheapest first, as
# baseline lines; none (and $w/stages empty) when the coverage map says no stage executes the
# line. With the map, the stages that execute the line; without it, or for a line the map does
# not know (no code of its own), every golden and every quick test.
stages_of() {
    if [ $use_map -eq 1 ] && awk -F'\t' -v k="$1:$2" '$1 == k { print $2; f = 1; exit } END { exit !f }' \
        "$mapdir/lines" >"$w/selected"; then
        tr ' ' '\n' <"$w/selected" | awk 'NR == FNR { if ($0 != "") want[$0] = 1; next }
            ($1 ":" $2) in want' - "$out/baseline" >"$w/stages"
    else
        grep -v '^quick ' "$out/baseline" >"$w/stages"
    fi
}

# run_stages: run $w/stages against the mutant in $t, first failure wins; sets status and
# detail (both empty when every stage passed). Each stage has its own CPU limit, factor x its
# unmutated CPU + 10 s: a stage over it is a timeout.
run_stages() {
    nrun=0
    while read -r kind name secs bcpu; do
        nrun=$((nrun + 1))
        lim=$(limit_of "$secs" "$bcpu")
        case $kind in
            golden) golden_stage "$t" "$name" "$lim" "$w/stage.log" ;;
            *) (cd "$t" && stage "$lim" "$w/stage.log" build/cftest --tier quick --test "$name") ;;
        esac
        rc=$?
        [ $rc -eq 0 ] && continue
        stage_verdict "$kind" "$name" "$rc" "$lim"
        return
    done <"$w/stages"
}

# stage_verdict KIND NAME RC LIMIT: status and detail of a stage that did not pass.
stage_verdict() {
    if [ "$3" -eq 2 ]; then status=timeout detail="$1 $2 over ${4% *} s of CPU"; return; fi
    status=killed
    if [ "$1" = golden ]; then detail="golden $2"
    else detail=$(grep -m1 '^FAIL' "$w/stage.log" | awk '{print "test " $2}')
         [ -n "$detail" ] || detail="cftest crashed in test $2"
    fi
    san=$(grep -m1 -o 'runtime error: .*\|AddressSanitizer: [a-z-]*' "$w/stage.log" "$w/stage.log.raw" 2>/dev/null |
          head -1 | cut -d: -f2- | cut -c1-80)
    [ -z "$san" ] || detail="$detail ($san)"
}

# run_mutant WORKER ID: build and test one mutant, write its result line.
run_mutant() {
    w=$out/w$1
    t=$w/tree
    id=$2
    file=${id%%:*}
    line=${id#*:}
    line=${line%%:*}
    res=$(result_file "$id")
    t0=$(now)
    status="" detail=""
    touch "$w/dirty"
    # shellcheck disable=SC2086
    if ! "$out/mutgen" apply $types "$id" "$root/$file" >"$t/$file.mut"; then
        status=stillborn detail="mutgen apply failed"
    else
        sleep 0.01 # a strictly newer mtime than the objects, on coarse clocks too
        mv "$t/$file.mut" "$t/$file"
        : >"$w/stamp"
        if ! build_in "$t" >"$w/build.log" 2>&1; then
            status=stillborn detail=$(grep -m1 'error' "$w/build.log" | cut -c1-120)
        fi
    fi
    changed=$(cd "$t/build" && find obj -name '*.o' -newer "$w/stamp")
    if [ -z "$status" ]; then
        same=1
        for o in $changed; do cmp -s "$t/build/$o" "$w/pristine/$o" || { same=0; break; }; done
        # (the sanitizers' build may compile a mutant that changes the plain code to the same)
        if [ $same -eq 1 ]; then
            if [ "$sanitize" -eq 1 ]; then status=survived detail="identical object code under the sanitizers"
            else status=equivalent detail="identical object code"; fi
        fi
    fi
    if [ -z "$status" ]; then
        stages_of "$file" "$line"
        if [ ! -s "$w/stages" ]; then
            status=survived detail="not covered: no quick golden or test executes the line"
        else
            run_stages
            [ -n "$status" ] || { status=survived detail="passed $nrun stages"; }
        fi
    fi
    # restore the unmutated source, objects and binaries with their old times
    cp -p "$root/$file" "$t/$file"
    for o in $changed; do
        cp -p "$w/pristine/$o" "$t/build/$o"
        cp -p "$w/pristine/${o%.o}.d" "$t/build/${o%.o}.d"
    done
    cp -p "$w/pristine/libclayfilm.a" "$w/pristine/cftest" "$w/pristine/clayfilm" "$t/build/"
    rm -f "$w/dirty"
    secs=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
    printf '%s\t%s\t%s\t%s\n' "$id" "$status" "$detail" "$secs" >"$res.tmp" && mv "$res.tmp" "$res"
    printf '%-44s %-10s %6s s  %s\n' "$id" "$status" "$secs" "$detail"
}

# worker W: every mutant of the plan whose line number is W modulo the number of workers.
worker() {
    n=0
    cut -f1 "$out/plan.txt" | while read -r id; do
        n=$((n + 1))
        [ $(( (n - 1) % jobs + 1 )) -eq "$1" ] || continue
        res=$(result_file "$id")
        if [ -f "$res" ]; then
            [ $retry -eq 1 ] && [ "$(cut -f2 "$res")" = survived ] &&
                ! grep -qxF "$id" "$out/argued.txt" || continue
        fi
        run_mutant "$1" "$id"
    done
}

# plan_results: "ID<TAB>STATUS<TAB>DETAIL" for each mutant of the plan, in its order (STATUS
# notrun when it has no result yet).
plan_results() {
    awk -F'\t' -v dir="$out/results" '{ f = $1; gsub("/", "_", f); f = dir "/" f
        if ((getline l < f) > 0) { split(l, r, "\t"); print r[1] "\t" r[2] "\t" r[3] } else print $1 "\tnotrun"
        close(f) }' "$out/plan.txt"
}

# The mutants argued equivalent in docs/verification.md ("Equivalent mutants"), one id a line.
argued_ids() {
    sed -n '/^## .*Equivalent mutants/,/^## /p' docs/verification.md 2>/dev/null |
        sed -n 's/^- `\([^`]*\)`.*/\1/p'
}

report() {
    eq_ids=$(argued_ids)
    total=$(wc -l <"$out/plan.txt")
    plan_results | awk -F'\t' -v eq="$(printf '%s\n' $eq_ids)" '
        BEGIN { n = split(eq, e, "\n"); for (i = 1; i <= n; i++) if (e[i] != "") argued[e[i]] = 1 }
        $2 == "survived" && ($1 in argued) { print $1 "\tequivalent\targued in docs/verification.md"; next }
        { print }' >"$out/report.txt"
    echo "mutate: $total mutants planned (of $(wc -l <"$out/all.txt") in src/core), seed '$seed'"
    awk -F'\t' -v all="$out/all.txt" -v san="$sanitize" '
        BEGIN { while ((getline l < all) > 0) { split(l, f, "\t"); change[f[1]] = f[2]; nall++ } }
        { n[$2]++
          if ($2 == "survived") { surv[++ns] = $1 "  " change[$1] (index($3, "not covered") == 1 ? "  (not covered)" : "")
                                  if (index($3, "not covered") == 1) nc++ } }
        END {
            printf "killed %d, timeout %d, survived %d (%d not covered), equivalent %d, stillborn %d, not run %d\n",
                n["killed"], n["timeout"], n["survived"], nc, n["equivalent"], n["stillborn"], n["notrun"]
            for (i = 1; i <= ns; i++) print "survivor: " surv[i]
            k = n["killed"] + n["timeout"]; d = k + n["survived"]
            if (d == 0) { print "killed: n/a (no mutant run)"; exit }
            ran = NR - n["notrun"]
            if (san) { printf "killed under the sanitizers: %d of the %d survivors run (%.1f%%)\n", k, d, 100 * k / d; exit }
            strict = sprintf("%.1f%% with the %d timeouts as survivors", 100 * n["killed"] / d, n["timeout"])
            if (ran == nall) { printf "killed: %.1f%% (every mutant; %s)\n", 100 * k / d, strict; exit }
            # a uniform sample of the mutants: the rate with its 95% Wilson score interval
            z = 1.96; p = k / d; den = 1 + z * z / d
            mid = (p + z * z / (2 * d)) / den; half = z * sqrt(p * (1 - p) / d + z * z / (4 * d * d)) / den
            printf "killed: %.1f%% of a sample (%d of %d mutants run, %d counted; 95%% interval %.1f-%.1f%%; %s)\n",
                100 * p, ran, nall, d, 100 * (mid - half), 100 * (mid + half), strict
        }' "$out/report.txt"
}

# The whole run is one function, read in full before it starts: editing this file while a
# campaign runs cannot change the campaign.
main() {
    root=$(cd "$(dirname "$0")/../.." && pwd)
    cd "$root" || exit 2
    jobs=${MUTATE_JOBS:-1}
    count=${MUTATE_COUNT:-0}
    seed=${MUTATE_SEED:-clayfilm}
    out=${MUTATE_DIR:-build/mutate}
    factor=${MUTATE_TIMEOUT_FACTOR:-3}
    map=${MUTATE_MAP:-auto}
    mode=run
    retry=0
    sanitize=0
    while [ $# -gt 0 ]; do
        case $1 in
            -j) jobs=$2; shift ;;
            -n) count=$2; shift ;;
            -s) seed=$2; shift ;;
            --report) mode=report ;;
            --list) mode=list ;;
            --retry-survivors) retry=1 ;;
            --sanitize-survivors) sanitize=1 ;;
            -h|--help) sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
            *) echo "mutate: unknown argument '$1' (see --help)" >&2; exit 2 ;;
        esac
        shift
    done
    case $out in /*) ;; *) out=$root/$out ;; esac
    mapdir=$out/map
    mkdir -p "$out/results" || exit 2

    # The generator, and the full list in the seeded order.
    ${CC:-cc} -std=c99 -O2 -o "$out/mutgen" verify/mutate/mutgen.c || exit 2
    types="-t include/clayfilm.h"
    for h in src/core/*.h; do types="$types -t $h"; done
    # shellcheck disable=SC2086
    "$out/mutgen" list $types src/core/*.c src/core/*.h >"$out/all.txt" || exit 2
    if [ "$mode" = list ]; then cat "$out/all.txt"; exit 0; fi
    "$out/mutgen" order "$seed" <"$out/all.txt" >"$out/order.txt" || exit 2
    if [ "$count" -gt 0 ]; then head -n "$count" "$out/order.txt" >"$out/plan.txt"
    else cp "$out/order.txt" "$out/plan.txt"; fi
    if [ "$sanitize" -eq 1 ]; then
        # the plan: the campaign's survivors, in its order; run in a directory of their own
        report >/dev/null
        mkdir -p "$out/san/results" || exit 2
        awk -F'\t' '$2 == "survived" { print $1 }' "$out/report.txt" >"$out/san/plan.txt"
        [ -s "$out/san/plan.txt" ] || { echo "mutate: no survivor to run under the sanitizers"; exit 0; }
        cp "$out/all.txt" "$out/mutgen" "$out/san/"
        out=$out/san
        if [ "$mode" = run ] && [ -z "${MUTATE_SAN_CFLAGS:-}" ]; then
            echo "mutate: --sanitize-survivors takes make sanitize's flags from MUTATE_SAN_OPT," \
                "MUTATE_SAN_CFLAGS, ASAN_OPTIONS and UBSAN_OPTIONS: run it as make mutate-sanitize" >&2
            exit 2
        fi
    fi

    if [ "$mode" = run ]; then
        argued_ids >"$out/argued.txt" # a survivor argued equivalent is not run again
        k=1
        while [ $k -le "$jobs" ]; do setup_tree $k || { echo "mutate: worker $k tree does not build"; exit 2; }; k=$((k + 1)); done
        # the unmutated times are measured again when a source or a test changed since
        if [ ! -f "$out/baseline" ] || [ "$(awk '{ print NF }' "$out/baseline" | sort -u)" != 4 ] || ! grep -q '^test ' "$out/baseline" || [ -n "$(find src/core include verify golden -newer "$out/baseline" -type f ! -path 'verify/mutate/*' | head -1)" ]; then
            baseline || exit 2
        fi
        echo "mutate: baseline (wall/CPU s):" $(awk '$1 != "test" {print $2 "=" $3 "/" $4}' "$out/baseline") \
            "and $(grep -c '^test ' "$out/baseline") quick tests alone"
        # the coverage map: worth its cost (about 6 quick tiers) past a few mutants, or once made
        plan_results >"$out/report.txt"
        todo=$(awk -F'\t' '$2 == "notrun"' "$out/report.txt" | wc -l)
        use_map=0
        case $map in
            1) use_map=1 ;;
            auto) { [ -f "$mapdir/lines" ] || [ "$todo" -gt 16 ]; } && use_map=1 ;;
        esac
        [ $retry -eq 1 ] && [ "$map" = auto ] && use_map=1
        if [ $use_map -eq 1 ]; then
            sh verify/mutate/covmap.sh "$mapdir" "$jobs" || { echo "mutate: the coverage map cannot be made (MUTATE_MAP=0 runs without it)"; exit 2; }
            echo "mutate: coverage map of $(awk -F'\t' '$2 != ""' "$mapdir/lines" | wc -l) executed lines" \
                "(of $(wc -l <"$mapdir/lines") executable) by $(cut -f2 "$mapdir/lines" | tr ' ' '\n' | sort -u | grep -c .) stages"
        else
            echo "mutate: no coverage map: each mutant runs every stage until one fails"
        fi
        k=1
        while [ $k -le "$jobs" ]; do worker $k & k=$((k + 1)); done
        wait
    fi
    report
}

main "$@"; exit $?
