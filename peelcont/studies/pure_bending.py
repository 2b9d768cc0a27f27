"""Pure-bending peel: the end moment's plateau against the analytic moment of theory §6.

Scene ``pure-bending``: the gecko strip of theory §3 (E = 2 GPa, h = 10 nm, L = 200 nm,
L_c = 150 nm) with its end rotation θ(L) prescribed up to 2.5 rad in steps of at most
0.01 rad, u_x(L) and u_y(L) free, u_x(0) = 0; the reaction is the end moment M. Meshes
of 150, 300 (the scene's), 600 and 1200 elements (quick mode: 300, steps up to 0.02 rad).

An inextensible strip peeled by a moment alone detaches along a circle of radius
R0 = EI/M, and the energy balance of the advancing front, M²/(2 EI) = w, gives the
plateau M = E h² √(w / (6 E h)) = 3.1971 nN with the thick-film w∞ of docs/theory.md §6
(R0 = 52.13 nm). The model's film of finite thickness adheres with w_h = 0.08 % less than w∞
(the upper face's attraction, ``work_of_adhesion_finite_h``), so its exact plateau is 0.04 %
lower; both references are reported.

The front is where the bottom face leaves the maximum-tension gap 5^(−1/6) r0, searched
on the nodes of [0, L_c] from X = 0 upwards. The plateau moment is the median of M while
the front is in :data:`PLATEAU_WINDOW` (X_f from 75 to 105 nm: the 50 nm free arm
takes about 1 rad before the front moves, the transient decays over the next 45 nm of
peeling). On the plateau the front must move by R0 per radian of end rotation (rolling
the circle); its fitted speed is a second, kinematic check (R0 = EI/M, so it is 0.04 %
longer with w_h).

Run: ``peelcont study pure-bending [--quick]`` or ``python studies/pure_bending.py
[--quick] [--out DIR]``; writes ``pure-bending.csv`` (M(θ) of the scene's mesh),
``pure-bending.json`` (plateau per mesh) and ``pure-bending.png``.
"""

from __future__ import annotations

import sys

import numpy as np

from peelcont.analytic import (max_tension_gap, pure_bending_moment, pure_bending_radius,
                               work_of_adhesion, work_of_adhesion_finite_h)
from peelcont.api import trace_scene
from peelcont.studies._common import figure, study_main, write_study

NAME = "pure-bending"

#: Young's modulus, GPa, and thickness, nm (docs/theory.md §3, the scene's values).
E = 2.0
HEIGHT = 10.0

#: Meshes; the headline plateau is the scene's 300 elements.
MESHES = (150, 300, 600, 1200)
QUICK_MESHES = (300,)
HEADLINE_ELEMENTS = 300

#: Cap on the rotation step, rad (None: the scene's 0.01 rad).
MAX_LAMBDA_STEP = None
QUICK_MAX_LAMBDA_STEP = 0.02

#: Front positions X_f (nm) over which M is the plateau moment.
PLATEAU_WINDOW = (75.0, 105.0)


def front_position(problem, q, lam, gap):
    """X_f: where the bottom face first exceeds ``gap`` on [0, L_c], from X = 0 (nm)."""
    x = problem.mesh.X
    adhesive = x <= problem.scene.geometry.adhesive_length * (1 + 1e-12)
    x, r = x[adhesive], problem.lower_face_gaps(q, lam)[adhesive]
    above = np.flatnonzero(r > gap)
    if above.size == 0:
        return float(x[-1])
    j = int(above[0])
    if j == 0:
        return 0.0
    return float(x[j - 1] + (gap - r[j - 1]) / (r[j] - r[j - 1]) * (x[j] - x[j - 1]))


def bend(elements, max_lambda_step=None):
    """The rotation-controlled branch on ``elements`` elements, with the front per point."""
    changes = {"n_eigenvalues": 0}
    if max_lambda_step is not None:
        changes["max_lambda_step"] = max_lambda_step
    traced = trace_scene("pure-bending", [f"mesh.elements={elements}"], options=changes)
    problem, branch = traced.problem, traced.branch
    gap = max_tension_gap(traced.scene.adhesion.r0)
    front = np.array([front_position(problem, branch.state(i), branch.lam[i], gap)
                      for i in branch.state_indices])
    return branch, front


def plateau(branch, front, moment):
    """Median M over the window, its spread, and the front speed −dX_f/dθ fitted there."""
    theta, m = branch.lam[branch.state_indices], branch.reaction[branch.state_indices]
    lo, hi = PLATEAU_WINDOW
    window = (front >= lo) & (front <= hi)
    if window.sum() < 3:
        raise RuntimeError(f"the front never crossed X_f in {PLATEAU_WINDOW} "
                           f"({branch.status}: {branch.message})")
    median = float(np.median(m[window]))
    speed = -float(np.polyfit(theta[window], front[window], 1)[0])
    return {"moment": median, "relative_difference": median / moment - 1,
            "spread": float((m[window].max() - m[window].min()) / median),
            "front_speed": speed, "theta_window": [float(theta[window].min()),
                                                   float(theta[window].max())],
            "points_in_window": int(window.sum())}


