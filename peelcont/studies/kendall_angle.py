"""Force-controlled peel of a soft strip at several angles against Kendall (beyond the paper).

Scene ``kendall-angle``: the theory §3 strip with E = E0/10 = 0.2 GPa (EA = E h = 2 N/m),
600 elements, a dead force of magnitude λ at X = L at the angle α to the substrate, the
left end held horizontally (u_x(0) = 0); the reaction is the displacement δ of X = L
along the force. Angles 30°, 45°, 60°, 90°, 120° (quick mode: 45° and 90° on 300
elements with steps up to 2 nm). Kendall's plateau is neutral equilibrium: λ stands
still while the front advances, so the branch is followed by arc length; after the
first loss of stability (the force-controlled onset of peeling, located) the whole
plateau is unstable under a dead load, which is what neutral equilibrium discretised
element by element looks like.

The front is where the bottom face leaves the maximum-tension gap 5^(−1/6) r0 (the zero
of the body force, S3), found on the nodes of [0, L_c] from X = 0 upwards. The plateau
force is the median of λ while the front is in :data:`PLATEAU_WINDOW` (X_f from 30 to
60 nm: past the transient of the first 90 nm of peeling — 120° needs the longest — and
clear of the left end); a run stops once the front passes :data:`FRONT_STOP`. The
median is insensitive to the ripple of the element-by-element detachment (±0.15 % on
300 elements, ±0.01 % on 600).

References. Kendall (docs/theory.md §6), F/EA = √((1 − cos α)² + 2w/(Eh)) − (1 − cos α),
assumes an unstressed adhered part. Holding the left end makes the adhered part carry the
horizontal component F cos α (frictionless contact), pre-stretched by
ε_a = F cos α / EA. Advancing the front by dc then moves the load point by
[(1 + ε_p) − (1 + ε_a) cos α] dc (ε_p = F/EA in the peeled arm) and converts adhered
into peeled strip, ½ EA (ε_p² − ε_a²) dc; the energy balance with w dc gives

    ½ sin²α f² + (1 − cos α) f = w/(E h),   f = F/EA,

which is Kendall's at 90° and above it for smaller angles, by about
cos²α f / (2 (1 − cos α + f)) while that is small (+3.8 % at 45°, +21 % at 30° for
this soft strip: not negligible).
Both are evaluated with the thick-film w∞ of docs/theory.md §6 and with the finite-h work of
adhesion w_h (``work_of_adhesion_finite_h``, 0.08 % lower: the upper face's attraction).

Run: ``peelcont study kendall-angle [--quick]`` or ``python studies/kendall_angle.py
[--quick] [--out DIR]``; writes ``kendall-angle.csv`` (one row per angle),
``kendall-angle.json`` (with the sampled λ(X_f) curves) and ``kendall-angle.png``.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from peelcont.analytic import (kendall_force, max_tension_gap, work_of_adhesion,
                               work_of_adhesion_finite_h)
from peelcont.api import trace_scene
from peelcont.scene import load_scene
from peelcont.studies._common import figure, study_main, write_study
from peelcont.studies.pure_bending import front_position

NAME = "kendall-angle"

#: Peeling angles, degrees.
ANGLES_DEG = (30.0, 45.0, 60.0, 90.0, 120.0)
QUICK_ANGLES_DEG = (45.0, 90.0)

#: Elements and largest arc-length step (nm); None keeps the scene's (600, 1 nm).
ELEMENTS = None
MAX_STEP = None
QUICK_ELEMENTS = 300
QUICK_MAX_STEP = 2.0

#: Front positions X_f (nm, material coordinate) over which λ is the plateau force.
PLATEAU_WINDOW = (30.0, 60.0)

#: A run stops once the front has passed below this X_f, nm.
FRONT_STOP = 25.0

#: Points of each λ(X_f) curve kept for the figure.
CURVE_POINTS = 400


def held_kendall_force(E, h, w, alpha):
    """Force of the energy balance with the adhered part held at X = 0 (module docstring).

    Root of ½ sin²α f² + (1 − cos α) f = w/(Eh), written without cancellation as
    f = 2g / (√((1 − cos α)² + 2 sin²α g) + (1 − cos α)), g = w/(Eh); N/m.
    """
    g = w / (E * h)
    a = 2.0 * math.sin(0.5 * alpha) ** 2
    s = math.sin(alpha) ** 2
    return E * h * 2.0 * g / (math.sqrt(a * a + 2.0 * s * g) + a)


def peel(angle_deg, elements=None, max_step=None):
    """Trace the force-controlled branch at ``angle_deg`` until the front passes
    :data:`FRONT_STOP`; returns the branch and per-point λ, δ and X_f."""
    overrides = [f"loading.angle={angle_deg!r}"]
    if elements is not None:
        overrides.append(f"mesh.elements={elements}")
    changes = {"n_eigenvalues": 0, "locate": ("snap-off",), "state_stride": 10**6}
    if max_step is not None:
        changes["max_step"] = max_step
    scene = load_scene("kendall-angle", overrides)
    gap = max_tension_gap(scene.adhesion.r0)
    lam, delta, front = [], [], []

    def watch(stepper, p):
        lam.append(p.lam)
        delta.append(p.reaction)
        front.append(front_position(stepper.problem, p.q, p.lam, gap))
        return "front passed" if front[-1] < FRONT_STOP else None

    traced = trace_scene(scene, options=changes, until=watch)
    return traced.problem, traced.branch, np.array(lam), np.array(delta), np.array(front)


def angle_result(angle_deg, elements, max_step):
    """Plateau force of one angle against the references (a row of the table)."""
    problem, branch, lam, delta, front = peel(angle_deg, elements, max_step)
    scene = problem.scene
    E, h = scene.material.E, scene.geometry.height
    alpha = math.radians(angle_deg)
    lo, hi = PLATEAU_WINDOW
    window = (front >= lo) & (front <= hi)
    if not window.any():
        raise RuntimeError(f"α = {angle_deg}°: the front never reached X_f in {PLATEAU_WINDOW}"
                           f" ({branch.status}: {branch.message})")
    plateau = float(np.median(lam[window]))
    w_inf, w_h = work_of_adhesion(), work_of_adhesion_finite_h(h)
    kendall = kendall_force(E, h, w_inf, alpha)
    held = held_kendall_force(E, h, w_inf, alpha)
    held_h = held_kendall_force(E, h, w_h, alpha)
    so = branch.snap_off
    stride = max(1, len(lam) // CURVE_POINTS)
    return {
        "angle_deg": angle_deg, "elements": scene.mesh.elements, "E": E, "h": h,
        "plateau_force": plateau,
        "plateau_spread": float((lam[window].max() - lam[window].min()) / plateau),
        "plateau_points": int(window.sum()),
        "kendall": kendall, "plateau_over_kendall": plateau / kendall,
        "kendall_finite_h": kendall_force(E, h, w_h, alpha),
        "held": held, "plateau_over_held": plateau / held,
        "held_finite_h": held_h, "plateau_over_held_finite_h": plateau / held_h,
        "adhered_strain": plateau * math.cos(alpha) / (E * h),
        "onset_force": None if so is None else so.lam,
        "onset_over_kendall": None if so is None else so.lam / kendall,
        "points": len(branch), "newton_iterations": branch.counters.newton_iterations,
        "wall_time": branch.wall_time, "status": branch.status,
        "curve": {"front": front[::stride].tolist(), "lam": lam[::stride].tolist(),
                  "delta": delta[::stride].tolist()},
    }


def run(quick: bool = False) -> dict:
    """Plateau force per angle against Kendall and the held-end balance; key numbers."""
    angles = QUICK_ANGLES_DEG if quick else ANGLES_DEG
    elements = QUICK_ELEMENTS if quick else ELEMENTS
    max_step = QUICK_MAX_STEP if quick else MAX_STEP
    rows = [angle_result(a, elements, max_step) for a in angles]
    label = {row["angle_deg"]: f"{row['angle_deg']:g}deg" for row in rows}
    key = {
        "plateau_force": {label[r["angle_deg"]]: r["plateau_force"] for r in rows},
        "kendall": {label[r["angle_deg"]]: r["kendall"] for r in rows},
        "plateau_over_kendall": {label[r["angle_deg"]]: r["plateau_over_kendall"]
                                 for r in rows},
        "plateau_over_held_finite_h": {label[r["angle_deg"]]: r["plateau_over_held_finite_h"]
                                       for r in rows},
        "onset_over_kendall": {label[r["angle_deg"]]: r["onset_over_kendall"] for r in rows},
        "max_abs_deviation_from_held_finite_h": max(
            abs(r["plateau_over_held_finite_h"] - 1) for r in rows),
        "wall_time_total": sum(r["wall_time"] for r in rows),
    }
    columns = ("angle_deg", "elements", "plateau_force", "plateau_spread", "kendall",
               "plateau_over_kendall", "kendall_finite_h", "held", "held_finite_h",
               "plateau_over_held_finite_h", "adhered_strain", "onset_force", "points",
               "wall_time")
    table = {c: [("" if r[c] is None else r[c]) for r in rows] for c in columns}
    parameters = {"scene": "kendall-angle", "E": rows[0]["E"], "h": rows[0]["h"],
                  "angles_deg": list(angles),
                  "elements": rows[0]["elements"], "max_step": max_step,
                  "plateau_window": list(PLATEAU_WINDOW), "front_stop": FRONT_STOP}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "rows": rows, "table": table}


def plot(result):
    """λ against the front position (left) and the plateau force against α (right)."""
    rows = result["rows"]
    fig, (left, right) = figure(2, width=5.6, height=4.4)
    for i, row in enumerate(rows):
        curve = row["curve"]
        left.plot(curve["front"], np.array(curve["lam"]) / row["held_finite_h"], color=f"C{i}",
                  lw=1, label=f"α = {row['angle_deg']:g}°")
    left.axvspan(*PLATEAU_WINDOW, color="0.9", label="plateau window")
    left.axhline(1.0, color="k", lw=0.8)
    left.set(xlabel="front position X_f (nm; the front moves from L_c = 150 to 0)",
             ylabel="λ / F_held(w_h)", ylim=(0.9, 1.1), xlim=(160, 0),
             title="force along the branch")
    left.legend(fontsize="small")
    degrees = np.linspace(15.0, 150.0, 271)
    e, h = result["parameters"]["E"], result["parameters"]["h"]
    w = work_of_adhesion()

    def scaled(force, deg):  # F (1 − cos α) / w: 1 for inextensible Kendall peeling
        return force * (1 - np.cos(np.radians(deg))) / w

    right.plot(degrees, [scaled(kendall_force(e, h, w, math.radians(d)), d) for d in degrees],
               "--", color="C1", label="Kendall (docs/theory.md §6)")
    right.plot(degrees, [scaled(held_kendall_force(e, h, w, math.radians(d)), d)
                         for d in degrees], "-", color="C2", label="Kendall, adhered part held")
    right.plot([r["angle_deg"] for r in rows],
               [scaled(r["plateau_force"], r["angle_deg"]) for r in rows], "o", color="C0",
               label="beam model plateau")
    right.set(xlabel="peeling angle α (°)", ylabel="F (1 − cos α) / w∞",
              title=f"plateau force, E = {e:g} GPa")
    right.legend(fontsize="small")
    for ax in (left, right):
        ax.grid(alpha=0.3)
    return fig


def write(result, out_dir=None):
    """Write kendall-angle.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
