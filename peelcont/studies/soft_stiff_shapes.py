"""Fig 9: shapes of the stiff/weak (E/A_H = 10 E0/A_H0) and soft/strong (A_H/E = 10 A_H0/E0) strip.

Two strips of the gecko scene (docs/theory.md §3, 300 elements): stiff/weak E = 10 E0 and
soft/strong E = E0/10, both at A_H = A_H0. By the scaling identity (docs/theory.md §8,
Π(γE, A_H) = γ Π(E, A_H/γ)) the equilibrium shapes depend on E/A_H only, so these are
also the shapes of E0 with A_H = A_H0/10 and 10 A_H0, with forces scaled by 1/10 and 10.
(``adhesion-curves`` checks the identity on the force curves.)

Each strip is traced from u = 0 to its snap-off point (the Fig 8a branches), and drawn
to scale at its force peak, at its snap-off point and at u = 30, 60, 100, 150 nm where
those lie below the snap-off u (the state re-solved at exactly that u by Newton from the
nearest stable branch state).

What the figure shows: the stiff/weak strip lifts a long, gently curved arm and lets go
early (u_s ≈ 68 nm), its free end barely sliding; the soft/strong one bends sharply at
the front and peels Kendall-like, its arm nearly vertical, up to u_s ≈ 185 nm, while its
adhered part slides towards the pulled end. The sharpest bend has a radius of order the
pure-bending radius R0 = h √(E h / (24 w∞)) (docs/theory.md §6: 16.5 nm and 165 nm, in the
ratio √100 = 10 of the two strips), a little above it (the process zone spreads the bend);
reported as ``min_curvature_radius_over_R0``.

Quick mode: the stiff strip on 150 elements; the soft one on 300 (150 elements snap
early, element by element) traced only to u = 60 nm (shapes at its peak, 30 nm and the
end of the trace).

Run: ``peelcont study soft-stiff-shapes [--quick]`` or
``python studies/soft_stiff_shapes.py [--quick] [--out DIR]``; writes
``soft-stiff-shapes.csv`` (one row per shape), ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys
from dataclasses import asdict

from peelcont.analytic import pure_bending_radius, work_of_adhesion
from peelcont.studies._branches import (draw_shapes, fig8a_strip, shape_numbers,
                                        stable_part, state_at, trace_to_snap_off)
from peelcont.studies._common import figure, study_main, write_study

NAME = "soft-stiff-shapes"

#: The two strips (E/E0 = 10 and 1/10 at A_H0); quick: see the module docstring.
STRIPS = {"stiff/weak": fig8a_strip(10.0), "soft/strong": fig8a_strip(0.1)}
QUICK_STRIPS = {"stiff/weak": fig8a_strip(10.0, 150),
                "soft/strong": fig8a_strip(0.1, 300, lambda_max=60.0)}

#: Lifts of the re-solved shapes, nm (those below a strip's last stable u).
U_SHAPES = (30.0, 60.0, 100.0, 150.0)

#: A fixed lift this close to the peak or the end of the trace is skipped, nm.
MIN_SEPARATION = 3.0


def strip_shapes(trace) -> dict:
    """The shapes of one traced strip (module docstring), name → ``shape_numbers``."""
    problem, branch = trace.problem, trace.branch
    last = stable_part(branch)
    peak = max((sp for sp in branch.special("reaction-max") if sp.index < last),
               key=lambda sp: sp.reaction)  # the highest of the located maxima
    snap = branch.snap_off
    end = (("snap-off", snap.state, snap.lam) if snap is not None
           else ("end of trace", branch.state(last), float(branch.lam[last])))
    states = [("peak", peak.state, peak.lam), end]
    for u in U_SHAPES:
        if all(abs(u - lam) >= MIN_SEPARATION for _, _, lam in states) and u < end[2]:
            states.append((f"u={u:g}", state_at(problem, branch, u, 0, last).q, u))
    states.sort(key=lambda s: s[2])
    return {name: shape_numbers(problem, q, lam, name) for name, q, lam in states}


def run(quick: bool = False) -> dict:
    """Trace both strips and describe their shapes."""
    strips = QUICK_STRIPS if quick else STRIPS
    key, outlines, table = {}, {}, {c: [] for c in (
        "strip", "E_over_E0", "shape", "u", "P", "end_rotation_deg", "peel_front_X",
        "free_end_x", "min_curvature_radius", "arm_statics_max")}
    for label, strip in strips.items():
        trace = trace_to_snap_off(strip)
        shapes = strip_shapes(trace)
        R0 = pure_bending_radius(strip.E, trace.problem.h, work_of_adhesion(strip.hamaker))
        snap = trace.branch.snap_off
        key[label] = {
            "E_over_E0": strip.E_ratio, "A_H_over_A_H0": strip.A_ratio,
            "peak_force": trace.branch.peak_reaction, "peak_u": trace.branch.peak_lambda,
            "snap_off_u": None if snap is None else snap.lam,
            "pure_bending_radius": R0,
            "min_curvature_radius_over_R0": {n: s["min_curvature_radius"] / R0
                                             for n, s in shapes.items()},
            "arm_statics_max": max(max(s["arm_statics"].values()) for s in shapes.values()),
            "shapes": {n: {k: v for k, v in s.items() if k not in ("outline", "name")}
                       for n, s in shapes.items()},
        }
        outlines[label] = {n: s["outline"] for n, s in shapes.items()}
        for n, s in shapes.items():
            table["strip"].append(label)
            table["E_over_E0"].append(strip.E_ratio)
            table["shape"].append(n)
            for column in ("u", "P", "end_rotation_deg", "peel_front_X", "free_end_x",
                           "min_curvature_radius"):
                table[column].append(s[column])
            table["arm_statics_max"].append(max(s["arm_statics"].values()))
    parameters = {"strips": {label: asdict(s) for label, s in strips.items()},
                  "u_shapes": list(U_SHAPES)}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "outlines": outlines, "table": table}


def plot(result):
    """Fig 9: the stiff/weak strip (left) and the soft/strong one (right), to scale."""
    fig, axes = figure(2, width=6.5, height=6.0)
    for ax, (label, numbers) in zip(axes, result["key"].items()):
        shapes = {n: {**s, "outline": result["outlines"][label][n]}
                  for n, s in numbers["shapes"].items()}
        draw_shapes(ax, shapes, f"{label}: E = {numbers['E_over_E0']:g} E0, A_H = A_H0 "
                    f"(| marks X = L_c)")
    return fig


def write(result, out_dir=None):
    """Write soft-stiff-shapes.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
