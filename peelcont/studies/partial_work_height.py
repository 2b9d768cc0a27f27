"""Fig 5: partial works of adhesion w_T, w_M (S9) versus the thickness h, for six R0.

A section of thickness h is peeled along a circle of radius R0 up to α_d = 90° (theory §6,
S9; A_H = 0.1 GPa·nm³, r0 = 0.4 nm, the thick-film gap r_eq), works normalised by
w∞ = 30.66 mJ/m². Parameters: R0 = 5, 10, 20, 50, 100, 500 nm; h log-spaced over
0.1…100 nm (61 thicknesses; 7 in quick mode).

Key numbers: the check of docs/theory.md §6 at h = 10 nm, R0 = 50 nm (w_T/w∞ = 0.9136,
w_M/w∞ = 0.0856); for each R0 the thickness at which the total (w_T + w_M) reaches
95 % of w∞ (docs/theory.md §6: the total falls well below w∞ under h ≈ 1 nm and tends to it
for h ≳ 3 nm), by root finding in log h, and the totals at h = 3 nm and at the thinnest h.
The total is W(α_d) − W(0) of (S6), so it hardly depends on R0: the thin film loses
adhesion because its upper face pulls back, V(r_eq + h) in W(0). R0 only shifts the
split between w_T and w_M.

Run: ``peelcont study partial-work-height [--quick]`` or
``python studies/partial_work_height.py [--quick] [--out DIR]``.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.optimize import brentq

from peelcont.analytic import partial_work, work_of_adhesion
from peelcont.studies._common import study_main, write_study
from peelcont.studies._partial_work import plot_partial_works

NAME = "partial-work-height"

#: Peeling radii, nm.
RADII = (5.0, 10.0, 20.0, 50.0, 100.0, 500.0)

#: Section thicknesses, nm.
HEIGHTS = np.logspace(-1.0, 2.0, 61)
QUICK_HEIGHTS = np.logspace(-1.0, 2.0, 7)

#: Final peeling angle, rad.
ALPHA_D = math.pi / 2

#: docs/theory.md §6 check point (h, R0), nm.
CHECK = (10.0, 50.0)

#: Fraction of w∞ whose thickness is reported, and a thickness "≳ 3 nm" of theory §6.
TOTAL_FRACTION = 0.95
THICK = 3.0

#: Tolerance of the thickness root in log h (relative in h).
LOG_HEIGHT_TOL = 1e-5


def _label(radius):
    return f"R0={radius:g}"


def _total(h, radius):
    return sum(partial_work(h, radius, ALPHA_D))


def thickness_for_total(radius, w_inf, heights):
    """h at which (w_T + w_M) = TOTAL_FRACTION · w∞, for h within ``heights``; or None."""
    lo, hi = math.log(heights[0]), math.log(heights[-1])

    def f(log_h):
        return _total(math.exp(log_h), radius) / w_inf - TOTAL_FRACTION

    if f(lo) * f(hi) > 0:
        return None
    return math.exp(brentq(f, lo, hi, xtol=LOG_HEIGHT_TOL))


def run(quick: bool = False) -> dict:
    """w_T/w∞ and w_M/w∞ on the (R0, h) grid, and the key numbers (module docstring)."""
    heights = QUICK_HEIGHTS if quick else HEIGHTS
    w_inf = work_of_adhesion()
    table = {"h": heights.tolist()}
    thinnest = {}
    for radius in RADII:
        works = np.array([partial_work(h, radius, ALPHA_D) for h in heights]) / w_inf
        table[f"w_T_over_w_inf_{_label(radius)}"] = works[:, 0].tolist()
        table[f"w_M_over_w_inf_{_label(radius)}"] = works[:, 1].tolist()
        thinnest[_label(radius)] = float(works[0].sum())
    check = partial_work(*CHECK, ALPHA_D)
    crossings = {_label(r): thickness_for_total(r, w_inf, heights) for r in RADII}
    key = {
        "w_inf": w_inf,
        "check": {"h": CHECK[0], "R0": CHECK[1], "w_T_over_w_inf": check.w_T / w_inf,
                  "w_M_over_w_inf": check.w_M / w_inf},
        "h_at_total_fraction": {k: v for k, v in crossings.items() if v is not None},
        "total_over_w_inf_at_h_thick": {_label(r): _total(THICK, r) / w_inf for r in RADII},
        "total_over_w_inf_at_h_min": thinnest,
    }
    parameters = {"radii": list(RADII), "alpha_d": ALPHA_D, "total_fraction": TOTAL_FRACTION,
                  "h_thick": THICK, "heights": [float(heights[0]), float(heights[-1]),
                                                len(heights)]}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "table": table}


def plot(result):
    """Fig 5: w_T/w∞ (left) and w_M/w∞ (right) against h, one line per R0."""
    return plot_partial_works(result, "h", "thickness h (nm)", result["parameters"]["radii"], _label)


def write(result, out_dir=None):
    """Write partial-work-height.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
