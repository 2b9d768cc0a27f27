"""Fig 7: the deformed E0 strip at u = 0, at the force peak, at 50 and 100 nm and at snap-off.

The gecko scene (docs/theory.md §3: L = 200 nm, h = 10 nm, L_c = 150 nm, E = E0 = 2 GPa,
A_H0 = 0.1 GPa·nm³, 300 elements) traced from u = 0 to its snap-off point (theory §8).
The shapes are states of that branch: the initial equilibrium, the located reaction
maximum, the located snap-off point (a fold), and the equilibria at exactly u = 50 and
100 nm, re-solved by Newton at fixed u (:func:`peelcont.model.newton_at`) from the
nearest state of the stable branch. Each is drawn to scale (equal axes, both faces:
the axis ± (h/2) n, docs/theory.md §4) above the substrate y ≤ 0, with the end of the
adhesive part X = L_c marked.

Key numbers per shape: u, P, end rotation θ(L), the peel front (the largest X up to
which the bottom face stays within 1 nm of the substrate), the gap of the free end,
energies, and the statics of the non-adhesive arm X ∈ [L_c, L]: no adhesion acts
there, so each of its sections must carry exactly the end's force (0, P) and the moment
P (x(L) − x) of it (``_branches.arm_statics``; an independent check of the discrete
equilibrium, to round-off). The initial strip is flat: its gap is the finite-h film's
(theory §6). The sharpest bend, at the peel front, has a radius close to the pure-bending
radius R0 = h √(E h / (24 w∞)) = 52.13 nm (docs/theory.md §6), the radius at which the
bending energy EI κ²/2 stored per unit length peeled equals w∞; measured 1.12–1.22 R0, the
Lennard-Jones process zone spreading the bend. The free end slides towards the pulled
one on the frictionless substrate (88 nm by the snap-off).

The legend prints a force below ``force_resolution`` as 0 (with the bound): the force of
a lift of half the legend's u step of 0.01 nm at the branch's initial stiffness
(``_branches.force_resolution``), i.e. one that no printed u tells from the flat strip.
The flat strip's own force, of the end held at the thick-film gap while the finite-h film
settles a little higher, is orders of magnitude below it.

Quick mode: 150 elements.

Run: ``peelcont study shapes [--quick]`` or ``python studies/shapes.py [--quick]
[--out DIR]``; writes ``shapes.csv`` (one row per shape), ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys
from dataclasses import asdict

from peelcont.analytic import pure_bending_radius, work_of_adhesion
from peelcont.studies._branches import (draw_shapes, fig8a_strip, force_resolution,
                                        shape_numbers, stable_part, state_at,
                                        trace_to_snap_off)
from peelcont.studies._common import figure, study_main, write_study

NAME = "shapes"

#: The strip: E = E0 on the reference mesh (quick: 150 elements).
STRIP = fig8a_strip(1.0, 300)
QUICK_STRIP = fig8a_strip(1.0, 150)

#: Lifts at which the state is re-solved exactly, nm.
U_FIXED = (50.0, 100.0)

#: Gap below which the bottom face counts as adhered (peel front), nm.
ADHERED_GAP = 1.0


def run(quick: bool = False) -> dict:
    """Trace the E0 strip to its snap-off and describe the five shapes."""
    strip = QUICK_STRIP if quick else STRIP
    trace = trace_to_snap_off(strip)
    problem, branch = trace.problem, trace.branch
    last = stable_part(branch)
    peak = max((sp for sp in branch.special("reaction-max") if sp.index < last),
               key=lambda sp: sp.reaction)  # the highest of the located maxima
    snap = branch.snap_off
    states = [("initial", branch.state(0), 0.0, 0), ("peak", peak.state, peak.lam, 0)]
    for u in U_FIXED:
        eq = state_at(problem, branch, u, 0, last)
        states.append((f"u={u:g}", eq.q, u, eq.iterations))
    states.append(("snap-off", snap.state, snap.lam, 0))
    states.sort(key=lambda s: s[2])
    shapes = []
    for name, q, lam, iterations in states:
        shape = shape_numbers(problem, q, lam, name, ADHERED_GAP)
        shape["newton_iterations"] = iterations
        shapes.append(shape)
    statics = [s["arm_statics"] for s in shapes if "arm_statics" in s]
    R0 = pure_bending_radius(strip.E, problem.h, work_of_adhesion(strip.hamaker))
    key = {
        "peak_force": peak.reaction, "peak_u": peak.lam,
        "snap_off_u": snap.lam, "snap_off_force": snap.reaction,
        "snap_off_kind": snap.coincides_with or "stability loss",
        "initial_gap": shapes[0]["min_gap"],
        "initial_max_rotation_deg": shapes[0]["max_abs_rotation_deg"],
        "arm_statics_max": max(max(s.values()) for s in statics),
        "pure_bending_radius": R0,
        "force_resolution": force_resolution(branch),
        "min_curvature_radius_over_R0": {s["name"]: s["min_curvature_radius"] / R0
                                         for s in shapes if s["u"] > 0},
        "shapes": {s["name"]: {k: v for k, v in s.items() if k not in ("outline", "name")}
                   for s in shapes},
    }
    table = {"shape": [s["name"] for s in shapes]}
    for column in ("u", "P", "end_rotation_deg", "peel_front_X", "free_end_x", "free_end_gap",
                   "internal_energy", "adhesion_energy"):
        table[column] = [s[column] for s in shapes]
    parameters = {"strip": asdict(strip), "u_fixed": list(U_FIXED),
                  "adhered_gap": ADHERED_GAP, "wall_time": trace.wall_time}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "outlines": {s["name"]: s["outline"] for s in shapes}, "table": table}


def plot(result):
    """Fig 7: the five shapes to scale (| marks X = L_c on each)."""
    fig, ax = figure(1, width=9.0, height=7.5)
    shapes = {name: {**s, "outline": result["outlines"][name]}
              for name, s in result["key"]["shapes"].items()}
    draw_shapes(ax, shapes, "Fig 7: E0 strip to scale (| marks the end of the adhesive "
                "part X = L_c)", result["key"]["force_resolution"])
    return fig


def write(result, out_dir=None):
    """Write shapes.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
