#!/usr/bin/env bash
# repro_checkpoint.sh - checkpoints are portable bytes: a run stopped part way on one build (a
# big-endian one under qemu-user, say) resumes on another (x86-64) to the same final hash, and
# to the same final checkpoint file byte for byte, as a run never stopped; and the reverse.
# verify/repro.sh runs it between a big-endian build and a native one (docs/porting.md).
#
# Usage: verify/repro_checkpoint.sh DIR SCENE NAME_A "CMD_A" NAME_B "CMD_B"
#   CMD is the command that runs the CLI, e.g. "qemu-s390x build/repro/s390x-O2/clayfilm".
#   The straight run, the reference, is done with CMD_B (the native build: cheap).
# Environment: REPRO_CKPT_EVERY (default 5) the checkpoint interval in timesteps.
#
# A checkpoint part way is caught by watching the file (it is replaced by an atomic rename, so
# a copy is always a whole checkpoint): A's run is killed (SIGKILL) right after its first
# checkpoint is copied, so its resume redoes most of the run on B; B's run, the cheap one, is let
# run and the middle one of its checkpoints before the end is resumed on A, which so redoes only
# the cheaper second half. A copy equal to the straight run's final checkpoint is not part way
# and does not count; none left fails the test.
set -u
[ $# -eq 6 ] || { sed -n '7,10p' "$0" >&2; exit 2; }
dir=$1 scene=$2 na=$3 ca=$4 nb=$5 cb=$6
every=${REPRO_CKPT_EVERY:-5}
rm -rf "$dir"
mkdir -p "$dir"
fail=0
bad() { echo "checkpoint: FAIL: $*"; fail=1; }
hash_in() { sed -n 's/^hash:[[:space:]]*//p' "$1" | head -n 1; }

# The timestep a checkpoint resumes at, from the message --resume gives for a snapshot before
# it (informational only: "?" if the message changes).
step_of() { # cmd checkpoint
    local t
    # shellcheck disable=SC2086
    t=$($1 run --resume "$2" --snapshots 0 --out "$dir/probe" 2>&1 >/dev/null |
        sed -n 's/.*before timestep \([0-9][0-9]*\), where.*/\1/p')
    echo "${t:-?}"
}

# Run CMD on the scene with checkpoints into DIR/WHO/run.ck and copy each new one to
# DIR/WHO/copy.K. mode first: kill the run after the first copy; mode all: let it finish.
watch_run() { # who cmd mode
    local w=$dir/$1 k=0 pid
    mkdir -p "$w"
    # shellcheck disable=SC2086
    $2 run "$scene" --checkpoint "$w/run.ck" --checkpoint-every "$every" >"$w/run.log" 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null; do
        if [ -f "$w/run.ck" ] && { [ $k -eq 0 ] || ! cmp -s "$w/run.ck" "$w/copy.$k"; }; then
            k=$((k + 1))
            cp "$w/run.ck" "$w/copy.$k"
            if [ "$3" = first ]; then kill -KILL "$pid" 2>/dev/null; break; fi
        fi
        sleep 0.02
    done
    wait "$pid" 2>/dev/null
    # Copies before the final checkpoint; of those, the first (mode first) or the middle one.
    while [ $k -gt 0 ] && cmp -s "$w/copy.$k" "$dir/straight.ck"; do k=$((k - 1)); done
    if [ $k -eq 0 ]; then echo ""; else echo "$w/copy.$(( (k + 1) / 2 ))"; fi
}

# The reference: B straight through, with the same interval (the interval is in the file).
# shellcheck disable=SC2086
$cb run "$scene" --checkpoint "$dir/straight.ck" --checkpoint-every "$every" >"$dir/straight.log" 2>&1 ||
    { bad "$nb straight run of $scene failed: $(tail -n 1 "$dir/straight.log")"; exit 1; }
h0=$(hash_in "$dir/straight.log")
echo "checkpoint: $nb straight run of $scene: hash $h0"

# pass FROM_NAME FROM_CMD MODE TO_NAME TO_CMD
pass() {
    local f=$1 fc=$2 mode=$3 t=$4 tc=$5 ck h w
    w=$f-to-$t
    ck=$(watch_run "$w" "$fc" "$mode")
    if [ -z "$ck" ]; then
        bad "$f wrote no checkpoint part way (log $dir/$w/run.log: $(tail -n 1 "$dir/$w/run.log"))"
        return
    fi
    cp "$ck" "$dir/$w/resume.ck"
    echo "checkpoint: $f stopped at timestep $(step_of "$cb" "$ck") ($ck)"
    # shellcheck disable=SC2086
    if ! $tc run --resume "$dir/$w/resume.ck" >"$dir/$w/resume.log" 2>&1; then
        bad "$t could not resume $f's checkpoint: $(tail -n 1 "$dir/$w/resume.log")"
        return
    fi
    h=$(hash_in "$dir/$w/resume.log")
    if [ "$h" = "$h0" ]; then echo "checkpoint: $t resumed it to hash $h, as the straight run"
    else bad "$t resumed $f's checkpoint to hash ${h:-none}, the straight run gave $h0"; fi
    # The resumed run saved its end into the file it resumed from: the same bytes as B's end.
    if cmp -s "$dir/$w/resume.ck" "$dir/straight.ck"; then
        echo "checkpoint: $t's final checkpoint is byte for byte the straight run's"
    else bad "$t's final checkpoint differs from $nb's straight run ($dir/$w/resume.ck)"; fi
}
pass "$na" "$ca" first "$nb" "$cb"
pass "$nb" "$cb" all "$na" "$ca"
if [ $fail -eq 0 ]; then echo "checkpoint: OK: $na and $nb resume each other's checkpoints"; fi
exit $fail
