"""sandpile.angle, profile, history and network_stats give what `sandpile angle`, `profile`,
`history` and `network-stats` print for the same input, key for key and digit for digit."""
import csv
import json
import io

import numpy as np
import pytest

import sandpile
from conftest import LIGGGHTS, PLATE, SOURCE, cli, cli_json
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


@pytest.mark.parametrize("region", ["heap", "all", ("box", -0.03, 0.0, -0.02, 0.02, -0.001, 0.05)])
def test_network_stats_is_the_command_lines_json(liggghts_args, region):
    words = [region] if isinstance(region, str) else [str(v) for v in region]
    want = json.loads(cli("network-stats", *liggghts_args, "--region", *words)[1])
    assert sandpile.network_stats(read_liggghts(), region=region) == want


def test_network_stats_of_a_run_file(short_run):
    path = str(short_run / "run.h5")
    want = cli_json("network-stats", path, "--rattler-min-contacts", "2")
    assert sandpile.network_stats(sandpile.read(path), rattler_min_contacts=2) == want


def test_force_anisotropies_add_up_to_the_stress_ratio(short_run):
    """Equal spheres have branches of nearly one length, so the Love-Weber stress of the pairs is
    nearly proportional to the force tensor chi: (sigma_1 - sigma_3) / tr(sigma) = (2/5)(a_c + a_n + a_t)
    (docs/NETWORK.md) holds to the spread of the branch lengths, a per-mille of d."""
    stats = sandpile.network_stats(sandpile.read(str(short_run / "run.h5")), region="all")
    moment = np.array(stats["love_weber_stress"]["pair_moment_Nm"])
    sigma = np.linalg.eigvalsh(0.5 * (moment + moment.T))
    total = stats["fabric_anisotropy"] + stats["normal_force_anisotropy"] + stats["tangential_force_anisotropy"]
    assert total == pytest.approx(stats["force_anisotropy"]["combined"], abs=1e-12)
    assert (sigma[-1] - sigma[0]) / sigma.sum() == pytest.approx(0.4 * total, rel=0.02)


def test_network_stats_refuses_as_the_command_line(liggghts_args):
    with pytest.raises(RuntimeError) as raised:
        sandpile.network_stats(read_liggghts(), region=("box", 1.0, 2.0, 1.0, 2.0, 1.0, 2.0))
    _, _, stderr = cli("network-stats", *liggghts_args, "--region", "box", "1", "2", "1", "2", "1", "2", check=False)
    assert stderr.strip() == "error: " + str(raised.value)


def test_the_rattler_rule_follows_the_contacts_friction(tmp_path):
    # LIGGGHTS's contacts carry tangential forces: the frictional rule, k = 2.
    assert sandpile.network_stats(read_liggghts())["rattler_rule"]["min_force_bearing_contacts"] == 2
    # The same dump with every tangential force zeroed (its last three columns): frictionless, k = d + 1 = 4.
    lines = (LIGGGHTS / "contacts40000.local").read_text().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES")) + 1
    rows = [l.split() for l in lines[start:] if l.strip()]
    frictionless = lines[:start] + [" ".join(r[:12] + ["0", "0", "0"]) for r in rows]
    path = tmp_path / "frictionless.local"
    path.write_text("\n".join(frictionless) + "\n")
    frame = sandpile.read(str(LIGGGHTS / "dump40000.liggghts"), contacts=[str(path)],
                          liggghts_contacts=["pos", "id", "force_normal", "force_tangential"], plate=PLATE)
    assert sandpile.network_stats(frame)["rattler_rule"]["min_force_bearing_contacts"] == 4
    # A given mu_s > 0 says frictional whatever the forces; an explicit k wins over both.
    assert sandpile.network_stats(frame, sliding_friction=0.5)["rattler_rule"]["min_force_bearing_contacts"] == 2
    assert sandpile.network_stats(frame, rattler_min_contacts=3)["rattler_rule"]["min_force_bearing_contacts"] == 3


def test_chains_are_the_command_lines_json(liggghts_args):
    want = json.loads(cli("chains", *liggghts_args, "--max-angle", "30")[1])
    assert sandpile.chains(read_liggghts(), max_angle=30) == want
    with pytest.raises(RuntimeError, match="--max-angle"):
        sandpile.chains(read_liggghts(), max_angle=0)


