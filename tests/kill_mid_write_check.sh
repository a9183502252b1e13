#!/usr/bin/env bash
# A run killed in the middle of writing run.h5, at chosen write calls, then resumed to its end:
# every resume must finish and give a run.h5 bit-identical to an uninterrupted run.
#   kill_mid_write_check.sh SANDPILE H5_IDENTICAL SCENE WORK FIRST LAST STRIDE
# strace's fault injection delivers SIGKILL at the Nth pwrite64 of the run, for N = FIRST,
# FIRST + STRIDE, ... LAST: a kill inside a flush, where the superblock's end of allocation can
# be left short of the metadata already written (a resume then failed with "addr overflow"
# before sandpile moved that end as h5clear --increment does). Skipped (exit 77) without strace.
set -u
sandpile=$1 identical=$2 scene=$3 work=$4 first=$5 last=$6 stride=$7
command -v strace > /dev/null || { echo "strace is not installed: skipped"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
"$sandpile" run "$scene" --out "$work/reference" --progress 0 > "$work/reference.log" 2>&1 ||
  fail "the uninterrupted run failed: $(cat "$work/reference.log")"
checked=0
for ((n = first; n <= last; n += stride)); do
  rm -rf "$work/killed"
  strace -f -o /dev/null -e trace=pwrite64 -e inject=pwrite64:signal=SIGKILL:when="$n" \
    "$sandpile" run "$scene" --out "$work/killed" --progress 0 > "$work/killed.log" 2>&1
  [ ! -f "$work/killed/summary.json" ] || fail "write $n: the run ended before the kill (LAST is beyond the run)"
  # Killed before the checkpoint of step 0 was complete: nothing to resume, nothing to check.
  [ -f "$work/killed/checkpoint.h5" ] || continue
  "$sandpile" run --resume "$work/killed" --progress 0 > "$work/resume.log" 2>&1 ||
    fail "killed at write $n, the resume failed: $(grep -m1 error "$work/resume.log")"
  "$identical" "$work/reference/run.h5" "$work/killed/run.h5" > "$work/diff.log" 2>&1 ||
    fail "killed at write $n and resumed: run.h5 differs from the uninterrupted run: $(head -3 "$work/diff.log")"
  checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || fail "no kill left a checkpoint to resume from"
echo "$checked kills in the middle of writing, each resumed to a bit-identical run.h5"
