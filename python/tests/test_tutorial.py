"""Every ```python block of docs/PYTHON.md's module section runs, in order, in one namespace,
from a scratch directory that sees the checkout's tests/ and data/ (so its outputs land there)."""
import contextlib
import io
import os
import re

from conftest import SOURCE


def test_every_tutorial_block_runs(tmp_path, monkeypatch):
    text = (SOURCE / "docs" / "PYTHON.md").read_text()
    section = text[text.index("## The `sandpile` module"):text.index("## Particles, contacts and observables with h5py")]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) >= 4
    for name in ("tests", "data"):
        os.symlink(SOURCE / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    namespace = {}
    printed = io.StringIO()
    for k, block in enumerate(blocks):
        with contextlib.redirect_stdout(printed):
            exec(compile(block, f"docs/PYTHON.md block {k + 1}", "exec"), namespace)
    out = printed.getvalue()
    assert "coordination number" in out and "angle" in out
    assert (tmp_path / "normal_force_distribution.png").stat().st_size > 1000
    assert (tmp_path / "tutorial_run" / "run.h5").exists()
    assert "refused:" in out and "particles.cont" in out
