"""Fig 4: partial works of adhesion w_T, w_M (S9) versus the peeling radius R0, for five h.

A section of thickness h is peeled along a circle of radius R0 up to α_d = 90°
(docs/theory.md §6, S9; A_H = 0.1 GPa·nm³, r0 = 0.4 nm, the thick-film gap r_eq); w_T is the
work of the line force, w_M that of the line moment, both normalised by w∞ = 30.66 mJ/m².
Parameters: h = 0.5, 1, 3, 10, 30 nm; R0 log-spaced over 1…1000 nm (61 radii; 7 in
quick mode).

Key numbers: the check of docs/theory.md §6 at h = 10 nm, R0 = 50 nm (w_T/w∞ = 0.9136,
w_M/w∞ = 0.0856); for each h the total (w_T + w_M)/w∞ at R0 = 1000 nm (→ 1 for
h ≳ 3 nm, well below 1 under h ≈ 1 nm); and the ratio h/R0 at which w_M reaches 5 % of
the total (theory §6: about 0.1), found by root finding in log R0, not read off the grid.

Run: ``peelcont study partial-work-radius [--quick]`` or
``python studies/partial_work_radius.py [--quick] [--out DIR]``.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.optimize import brentq

from peelcont.analytic import partial_work, work_of_adhesion
from peelcont.studies._common import study_main, write_study
from peelcont.studies._partial_work import plot_partial_works

NAME = "partial-work-radius"

#: Section thicknesses, nm.
HEIGHTS = (0.5, 1.0, 3.0, 10.0, 30.0)

#: Peeling radii, nm.
RADII = np.logspace(0.0, 3.0, 61)
QUICK_RADII = np.logspace(0.0, 3.0, 7)

#: Final peeling angle, rad.
ALPHA_D = math.pi / 2

#: docs/theory.md §6 check point (h, R0), nm.
CHECK = (10.0, 50.0)

#: Share of w_M in the total whose crossing is reported.
MOMENT_SHARE = 0.05

#: Tolerance of that crossing in log R0 (relative in R0).
LOG_RADIUS_TOL = 1e-5


def _label(h):
    return f"h={h:g}"


def _moment_share(h, radius):
    work = partial_work(h, radius, ALPHA_D)
    return work.w_M / (work.w_T + work.w_M)


def moment_share_crossing(h, radii):
    """h/R0 at which w_M / (w_T + w_M) = MOMENT_SHARE, for R0 within ``radii``.

    The share falls as R0 grows (the moment arm h/2 matters less on a wide circle), so
    the crossing is bracketed by the ends of the radius range; None if it is not.
    """
    lo, hi = math.log(radii[0]), math.log(radii[-1])

    def f(log_radius):
        return _moment_share(h, math.exp(log_radius)) - MOMENT_SHARE

    if f(lo) * f(hi) > 0:
        return None
    return h / math.exp(brentq(f, lo, hi, xtol=LOG_RADIUS_TOL))


def run(quick: bool = False) -> dict:
    """w_T/w∞ and w_M/w∞ on the (h, R0) grid, and the key numbers (module docstring)."""
    radii = QUICK_RADII if quick else RADII
    w_inf = work_of_adhesion()
    table = {"R0": radii.tolist()}
    totals = {}
    for h in HEIGHTS:
        works = np.array([partial_work(h, radius, ALPHA_D) for radius in radii]) / w_inf
        table[f"w_T_over_w_inf_{_label(h)}"] = works[:, 0].tolist()
        table[f"w_M_over_w_inf_{_label(h)}"] = works[:, 1].tolist()
        totals[_label(h)] = float(works[-1].sum())
    check = partial_work(*CHECK, ALPHA_D)
    crossings = {_label(h): moment_share_crossing(h, radii) for h in HEIGHTS}
    key = {
        "w_inf": w_inf,
        "check": {"h": CHECK[0], "R0": CHECK[1], "w_T_over_w_inf": check.w_T / w_inf,
                  "w_M_over_w_inf": check.w_M / w_inf},
        "total_over_w_inf_at_R0_max": totals,
        "moment_share_crossing_h_over_R0": {k: v for k, v in crossings.items()
                                            if v is not None},
    }
    parameters = {"heights": list(HEIGHTS), "alpha_d": ALPHA_D, "moment_share": MOMENT_SHARE,
                  "radii": [float(radii[0]), float(radii[-1]), len(radii)]}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "table": table}


def plot(result):
    """Fig 4: w_T/w∞ (left) and w_M/w∞ (right) against R0, one line per h."""
    return plot_partial_works(result, "R0", "peeling radius R0 (nm)", result["parameters"]["heights"], _label)


def write(result, out_dir=None):
    """Write partial-work-radius.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
