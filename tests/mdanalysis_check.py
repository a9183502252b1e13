"""run.h5 read by MDAnalysis's H5MD reader, as docs/PYTHON.md shows, against h5py.
Exit code 77 (CTest: skipped) where MDAnalysis is not installed.
Usage: /usr/bin/python3 tests/mdanalysis_check.py RUN.h5"""
import sys
import warnings

try:
    import MDAnalysis as mda
    from MDAnalysis import units
    from MDAnalysis.coordinates.H5MD import H5MDReader
except ImportError:
    print("MDAnalysis not installed (apt-get install python3-mdanalysis): skipped")
    sys.exit(77)
import h5py
import numpy as np

warnings.simplefilter("ignore")
path = sys.argv[1]

with h5py.File(path, "r", swmr=True) as f:
    position = f["particles/all/position/value"][-1]
    velocity = f["particles/all/velocity/value"][-1]
    frames = len(f["particles/all/position/time"])
    last_time = f["particles/all/position/time"][-1]
n = position.shape[0]

# As it comes: MDAnalysis 2.4 knows no metre. When a later version does, this reads and we say so.
u = mda.Universe.empty(n)
try:
    u.load_new(path, format="H5MD")
    print("MDAnalysis reads run.h5 without help: the metre lines in docs/PYTHON.md can go")
except RuntimeError as error:
    if "'m'" not in str(error):
        raise
    print("as documented, MDAnalysis", mda.__version__, "does not know the metre:", error)

# With the metre registered (docs/PYTHON.md), every unit is read and converted (Angstrom, ps).
units.lengthUnit_factor["m"] = 1e-10
H5MDReader._unit_translation["length"]["m"] = "m"
u = mda.Universe.empty(n)
u.load_new(path, format="H5MD")
expected = {"time": "s", "length": "m", "velocity": "m/s", "force": "N"}
assert u.trajectory.units == expected, u.trajectory.units
assert len(u.trajectory) == frames, (len(u.trajectory), frames)
u.trajectory[-1]
alive = ~np.isnan(position[:, 0])
assert alive.any()
np.testing.assert_allclose(u.atoms.positions[alive], position[alive] * 1e10, rtol=1e-5)
# Angstrom per ps: 1 m/s = 1e10 A / 1e12 ps.
np.testing.assert_allclose(u.atoms.velocities[alive], velocity[alive] * 1e-2, rtol=1e-5, atol=1e-12)
np.testing.assert_allclose(u.trajectory.time, last_time * 1e12, rtol=1e-9)
print("MDAnalysis:", n, "atoms,", frames, "frames; positions, velocities and times agree with h5py")
