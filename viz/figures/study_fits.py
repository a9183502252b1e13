"""The committed thickness fits of the study (stdlib only: scripts/make-study-doc reads them too,
in an interpreter that may lack matplotlib)."""
import json
import math
import re


def thickness_fits(data):
    """(d in mm, fit) of every fitted thickness sweep fig13_thickness_d<N>mm in `data`, by d."""
    fits = []
    for path in data.glob("fig13_thickness_d*mm_fit.json"):
        m = re.search(r"_d(\d+(?:\.\d+)?)mm_fit", path.name)
        fit = json.loads(path.read_text())
        if m and "k" in fit:
            fits.append((float(m.group(1)), fit))
    return sorted(fits, key=lambda f: f[0])


def seed_statistics(values):
    """The statistics of one study point's seeds, as STUDY.md reports them: the mean, the
    seed-to-seed standard deviation (n - 1 in the denominator) and the standard error of the mean
    (that deviation over sqrt(n)). The spread and the error are nan for a single seed."""
    values = [float(v) for v in values]
    n = len(values)
    mean = sum(values) / n
    spread = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return {"seeds": n, "mean": mean, "spread": spread, "standard_error": spread / math.sqrt(n)}


def difference_error(a, b):
    """The standard error of mean(b) - mean(a) for independent seeds: sqrt(s_a^2 / n_a + s_b^2 / n_b)."""
    sa, sb = seed_statistics(a), seed_statistics(b)
    return math.sqrt(sa["spread"] ** 2 / sa["seeds"] + sb["spread"] ** 2 / sb["seeds"])


def thickness_points(table):
    """(w, mean angle, standard error of the mean) per thickness of a results table, for the
    points with two or more finished seeds: the rows `sandpile fit-thickness` is given."""
    groups = {}
    for r in table:
        if heap_angle(r) is not None:
            groups.setdefault(float(r["w_d"]), []).append(heap_angle(r))
    points = []
    for w, angles in sorted(groups.items()):
        if len(angles) > 1:
            s = seed_statistics(angles)
            points.append((w, s["mean"], s["standard_error"]))
    return points


SIGNIFICANT_SLOPE_ERRORS = 2.0  # as analysis/heap_verdict.hpp's kSignificantSlopeErrors


def heap_angle(row):
    """A results-table row's angle, or None where it formed no heap. Tables made since the heap
    verdict (analysis/heap_verdict.hpp) say so in heap_formed; in older ones the verdict's slope
    rule is applied to the row's own angle and error: no heap unless the angle lies more than two
    standard errors above level. (Its other rule, a heap under 2 d high, needs the height, which
    older tables lack.)"""
    if row.get("status") != "ok" or row.get("heap_formed") == "false" or not row.get("angle_mean_degrees"):
        return None
    angle = float(row["angle_mean_degrees"])
    error = float(row["angle_mean_error_degrees"]) if row.get("angle_mean_error_degrees") else 0.0
    return angle if angle - SIGNIFICANT_SLOPE_ERRORS * error > 0.0 else None
