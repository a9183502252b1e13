#!/usr/bin/env python3
"""What a Python call costs against the command line, for the angle of one heap: the median wall
time of `sandpile angle RUN.h5` (a process: start, read, measure, print JSON) against
sandpile.read + sandpile.angle in one interpreter, and sandpile.angle alone on a frame already read.
Both give the same dict (python/tests check it). Run on an idle machine:

  PYTHONPATH=build/python /usr/bin/python3 bench/python_angle_overhead.py RUN.h5 [--repeats 15]
"""
import argparse
import json
import statistics
import subprocess
import time
from pathlib import Path

import sandpile

ROOT = Path(__file__).resolve().parent.parent


def median_seconds(work, repeats):
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        work()
        times.append(time.perf_counter() - began)
    return statistics.median(times)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run")
    p.add_argument("--repeats", type=int, default=15)
    p.add_argument("--sandpile", default=str(ROOT / "build" / "sandpile"))
    a = p.parse_args()
    cli = lambda: json.loads(subprocess.run([a.sandpile, "angle", a.run], check=True, capture_output=True, text=True).stdout)
    assert cli() == sandpile.angle(sandpile.read(a.run))
    frame = sandpile.read(a.run)
    rows = {"command line (process, read, angle, JSON)": median_seconds(cli, a.repeats),
            "sandpile.read + sandpile.angle": median_seconds(lambda: sandpile.angle(sandpile.read(a.run)), a.repeats),
            "sandpile.angle on a frame already read": median_seconds(lambda: sandpile.angle(frame), a.repeats),
            "sandpile.read alone": median_seconds(lambda: sandpile.read(a.run), a.repeats)}
    print(f"{a.run}: {len(frame)} spheres, medians of {a.repeats}")
    for name, seconds in rows.items():
        print(f"  {name}: {1000 * seconds:.1f} ms")


if __name__ == "__main__":
    main()
