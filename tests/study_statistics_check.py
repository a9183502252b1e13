#!/usr/bin/env python3
"""The study tables' seed statistics (viz/figures/study_fits.py, used by scripts/make-study-doc)
against numbers worked out here by hand: the mean, the seed-to-seed standard deviation with n - 1,
the standard error of the mean, the error of a trend between two points, and the thickness rows
handed to `sandpile fit-thickness`. Usage: study_statistics_check.py SOURCE_DIR"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(sys.argv[1]) / "viz" / "figures"))
from study_fits import difference_error, heap_angle, seed_statistics, thickness_points  # noqa: E402

failures = []
checks = 0


def check(ok, message):
    global checks
    checks += 1
    if not ok:
        failures.append(message)


def near(name, got, want, tolerance=1e-12):
    check(abs(got - want) <= tolerance * max(1.0, abs(want)), f"{name}: got {got!r}, expected {want!r}")


# 20, 22, 27: mean 23, deviations -3, -1, 4, squares 26, variance 26 / 2 = 13.
s = seed_statistics([20, 22, 27])
near("mean", s["mean"], 23.0)
near("spread", s["spread"], math.sqrt(13.0))
near("standard error", s["standard_error"], math.sqrt(13.0 / 3.0))
check(s["seeds"] == 3, f"seeds: {s['seeds']}")
one = seed_statistics([25.5])
near("single seed mean", one["mean"], 25.5)
check(math.isnan(one["spread"]) and math.isnan(one["standard_error"]), "a single seed must have no spread (nan), not 0")

# 30, 34: mean 32, variance (4 + 4) / 1 = 8. The trend's error sqrt(13/3 + 8/2).
near("trend error", difference_error([20, 22, 27], [30, 34]), math.sqrt(13.0 / 3.0 + 4.0))
near("trend error is symmetric", difference_error([30, 34], [20, 22, 27]), math.sqrt(13.0 / 3.0 + 4.0))

# Thickness rows: w = 4 has 3 seeds, w = 8 two (one failed, one without an angle), w = 12 one seed (dropped).
table = [
    {"w_d": "4", "status": "ok", "angle_mean_degrees": "20"},
    {"w_d": "4", "status": "ok", "angle_mean_degrees": "22"},
    {"w_d": "4", "status": "ok", "angle_mean_degrees": "27"},
    {"w_d": "8", "status": "ok", "angle_mean_degrees": "30"},
    {"w_d": "8", "status": "ok", "angle_mean_degrees": "34"},
    {"w_d": "8", "status": "failed", "angle_mean_degrees": "90"},
    {"w_d": "8", "status": "ok", "angle_mean_degrees": ""},
    {"w_d": "12", "status": "ok", "angle_mean_degrees": "18"},
]
points = thickness_points(table)
check([p[0] for p in points] == [4.0, 8.0], f"thickness rows: {points}")
if len(points) == 2:
    near("w=4 mean", points[0][1], 23.0)
    near("w=4 standard error", points[0][2], math.sqrt(13.0 / 3.0))
    near("w=8 mean", points[1][1], 32.0)
    near("w=8 standard error", points[1][2], math.sqrt(8.0 / 2.0))

# No heap: a row that says so, or (tables from before the verdict) an angle within two of its
# standard errors of level: 5 +- 3 (5 - 6 < 0) and -4 +- 1 are none, 10 +- 3 (10 - 6 > 0) is 10.
check(heap_angle({"status": "ok", "angle_mean_degrees": "10", "angle_mean_error_degrees": "3"}) == 10.0, "10 +- 3")
check(heap_angle({"status": "ok", "angle_mean_degrees": "5", "angle_mean_error_degrees": "3"}) is None, "5 +- 3")
check(heap_angle({"status": "ok", "angle_mean_degrees": "6", "angle_mean_error_degrees": "3"}) is None, "6 +- 3")
check(heap_angle({"status": "ok", "angle_mean_degrees": "-4", "angle_mean_error_degrees": "1"}) is None, "-4 +- 1")
check(heap_angle({"status": "ok", "heap_formed": "false", "angle_mean_degrees": "", "angle_mean_error_degrees": ""}) is None,
      "heap_formed false")
check(heap_angle({"status": "failed", "angle_mean_degrees": "30", "angle_mean_error_degrees": "1"}) is None, "failed")
check(heap_angle({"status": "ok", "heap_formed": "true", "angle_mean_degrees": "30", "angle_mean_error_degrees": "1"}) == 30.0,
      "heap_formed true")
# And the thickness rows leave no-heap runs out: w = 8 with a level third seed keeps its two.
with_level = thickness_points(table + [{"w_d": "8", "status": "ok", "angle_mean_degrees": "1",
                                       "angle_mean_error_degrees": "2"}])
near("w=8 mean without its level seed", with_level[1][1], 32.0)

for f in failures:
    print("FAIL", f)
print(f"{checks - len(failures)} of {checks} checks passed")
sys.exit(1 if failures else 0)
