"""Errors are exceptions carrying the command line's own messages (file, key, what was expected)."""
import pytest

import sandpile
from conftest import SHORT_SCENE, cli


def test_a_missing_file(tmp_path):
    missing = str(tmp_path / "nothing.h5")
    with pytest.raises(RuntimeError) as raised:
        sandpile.read(missing)
    code, _, stderr = cli("angle", missing, check=False)
    assert code != 0 and stderr.strip() == "error: " + str(raised.value)


def test_a_bad_frame_index(short_run):
    path = str(short_run / "run.h5")
    with pytest.raises(RuntimeError) as raised:
        sandpile.read(path, frame="first")
    _, _, stderr = cli("angle", path, "--frame", "first", check=False)
    assert stderr.strip() == "error: " + str(raised.value)


def test_an_unknown_scene_key_is_a_scene_error(tmp_path):
    with pytest.raises(sandpile.SceneError) as raised:
        sandpile.run(str(SHORT_SCENE), out=str(tmp_path / "r"), set={"contact.particle_particle.rolling_fiction": 1e-4})
    assert isinstance(raised.value, ValueError)
    code, _, stderr = cli("run", SHORT_SCENE, "--out", tmp_path / "c", "--set",
                          "contact.particle_particle.rolling_fiction=1e-4", check=False)
    assert code == 2 and stderr.strip() == "error: " + str(raised.value)
    assert "rolling_fiction" in str(raised.value)
    assert not (tmp_path / "r").exists()  # a refused scene leaves no directory behind, as the CLI does


def test_an_unknown_method(short_run):
    frame = sandpile.read(str(short_run / "run.h5"))
    with pytest.raises(ValueError) as raised:
        sandpile.angle(frame, "nearest_to_paper")
    _, _, stderr = cli("angle", short_run / "run.h5", "--method", "nearest_to_paper", check=False)
    assert stderr.strip() == "error: " + str(raised.value)