def test_stress_fields_are_the_command_lines(short_run, tmp_path):
    path = str(short_run / "run.h5")
    cli("stress", path, "--out", tmp_path, "--csv", "--width", "0.01", "--spacing", "0.004")
    want = json.loads((tmp_path / "stress.json").read_text())["frames"][0]
    got = sandpile.stress_fields(sandpile.read(path), width=0.01, spacing=0.004)
    fields = got.pop("fields")
    csv_file = tmp_path / want.pop("files")["csv"]
    assert got == want
    # The arrays are the CSV's columns, point for point (x fastest, so [z, y, x] in C order).
    rows = np.loadtxt(csv_file, delimiter=",", skiprows=1)
    nz, ny, nx = fields["density"].shape
    assert (nx, ny, nz) == tuple(want["grid"]["points"])
    np.testing.assert_allclose(rows[:, 3], fields["density"].ravel(), rtol=1e-9)
    np.testing.assert_allclose(rows[:, 7:16], fields["stress"].reshape(-1, 9), rtol=1e-9, atol=1e-9 * np.abs(rows[:, 7:16]).max())
    np.testing.assert_allclose(rows[:, 0], np.tile(fields["x"], ny * nz), rtol=1e-9, atol=1e-12)  # 10 digits
    np.testing.assert_allclose(rows[:, 2], np.repeat(fields["z"], nx * ny), rtol=1e-9, atol=1e-12)
    with pytest.raises(RuntimeError, match="--kernel"):
        sandpile.stress_fields(sandpile.read(path), kernel="cubic")


def test_base_pressure_is_the_command_lines_json(short_run, tmp_path):
    path = str(short_run / "run.h5")
    assert sandpile.base_pressure(sandpile.read(path), bin=2.0) == cli_json("base-pressure", path, "--bin", "2")
    # Two seeds pooled: the same run twice under two names (identical frames: zero errors).
    twin = tmp_path / "twin.h5"
    twin.write_bytes((short_run / "run.h5").read_bytes())
    pooled = sandpile.base_pressure([sandpile.read(path), sandpile.read(str(twin))])
    assert pooled == cli_json("base-pressure", path, twin)
    assert pooled["frames"] == 2 and pooled["centre_to_peak_ratio_error"] == 0.0


def test_base_pressure_of_a_dump_without_walls_says_so(liggghts_args):
    with pytest.raises(RuntimeError) as raised:
        sandpile.base_pressure(read_liggghts())
    _, _, stderr = cli("base-pressure", *liggghts_args, check=False)
    assert stderr.strip() == "error: " + str(raised.value)


def test_base_pressure_refuses_a_heap_without_plate_contacts():
    frame = sandpile.read(str(LIGGGHTS / "dump40000.liggghts"), contacts=[str(LIGGGHTS / "contacts40000.local")],
                          liggghts_contacts=["pos", "id", "force_normal", "force_tangential"],
                          plate=(-0.03, 0.03, -0.001, -0.02, 0.02))
    with pytest.raises(RuntimeError, match="no wall contact of the heap's spheres lies on the plate"):
        sandpile.base_pressure(frame, density=2500)


def test_base_pressures_plate_force_is_the_arches_plate_share(short_run):
    # Two codes, one force: base-pressure finds the plate's contacts by their points on its top
    # face, `sandpile arches` by the wall each contact is with (run.h5's walls).
    path = str(short_run / "run.h5")
    arches = cli_json("arches", path)
    pressure = sandpile.base_pressure(sandpile.read(path))
    assert pressure["plate_share_of_weight"] == pytest.approx(arches["plate_share"], rel=1e-9)


def test_base_pressure_from_the_field_carries_the_plates_force(short_run, tmp_path):
    """The plate contacts' forces spread by the kernel, binned as the contacts are, add up to the
    plate's contact force less what spreads past the plate's edges: no more, and with a heap whose
    foot is a cutoff or more inside the edges (the CI heap's is not), all of it. A frame pooled with
    itself has no spread; the command line's --field gives the module's field=True."""
    path = str(short_run / "run.h5")
    frame = sandpile.read(path)
    one = sandpile.base_pressure(frame, field=True)
    field = one["field"]
    assert field["plate_normal_force_N"] <= one["plate_normal_force_N"] * (1 + 1e-12)
    assert field["plate_normal_force_N"] == pytest.approx(one["plate_normal_force_N"], rel=0.05)
    assert [b["from_centre_m"] for b in field["profile"]] == [b["from_centre_m"] for b in one["profile"]]
    assert all(b["contacts_reaching"] > 0 for b in field["profile"])
    # Moved to a centre off the plate's middle, the bins still carry no more than the plate's force.
    off = sandpile.base_pressure(frame, field=True, centre=0.5 * (frame.plate[0] + frame.plate[1]) + 0.02)
    assert off["field"]["plate_normal_force_N"] <= one["plate_normal_force_N"] * (1 + 1e-12)
    twice = sandpile.base_pressure([frame, frame], field=True)["field"]
    assert twice["centre_to_peak_ratio"] == pytest.approx(field["centre_to_peak_ratio"], rel=1e-12)
    assert twice["centre_to_peak_ratio_error"] == 0.0
    assert all(b["pressure_error_Pa"] == 0.0 for b in twice["profile"])
    assert cli_json("base-pressure", path, "--field") == one


