"""Checks of scripts/make-performance-doc, the generator of docs/PERFORMANCE.md.

1. median_interval, the distribution-free interval for the median that judges the output's cost,
   against an independent count: for each n up to 16, all 2^n ways the n values can fall below or
   above the true median (each way equally likely whatever the distribution) are enumerated, and
   the interval [k-th smallest, k-th largest] misses the median in exactly those with fewer than k
   values on one side. Its coverage must be at least 95%, and with k + 1 below 95% (k the largest);
   where even the widest interval covers less, there must be none.
2. The committed docs/PERFORMANCE.md is what the generator makes of the committed data: a change
   to either that was not followed by a regeneration fails here.
Usage: performance_doc_check.py REPOSITORY_ROOT
"""
import importlib.machinery
import importlib.util
import itertools
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def load_generator(root):
    loader = importlib.machinery.SourceFileLoader("make_performance_doc", str(root / "scripts" / "make-performance-doc"))
    spec = importlib.util.spec_from_loader(loader.name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def coverage_by_enumeration(n, k):
    """The share of the 2^n below/above patterns in which at least k values lie on each side."""
    covered = 0
    for pattern in itertools.product((0, 1), repeat=n):
        below = sum(pattern)
        if below >= k and n - below >= k:
            covered += 1
    return covered / 2 ** n


def check_median_interval(generator):
    failures = []
    for n in range(1, 17):
        values = [float(v) for v in range(n)]  # sorted: the k-th smallest is values[k - 1]
        got = generator.median_interval(values)
        widest = coverage_by_enumeration(n, 1)
        if widest < 0.95:
            if got is not None:
                failures.append(f"n = {n}: an interval {got}, though even min..max covers only {widest:.4f}")
            continue
        if got is None:
            failures.append(f"n = {n}: no interval, though min..max covers {widest:.4f}")
            continue
        low, high, claimed = got
        k = int(low) + 1
        if high != values[n - k]:
            failures.append(f"n = {n}: the interval {low}..{high} is not the k-th smallest to the k-th largest")
            continue
        coverage = coverage_by_enumeration(n, k)
        if coverage < 0.95:
            failures.append(f"n = {n}, k = {k}: covers {coverage:.4f} < 0.95")
        if k + 1 <= n - k and coverage_by_enumeration(n, k + 1) >= 0.95:
            failures.append(f"n = {n}: k = {k + 1} would still cover 95%, so k = {k} is not the largest")
        if abs(claimed - coverage) > 1e-12:
            failures.append(f"n = {n}: claims coverage {claimed:.6f}, enumeration gives {coverage:.6f}")
    return failures


def check_committed_doc(root):
    with tempfile.TemporaryDirectory() as scratch:
        copy = Path(scratch)
        shutil.copytree(root / "scripts", copy / "scripts")
        shutil.copytree(root / "data" / "performance", copy / "data" / "performance")
        (copy / "docs").mkdir()
        done = subprocess.run([sys.executable, str(copy / "scripts" / "make-performance-doc")], capture_output=True,
                              text=True)
        if done.returncode != 0:
            return [f"make-performance-doc failed on the committed data:\n{done.stderr[-2000:]}"]
        made = (copy / "docs" / "PERFORMANCE.md").read_text()
    committed = (root / "docs" / "PERFORMANCE.md").read_text()
    if made != committed:
        return ["docs/PERFORMANCE.md is not what scripts/make-performance-doc makes of data/performance/: "
                "regenerate it (scripts/make-performance-doc) and commit both"]
    return []


def main():
    root = Path(sys.argv[1]).resolve()
    failures = check_median_interval(load_generator(root)) + check_committed_doc(root)
    for failure in failures:
        print(failure)
    if failures:
        return 1
    print("median_interval agrees with enumeration for n = 1..16; docs/PERFORMANCE.md is up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
