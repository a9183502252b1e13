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
