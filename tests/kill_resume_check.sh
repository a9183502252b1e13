#!/usr/bin/env bash
# Kill and resume: a run stopped by SIGTERM at a random moment, resumed, killed by SIGKILL at a
# random moment, and resumed again must end with a run.h5 bit-identical to an uninterrupted
# run's (same thread count), with no frame lost or repeated.
# Usage: kill_resume_check.sh SANDPILE H5_IDENTICAL SCENE WORK_DIR
set -uo pipefail
sandpile=$1 identical=$2 scene=$3 work=$4
rm -rf "$work" && mkdir -p "$work/whole" "$work/interrupted"
fail() { echo "FAIL: $*"; exit 1; }
now() { date +%s.%N; }
fraction() { awk -v t="$1" -v lo="$2" -v hi="$3" -v r="$RANDOM" 'BEGIN { printf "%.2f", t * (lo + (hi - lo) * r / 32767) }'; }
run=("$sandpile" run --threads 1 --progress 0)

start=$(now)
"${run[@]}" "$scene" --out "$work/whole" > "$work/whole.log" 2>&1 || fail "uninterrupted run failed: $(cat "$work/whole.log")"
took=$(awk -v a="$start" -v b="$(now)" 'BEGIN { print b - a }')
echo "uninterrupted run: $took s"

# 1. SIGTERM: a checkpoint is written and the run exits cleanly with 128 + 15.
delay=$(fraction "$took" 0.15 0.45)
"${run[@]}" "$scene" --out "$work/interrupted" > "$work/term.log" 2>&1 &
pid=$!
sleep "$delay"
kill -TERM "$pid"
wait "$pid"
status=$?
echo "SIGTERM after $delay s: exit $status; $(tail -1 "$work/term.log")"
[ "$status" -eq 143 ] || fail "SIGTERM: expected exit 143, got $status: $(cat "$work/term.log")"
grep -q "checkpoint written" "$work/term.log" || fail "SIGTERM: no checkpoint reported"
[ -f "$work/interrupted/checkpoint.h5" ] || fail "SIGTERM: no checkpoint.h5"
[ ! -f "$work/interrupted/summary.json" ] || fail "SIGTERM: an interrupted run wrote summary.json"

# 2. Resumed, then SIGKILL at a random moment: nothing is written on the way out.
delay=$(fraction "$took" 0.10 0.30)
"${run[@]}" --resume "$work/interrupted" > "$work/kill.log" 2>&1 &
pid=$!
sleep "$delay"
kill -KILL "$pid"
wait "$pid"
status=$?
echo "SIGKILL after $delay s of the resumed run: exit $status"
[ "$status" -eq 137 ] || fail "SIGKILL: the resumed run ended before the kill (exit $status): $(cat "$work/kill.log")"

# 3. Resumed to the end.
"${run[@]}" --resume "$work/interrupted" > "$work/final.log" 2>&1 || fail "final resume failed: $(cat "$work/final.log")"
grep "resuming at" "$work/final.log"
[ ! -f "$work/interrupted/checkpoint.h5" ] || fail "a finished run left its checkpoint"

"$identical" "$work/whole/run.h5" "$work/interrupted/run.h5" || fail "the resumed run.h5 differs from the uninterrupted one"
steps() { sed -n 's/.*"steps": \([0-9]*\).*/\1/p' "$1"; }
[ "$(steps "$work/whole/summary.json")" = "$(steps "$work/interrupted/summary.json")" ] || fail "step counts differ"
echo "bit-identical after SIGTERM, SIGKILL and two resumes"
