#!/usr/bin/python3
"""`sandpile stress` on the CI scene's run (its last frame, the heap at rest), as a user runs it.

  stress_fields_check.py SANDPILE RUN_DIR OUT

1. It writes DIR/stress.json, DIR/fields.pvd and one .vti naming every field the docs list.
2. At rest a heap's weight is all on the walls: the walls' force from the field, t_w integrated
   over the grid, is the region's weight to 2% (the spheres still moving below the at-rest speed,
   and those on the plate's edge whose centre lies outside the heap region but whose contacts
   reach the grid), and it equals the direct sum of the same wall contacts to the lattice sum's
   accuracy (1e-3, tests/test_coarse_grain.cpp).
3. The base traction integrates, over x, times the base's depth, to the vertical wall force within
   one cutoff of the plate: positive, and no more than the weight (the front and rear walls' friction
   holds up the rest, Janssen's effect).
4. The momentum balance residual is finite and below a fifth of the |rho g| it is measured against:
   a field whose stress did not balance gravity (a sign, a factor of two) leaves a residual of the
   order of rho g; at rest what remains is the grid's differences (tests/test_coarse_grain.cpp).
"""
import json
import math
import subprocess
import sys
from pathlib import Path


def main():
    sandpile, run_dir, out = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    done = subprocess.run([sandpile, "stress", str(run_dir / "run.h5"), "--out", str(out)], capture_output=True, text=True)
    print(done.stdout + done.stderr)
    if done.returncode != 0:
        sys.exit(f"sandpile stress failed ({done.returncode})")
    summary = json.loads((out / "stress.json").read_text())
    frame = summary["frames"][-1]
    failures = []
    vti = (out / frame["files"]["vti"]).read_bytes()
    for name in ("density", "velocity", "stress", "contact_stress", "wall_stress", "kinetic_stress", "pressure",
                 "deviatoric_stress", "wall_force_density", "balance_residual"):
        if f'Name="{name}"'.encode() not in vti:
            failures.append(f"{frame['files']['vti']} has no point data {name}")
    if frame["files"]["vti"].encode() not in (out / "fields.pvd").read_bytes():
        failures.append("fields.pvd does not list the frame's .vti")

    weight = frame["region_weight_N"]
    field_force, direct = frame["wall_force_N"], frame["wall_contact_force_N"]
    if not abs(frame["wall_force_over_weight"] - 1.0) < 0.02:
        failures.append(f"the walls carry {frame['wall_force_over_weight']} of the heap's weight, not all of it")
    for a in range(3):
        if not abs(field_force[a] - direct[a]) <= 1e-3 * weight:
            failures.append(f"wall force {a}: {field_force[a]} N from the field, {direct[a]} N from the contacts")

    traction = frame["base_traction"]
    grid = frame["grid"]
    base_force = sum(row["traction_Pa"] for row in traction) * grid["spacing_m"] * frame["base_depth_m"]
    if not 0.0 < base_force <= 1.02 * weight:
        failures.append(f"the base traction integrates to {base_force} N, against the heap's weight {weight} N")

    balance = frame["balance"]
    if not (balance["interior_points"] > 0 and math.isfinite(balance["relative_residual"]) and balance["relative_residual"] < 0.2):
        failures.append(f"the momentum balance: {balance}")
    print(f"walls carry {frame['wall_force_over_weight']:.4f} of the weight; base traction {base_force:.4g} N of "
          f"{field_force[2]:.4g} N; balance residual {balance['relative_residual']:.3g} of rho g over "
          f"{balance['interior_points']} points")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
