#!/usr/bin/env bash
# `sandpile study accuracy --quick`: the probes' errors fall as dt falls (the command fails
# otherwise), every heap run of the five accuracy sweeps finishes, and a rerun runs nothing again.
# Usage: accuracy_quick_check.sh SANDPILE WORK_DIR
set -uo pipefail
sandpile=$1 work=$2
rm -rf "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$sandpile" study accuracy --quick --out "$work" > "$work.log" 2>&1 || fail "the quick study failed: $(grep -v '^sweep: ' "$work.log")"
grep -q "every probe error falls as dt falls" "$work.log" || fail "no convergence verdict: $(cat "$work.log")"
[ "$(grep -c '^time_step_fraction,' "$work/probes.csv")" -eq 4 ] || fail "probes.csv lacks the four fractions"
for sweep in accuracy_time_step accuracy_modulus accuracy_skin accuracy_tangential accuracy_rolling; do
  table="$work/$sweep/results.csv"
  [ -f "$table" ] || fail "no $table"
  rows=$(($(wc -l < "$table") - 1))
  ok=$(grep -c ',ok,' "$table")
  [ "$rows" -ge 2 ] && [ "$ok" -eq "$rows" ] || fail "$table: $ok of $rows runs finished"
done
"$sandpile" study accuracy --quick --out "$work" > "$work.rerun.log" 2>&1 || fail "the rerun failed"
# Each sweep's line reads "NAME: N points (K finished before), ...": on the rerun K must be N.
resumed=$(sed -n 's/^accuracy_[a-z_]*: \([0-9]*\) points (\([0-9]*\) finished before).*/\1 \2/p' "$work.rerun.log" |
          awk '$1 == $2 && $1 > 0' | wc -l)
[ "$resumed" -eq 5 ] || fail "the rerun ran finished points again: $(grep 'finished before' "$work.rerun.log")"
echo "quick accuracy study: errors fall with dt, every heap run finished, the rerun skipped them"
