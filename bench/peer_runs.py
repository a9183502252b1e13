"""What the peer benchmarks share (bench/compare_peers, bench/lammps_scaling): running a code and
timing it, the settled bed of a scene, the LAMMPS/LIGGGHTS data file of that bed, sandpile's own
LAMMPS deck of a scene that starts from it, and the numbers LAMMPS prints at the end of a run."""
import os
import re
import subprocess
import sys
import time
import tomllib
from pathlib import Path

# Open MPI as root, and one OpenMP thread per rank: ranks stand for cores.
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1", "OMP_NUM_THREADS": "1"}


def scene_values(scene):
    """A discharge-box scene's numbers the peer decks need, read from the scene file itself."""
    with open(scene, "rb") as f:
        s = tomllib.load(f)
    d = s["particles"]["diameter"]
    c = s["container"]
    return {"density": s["material"]["density"], "E": s["material"]["youngs_modulus"],
            "nu": s["material"]["poisson_ratio"], "g": -s["gravity"]["acceleration"][2], "d": d,
            "pp": s["contact"]["particle_particle"], "pw": s["contact"]["particle_wall"],
            "half_width": 0.5 * c["width"] * d, "thickness": c["thickness"] * d, "plate_z": c["plate_height"] * d}


def run(command, cwd=None, env=None):
    """Runs a command to its end; returns its standard output and wall seconds, or exits with its tail."""
    full_env = dict(os.environ, **(env or {}))
    start = time.monotonic()
    done = subprocess.run([str(c) for c in command], cwd=cwd, env=full_env, capture_output=True, text=True)
    seconds = time.monotonic() - start
    if done.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed ({done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
    return done.stdout, seconds


def settled_bed(bench, scene, settle, path):
    """The scene's spheres settled for `settle` simulated seconds with the gates closed, by
    bench_settled_bed, written once to `path` (x y z vx vy vz wx wy wz d per line) and reused."""
    if not path.exists():
        print(f"settling the bed of {scene.name} ({settle} s simulated) ...", flush=True)
        run([bench, "--scene", scene, "--settle", settle, "--steps", 1, "--repeats", 1, "--save-bed", path])
    return [[float(v) for v in line.split()] for line in path.read_text().split("\n") if line.strip()]


def write_data_file(path, bed, v, atom_types, scene):
    """A LAMMPS/LIGGGHTS data file (atom_style sphere / granular: id type diameter density x y z)."""
    lo = [min(s[k] - s[9] for s in bed) for k in range(3)]
    hi = [max(s[k] + s[9] for s in bed) for k in range(3)]
    lo = [min(lo[0], -v["half_width"]) - v["d"], min(lo[1], 0.0) - v["d"], min(lo[2], v["plate_z"]) - v["d"]]
    hi = [max(hi[0], v["half_width"]) + v["d"], max(hi[1], v["thickness"]) + v["d"], hi[2] + 20 * v["d"]]
    out = [f"settled bed of {scene.name} for the peer benchmarks (bench/peer_runs.py)", "", f"{len(bed)} atoms",
           f"{atom_types} atom types", ""]
    for k, axis in enumerate("xyz"):
        out.append(f"{lo[k]!r} {hi[k]!r} {axis}lo {axis}hi")
    out += ["", "Atoms", ""]
    out += [f"{i + 1} 1 {s[9]!r} {v['density']!r} {s[0]!r} {s[1]!r} {s[2]!r}" for i, s in enumerate(bed)]
    out += ["", "Velocities", ""]
    out += [f"{i + 1} {s[3]!r} {s[4]!r} {s[5]!r} {s[6]!r} {s[7]!r} {s[8]!r}" for i, s in enumerate(bed)]
    path.write_text("\n".join(out) + "\n")


def lammps_bed_deck(work, sandpile, scene, dt, steps):
    """sandpile's own LAMMPS export (work/lammps/in.sandpile) of `scene` importing work/bed.data,
    the gates never opened, `steps` steps of dt, no dumps: the deck as a user gets it, timed."""
    text = scene.read_text()
    text = re.sub(r"(?m)^count = .*$", 'from = "bed.data"', text)
    text = re.sub(r"(?m)^time_step = .*$", f"time_step = {dt!r}", text)
    text = re.sub(r"(?m)^end_time = .*$", f"end_time = {steps * dt!r}", text)
    text = re.sub(r"(?m)^gates_open_at = .*$", "gates_open_at = 1.0e9", text)
    text = re.sub(r"(?m)^sink_below = .*$", "", text)
    text = re.sub(r"(?m)^interval = .*$", f"interval = {2 * steps * dt!r}", text)
    (work / "bed_scene.toml").write_text(text)
    run([sandpile, "export", work / "bed_scene.toml", "--lammps-input", "--out", work / "lammps"])
    deck = work / "lammps" / "in.sandpile"
    kept = [l for l in deck.read_text().split("\n") if not l.startswith(("dump ", "compute "))]
    kept = [f"thermo {steps}" if l.startswith("thermo ") else l for l in kept]
    deck.write_text("\n".join(kept) + "\n")
    return deck


def loop_time(output):
    """(seconds, ranks, steps, atoms) from the last 'Loop time of T on P procs for N steps with A atoms'."""
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", output)
    if not m:
        sys.exit("no 'Loop time' line in the peer's output:\n" + output[-2000:])
    seconds, ranks, steps, atoms = m[-1]
    return float(seconds), int(ranks), int(steps), int(atoms)


def loop_rate(output, atoms):
    """particle-steps/s from a LAMMPS/LIGGGHTS run's last 'Loop time' line, for `atoms` spheres."""
    seconds, _, steps, _ = loop_time(output)
    return atoms * steps / seconds


def memory_per_rank_mb(output):
    """The mean of LAMMPS's 'Per MPI rank memory allocation (min/avg/max)' over the run's lines:
    LAMMPS's own count of its arrays per rank, in Mbytes of 2^20 bytes (MPI's buffers are not in it)."""
    m = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.eE+-]+ \| ([0-9.eE+-]+) \| [0-9.eE+-]+ Mbytes",
                   output)
    if not m:
        sys.exit("no 'Per MPI rank memory allocation' line in LAMMPS's output:\n" + output[-2000:])
    return max(float(x) for x in m)
