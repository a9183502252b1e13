#!/usr/bin/env bash
# Kill and resume: a run stopped by SIGINT at a random moment, resumed and stopped by SIGTERM,
# resumed and killed by SIGKILL, and resumed to the end must leave a run.h5 bit-identical to an
# uninterrupted run's (same thread count), with no frame lost or repeated.
# Usage: kill_resume_check.sh SANDPILE H5_IDENTICAL SCENE WORK_DIR
set -uo pipefail
sandpile=$1 identical=$2 scene=$3 work=$4
rm -rf "$work" && mkdir -p "$work/whole"
fail() { echo "FAIL: $*"; exit 1; }
now() { date +%s.%N; }
fraction() { awk -v t="$1" -v lo="$2" -v hi="$3" -v r="$RANDOM" 'BEGIN { printf "%.2f", t * (lo + (hi - lo) * r / 32767) }'; }
run=("$sandpile" run --threads 1 --progress 0)

start=$(now)
"${run[@]}" "$scene" --out "$work/whole" > "$work/whole.log" 2>&1 || fail "uninterrupted run failed: $(cat "$work/whole.log")"
took=$(awk -v a="$start" -v b="$(now)" 'BEGIN { print b - a }')
echo "uninterrupted run: $took s"

# 1. SIGINT (Ctrl-C), then 2. SIGTERM on the resumed run: each writes a checkpoint and exits
# cleanly with 128 + the signal number, leaving no summary.json.
interrupt() {  # interrupt SIGNAL EXPECTED_STATUS LOG DELAY_FRACTIONS... ; then the run command
  local signal=$1 expected=$2 log=$3 lo=$4 hi=$5
  shift 5
  local delay
  delay=$(fraction "$took" "$(scaled "$lo")" "$(scaled "$hi")")
  "$@" > "$log" 2>&1 &
  local pid=$!
  sleep "$delay"
  kill "-$signal" "$pid"
  wait "$pid"
  local status=$?
  echo "SIG$signal after $delay s: exit $status; $(tail -1 "$log")"
  if [ "$status" -eq 0 ]; then
    # It ran to its end. Its time loop outlasting the delay means the signal came while it was
    # still starting and ignored it (bash starts a background job with SIGINT ignored, until the
    # run sets its handler): too early. Else it finished before the signal: too late.
    local loop_seconds
    loop_seconds=$(sed -n 's/.* in \([0-9.e+-]*\) s wall.*/\1/p' "$log")
    awk -v w="${loop_seconds:-0}" -v d="$delay" 'BEGIN { exit !(w > d) }' && return 3
    return 2
  fi
  # Killed before its header, so before its signal handlers were set (a loaded machine starts a
  # run slowly): too early, tried again at the same delays.
  [ "$status" -eq "$expected" ] && ! grep -q "^scene: " "$log" && return 3
  [ "$status" -eq "$expected" ] || fail "SIG$signal: expected exit $expected, got $status: $(cat "$log")"
}
# One try of stages 1-4 below; returns 2 when a run ended before its signal came (the machine ran
# it faster than the uninterrupted run measured: a shared machine's speed swings), which is
# tried again with the delays halved, and 3 when the signal came before the run had begun, tried
# again as it was; any real failure exits at once.
attempt() {
rm -rf "$work/interrupted" && mkdir -p "$work/interrupted"
for stage in "INT 130 0.10 0.30" "TERM 143 0.10 0.25"; do
  read -r signal expected lo hi <<< "$stage"
  if [ "$signal" = INT ]; then
    interrupt "$signal" "$expected" "$work/$signal.log" "$lo" "$hi" "${run[@]}" "$scene" --out "$work/interrupted" || return
  else
    interrupt "$signal" "$expected" "$work/$signal.log" "$lo" "$hi" "${run[@]}" --resume "$work/interrupted" || return
  fi
  grep -q "checkpoint written" "$work/$signal.log" || fail "SIG$signal: no checkpoint reported"
  [ -f "$work/interrupted/checkpoint.h5" ] || fail "SIG$signal: no checkpoint.h5"
  [ ! -f "$work/interrupted/summary.json" ] || fail "SIG$signal: an interrupted run wrote summary.json"
done

# 3. Resumed, then SIGKILL at a random moment: nothing is written on the way out.
delay=$(fraction "$took" "$(scaled 0.10)" "$(scaled 0.25)")
"${run[@]}" --resume "$work/interrupted" > "$work/kill.log" 2>&1 &
pid=$!
sleep "$delay"
kill -KILL "$pid"
wait "$pid"
status=$?
echo "SIGKILL after $delay s of the resumed run: exit $status"
[ "$status" -eq 0 ] && return 2  # it finished before the kill: a timing miss
[ "$status" -eq 137 ] || fail "SIGKILL: the resumed run failed before the kill (exit $status): $(cat "$work/kill.log")"

# 4. Resumed to the end.
"${run[@]}" --resume "$work/interrupted" > "$work/final.log" 2>&1 || fail "final resume failed: $(cat "$work/final.log")"
grep "resuming at" "$work/final.log"
[ ! -f "$work/interrupted/checkpoint.h5" ] || fail "a finished run left its checkpoint"

"$identical" "$work/whole/run.h5" "$work/interrupted/run.h5" || fail "the resumed run.h5 differs from the uninterrupted one"
steps() { sed -n 's/.*"steps": \([0-9]*\).*/\1/p' "$1"; }
[ "$(steps "$work/whole/summary.json")" = "$(steps "$work/interrupted/summary.json")" ] || fail "step counts differ"
echo "bit-identical after SIGINT, SIGTERM, SIGKILL and three resumes"
}

scale=1
scaled() { awk -v x="$1" -v s="$scale" 'BEGIN { printf "%.4f", x * s }'; }
for try in 1 2 3 4 5 6; do
  attempt && exit 0
  case $? in
    2) echo "try $try: a run ended before its signal; again with the delays halved"
       scale=$(awk -v s="$scale" 'BEGIN { print s / 2 }') ;;
    3) echo "try $try: a signal came before its run had begun; again" ;;
    *) exit 1 ;;
  esac
done
fail "no try's runs met their signals in time ($try tries; the delays were last $scale of the first)"
