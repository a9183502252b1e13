"""sandpile from Python: read a run.h5 or LIGGGHTS/LAMMPS dumps into a Frame (numpy arrays
without copies), measure it with the functions the command line uses, and run scenes.

    import sandpile
    frame = sandpile.read("out/base/run.h5")            # the last frame
    print(frame.positions.shape, len(frame.contacts))
    result = sandpile.angle(frame)                      # the dict `sandpile angle` prints
    print(result["result"]["angle_degrees"])
    summary = sandpile.run("data/scenes/zhou2001_ci.toml", out="out/ci", set={"run.seed": 3})

Errors carry the command line's messages: a refused scene raises sandpile.SceneError (a
ValueError) naming the file, key and what was expected; unreadable input raises RuntimeError or
ValueError. docs/PYTHON.md is the tutorial.
"""
import functools
import os

from . import _sandpile
from ._sandpile import Frame, SceneError, angle, arches, base_pressure, chains, network_stats, profile, stress_fields, sweep_point, sweep_table


def _path(p):
    """A str or os.PathLike as the str the C++ core takes; a list of them as a list."""
    if isinstance(p, (list, tuple)):
        return [os.fspath(q) for q in p]
    return os.fspath(p) if p is not None else None


@functools.wraps(_sandpile.read)
def read(path, **options):
    return _sandpile.read(_path(path), **options)


@functools.wraps(_sandpile.history)
def history(path, **options):
    return _sandpile.history(_path(path), **options)


@functools.wraps(_sandpile.run)
def run(scene=None, **options):
    for key in ("out", "resume"):
        if key in options:
            options[key] = _path(options[key])
    return _sandpile.run(_path(scene), **options)

__all__ = ["Frame", "SceneError", "Toml", "angle", "arches", "base_pressure", "chains", "history", "network_stats", "profile", "read", "run",
           "stress_fields", "sweep_point", "sweep_table"]


class Toml:
    """Raw TOML value text for run(set=...), where a plain str would be quoted as a TOML string:
    sandpile.run(scene, set={"particles.size_distribution": sandpile.Toml('{ law = "lognormal" }')})."""

    def __init__(self, text):
        self.raw_toml = str(text)

    def __repr__(self):
        return f"Toml({self.raw_toml!r})"
