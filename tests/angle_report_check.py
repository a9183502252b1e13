#!/usr/bin/env python3
"""What `sandpile angle` and `sandpile fit-thickness` report, recomputed here from what they were
given, independently of the C++ code: a synthetic heap is written as a LIGGGHTS dump; the heap's
count and height and the bins profile (highest sphere top per 1 d bin) are recomputed from its
centres; `sandpile profile` lists the surface points, and for every side of every criterion on both surfaces the
slope, intercept, R^2, the slope's standard error (closed-form least squares over the reported
window), the angle and its error (through d atan(g)/dg), the two sides' mean and its error
0.5 sqrt(e_l^2 + e_r^2) and the window sensitivity (largest minus smallest neighbour) must be what
the JSON says. For fit-thickness: chi^2 from the reported parameters, and errors that double when
every given error doubles (absolute, not scaled by chi^2/dof).
Usage: angle_report_check.py SANDPILE WORK_DIR"""
import csv
import io
import json
import math
import random
import subprocess
import sys
from pathlib import Path

sandpile, work = sys.argv[1], Path(sys.argv[2])
work.mkdir(parents=True, exist_ok=True)
failures, checks = [], 0
D = 0.01
PLATE = (-0.25, 0.25, 0.2)


def check(ok, message):
    global checks
    checks += 1
    if not ok:
        failures.append(message)


def near(name, got, want, tolerance):
    check(got is not None and abs(got - want) <= tolerance, f"{name}: got {got!r}, expected {want!r}")


def run(*args):
    r = subprocess.run([sandpile, *map(str, args)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"sandpile {' '.join(map(str, args))} failed: {r.stderr}")
    return r.stdout


def write_heap(path):
    """Columns every 0.5 d, filled up to a foot of 1.5 d then slopes of 27 (left) and 33 (right)
    degrees, with a rough face: the JSON is checked against its own points, whatever they are.
    Returns the centres."""
    rng = random.Random(4)
    atoms = []
    x = PLATE[0] + 0.5 * D
    while x < PLATE[1] - 0.25 * D:
        left = x < 0.5 * (PLATE[0] + PLATE[1])
        s = x - PLATE[0] if left else PLATE[1] - x
        g = math.tan(math.radians(27.0 if left else 33.0))
        surface = 1.5 * D + g * max(0.0, s - 5 * D)
        for y in (0.005, 0.015, 0.025, 0.035):
            top = surface - 0.4 * D * rng.random()
            while top > 0.5 * D:
                atoms.append((x + rng.uniform(-0.1, 0.1) * D, y, PLATE[2] + top - 0.5 * D))
                top -= D
        x += 0.5 * D
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(len(atoms)), "ITEM: BOX BOUNDS ff ff ff",
             "-0.3 0.3", "0 0.04", "0 0.5", "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius"]
    lines += [f"{i + 1} 1 {a[0]:.17g} {a[1]:.17g} {a[2]:.17g} 0 0 0 0 0 0 0.005" for i, a in enumerate(atoms)]
    path.write_text("\n".join(lines) + "\n")
    return atoms


def least_squares(points):
    n = len(points)
    ms = sum(p[0] for p in points) / n
    mh = sum(p[1] for p in points) / n
    sss = sum((p[0] - ms) ** 2 for p in points)
    ssh = sum((p[0] - ms) * (p[1] - mh) for p in points)
    shh = sum((p[1] - mh) ** 2 for p in points)
    slope = ssh / sss
    intercept = mh - slope * ms
    rss = sum((p[1] - intercept - slope * p[0]) ** 2 for p in points)
    error = math.sqrt(rss / (n - 2) / sss)
    return slope, intercept, error, 1 - rss / shh


def check_side(name, side, points):
    if not side["ok"]:
        return None
    # The window is a contiguous stretch of the side's points ordered by distance, except the
    # height fraction, which keeps points by height within it.
    inside = [p for p in points if side["fitted_from_m"] - 1e-12 <= p[0] <= side["fitted_to_m"] + 1e-12]
    if "height_fraction" in name:
        top = max(p[1] for p in points)
        lower, upper = (0.2, 0.8)
        inside = [p for p in inside if lower * top <= p[1] <= upper * top]
    check(len(inside) == side["points"], f"{name}: {side['points']} points reported, {len(inside)} in its range")
    if len(inside) != side["points"]:
        return None
    slope, intercept, error, r2 = least_squares(inside)
    angle = math.degrees(math.atan(slope))
    angle_error = math.degrees(error / (1 + slope * slope))
    near(f"{name} slope", side["slope"], slope, 1e-9)
    near(f"{name} intercept", side["intercept_m"], intercept, 1e-11)
    near(f"{name} slope error", side["slope_error"], error, 1e-9 * max(error, 1e-3))
    near(f"{name} R^2", side["r_squared"], r2, 1e-9)
    near(f"{name} angle", side["angle_degrees"], angle, 1e-7)
    near(f"{name} angle error", side["angle_error_degrees"], angle_error, 1e-7 * max(angle_error, 1e-3))
    return angle, angle_error


