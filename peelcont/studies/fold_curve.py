"""The continuous Table 1: the snap-off fold and its peeling work as functions of E, and the cusp.

Beyond the paper. The gecko strip of theory §3 (300 elements, A_H = A_H0): its snap-off
fold at E = E0 is continued in E from E/E0 = 0.1 to 1e4 by the fold-curve continuation
of :mod:`peelcont.codim2` (the minimally augmented fold system, docs/folds.md), with a
fold located exactly at each E/E0 of Fig 8a. Going up in E the snap-off u falls from
185 nm (0.1) through 148 (1) to 6 nm (1e3); at the cusp, E_c ≈ 5665 E0 and u ≈ 2.29 nm,
the snap-off fold meets the fold where the branch turns back, and beyond it no strip
snaps at small u. The curve goes on along that second fold (sheet 1) back down in E.

The sampled branches of Table 1 (``peeling-work``'s strips, each traced to its snap-off
point by the ordinary continuation) are overlaid and compared where both are located
folds: u and the energy-identity work W = Π(fold) − Π(0) must agree to 1e-6 relative
(``max_relative_difference_u``, ``…_W``). E/E0 = 1e4 is above the cusp: its branch has
no fold on the curve (its snap-off is where it stands on its end) and is not compared.
The paper's own Table 1 numbers are not in this repository; only the computed branches
are overlaid.

Costs (``cost``): the fold curve's wall time and linearizations, beside the sum of the
branches' (the curve's own trace of the E0 branch to its snap-off included).

Quick mode: 100 elements, E/E0 from 1 to 1e4 with branches at 10 and 1e3, seconds.
Full mode: about ten seconds, half of it the eight branches.

Run: ``peelcont study fold-curve [--quick]`` or ``python studies/fold_curve.py [--quick]
[--out DIR]``; writes ``fold-curve.csv`` (one row per fold), ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys
import time

from peelcont.studies._branches import FIG8A_RATIOS, cell, fig8a_strip, trace_to_snap_off
from peelcont.studies._common import study_main, write_study

NAME = "fold-curve"

#: E0 of the gecko scene [GPa].
E0 = 2.0
#: The range of E/E0 followed and the sampled strips (Table 1's).
RANGE = (0.1, 1e4)
RATIOS = FIG8A_RATIOS
ELEMENTS = 300
QUICK_RANGE = (1.0, 1e4)
QUICK_RATIOS = (10.0, 1e3)
QUICK_ELEMENTS = 100


def run(quick: bool = False) -> dict:
    """Follow the fold curve, trace the sampled strips, compare (module docstring)."""
    from peelcont.codim2 import continue_fold
    from peelcont.scene import load_scene

    lo, hi = QUICK_RANGE if quick else RANGE
    ratios = QUICK_RATIOS if quick else RATIOS
    elements = QUICK_ELEMENTS if quick else ELEMENTS
    scene = load_scene("gecko", {"mesh.elements": elements})
    curve = continue_fold(scene, "material.E", lo * E0, hi * E0, log_scale=True,
                          values=[r * E0 for r in ratios if lo <= r <= hi])
    on_curve = {round(p.parameter / E0, 9): p for p in curve.points
                if p.sheet == 0 and p.located_at in ("value", "start")}
    cusp_E = curve.cusps[0].parameter if curve.cusps else float("inf")
    samples, rows, branch_time = [], [], 0.0
    for r in ratios:
        t0 = time.perf_counter()
        trace = trace_to_snap_off(fig8a_strip(r, elements))
        branch_time += time.perf_counter() - t0
        b, so = trace.branch, trace.branch.snap_off
        if so is None:
            continue
        samples.append({"material.E": r * E0, "u": so.lam, "peeling_work": b.peeling_work_energy})
        fold = on_curve.get(round(r, 9))
        if fold is None or r * E0 > cusp_E:
            continue
        rows.append({"E_over_E0": r, "branch_u": so.lam, "fold_u": fold.u,
                     "branch_W": b.peeling_work_energy, "fold_W": fold.peeling_work,
                     "relative_difference_u": abs(fold.u - so.lam) / so.lam,
                     "relative_difference_W": abs(fold.peeling_work - b.peeling_work_energy)
                     / abs(b.peeling_work_energy)})
    cusps = [{"E": c.parameter, "E_over_E0": c.parameter / E0, "u": c.u,
              "tolerance": c.tolerance, "E_tolerance": c.parameter_tolerance,
              "force": c.point.force, "peeling_work": c.point.peeling_work,
              "status": c.status} for c in curve.cusps]
    key = {
        "status": curve.status,
        "cusps": cusps,
        "agreement": {f"E/E0={r['E_over_E0']:g}": r for r in rows},
        "max_relative_difference_u": max((r["relative_difference_u"] for r in rows), default=0.0),
        "max_relative_difference_W": max((r["relative_difference_W"] for r in rows), default=0.0),
        "cost": {"fold_curve_seconds": curve.wall_time,
                 "fold_curve_linearizations": curve.linearizations,
                 "fold_curve_points": len(curve.points),
                 "branches_seconds": branch_time, "branches": len(ratios)},
    }
    table = {"E_over_E0": [p.parameter / E0 for p in curve.points],
             "u": [p.u for p in curve.points], "force": [p.force for p in curve.points],
             "peeling_work": [p.peeling_work for p in curve.points],
             "sheet": [p.sheet for p in curve.points],
             "located_at": [p.located_at for p in curve.points]}
    return {"name": NAME, "quick": quick,
            "parameters": {"E_over_E0_range": [lo, hi], "elements": elements,
                           "sampled_E_over_E0": list(ratios)},
            "key": key, "samples": [{k: cell(v) for k, v in s.items()} for s in samples],
            "curve": {"key": "material.E",
                      "points": [{"material.E": p.parameter, "u": p.u,
                                  "peeling_work": p.peeling_work, "sheet": p.sheet}
                                 for p in curve.points],
                      "cusps": [{"material.E": c.parameter, "u": c.u,
                                 "tolerance": c.tolerance,
                                 "peeling_work": c.point.peeling_work}
                                for c in curve.cusps]},
            "table": table}


def plot(result):
    """Fold u and peeling work against E/E0, the branches as points, the cusp starred."""
    from peelcont.codim2.output import plot as fold_plot

    return fold_plot(result["curve"], result["samples"], scale=E0, xlabel="E / E0")


def write(result, out_dir=None):
    """Write fold-curve.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
