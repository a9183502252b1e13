"""sandpile.angle and sandpile.profile give what `sandpile angle` and `sandpile profile` print
for the same input, key for key and digit for digit."""
import csv
import io

import pytest

import sandpile
from conftest import LIGGGHTS, PLATE, cli, cli_json
from test_frame import read_liggghts


@pytest.mark.parametrize("method", [None, "height_fraction", "slope_run", "apex_distance"])
def test_angle_is_the_command_lines_json(liggghts_args, method):
    extra = ["--method", method] if method else []
    assert sandpile.angle(read_liggghts(), method) == cli_json("angle", *liggghts_args, *extra)


def test_fixed_windows_and_bins(liggghts_args):
    frame = read_liggghts()
    got = sandpile.angle(frame, window_fraction=(0.1, 0.9), bin=2.0, alpha_probe=1.5)
    want = cli_json("angle", *liggghts_args, "--window-fraction", "0.1", "0.9", "--bin", "2", "--alpha-probe", "1.5")
    assert got == want


def test_angle_of_a_run_file(short_run):
    path = str(short_run / "run.h5")
    assert sandpile.angle(sandpile.read(path)) == cli_json("angle", path)


@pytest.mark.parametrize("method", ["bins", "alpha"])
def test_profile_is_the_command_lines_csv(liggghts_args, method):
    got = sandpile.profile(read_liggghts(), method)
    rows = list(csv.DictReader(io.StringIO(cli("profile", *liggghts_args, "--method", method)[1])))
    for side in ("left", "right"):
        want = [r for r in rows if r["side"] == side]
        assert len(got[side]["height_m"]) == len(want)
        for key in ("distance_from_edge_m", "x_m", "height_m"):
            assert got[side][key].tolist() == [float(r[key]) for r in want]


def test_a_frame_without_a_plate_says_what_to_give():
    frame = sandpile.read(str(LIGGGHTS / "dump40000.liggghts"))
    assert frame.plate is None
    with pytest.raises(RuntimeError) as raised:
        sandpile.angle(frame)
    _, _, stderr = cli("angle", LIGGGHTS / "dump40000.liggghts", check=False)
    assert stderr.strip() == "error: " + str(raised.value)


def history_csv(*args):
    return list(csv.DictReader(io.StringIO(cli("history", *args)[1])))


def expect_history(got, rows):
    assert len(got["time_s"]) == len(rows)
    for key in rows[0]:
        # The CSV prints 6 significant digits; the arrays hold every digit.
        assert got[key].tolist() == pytest.approx([float(r[key]) for r in rows], rel=1e-5, abs=1e-300), key


def test_history_of_dumps_is_the_command_lines(liggghts_args):
    got = sandpile.history(str(LIGGGHTS / "dump40000.liggghts"), contacts=[str(LIGGGHTS / "contacts40000.local")],
                           liggghts_contacts=["pos", "id", "force_normal", "force_tangential"], plate=PLATE,
                           density=2500, rolling_friction=5e-5)
    expect_history(got, history_csv(*liggghts_args, "--density", "2500", "--rolling-friction", "5e-5"))
    assert got["particles_on_plate"].tolist() == [69]


def test_history_of_a_run_file(short_run):
    path = str(short_run / "run.h5")
    expect_history(sandpile.history(path), history_csv(path))


def test_history_says_what_a_dump_lacks():
    with pytest.raises(RuntimeError) as raised:
        sandpile.history(str(LIGGGHTS / "dump40000.liggghts"), plate=PLATE, density=2500)
    _, _, stderr = cli("history", LIGGGHTS / "dump40000.liggghts", "--plate", *map(str, PLATE), "--density", "2500",
                       check=False)
    assert stderr.strip() == "error: " + str(raised.value)
