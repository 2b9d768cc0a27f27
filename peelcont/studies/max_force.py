"""Fig 10: maximum peeling force against the bending stiffness EI/EI0, with its limits.

The gecko strip of docs/theory.md §3 under displacement control (scene ``gecko``), with the
Young's modulus scaled, E = (EI/EI0) E0 (h is fixed, so EI/EI0 = E/E0), for 25 values
log-spaced from EI/EI0 = 1/30 to 1e6, E0 itself, and on to 1e7 and 1e8 (quick mode:
0.1, 1, 1e3, 1e6). Each branch is traced from u = 0 until its force has fallen :data:`DROP` below
the largest force so far, or to the snap-off point (``stop = "snap-off"``) if that
comes first; only the maximum is kept. The maximum is the best accepted point refined
by displacement-controlled Newton solves and a bounded scalar maximisation over the
two neighbouring steps (the peak lies on the stable part, where u parametrises the
branch). The continuation locates folds and the snap-off point only: on a mesh that
just resolves a soft strip's process zone the force ripples element by element, and
locating every ripple's extremum would cost several times the run.

Mesh: the process zone of a soft strip shrinks like √E (the bending length
h √(E h / w) of the peeling front), so the element count grows like 1/√E from
1200 elements at E0/30 (measured: 1200 and 2400 elements give the same maximum to six
digits there, 600 elements 5e-4 more), n(E) = max(300, 1200 √((E0/30)/E)), rounded up
to a multiple of 4 so that L_c = 150 nm falls on a node; stiff strips keep the
scene's 300 elements. Quick mode uses 300 elements throughout (E0/10 then rides its
element ripples, 0.2 % high).

Limits drawn: Kendall's 90° force for each E (docs/theory.md §6; it depends on E through the
stretch of the peeled arm, 30.641 mN/m at E0, w∞ as E → ∞), P∞,2 (S8, rigid strip
hinged at its bottom-left corner) and P∞,free (S8b, free rigid strip), the limit the
beam model approaches as E → ∞. A full run also traces a few branches to snap-off
without the early stop and checks that the maximum is unchanged.

Run: ``peelcont study max-force [--quick]`` or ``python studies/max_force.py [--quick]
[--out DIR]``; writes ``max-force.csv`` (one row per stiffness), ``max-force.json`` and
``max-force.png``.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy.optimize import minimize_scalar

from peelcont.analytic import (kendall_force, rigid_free_rotation, rigid_free_strip,
                               work_of_adhesion, work_of_adhesion_finite_h)
from peelcont.api import trace_scene
from peelcont.model import newton_at
from peelcont.studies._branches import Strip
from peelcont.studies._common import figure, study_main, write_study
from peelcont.studies._sweep import strip_ratio, sweep_rows

NAME = "max-force"

#: Reference Young's modulus E0, GPa, and strip thickness, nm (docs/theory.md §3).
E0 = 2.0
HEIGHT = 10.0

#: Stiffness ratios EI/EI0 = E/E0 of the sweep: 25 log-spaced in [1/30, 1e6], the
#: reference strip E0 itself, then 1e7 and 1e8.
RATIOS = tuple(sorted(np.logspace(math.log10(1.0 / 30.0), 6.0, 25).tolist() + [1.0])) + (
    1e7, 1e8)
QUICK_RATIOS = (0.1, 1.0, 1e3, 1e6)

#: Mesh rule (module docstring): SOFT_ELEMENTS at SOFT_RATIO, growing like 1/√E,
#: never fewer than MIN_ELEMENTS.
SOFT_RATIO = 1.0 / 30.0
SOFT_ELEMENTS = 1200
QUICK_SOFT_ELEMENTS = 300
MIN_ELEMENTS = 300

#: A run ends once its force is this fraction below the largest force so far.
DROP = 0.10

#: Branches traced to snap-off without the early stop (full mode), to check it.
CHECK_RATIOS = (1.0 / 3.0, 1.0, 100.0, 1e4)
QUICK_CHECK_RATIOS = ()


def elements_for(ratio, soft_elements=SOFT_ELEMENTS):
    """Elements for EI/EI0 = ``ratio``: the √E rule of the module docstring."""
    n = soft_elements * math.sqrt(SOFT_RATIO / ratio)
    return max(MIN_ELEMENTS, 4 * math.ceil(n / 4 - 1e-9))


def trace(ratio, elements, drop=DROP):
    """Trace the branch of EI/EI0 = ``ratio`` until the force falls ``drop`` below its
    running maximum (None: to snap-off). Returns the accepted (u, P) and the
    neighbourhood of the largest force: its state and the u of the points either side."""
    us, forces, best = [], [], [0, None]  # best: index of the largest force, its state

    def watch(stepper, point):
        us.append(point.lam)
        forces.append(point.reaction)
        if best[1] is None:  # the initial point
            best[1] = point.q.copy()
            return None
        if point.reaction > forces[best[0]]:
            best[:] = [len(forces) - 1, point.q.copy()]
        if drop is not None and point.reaction < (1.0 - drop) * forces[best[0]]:
            return "force dropped"
        return None

    traced = trace_scene("gecko", [f"material.E={E0 * ratio!r}", f"mesh.elements={elements}",
                                   'continuation.stop="snap-off"'],
                         options={"n_eigenvalues": 0, "locate": ("fold", "snap-off"),
                                  "state_stride": 10**6}, until=watch)
    return (traced.problem, traced.branch, np.array(us), np.array(forces), best[0],
            best[1])


def refine_maximum(problem, us, forces, best, best_q):
    """Largest P(u) between the accepted neighbours of point ``best``, each P(u) from a
    displacement-controlled Newton solve started at the best point's state. Returns
    (u, P, refined); refined is False if a solve failed (the accepted point is kept)."""
    lo, hi = us[max(best - 1, 0)], us[min(best + 1, len(us) - 1)]
    u_best, p_best = float(us[best]), float(forces[best])
    if not hi > lo:
        return u_best, p_best, False

    def negative_force(u):
        q, converged, _ = newton_at(problem, u, best_q)
        if not converged:
            raise ArithmeticError(f"Newton did not converge at u = {u}")
        return -problem.reaction(q, u)

    try:
        res = minimize_scalar(negative_force, bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-6 * (hi - lo)})
    except ArithmeticError:
        return u_best, p_best, False
    if -res.fun < p_best:
        return u_best, p_best, True
    return float(res.x), float(-res.fun), True


def kendall_90(ratio, w=None):
    """Kendall's 90° force of the strip with E = ratio E0 (theory §6), N/m; w defaults to
    w∞ (the thick film of docs/theory.md §6; the finite-h w_h is 0.08 % lower)."""
    w = work_of_adhesion() if w is None else w
    return kendall_force(E0 * ratio, HEIGHT, w, math.pi / 2)


def maximum_force(ratio, elements, drop=DROP):
    """The maximum force of one stiffness and what it cost (a row of the table)."""
    start = time.perf_counter()
    problem, branch, us, forces, best, best_q = trace(ratio, elements, drop)
    t_refine = time.perf_counter()
    u_max, p_max, refined = refine_maximum(problem, us, forces, best, best_q)
    t_refine = time.perf_counter() - t_refine
    so = branch.snap_off
    return {
        "EI_over_EI0": ratio, "E": E0 * ratio, "elements": elements,
        "P_max": p_max, "u_at_max": u_max, "P_max_accepted": float(forces[best]),
        "refined": refined, "kendall_90": kendall_90(ratio),
        "P_max_over_kendall": p_max / kendall_90(ratio),
        "P_max_over_kendall_finite_h": p_max / kendall_90(
            ratio, work_of_adhesion_finite_h(HEIGHT)),
        "status": branch.status, "stop": "drop" if branch.status == "running" else
        branch.stop_reason, "u_end": float(us[-1]),
        "snap_off_u": None if so is None else so.lam,
        "points": len(branch), "newton_iterations": branch.counters.newton_iterations,
        "wall_time": branch.wall_time, "refine_time": t_refine,
        "total_time": time.perf_counter() - start,
    }


def max_force_point(scene) -> dict:
    """A sweep's point: the row of the stiffness and mesh of this scene. A branch the
    study stops once its force has dropped stays "running": a finished point."""
    row = maximum_force(strip_ratio(scene), scene.mesh.elements)
    return {"status": "finished" if row["status"] in ("running", "finished") else "failed",
            "message": f"branch {row['status']}", "row": row}


def run(quick: bool = False) -> dict:
    """Maximum force for each stiffness of the sweep, the limits and the key numbers."""
    ratios = QUICK_RATIOS if quick else RATIOS
    soft = QUICK_SOFT_ELEMENTS if quick else SOFT_ELEMENTS
    strips = [Strip(E_ratio=r, elements=elements_for(r, soft)) for r in ratios]
    rows = sweep_rows(strips, f"{__name__}:max_force_point", workers=1 if quick else None)
    hinged = rigid_free_rotation(height=HEIGHT, length=200.0, adhesive_length=150.0)
    free = rigid_free_strip(length=200.0, adhesive_length=150.0)
    limits = {"kendall_90_E0": kendall_90(1.0), "kendall_90_inextensible": work_of_adhesion(),
              "P_inf_2": hinged.force, "P_inf_free": free.force, "u_inf_free": free.u}

    checks = []
    for r in (QUICK_CHECK_RATIOS if quick else CHECK_RATIOS):
        n = elements_for(r, soft)
        _, _, us_full, full, best_full, _ = trace(r, n, drop=None)
        _, _, us_early, early, best_early, _ = trace(r, n)
        checks.append({"EI_over_EI0": r, "elements": n,
                       "P_max_accepted_full": float(full[best_full]),
                       "P_max_accepted_early": float(early[best_early]),
                       "relative_difference": float(full[best_full] / early[best_early] - 1),
                       "u_end_full": float(us_full[-1]), "u_end_early": float(us_early[-1])})

    def key_row(row):
        return {k: row[k] for k in ("EI_over_EI0", "elements", "P_max", "u_at_max",
                                    "kendall_90", "P_max_over_kendall",
                                    "P_max_over_kendall_finite_h")} | {
            "P_max_over_P_inf_free": row["P_max"] / limits["P_inf_free"],
            "P_max_over_P_inf_2": row["P_max"] / limits["P_inf_2"]}

    by_ratio = {row["EI_over_EI0"]: row for row in rows}
    at_1e6 = min(rows, key=lambda row: abs(math.log10(row["EI_over_EI0"]) - 6.0))
    key = {
        "softest": key_row(rows[0]),
        "E0": key_row(by_ratio[1.0]) if 1.0 in by_ratio else None,
        "at_1e6": key_row(at_1e6),
        "stiffest": key_row(rows[-1]),
        "limits": limits,
        "all_refined": all(row["refined"] for row in rows),
        "all_finished": all(row["status"] in ("running", "finished") for row in rows),
        "early_stop_check_max_relative_difference": (
            max(abs(c["relative_difference"]) for c in checks) if checks else None),
        "wall_time_total": sum(row["wall_time"] for row in rows),
        "points_total": sum(row["points"] for row in rows),
    }
    columns = ("EI_over_EI0", "E", "elements", "P_max", "u_at_max", "P_max_accepted",
               "kendall_90", "P_max_over_kendall", "u_end", "points", "newton_iterations",
               "wall_time")
    table = {c: [row[c] for row in rows] for c in columns}
    table["stop"] = [row["stop"] for row in rows]
    parameters = {"E0": E0, "h": HEIGHT, "ratios": list(ratios), "drop": DROP,
                  "soft_ratio": SOFT_RATIO, "soft_elements": soft,
                  "min_elements": MIN_ELEMENTS, "scene": "gecko"}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "rows": rows, "early_stop_checks": checks, "table": table}


def plot(result):
    """Fig 10: P_max against EI/EI0 with the limits (left), u at the maximum (right)."""
    table, limits = result["table"], result["key"]["limits"]
    ratio = np.array(table["EI_over_EI0"])
    fig, (left, right) = figure(2, width=5.6, height=4.4)
    grid = np.logspace(math.log10(ratio.min()) - 0.3, math.log10(ratio.max()) + 0.3, 200)
    left.loglog(ratio, table["P_max"], "o-", color="C0", ms=4, label="beam model, max P")
    left.loglog(grid, [kendall_90(r) for r in grid], "--", color="C1",
                label="Kendall 90° (w∞, stretch at each E)")
    left.axhline(limits["P_inf_2"], color="C2", ls=":",
                 label=f"P∞,2 = {limits['P_inf_2']:.4g} N/m (hinged corner, S8)")
    left.axhline(limits["P_inf_free"], color="C3", ls="-.",
                 label=f"P∞,free = {limits['P_inf_free']:.4g} N/m (free strip, S8b)")
    left.set(xlabel="bending stiffness EI / EI0", ylabel="maximum peeling force (N/m)",
             title="Fig 10: maximum force")
    left.set_ylim(top=30.0)
    left.legend(fontsize="small", loc="upper left")
    right.loglog(ratio, table["u_at_max"], "o-", color="C0", ms=4)
    right.axhline(limits["u_inf_free"], color="C3", ls="-.",
                  label=f"free rigid strip: u = {limits['u_inf_free']:.3g} nm")
    right.set(xlabel="bending stiffness EI / EI0", ylabel="lift u at the maximum (nm)",
              title="where the maximum is reached")
    right.legend(fontsize="small")
    for ax in (left, right):
        ax.grid(alpha=0.3, which="both")
    return fig


def write(result, out_dir=None):
    """Write max-force.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
