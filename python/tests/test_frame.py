"""sandpile.read: a Frame's arrays are the dump's numbers, views of the Frame's memory (no copy)
that keep it alive, read-only, and a new read never shares memory with an old one."""
import gc

import numpy as np
import pytest

import sandpile
from conftest import LIGGGHTS, PLATE


def dump_atoms():
    lines = (LIGGGHTS / "dump40000.liggghts").read_text().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    rows = [l.split() for l in lines[start:] if l.strip()]
    return {int(r[0]): [float(v) for v in r[2:]] for r in rows}


def read_liggghts(**options):
    return sandpile.read(str(LIGGGHTS / "dump40000.liggghts"), contacts=[str(LIGGGHTS / "contacts40000.local")],
                         liggghts_contacts=["pos", "id", "force_normal", "force_tangential"], plate=PLATE, **options)


def test_arrays_are_the_dumped_numbers():
    frame = read_liggghts()
    atoms = dump_atoms()
    assert len(frame) == len(atoms) == 69
    assert frame.step == 40000
    for k, i in enumerate(frame.ids):
        x, y, z, vx, vy, vz, wx, wy, wz, r = atoms[int(i)]
        assert frame.positions[k].tolist() == [x, y, z]
        assert frame.velocities[k].tolist() == [vx, vy, vz]
        assert frame.spins[k].tolist() == [wx, wy, wz]
        assert frame.radii[k] == r
    assert frame.plate[:3] == PLATE


def test_contacts_are_the_contact_dump():
    frame = read_liggghts()
    c = frame.contacts
    assert len(c) == 133  # the contact dump's entries
    assert set(c.dtype.names) >= {"a", "b", "with_wall", "normal_force", "tangential_force", "overlap", "point"}
    # The first entry: ids 16 and 39, normal force (0.000721652, -0.0100309, -0.0254963) on 16.
    first = c[(c["a"] == 16) & (c["b"] == 39)]
    assert len(first) == 1
    assert first["normal_force"][0].tolist() == [0.000721652, -0.0100309, -0.0254963]
    assert not c["with_wall"].any()


@pytest.mark.parametrize("name", ["ids", "positions", "velocities", "spins", "radii", "contacts"])
def test_each_array_alone_keeps_its_frame_alive(name):
    expected = np.array(getattr(read_liggghts(), name))  # a copy, from a frame of its own
    frame = read_liggghts()
    view = getattr(frame, name)
    assert type(view.base).__name__ == "Frame"  # a view of the frame's memory, not a copy
    assert not view.flags.writeable
    with pytest.raises(ValueError):
        view[0] = view[0]
    del frame
    gc.collect()
    np.testing.assert_array_equal(view, expected)  # held by this view alone, the memory is still the frame's


def test_two_views_share_one_buffer():
    frame = read_liggghts()
    a, b = frame.positions, frame.positions
    assert a is not b and np.shares_memory(a, b)


def test_every_contact_field_is_the_run_files(short_run):
    import h5py
    path = str(short_run / "run.h5")
    frame = sandpile.read(path)
    c = frame.contacts
    with h5py.File(path, "r") as f:
        assert frame.step == int(f["contacts/step"][-1]) and frame.time == float(f["contacts/time"][-1])
        pairs, walls = f["contacts/particle_particle"], f["contacts/particle_wall"]
        first, count = int(pairs["first"][-1]), int(pairs["count"][-1])
        wfirst, wcount = int(walls["first"][-1]), int(walls["count"][-1])
        p = c[~c["with_wall"]]
        w = c[c["with_wall"]]
        assert len(p) == count and len(w) == wcount and wcount > 0
        rows = slice(first, first + count)
        for field, dataset in (("a", "id_a"), ("b", "id_b"), ("normal_force", "normal_force"),
                               ("tangential_force", "tangential_force"), ("rolling_torque_a", "rolling_torque_a"),
                               ("rolling_torque_b", "rolling_torque_b"), ("rolling_resistance", "rolling_resistance"),
                               ("overlap", "overlap"), ("point", "contact_point")):
            np.testing.assert_array_equal(p[field], pairs[dataset][rows], err_msg=field)
        rows = slice(wfirst, wfirst + wcount)
        for field, dataset in (("a", "id"), ("b", "wall"), ("normal_force", "normal_force"),
                               ("tangential_force", "tangential_force"), ("rolling_torque_a", "rolling_torque"),
                               ("rolling_resistance", "rolling_resistance"), ("overlap", "overlap"),
                               ("point", "contact_point")):
            np.testing.assert_array_equal(w[field], walls[dataset][rows], err_msg=field)


def test_without_contacts_and_at_a_time(short_run):
    path = str(short_run / "run.h5")
    assert len(sandpile.read(path, with_contacts=False).contacts) == 0
    first = sandpile.read(path, frame=0)
    assert sandpile.read(path, time=first.time + 1e-9).step == first.step


def test_a_new_read_is_new_memory():
    first, second = read_liggghts(), read_liggghts()
    assert not np.shares_memory(first.positions, second.positions)
    np.testing.assert_array_equal(first.positions, second.positions)


def test_a_run_file_frame(short_run):
    frame = sandpile.read(str(short_run / "run.h5"))
    assert len(frame) > 0 and frame.plate is not None
    assert frame.positions.shape == (len(frame), 3) and frame.radii.shape == (len(frame),)
    earlier = sandpile.read(str(short_run / "run.h5"), frame=0)
    assert earlier.time < frame.time


def test_paths_may_be_pathlib(short_run):
    frame = sandpile.read(short_run / "run.h5")
    assert len(frame) > 0 and frame.input == str(short_run / "run.h5")
    assert len(sandpile.history(short_run / "run.h5")["time_s"]) > 0
