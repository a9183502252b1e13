#!/usr/bin/env bash
# The sweep pipeline as CI runs it: a --quick sweep (threaded), the same sweep under
# `mpirun -np 2 --oversubscribe` (the same table but for wall times), a resume test (killed
# mid-sweep, rerun: finished points skipped, the table the same), study figures and STUDY.md.
# Usage: sweep_pipeline_check.sh SANDPILE SOURCE_DIR WORK_DIR HAVE_MPI(0|1)
set -euo pipefail
sandpile=$1 source=$2 work=$3 have_mpi=$4
sweep=$source/data/sweeps/fig4_rolling_friction.toml
rm -rf "$work" && mkdir -p "$work"

# The table without the columns that depend on the machine (wall time, threads): column names
# are read from the header so the check follows the table.
comparable() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    print(",".join(f"{k}={v}" for k, v in r.items() if k not in ("wall_seconds", "threads", "particle_steps_per_second")))
PY
}

echo "== threaded"
"$sandpile" sweep "$sweep" --quick --out "$work/threaded" --jobs 2
test -s "$work/threaded/results.csv"
grep -q ",ok," "$work/threaded/results.csv"

echo "== typo in a sweep file fails before anything runs"
sed 's/rolling_friction"$/rolling_fricton"/' "$sweep" > "$work/typo.toml"
sed -i 's|"../scenes/|"'"$source"'/data/scenes/|' "$work/typo.toml"
if "$sandpile" sweep "$work/typo.toml" --quick --out "$work/typo" 2> "$work/typo.err"; then
  echo "a sweep naming an unknown key ran"; exit 1
fi
grep -q "did you mean" "$work/typo.err"
test ! -e "$work/typo/points/0000"

echo "== mpirun -np 2"
if [ "$have_mpi" = 1 ]; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    mpirun -np 2 --oversubscribe "$sandpile" sweep "$sweep" --quick --out "$work/mpi" --mpi
  diff <(comparable "$work/threaded/results.csv") <(comparable "$work/mpi/results.csv")
else
  # Without MPI, asking for it must say so clearly.
  if "$sandpile" sweep "$sweep" --quick --out "$work/mpi" --mpi 2> "$work/mpi.err"; then exit 1; fi
  grep -q "built without MPI" "$work/mpi.err"
fi

echo "== resume"
"$sandpile" sweep "$sweep" --quick --out "$work/resume" --jobs 1 > "$work/resume.log" 2>&1 &
pid=$!
# Kill once the first point is finished and the second is under way.
for _ in $(seq 1 600); do
  [ -e "$work/resume/points/0000/result.json" ] && [ -e "$work/resume/points/0001/log.txt" ] && break
  sleep 0.2
done
kill -TERM "$pid"
wait "$pid" 2>/dev/null || true
test -e "$work/resume/points/0000/result.json"
first=$(stat -c %Y "$work/resume/points/0000/result.json")
"$sandpile" sweep "$sweep" --quick --out "$work/resume" --jobs 2 | tee "$work/resume2.log"
grep -q "(1 finished before)" "$work/resume2.log"
test "$(stat -c %Y "$work/resume/points/0000/result.json")" = "$first"
diff <(comparable "$work/threaded/results.csv") <(comparable "$work/resume/results.csv")
echo "== study figures from the table"
mkdir -p "$work/study"
cp "$work/threaded/results.csv" "$work/study/fig4_rolling_friction.csv"
cp "$work/threaded/results.json" "$work/study/fig4_rolling_friction.json"
/usr/bin/python3 "$source/viz/figures/make_figures.py" --study "$work/study" "$work/figures"
test -s "$work/figures/study_fig4_rolling_friction.png"
echo "sweep pipeline: all checks passed"