# Every keyword, with a value other than its default, means what the command line's option means.
@pytest.mark.parametrize("kwargs, flags", [
    ({"window_distance": (2.0, 9.0)}, ["--window-distance", "2", "9"]),
    ({"method": "slope_run", "bin": 0.5}, ["--method", "slope_run", "--bin", "0.5"]),
    ({"alpha_probe": 0.8}, ["--alpha-probe", "0.8"]),
])
def test_every_angle_keyword_is_its_option(liggghts_args, kwargs, flags):
    kwargs = dict(kwargs)
    method = kwargs.pop("method", None)
    assert sandpile.angle(read_liggghts(), method, **kwargs) == cli_json("angle", *liggghts_args, *flags)


def test_profile_keywords_are_their_options(liggghts_args):
    got = sandpile.profile(read_liggghts(), "alpha", alpha_probe=0.7)
    rows = list(csv.DictReader(io.StringIO(cli("profile", *liggghts_args, "--method", "alpha", "--alpha-probe", "0.7")[1])))
    assert got["left"]["height_m"].tolist() == [float(r["height_m"]) for r in rows if r["side"] == "left"]
    got = sandpile.profile(read_liggghts(), bin=0.5)
    rows = list(csv.DictReader(io.StringIO(cli("profile", *liggghts_args, "--bin", "0.5")[1])))
    assert got["left"]["height_m"].tolist() == [float(r["height_m"]) for r in rows if r["side"] == "left"]


@pytest.mark.parametrize("kwargs, flags", [
    ({"bins_per_decade": 3, "tail_bin_width": 0.5}, ["--bins-per-decade", "3", "--tail-bin-width", "0.5"]),
    ({"power_law_from": 0.1, "force_threshold": 0.001}, ["--power-law-from", "0.1", "--force-threshold", "0.001"]),
    ({"sliding_friction": 0.3, "sliding_tolerance": 0.01}, ["--sliding-friction", "0.3", "--sliding-tolerance", "0.01"]),
    ({"surface_cell_reach": 3.0}, ["--surface-cell-reach", "3"]),
    ({"voronoi": False}, ["--no-voronoi"]),
])
def test_every_network_keyword_is_its_option(liggghts_args, kwargs, flags):
    assert sandpile.network_stats(read_liggghts(), **kwargs) == cli_json("network-stats", *liggghts_args, *flags)


def test_history_gravity_is_its_option(liggghts_args):
    got = sandpile.history(str(LIGGGHTS / "dump40000.liggghts"), contacts=[str(LIGGGHTS / "contacts40000.local")],
                           liggghts_contacts=["pos", "id", "force_normal", "force_tangential"], plate=PLATE,
                           density=2500, rolling_friction=5e-5, gravity=3.7)
    expect_history(got, history_csv(*liggghts_args, "--density", "2500", "--rolling-friction", "5e-5", "--gravity", "3.7"))


def test_base_pressure_keywords_are_their_options(short_run):
    path = str(short_run / "run.h5")
    got = sandpile.base_pressure(sandpile.read(path), bin=1.5, centre=0.01, density=2000, gravity=9.0)
    assert got == cli_json("base-pressure", path, "--bin", "1.5", "--centre", "0.01", "--density", "2000", "--gravity", "9")


def test_arches_is_the_command_lines_json(short_run, liggghts_args):
    path = str(short_run / "run.h5")
    assert sandpile.arches(sandpile.read(path), thickness_bins=4) == cli_json("arches", path, "--thickness-bins", "4")
    with pytest.raises(RuntimeError) as raised:
        sandpile.arches(read_liggghts())
    _, _, stderr = cli("arches", *liggghts_args, check=False)
    assert stderr.strip() == "error: " + str(raised.value)


