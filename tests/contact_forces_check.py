"""Every frame of a run.h5: each sphere's force is gravity plus the forces of the contacts the
frame lists for it (on id_a as written, on id_b the opposite, on a sphere touching a wall as
written). The run leaves the contacts' forces unwritten on steps nobody reads (run_cadence.hpp);
a frame that took such a step's stale forces, or missed a contact, fails here.
Gravity is not in the file: what is left once the contacts are taken away must point along
gravity's line (vertical in our scenes) and be proportional to r^3 (one density).
Usage: /usr/bin/python3 tests/contact_forces_check.py RUN.h5"""
import sys

import h5py
import numpy as np

path = sys.argv[1]
failures = []
with h5py.File(path, "r", swmr=True) as f:
    p = f["particles/all"]
    ids, force, radius = p["id/value"][:], p["force/value"][:], p["radius/value"][:]
    pp, pw = f["contacts/particle_particle"], f["contacts/particle_wall"]
    frames_with_contacts = 0
    for frame in range(force.shape[0]):
        rows = {int(i): r for r, i in enumerate(ids[frame]) if i >= 0}
        alive = np.isfinite(force[frame, :, 0])
        summed = np.zeros_like(force[frame])
        scale = np.zeros(force.shape[1])  # the sum of |F| of each sphere's contacts: the rounding's scale
        a, n = int(pp["first"][frame]), int(pp["count"][frame])
        if n:
            frames_with_contacts += 1
        for k in range(a, a + n):
            f_c = pp["normal_force"][k] + pp["tangential_force"][k]
            i, j = rows[int(pp["id_a"][k])], rows[int(pp["id_b"][k])]
            summed[i] += f_c
            summed[j] -= f_c
            scale[i] += np.linalg.norm(f_c)
            scale[j] += np.linalg.norm(f_c)
        a, n = int(pw["first"][frame]), int(pw["count"][frame])
        for k in range(a, a + n):
            f_c = pw["normal_force"][k] + pw["tangential_force"][k]
            i = rows[int(pw["id"][k])]
            summed[i] += f_c
            scale[i] += np.linalg.norm(f_c)
        rest = force[frame] - summed
        r3 = radius[frame] ** 3
        weight_per_r3 = np.median(rest[alive, 2] / r3[alive])
        weight = np.abs(weight_per_r3) * r3
        tolerance = 1e-9 * (scale + weight)
        off_line = np.abs(rest[:, :2]).max(axis=1)
        off_weight = np.abs(rest[:, 2] - weight_per_r3 * r3)
        bad = alive & ((off_line > tolerance) | (off_weight > tolerance))
        if bad.any():
            r = int(np.argmax(np.where(bad, np.maximum(off_line, off_weight) / tolerance, 0)))
            failures.append(f"frame {frame}: {int(bad.sum())} spheres' forces are not gravity plus their listed "
                            f"contacts; e.g. id {ids[frame][r]}: force {force[frame][r]}, contacts {summed[r]}")
if frames_with_contacts == 0:
    failures.append("no frame lists any contact: nothing was checked")
for line in failures:
    print(line)
print(f"{path}: {force.shape[0]} frames, {frames_with_contacts} with contacts:",
      "FAILED" if failures else "every sphere's force is gravity plus its listed contacts")
sys.exit(1 if failures else 0)
