"""sandpile.run: the same run as `sandpile run` (same seed and thread count, same bits), a
progress callback with numbers, stopping and resuming, Ctrl-C at a checkpoint, and the GIL
released while the simulation steps."""
import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import sandpile
from conftest import SHORT_SCENE

SHORT = {"run.end_time": 0.3}


def test_the_same_run_as_the_command_line(tmp_path, short_run):
    summary = sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "py"), set=SHORT, threads=1, quiet=True)
    cli_summary = json.loads((short_run / "summary.json").read_text())
    assert summary["stopped"] is False and summary["out"] == str(tmp_path / "py")
    for key in ("steps", "final_particles", "particles_on_plate", "final_kinetic_energy", "frames", "simulated_time"):
        assert summary[key] == cli_summary[key], key
    np.testing.assert_array_equal(sandpile.read(summary["out"] + "/run.h5").positions,
                                  sandpile.read(str(short_run / "run.h5")).positions)


def test_progress_reports_numbers(tmp_path):
    seen = []
    summary = sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "p"), set=SHORT, progress=seen.append,
                           progress_every=0.02, quiet=True)
    assert summary["stopped"] is False and seen
    assert {"time_s", "step", "steps_per_second", "particles", "above_plate", "kinetic_energy_J", "eta_s"} <= set(seen[0])
    times = [p["time_s"] for p in seen]
    assert times == sorted(times) and times[-1] <= summary["simulated_time"]


def test_a_callback_stops_the_run_at_a_checkpoint_and_it_resumes(tmp_path):
    out = str(tmp_path / "s")
    stopped = sandpile.run(str(SHORT_SCENE), out=out, set=SHORT, progress=lambda p: False, progress_every=0.01,
                           quiet=True)
    assert stopped["stopped"] is True and os.path.exists(out + "/checkpoint.h5")
    assert not os.path.exists(out + "/summary.json")
    done = sandpile.run(resume=out, quiet=True)
    assert done["stopped"] is False and done["simulated_time"] == pytest.approx(0.3, abs=1e-3)


def test_an_exception_in_the_callback_stops_the_run_and_is_raised(tmp_path):
    def fail(progress):
        raise ZeroDivisionError("from the callback")
    with pytest.raises(ZeroDivisionError, match="from the callback"):
        sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "e"), set=SHORT, progress=fail, progress_every=0.01,
                     quiet=True)
    assert os.path.exists(str(tmp_path / "e" / "checkpoint.h5"))


def test_ctrl_c_stops_at_a_checkpoint(tmp_path):
    out = str(tmp_path / "c")
    def interrupt(progress):
        os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C would, while the run is stepping
    with pytest.raises(KeyboardInterrupt, match="checkpoint written"):
        sandpile.run(str(SHORT_SCENE), out=out, set=SHORT, progress=interrupt, progress_every=0.01, quiet=True)
    assert os.path.exists(out + "/checkpoint.h5")
    assert sandpile.run(resume=out, quiet=True)["stopped"] is False


def test_the_gil_is_released_while_it_steps(tmp_path):
    result = {}
    worker = threading.Thread(target=lambda: result.update(
        sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "g"), set={"run.end_time": 0.8}, progress_every=0,
                     quiet=True)))
    ticks = 0
    worker.start()
    begun = time.monotonic()
    while worker.is_alive():
        ticks += 1  # pure Python: runs only while the simulation does not hold the GIL
        time.sleep(0.001)
    worker.join()
    elapsed = time.monotonic() - begun
    assert result["stopped"] is False
    # Held, the GIL would let the loop tick once or twice during the whole run.
    assert elapsed > 0.1 and ticks > 0.25 * elapsed / 0.001, (elapsed, ticks)


def test_set_takes_python_values(tmp_path):
    summary = sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "v"), quiet=True,
                           set={"run.end_time": 0.05, "particles.count": 200, "gravity.acceleration": [0.0, 0.0, -9.81]})
    assert summary["initial_particles"] == 200