def test_network_stats_pooled_over_copies_of_one_frame(short_run, tmp_path):
    """A frame pooled with itself: every measure's mean is its own value with no spread, the pooled
    P(f) has twice each count, and the tail fit of the doubled sample finds the same beta with the
    Fisher information doubled, so its error falls by sqrt(2). The command line pools run files as
    the module pools frames."""
    path = str(short_run / "run.h5")
    frame = sandpile.read(path)
    one = sandpile.network_stats(frame, region="all")
    pooled = sandpile.network_stats([frame, frame], region="all")
    assert pooled["frames"] == [one, one]
    measures = pooled["pooled"]["measures"]
    assert measures["coordination_number"] == {"frames": 2, "mean": one["coordination_number"],
                                               "standard_deviation": 0.0, "standard_error": 0.0}
    assert measures["strong_network/deviatoric_stress_share"]["mean"] == one["strong_network"]["deviatoric_stress_share"]
    single_bins = one["normal_force_distribution"]["bins"]
    pooled_bins = pooled["pooled"]["normal_force_distribution"]["bins"]
    assert [b["count"] for b in pooled_bins] == [2 * b["count"] for b in single_bins]
    assert [b["density"] for b in pooled_bins] == pytest.approx([b["density"] for b in single_bins], rel=1e-12)
    tail, single_tail = pooled["pooled"]["normal_force_tail"], one["normal_force_tail"]
    assert tail["beta"] == pytest.approx(single_tail["beta"], rel=1e-9)
    assert tail["beta_error"] == pytest.approx(single_tail["beta_error"] / np.sqrt(2.0), rel=1e-6)
    copy = tmp_path / "seed_copy.h5"
    copy.write_bytes((short_run / "run.h5").read_bytes())
    from_cli = cli_json("network-stats", path, copy, "--region", "all")
    assert from_cli["frames"][1]["input"] == str(copy)
    from_cli["frames"][1]["input"] = path
    assert from_cli == pooled


def test_network_stats_pools_only_seeds_of_one_scene(short_run):
    """Frames on other plates are not seeds of one heap (as base-pressure refuses them too), and an
    empty list is no pool."""
    frame = sandpile.read(str(short_run / "run.h5"))
    with pytest.raises(Exception, match="plate differs"):
        sandpile.network_stats([frame, read_liggghts()])
    with pytest.raises(Exception, match="no frames to pool"):
        sandpile.network_stats([])


def test_angle_of_a_lifted_cylinder_is_the_command_lines(tmp_path):
    """A small lifted cylinder (300 spheres, a quick lift): the heap round the axis is measured as
    `sandpile angle` measures it, with the silhouettes' views asked for."""
    scene = SOURCE / "data" / "scenes" / "lifted_cylinder.toml"
    cli("run", scene, "--out", tmp_path, "--threads", 1, "--progress", 0, "--force",
        "--set", "particles.count=300", "--set", "container.height=16", "--set", "container.lift_at=0.4",
        "--set", "container.lift_speed=0.2", "--set", "container.lift_height=8", "--set", "run.end_time=1.2")
    path = str(tmp_path / "run.h5")
    got = sandpile.angle(sandpile.read(path), azimuths=3)
    assert got == cli_json("angle", path, "--azimuths", 3)
    assert got["geometry"] == "axisymmetric"
    assert got["silhouette"]["azimuths"] == 3
    assert got["heap_particles"] == 300


def test_angle_of_a_rotating_drum_is_the_command_lines(tmp_path):
    """A small drum turned for one revolution and a little: its dynamic angle over the frames from
    one revolution after full speed, as `sandpile angle` gives it."""
    scene = SOURCE / "data" / "scenes" / "rotating_drum.toml"
    cli("run", scene, "--out", tmp_path, "--threads", 1, "--progress", 0, "--force",
        "--set", "particles.count=150", "--set", "container.diameter=12", "--set", "container.length=3",
        "--set", "container.rpm=30", "--set", "container.spin_from=0.3", "--set", "container.spin_ramp=0.1",
        "--set", "run.end_time=3.0")
    path = str(tmp_path / "run.h5")
    got = sandpile.angle(sandpile.read(path))
    assert got == cli_json("angle", path)
    assert got["geometry"] == "rotating drum"
    assert got["from_s"] == pytest.approx(0.4 + 2.0)  # full speed at 0.4 s, one turn at 30 rpm is 2 s
    assert got["result"]["frames"] > 0
