#!/usr/bin/python3
"""Checks of scripts/make-scaling-doc, the generator of docs/SCALING.md's measured part.

1. paired() pairs runs by round: on a table made here, with times chosen so each ratio is known,
   it returns time(a) / time(b) of the same round, skips a round where either is missing, and
   keeps cases, codes and decks apart.
2. The committed docs/SCALING.md is what the generator makes of the committed
   data/performance/lammps_scaling.csv (its --check).
Usage: scaling_doc_check.py REPOSITORY_ROOT
"""
import importlib.machinery
import importlib.util
import subprocess
import sys
from pathlib import Path


def main():
    root = Path(sys.argv[1])
    loader = importlib.machinery.SourceFileLoader("make_scaling_doc", str(root / "scripts" / "make-scaling-doc"))
    spec = importlib.util.spec_from_loader(loader.name, loader)
    doc = importlib.util.module_from_spec(spec)
    loader.exec_module(doc)

    def row(case, code, deck, ranks, rnd, seconds):
        return {"case": case, "code": code, "deck": deck, "ranks": ranks, "round": rnd, "seconds": seconds}
    rows = [row("c", "LAMMPS", "rcb", 1, 1, 10.0), row("c", "LAMMPS", "rcb", 2, 1, 5.0),
            row("c", "LAMMPS", "rcb", 1, 2, 9.0), row("c", "LAMMPS", "rcb", 2, 2, 6.0),
            row("c", "LAMMPS", "rcb", 1, 3, 8.0),  # round 3 has no 2-rank run: no pair
            row("c", "LAMMPS", "brick", 2, 1, 7.5), row("c", "LAMMPS", "brick", 2, 2, 9.0),
            row("c", "sandpile", "rcb", 2, 1, 1.0), row("d", "LAMMPS", "rcb", 2, 1, 100.0)]
    failures = []
    got = doc.paired(rows, "c", "LAMMPS", "rcb", 1, "rcb", 2)
    if got != [2.0, 1.5]:
        failures.append(f"rcb 1 over 2 ranks: {got}, expected [2.0, 1.5]")
    got = doc.paired(rows, "c", "LAMMPS", "brick", 2, "rcb", 2)
    if got != [1.5, 1.5]:
        failures.append(f"brick over rcb on 2 ranks: {got}, expected [1.5, 1.5]")
    if doc.ratios_text([2.0, 1.5, 1.0]) != "x2.00, x1.50, x1.00; median **x1.50**":
        failures.append(f"ratios_text: {doc.ratios_text([2.0, 1.5, 1.0])!r}")
    done = subprocess.run([sys.executable, root / "scripts" / "make-scaling-doc", "--check"], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append(done.stdout + done.stderr)
    if failures:
        sys.exit("\n".join(failures))
    print("make-scaling-doc: pairs by round; docs/SCALING.md up to date")


if __name__ == "__main__":
    main()