def check_result(name, result, profile):
    sides = {s: check_side(f"{name} {s}", result[s], profile[s]) for s in ("left", "right")}
    if sides["left"] and sides["right"]:
        (al, el), (ar, er) = sides["left"], sides["right"]
        near(f"{name} mean", result["angle_degrees"], 0.5 * (al + ar), 1e-7)
        near(f"{name} mean error", result["angle_error_degrees"], 0.5 * math.hypot(el, er), 1e-7)
    else:
        failures.append(f"{name}: both sides should fit on this heap: {result.get('problem')}")
    if "sensitivity" in result:
        angles = [v["angle_degrees"] for v in result["sensitivity"] if v["angle_degrees"] is not None]
        near(f"{name} sensitivity range", result["sensitivity_range_degrees"], max(angles) - min(angles), 1e-9)
        for side, key in (("left", "sensitivity_range_left_degrees"), ("right", "sensitivity_range_right_degrees")):
            a = [v[f"{side}_degrees"] for v in result["sensitivity"] if f"{side}_degrees" in v]
            near(f"{name} {key}", result[key], max(a) - min(a), 1e-9)


dump = work / "heap.liggghts"
atoms = write_heap(dump)
plate = ["--plate", *PLATE]
report = json.loads(run("angle", dump, *plate))
# The heap and the bins profile from the atoms: centres above the plate within its extent; per
# bin of 1 d from each edge, the highest sphere top above the plate.
on_plate = [a for a in atoms if a[2] > PLATE[2] and PLATE[0] <= a[0] <= PLATE[1]]
check(report["heap_particles"] == len(on_plate), f"heap_particles {report['heap_particles']}, {len(on_plate)} on the plate")
near("heap height", report["heap_height_m"], max(a[2] + 0.5 * D for a in on_plate) - PLATE[2], 1e-12)
near("diameter", report["diameter_m"], D, 1e-15)
near("bin width", report["bin_width_m"], D, 1e-15)
expected_bins = {"left": {}, "right": {}}
for x, _, z in on_plate:
    side = "left" if x < 0.5 * (PLATE[0] + PLATE[1]) else "right"
    s = x - PLATE[0] if side == "left" else PLATE[1] - x
    b = int(s / D)
    if b < int((PLATE[1] - PLATE[0]) / 2 / D + 1e-9):
        expected_bins[side][b] = max(expected_bins[side].get(b, -1.0), z + 0.5 * D - PLATE[2])
for surface, method in (("bins", "bins"), ("alpha_shape", "alpha")):
    profile = {"left": [], "right": []}
    for row in csv.DictReader(io.StringIO(run("profile", dump, *plate, "--method", method))):
        profile[row["side"]].append((float(row["distance_from_edge_m"]), float(row["height_m"])))
    for side in profile.values():
        side.sort()
    if surface == "bins":
        for side in ("left", "right"):
            want = [((b + 0.5) * D, h) for b, h in sorted(expected_bins[side].items())]
            check(len(want) == len(profile[side]), f"bins {side}: {len(profile[side])} points, {len(want)} bins filled")
            for (s, h), (ws, wh) in zip(profile[side], want):
                near(f"bins {side} bin at {ws:.3f}", s, ws, 1e-12)
                near(f"bins {side} height at {ws:.3f}", h, wh, 1e-12)
    else:
        check(report["alpha_shape_result"]["exposed_spheres"] == len(profile["left"]) + len(profile["right"]),
              "exposed_spheres is not the alpha profile's point count")
    for criterion, result in report["methods"][surface].items():
        check_result(f"{surface} {criterion}", result, profile)
check(report["result"] == report["methods"]["bins"][report["result"]["method"]], "result is not the default criterion's")
near("top-level sensitivity", report["sensitivity_range_degrees"], report["result"]["sensitivity_range_degrees"], 0)

# fit-thickness: chi^2 recomputed from the reported parameters; errors absolute.
rng = random.Random(8)
rows = [(w, 25 * (1 + 0.6 * math.exp(-0.25 * w)) + rng.gauss(0, 0.3), 0.3) for w in range(2, 26, 2)]
for name, scale in (("thickness.csv", 1.0), ("thickness_doubled.csv", 2.0)):
    (work / name).write_text("w,theta,error\n" + "".join(f"{w},{t!r},{e * scale}\n" for w, t, e in rows))
fit = json.loads(run("fit-thickness", work / "thickness.csv"))
wide = json.loads(run("fit-thickness", work / "thickness_doubled.csv"))
chi = sum(((fit["theta_0"] * (1 + fit["alpha"] * math.exp(-fit["k"] * w)) - t) / e) ** 2 for w, t, e in rows)
near("fit-thickness chi^2", fit["chi_squared"], chi, 1e-6 * chi)
check(fit["degrees_of_freedom"] == len(rows) - 3, f"degrees of freedom {fit['degrees_of_freedom']}")
for (w, t, _), row in zip(rows, fit["linearised"]):
    near(f"fit-thickness w {w}", row["w"], w, 0)
    near(f"fit-thickness relative excess at w {w}", row["relative_excess"], (t - fit["theta_0"]) / fit["theta_0"], 1e-12)
for p in ("theta_0", "alpha", "k"):
    near(f"fit-thickness {p} with doubled errors", wide[p], fit[p], 1e-6 * abs(fit[p]))
    near(f"fit-thickness {p}_error doubles", wide[f"{p}_error"], 2 * fit[f"{p}_error"], 1e-5 * fit[f"{p}_error"])

for f in failures:
    print("FAIL", f)
print(f"{checks - len(failures)} of {checks} checks passed")
sys.exit(1 if failures else 0)
