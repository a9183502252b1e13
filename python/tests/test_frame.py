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


def test_arrays_are_views_that_keep_the_frame_alive():
    frame = read_liggghts()
    a, b = frame.positions, frame.positions
    assert a is not b and np.shares_memory(a, b)  # two views of one buffer, not two copies
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    expected = np.array(a)  # a copy, to compare with after the frame is gone
    contacts = frame.contacts
    del frame, b
    gc.collect()
    np.testing.assert_array_equal(a, expected)  # the view still owns the frame's memory
    assert len(contacts) == 133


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
