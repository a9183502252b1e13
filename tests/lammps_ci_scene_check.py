#!/usr/bin/python3
"""The exported LAMMPS deck of the CI scene, run by LAMMPS on two MPI ranks, against sandpile.

  lammps_ci_scene_check.py SANDPILE SCENE BAND SANDPILE_RUN OUT

1. The deck balances its ranks (comm_style tiled, fix balance ... rcb), and it does: at the end,
   the heap at rest on the plate after the discharge, neither rank holds more than 1.25 times the
   mean. fix balance re-cuts once the busiest rank holds 1.1 times the mean (checked every 1000
   steps); the rest leaves room for spheres that cross a cut between two checks. LAMMPS's default,
   equal slabs of the box (here 1 by 1 by 2), leaves the whole heap to the lower rank: 2 times the
   mean.
2. LAMMPS's heap is one of sandpile's heaps: its count on the plate and its angle (the method the
   band names) lie in the band of sandpile's seeds of this scene (data/reference_ci/band.csv, the
   same band the sandpile run is held to). The deck's model differs from ours (docs/MODEL.md); on
   the base scene that difference is measured as fewer spheres on the plate and a lower angle,
   both within a seed's spread (docs/RESULTS.md). A deck that lost a term of the model (rolling
   friction, the walls, the gates' cue) leaves the band.
3. Prints LAMMPS's heap beside sandpile's own run of the same scene and seed (SANDPILE_RUN).
Exit 77 (skipped) when lmp or mpirun is missing.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

BALANCE_LIMIT = 1.25


def main():
    sandpile, scene, band_file, sandpile_run, out = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4]), Path(sys.argv[5])
    if not shutil.which("lmp") or not shutil.which("mpirun"):
        print("LAMMPS not installed (apt-get install --no-install-recommends lammps): skipped")
        return 77
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    subprocess.run([sandpile, "export", scene, "--lammps-input", "--out", out], check=True)
    deck = (out / "in.sandpile").read_text()
    for line in ("comm_style tiled", "balance 1.1 rcb", "fix balance all balance"):
        if line not in deck:
            sys.exit(f"the deck has no '{line}' line:\n{deck}")

    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    done = subprocess.run(["mpirun", "--oversubscribe", "-np", "2", "lmp", "-in", "in.sandpile", "-log", "lammps.log"],
                          cwd=out, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"LAMMPS failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    log = done.stdout
    runs = re.findall(r"Loop time of [0-9.eE+-]+ on (\d+) procs for \d+ steps", log)
    if not runs or any(p != "2" for p in runs):
        sys.exit(f"expected every run of the deck on 2 procs, got {runs}")

    # "Nlocal: ave max min" after each run; the last ends at the end time, the heap at rest.
    nlocal = re.findall(r"Nlocal:\s+([0-9.eE+-]+) ave\s+([0-9.eE+-]+) max\s+([0-9.eE+-]+) min", log)
    if not nlocal:
        sys.exit("LAMMPS printed no Nlocal line")
    ave, most, least = (float(v) for v in nlocal[-1])
    print(f"spheres per rank at the end: mean {ave:g}, max {most:g}, min {least:g} "
          f"(max/mean {most / ave:.3f}, allowed {BALANCE_LIMIT})")
    if most > BALANCE_LIMIT * ave:
        sys.exit(f"the ranks are not balanced: the busiest holds {most:g} spheres, {most / ave:.2f} x the mean {ave:g}")

    band = {row["quantity"]: row for row in csv.DictReader(band_file.open())}
    method = band["angle_degrees"]["angle_method"]
    dumps = sorted(out.glob("particles.*.lammps"), key=lambda p: int(p.name.split(".")[1]))

    def heap(args):
        report = subprocess.run([sandpile, "angle", "--method", method] + args, check=True, capture_output=True, text=True)
        result = json.loads(report.stdout)
        angle = result["result"]["angle_degrees"]
        if angle is None:  # "no heap": the band holds every seed's fit, weak heaps too (tests/reference_scene_check.cmake)
            angle = result["result"].get("fitted_angle_degrees")
        return result["heap_particles"], angle

    theirs = heap([str(dumps[-1]), "--scene", str(scene)])
    ours = heap([str(sandpile_run / "run.h5")])
    print(f"on the plate: LAMMPS {theirs[0]}, sandpile {ours[0]}; angle ({method}): LAMMPS {theirs[1]}, sandpile {ours[1]}")
    failures = []
    for quantity, value in (("on_plate", theirs[0]), ("angle_degrees", theirs[1])):
        low, high = float(band[quantity]["low"]), float(band[quantity]["high"])
        if value is None or not low <= value <= high:
            failures.append(f"LAMMPS's {quantity} {value} is outside sandpile's band [{low:g}, {high:g}] ({band_file})")
    if failures:
        sys.exit("\n".join(failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
