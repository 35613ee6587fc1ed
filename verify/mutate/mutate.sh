#!/bin/sh
# mutate.sh - mutation testing of src/core: how many wrong programs would the quick suite let
# through? Each mutant (verify/mutate/mutgen.c: one token of one core file changed) is built by
# swapping its objects into a worker's own build and run against the quick goldens
# (golden/QUICK, as `make golden-check` compares them) and the quick tier (build/cftest --tier
# quick), cheapest first, stopping at the first failure.
#
# Usage (from anywhere; works in the repository root):
#   verify/mutate/mutate.sh [-j N] [-n COUNT] [-s SEED] [--retry-survivors]   run, then report
#   verify/mutate/mutate.sh --report [-n COUNT] [-s SEED]                     report only
#   verify/mutate/mutate.sh --list                                            every mutant
# The mutants run in a fixed order, a hash of SEED and the mutant id (mutgen order): -n COUNT
# takes the first COUNT of it, so a sample is a uniform draw and a longer run extends it.
# Results are kept per mutant in $MUTATE_DIR/results (default build/mutate): a rerun skips the
# mutants done (--retry-survivors runs the survivors again, after a new test). Statuses:
#   killed       a golden differs, the CLI fails on it, or a quick test fails or crashes
#   timeout      a stage took more CPU than MUTATE_TIMEOUT_FACTOR (3) x its unmutated CPU + 10 s:
#                counted as killed (the suite would not pass in CI time)
#   equivalent   every recompiled object is byte-identical to the unmutated one (no output can
#                differ), or the mutant is argued equivalent in docs/verification.md
#                ("Equivalent mutants": a line starting with - `ID`)
#   survived     everything passed
#   stillborn    does not compile (not counted)
# The report ends with "killed: N%" = (killed + timeout) / (killed + timeout + survived).
set -u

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
    (cd "$t" && make -s B=build CFLAGS=-Wno-error build/cftest build/clayfilm) >"$w/setup.log" 2>&1 ||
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
    limited "$lim" "$@" >"$log" 2>&1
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
# limits derive from it.
baseline() {
    t=$out/w1/tree
    : >"$out/baseline"
    for g in $(golden_names); do
        t0=$(now); child_cpu; c0=$cpu
        golden_stage "$t" "$g" "36000 36000" "$out/w1/base.log" ||
            { echo "mutate: golden $g fails without any mutant"; return 1; }
        child_cpu
        echo "golden $g $(awk -v a="$t0" -v b="$(now)" -v c="$c0" -v d="$cpu" \
            'BEGIN { printf "%.2f %.2f", b - a, d - c }')" >>"$out/baseline"
    done
    t0=$(now); child_cpu; c0=$cpu
    (cd "$t" && build/cftest --tier quick --fail-fast) >"$out/w1/base.log" 2>&1 ||
        { tail -5 "$out/w1/base.log"; echo "mutate: the quick tier fails without any mutant"; return 1; }
    child_cpu
    echo "quick cftest $(awk -v a="$t0" -v b="$(now)" -v c="$c0" -v d="$cpu" \
        'BEGIN { printf "%.2f %.2f", b - a, d - c }')" >>"$out/baseline"
    # cheapest golden first: most mutants change a hash, and the smallest scene shows it
    sort -k4 -n "$out/baseline" -o "$out/baseline"
}

# "CPU WALL" limits of a stage of unmutated wall and CPU seconds $1 $2.
limit_of() {
    awk -v w="$1" -v c="$2" -v f="$factor" 'BEGIN { printf "%d %d", f * c + 10.999, 10 * (f * w + 10) }'
}

