"""Fig 6: partial works of adhesion w_T, w_M (S9) versus the final peeling angle α_d.

A section of thickness h is peeled along a circle of radius R0 up to α_d (docs/theory.md §6,
S9; A_H = 0.1 GPa·nm³, r0 = 0.4 nm, the thick-film gap r_eq), works normalised by
w∞ = 30.66 mJ/m². Parameters: α_d from 0 to 90° (91 angles; 10 in quick mode) for
(h, R0) = (10, 50) nm, the reference strip near its pure-bending radius 52 nm, and
(10, 5), (10, 500), (1, 50) nm to show how R0 and h move the saturation.

Key numbers: for each case w_T/w∞ and w_M/w∞ at 90° (the check of docs/theory.md §6 for
(10, 50): 0.9136 and 0.0856), and the saturation angle α_99 at which w_T + w_M reaches 99 %
of its 90° value, by root finding (docs/theory.md §6: saturation needs α_d ≳ 20° for the
reference strip). The bottom face opens as r1 − r_eq ≈ (R0 + h/2) α²/2, and adhesion is
spent within a few r0 of the substrate, so α_99 shrinks roughly like 1/√R0.

Run: ``peelcont study partial-work-angle [--quick]`` or
``python studies/partial_work_angle.py [--quick] [--out DIR]``.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.optimize import brentq

from peelcont.analytic import partial_work, work_of_adhesion
from peelcont.studies._common import figure, study_main, write_study

NAME = "partial-work-angle"

#: (h, R0) of each curve, nm; the first is the check point of docs/theory.md §6.
CASES = ((10.0, 50.0), (10.0, 5.0), (10.0, 500.0), (1.0, 50.0))

#: Final peeling angles, degrees.
ANGLES_DEG = np.linspace(0.0, 90.0, 91)
QUICK_ANGLES_DEG = np.linspace(0.0, 90.0, 10)

#: Fraction of the 90° total that defines the saturation angle.
SATURATION = 0.99

#: Tolerance of the saturation angle, rad.
ANGLE_TOL = 1e-6


def _label(h, radius):
    return f"h={h:g},R0={radius:g}"


def saturation_angle(h, radius, total_90):
    """α_d (rad) at which w_T + w_M = SATURATION · ``total_90``; the works grow with α_d."""
    def f(alpha_d):
        return sum(partial_work(h, radius, alpha_d)) / total_90 - SATURATION

    return brentq(f, 0.0, math.pi / 2, xtol=ANGLE_TOL)


def run(quick: bool = False) -> dict:
    """w_T/w∞ and w_M/w∞ against α_d for each case, and the key numbers (module docstring)."""
    degrees = QUICK_ANGLES_DEG if quick else ANGLES_DEG
    w_inf = work_of_adhesion()
    table = {"alpha_d_deg": degrees.tolist()}
    cases = {}
    for h, radius in CASES:
        works = np.array([partial_work(h, radius, math.radians(d)) for d in degrees]) / w_inf
        label = _label(h, radius)
        table[f"w_T_over_w_inf_{label}"] = works[:, 0].tolist()
        table[f"w_M_over_w_inf_{label}"] = works[:, 1].tolist()
        full = partial_work(h, radius, math.pi / 2)
        total_90 = full.w_T + full.w_M
        cases[label] = {"h": h, "R0": radius, "w_T_over_w_inf": full.w_T / w_inf,
                        "w_M_over_w_inf": full.w_M / w_inf,
                        "saturation_angle_deg": math.degrees(
                            saturation_angle(h, radius, total_90))}
    parameters = {"cases": [list(c) for c in CASES], "saturation": SATURATION,
                  "angles_deg": [float(degrees[0]), float(degrees[-1]), len(degrees)]}
    return {"name": NAME, "quick": quick, "parameters": parameters,
            "key": {"w_inf": w_inf, "cases": cases}, "table": table}


def plot(result):
    """Fig 6: w_T/w∞ (solid) and w_M/w∞ (dashed) against α_d, saturation angles dotted."""
    table = result["table"]
    fig, ax = figure(width=6.5, height=4.5)
    for label, case in result["key"]["cases"].items():
        text = f"h = {case['h']:g} nm, R0 = {case['R0']:g} nm"
        line, = ax.plot(table["alpha_d_deg"], table[f"w_T_over_w_inf_{label}"],
                        label=text)
        ax.plot(table["alpha_d_deg"], table[f"w_M_over_w_inf_{label}"], "--",
                color=line.get_color())
        ax.axvline(case["saturation_angle_deg"], color=line.get_color(), lw=0.8, ls=":")
    ax.set(xlabel="final peeling angle α_d (°)", ylabel="w / w∞", xlim=(0, 90),
           title=f"w_T solid, w_M dashed; dotted: "
                 f"{100 * result['parameters']['saturation']:g} % of the 90° total")
    ax.set_xticks(range(0, 91, 15))
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", loc="upper right", bbox_to_anchor=(1.0, 0.88))
    return fig


def write(result, out_dir=None):
    """Write partial-work-angle.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
