"""The committed thickness fits of the study (stdlib only: scripts/make-study-doc reads them too,
in an interpreter that may lack matplotlib)."""
import json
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