# run_mutant WORKER ID: build and test one mutant, write its result line.
run_mutant() {
    w=$out/w$1
    t=$w/tree
    id=$2
    file=${id%%:*}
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
        if ! (cd "$t" && make -s B=build CFLAGS=-Wno-error build/cftest build/clayfilm) >"$w/build.log" 2>&1; then
            status=stillborn detail=$(grep -m1 'error' "$w/build.log" | cut -c1-120)
        fi
    fi
    changed=$(cd "$t/build" && find obj -name '*.o' -newer "$w/stamp")
    if [ -z "$status" ]; then
        same=1
        for o in $changed; do cmp -s "$t/build/$o" "$w/pristine/$o" || { same=0; break; }; done
        [ $same -eq 1 ] && status=equivalent detail="identical object code"
    fi
    if [ -z "$status" ]; then
        # first the stages that killed the most mutants of this file so far (the order changes
        # only how soon a mutant dies, never its status), then every stage
        killers=$out/killers/$(basename "$file")
        { [ -f "$killers" ] && sort -k1,1nr "$killers" | head -n 3 | while read -r c kind name; do
              awk -v k="$kind" -v n="$name" '$1 == "quick" { q = $3 " " $4 } $1 == k && $2 == n { print; f = 1 }
                  END { if (!f) print k, n, q }' "$out/baseline"
          done
          cat "$out/baseline"; } >"$w/stages"
        while read -r kind name secs cpu; do
            lim=$(limit_of "$secs" "$cpu")
            case $kind in
                golden) golden_stage "$t" "$name" "$lim" "$w/stage.log" ;;
                test) (cd "$t" && stage "$lim" "$w/stage.log" build/cftest --tier quick --fail-fast --filter "$name") ;;
                *) (cd "$t" && stage "$lim" "$w/stage.log" build/cftest --tier quick --fail-fast) ;;
            esac
            case $? in
                0) continue ;;
                1) status=killed
                   if [ "$kind" = golden ]; then detail="golden $name"
                   else detail=$(grep -m1 '^FAIL' "$w/stage.log" | awk '{print "test " $2}')
                        [ -n "$detail" ] || detail="cftest crashed after $(grep '^ok' "$w/stage.log" | tail -1 | awk '{print $2}')"
                   fi ;;
                2) status=timeout detail="$kind $name over ${lim% *} s of CPU" ;;
            esac
            break
        done <"$w/stages"
        [ -n "$status" ] || status=survived
        case $detail in
            "golden "*|"test "*) mkdir -p "$out/killers"
                [ -f "$killers" ] || : >"$killers"
                awk -v k="$detail" '{ if ($2 " " $3 == k) { $1++; f = 1 } print } END { if (!f) print 1, k }' \
                    "$killers" >"$killers.tmp"
                mv "$killers.tmp" "$killers" ;;
        esac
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
            [ $retry -eq 1 ] && [ "$(cut -f2 "$res")" = survived ] || continue
        fi
        run_mutant "$1" "$id"
    done
}

report() {
    eq_ids=$(sed -n '/^## .*Equivalent mutants/,/^## /p' docs/verification.md 2>/dev/null |
        sed -n 's/^- `\([^`]*\)`.*/\1/p')
    total=$(wc -l <"$out/plan.txt")
    cut -f1 "$out/plan.txt" | while read -r id; do
        res=$(result_file "$id")
        if [ ! -f "$res" ]; then printf '%s\tnotrun\n' "$id"; continue; fi
        st=$(cut -f2 "$res")
        if [ "$st" = survived ] && printf '%s\n' $eq_ids | grep -qxF "$id"; then
            printf '%s\tequivalent\targued in docs/verification.md\n' "$id"
        else cut -f1-3 "$res"; fi
    done >"$out/report.txt"
    echo "mutate: $total mutants planned (of $(wc -l <"$out/all.txt") in src/core), seed '$seed'"
    awk -F'\t' -v all="$out/all.txt" '
        BEGIN { while ((getline l < all) > 0) { split(l, f, "\t"); change[f[1]] = f[2] } }
        { n[$2]++; if ($2 == "survived") surv[++ns] = $1 "  " change[$1] }
        END {
            printf "killed %d, timeout %d, survived %d, equivalent %d, stillborn %d, not run %d\n",
                n["killed"], n["timeout"], n["survived"], n["equivalent"], n["stillborn"], n["notrun"]
            for (i = 1; i <= ns; i++) print "survivor: " surv[i]
            d = n["killed"] + n["timeout"] + n["survived"]
            if (d > 0) printf "killed: %.1f%%\n", 100 * (n["killed"] + n["timeout"]) / d
            else print "killed: n/a (no mutant run)"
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
    mode=run
    retry=0
    while [ $# -gt 0 ]; do
        case $1 in
            -j) jobs=$2; shift ;;
            -n) count=$2; shift ;;
            -s) seed=$2; shift ;;
            --report) mode=report ;;
            --list) mode=list ;;
            --retry-survivors) retry=1 ;;
            -h|--help) sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
            *) echo "mutate: unknown argument '$1' (see --help)" >&2; exit 2 ;;
        esac
        shift
    done
    case $out in /*) ;; *) out=$root/$out ;; esac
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

    if [ "$mode" = run ]; then
        k=1
        while [ $k -le "$jobs" ]; do setup_tree $k || { echo "mutate: worker $k tree does not build"; exit 2; }; k=$((k + 1)); done
        # the unmutated times are measured again when a source or a test changed since
        if [ ! -f "$out/baseline" ] || [ "$(awk '{ print NF }' "$out/baseline" | sort -u)" != 4 ] || [ -n "$(find src/core include verify golden -newer "$out/baseline" -type f ! -path 'verify/mutate/*' | head -1)" ]; then
            baseline || exit 2
        fi
        echo "mutate: baseline (wall/CPU s):" $(awk '{print $2 "=" $3 "/" $4}' "$out/baseline")
        k=1
        while [ $k -le "$jobs" ]; do worker $k & k=$((k + 1)); done
        wait
    fi
    report
}

main "$@"; exit $?