def run(quick: bool = False) -> dict:
    """Moment plateau per mesh against the analytic moment; key numbers of the scene's mesh."""
    meshes = QUICK_MESHES if quick else MESHES
    step = QUICK_MAX_LAMBDA_STEP if quick else MAX_LAMBDA_STEP
    w_inf, w_h = work_of_adhesion(), work_of_adhesion_finite_h(HEIGHT)
    moment, moment_h = pure_bending_moment(E, HEIGHT, w_inf), pure_bending_moment(E, HEIGHT, w_h)
    radius = pure_bending_radius(E, HEIGHT, w_inf)
    radius_h = pure_bending_radius(E, HEIGHT, w_h)
    rows, curves, table = [], {}, None
    for n in meshes:
        branch, front = bend(n, step)
        p = plateau(branch, front, moment)
        rows.append({"elements": n, "plateau_moment": p["moment"],
                     "relative_difference": p["relative_difference"],
                     "relative_difference_finite_h": p["moment"] / moment_h - 1,
                     "spread": p["spread"], "front_speed": p["front_speed"],
                     "front_speed_over_R0": p["front_speed"] / radius,
                     "front_speed_over_R0_finite_h": p["front_speed"] / radius_h,
                     "theta_window": p["theta_window"], "points": len(branch),
                     "snap_off": None if branch.snap_off is None else branch.snap_off.lam,
                     "status": branch.status, "wall_time": branch.wall_time})
        idx = branch.state_indices
        curves[str(n)] = {"theta": branch.lam[idx].tolist(), "M": branch.reaction[idx].tolist(),
                          "front": front.tolist()}
        if n == HEADLINE_ELEMENTS:
            table = {"theta": branch.lam[idx].tolist(), "M": branch.reaction[idx].tolist(),
                     "front": front.tolist(), "stable": branch.stable[idx].astype(int).tolist()}
    head = next(r for r in rows if r["elements"] == HEADLINE_ELEMENTS)
    key = {
        "M_analytic": moment, "M_analytic_finite_h": moment_h, "R0": radius,
        "elements": HEADLINE_ELEMENTS,
        "M_plateau": head["plateau_moment"],
        "relative_difference": head["relative_difference"],
        "relative_difference_finite_h": head["relative_difference_finite_h"],
        "front_speed": head["front_speed"],
        "front_speed_over_R0": head["front_speed_over_R0"],
        "front_speed_over_R0_finite_h": head["front_speed_over_R0_finite_h"],
        "plateau_spread": head["spread"],
        "by_mesh": {str(r["elements"]): {"M_plateau": r["plateau_moment"],
                                         "relative_difference": r["relative_difference"],
                                         "relative_difference_finite_h":
                                             r["relative_difference_finite_h"]}
                    for r in rows},
        "wall_time_total": sum(r["wall_time"] for r in rows),
    }
    parameters = {"scene": "pure-bending", "E": E, "h": HEIGHT, "meshes": list(meshes),
                  "max_lambda_step": step, "plateau_window": list(PLATEAU_WINDOW)}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "rows": rows, "curves": curves, "table": table}


def plot(result):
    """M(θ) with the analytic plateau (left) and the plateau's relative difference (right)."""
    key, curves = result["key"], result["curves"]
    fig, (left, right) = figure(2, width=5.6, height=4.4)
    for i, (n, c) in enumerate(curves.items()):
        left.plot(c["theta"], c["M"], color=f"C{i}", lw=1.2, label=f"{n} elements")
        front = np.array(c["front"])
        on = front <= PLATEAU_WINDOW[1] + 25.0
        right.plot(np.array(c["theta"])[on], np.array(c["M"])[on] / key["M_analytic"] - 1,
                   color=f"C{i}", lw=1.2, label=f"{n} elements")
    for value, style, label in ((key["M_analytic"], "--", "E h² √(w∞/(6Eh)) (theory §6)"),
                                (key["M_analytic_finite_h"], ":", "same with w_h")):
        left.axhline(value, color="k", ls=style, lw=0.9, label=label)
        right.axhline(value / key["M_analytic"] - 1, color="k", ls=style, lw=0.9, label=label)
    left.set(xlabel="end rotation θ_L (rad)", ylabel="end moment M (nN)",
             title="pure-bending peel")
    window = [r for r in result["rows"] if r["elements"] == key["elements"]][0]["theta_window"]
    right.axvspan(*window, color="0.9", label=f"plateau window ({key['elements']} el.)")
    right.set(xlabel="end rotation θ_L (rad)", ylabel="M / M_analytic − 1",
              ylim=(-2.0e-3, 4e-4),
              title=f"plateau: {key['relative_difference']:+.2e} "
                    f"(front speed {key['front_speed_over_R0']:.4f} R0)")
    left.legend(fontsize="small", loc="lower right")
    right.legend(fontsize="small", loc="lower right")
    for ax in (left, right):
        ax.grid(alpha=0.3)
    return fig


def write(result, out_dir=None):
    """Write pure-bending.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
