"""Where the tests find the command line and the test data: SANDPILE_CLI (build/sandpile) and
SANDPILE_SOURCE_DIR (the checkout), set by CTest; the module itself comes from PYTHONPATH."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("SANDPILE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SANDPILE_CLI", str(SOURCE / "build" / "sandpile"))
LIGGGHTS = SOURCE / "tests" / "data" / "liggghts"
PLATE = (-0.03, 0.03, -0.001)
SHORT_SCENE = SOURCE / "tests" / "data" / "scenes" / "resume_short.toml"


def cli(*args, check=True):
    """Runs the command line; returns (exit code, stdout, stderr)."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"sandpile {' '.join(map(str, args))} failed: {r.stderr}")
    return r.returncode, r.stdout, r.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


@pytest.fixture(scope="session")
def liggghts_args():
    """The LIGGGHTS heap of tests/data/liggghts as the command line takes it."""
    return [str(LIGGGHTS / "dump40000.liggghts"), "--contacts", str(LIGGGHTS / "contacts40000.local"),
            "--liggghts-contacts", "pos,id,force_normal,force_tangential", "--plate", *map(str, PLATE)]


@pytest.fixture(scope="session")
def short_run(tmp_path_factory):
    """The CI scene cut short, run once by the command line (seed 1, one thread)."""
    out = tmp_path_factory.mktemp("cli_run")
    cli("run", SHORT_SCENE, "--out", out, "--threads", 1, "--progress", 0, "--set", "run.end_time=0.3", "--force")
    return out
