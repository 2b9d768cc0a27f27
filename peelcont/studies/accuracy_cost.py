"""Accuracy against cost: mesh, adhesion quadrature, step length and tolerance of the gecko run.

The reference problem (scene ``gecko``, E = E0, docs/theory.md §3) traced from u = 0 to its
snap-off point (``stop = "snap-off"``), with three results: the peak force, the snap-off
displacement u_s and the peeling work W_peel = ∫ P du up to u_s (docs/theory.md §8). One
knob is varied at a time from the scene's settings (300 elements, 4 adhesion Gauss points,
max_step = 50, max_lambda_step = 0.25 nm, tolerance = 1e-8), with the eigenvalue report
off (stability and the snap-off point come from the inertia of the LDLᵀ factorization):

- elements: 50 … 2400 (:data:`ELEMENTS`);
- adhesion Gauss points per element: 1, 2, 4, 8;
- max_lambda_step (the Δu cap, 400 nm = λ_max: none), and max_step without that cap;
- the Newton tolerance, 1e-6 … 1e-12; the engine's location tolerance of special points
  (arc length, 1e-3 … 1e-12) and its reaction-resolution tolerance (3e-3 … 3e-7), which
  a scene does not set;
- the number of lowest eigenvalues reported at each point, 0, 1, 3 (cost only);

plus a grid of the cheap end (100 … 300 elements × 1, 2, 4 Gauss points × the scene's
or long steps), since errors of several knobs add or cancel. Quick mode: 300, 600 and
1200 elements, the Gauss points, two tolerances, two step lengths and a small grid, all
with long steps (which change none of the three results, as the full study shows).

Reference: the runs on 600, 1200 and 2400 elements (quick: 300, 600, 1200). Where the
successive differences shrink with an observed order log2(d1/d2) within 0.5 of the
formal order 2 (linear elements, midpoint rule), the reference is the Richardson
extrapolation Q* = Q_2400 − d2/3; otherwise Q_2400 itself. The error of a run is
|Q − Q*| / |Q*|, the largest of the three its "error". A run that fails or misses the
snap-off point has no error and is drawn as failed.

Wall time is ``branch.wall_time`` (the continuation alone, kernels compiled before):
the median of :data:`REPEATS` runs for runs shorter than :data:`REPEAT_BELOW` seconds,
repeated in rounds over all settings so that a change of the shared machine's load does
not bias a few of them. The cheapest settings with every error below :data:`ACCURACY`
= 0.1 % are the fastest such run of all the study's runs; runs within :data:`TIE` of
its time are listed with it, since timing noise cannot separate them.

Only the mesh and the adhesion quadrature change the three results: peak and snap-off
are located special points and the work is a Hermite integral with the energy identity
as its check, so step lengths and tolerances (down to the failure of a loose Newton
tolerance) change only the cost.

Run: ``peelcont study accuracy-cost [--quick]`` or ``python studies/accuracy_cost.py
[--quick] [--out DIR]``; writes ``accuracy-cost.csv`` (one row per setting),
``accuracy-cost.json`` (reference, recommendation, per-axis summaries) and
``accuracy-cost.png`` (convergence in the mesh and the Pareto plot).
"""

from __future__ import annotations

import math
import statistics
import sys

import numpy as np

from peelcont import api
from peelcont.defaults import CONTINUATION_DEFAULTS
from peelcont.scene import load_scene
from peelcont.studies._common import figure, study_main, write_study

NAME = "accuracy-cost"

#: The three results and their labels.
QUANTITIES = ("peak_force", "snap_off_u", "peeling_work")

#: The scene's settings (the knobs varied here), with the eigenvalue report off, and the
#: engine's own default of the location tolerance, which a scene does not set.
BASE = {"elements": 300, "gauss_points": 4, "max_step": 50.0, "max_lambda_step": 0.25,
        "tolerance": 1e-8, "eigenvalues": 0, "location_tolerance": 1e-10,
        "reaction_tolerance": CONTINUATION_DEFAULTS["reaction_tolerance"]}
#: Long steps: no Δu cap (λ_max = 400 nm) and arc-length steps up to 20 nm.
LONG_STEPS = {"max_step": 20.0, "max_lambda_step": 400.0}
QUICK_BASE = BASE | LONG_STEPS

#: Scene defaults as shipped (what ``peelcont run gecko`` does), for comparison.
SCENE_DEFAULT = BASE | {"eigenvalues": 3}

ELEMENTS = (50, 100, 150, 200, 300, 400, 600, 800, 1200, 1600, 2400)
QUICK_ELEMENTS = (300, 600, 1200)

#: The doubling meshes of the reference (module docstring), the last one the finest.
REFERENCE_ELEMENTS = (600, 1200, 2400)
QUICK_REFERENCE_ELEMENTS = (300, 600, 1200)

#: One knob at a time: axis → values (applied on top of the base settings).
AXES = {
    "gauss_points": (1, 2, 4, 8),
    "max_lambda_step": (0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 400.0),
    "max_step": (0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0),
    "tolerance": (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12),
    "location_tolerance": (1e-3, 1e-5, 1e-7, 1e-10, 1e-12),
    "reaction_tolerance": (3e-3, 3e-4, 3e-5, 3e-6, 3e-7),
    "eigenvalues": (0, 1, 3),
}
QUICK_AXES = {
    "gauss_points": (1, 2, 4, 8),
    "max_step": (2.0, 20.0),
    "tolerance": (1e-8, 1e-10),
}
#: Settings shared by the max_step axis (the Δu cap would otherwise bind first).
AXIS_CONTEXT = {"max_step": {"max_lambda_step": 400.0}}

#: The grid of the cheap end: elements × Gauss points × step settings.
GRID = {"elements": (100, 150, 200, 300), "gauss_points": (1, 2, 4),
        "steps": ({}, LONG_STEPS)}
QUICK_GRID = {"elements": (150, 300), "gauss_points": (2, 4), "steps": ({},)}

#: Every error below this counts as accurate.
ACCURACY = 1e-3

#: Formal order of the mesh convergence, and how far the observed order may stray from it.
ORDER = 2.0
ORDER_SLACK = 0.5

#: Runs within this fraction of the cheapest one's time count as ties (timing noise of a
#: shared machine, measured: ±20 % between identical runs).
TIE = 0.2

#: Repeats of runs shorter than REPEAT_BELOW seconds (median reported).
REPEATS = 3
QUICK_REPEATS = 1
REPEAT_BELOW = 3.0


def _overrides(setting):
    return [f"mesh.elements={setting['elements']}",
            f"adhesion.gauss_points={setting['gauss_points']}",
            f"continuation.max_step={setting['max_step']!r}",
            f"continuation.max_lambda_step={setting['max_lambda_step']!r}",
            f"continuation.tolerance={setting['tolerance']!r}",
            'continuation.stop="snap-off"']


class Measurement:
    """One setting's scene, its results and its wall times (of the continuation alone:
    each trace builds its problem and compiles, or loads, the kernels before its clock
    starts)."""

    def __init__(self, setting):
        self.setting = setting
        self.scene = load_scene("gecko", _overrides(setting))
        self.options = {"n_eigenvalues": setting["eigenvalues"],
                        "location_tolerance": setting["location_tolerance"],
                        "reaction_tolerance": setting["reaction_tolerance"],
                        "state_stride": 10**6}
        self.times = []
        self.result = None

    def trace(self):
        """Trace the gecko branch to snap-off once more; keeps the first run's results."""
        branch = api.trace(self.scene, options=self.options)
        self.times.append(branch.wall_time)
        if self.result is None:
            self.result = _results(branch)
        return self

    @property
    def repeatable(self):
        """Short and successful: worth timing again."""
        return self.result["status"] == "finished" and self.times[0] < REPEAT_BELOW

    def row(self):
        return {**self.setting, **self.result, "wall_time": statistics.median(self.times),
                "wall_time_min": min(self.times), "wall_times": list(self.times)}


def _results(branch):
    so = branch.snap_off
    ok = branch.status == "finished" and so is not None
    return {
        "status": branch.status if branch.status != "finished" or ok else "no snap-off",
        "message": branch.message,
        "peak_force": branch.peak_reaction if ok else None,
        "snap_off_u": so.lam if ok else None,
        "peeling_work": branch.peeling_work if ok else None,
        "peeling_work_energy": branch.peeling_work_energy if ok else None,
        "work_relative_difference": branch.work_relative_difference if ok else None,
        "points": len(branch), "newton_iterations": branch.counters.newton_iterations,
        "rejected_steps": branch.counters.rejected_steps,
    }


def measure_all(settings, repeats):
    """Measure every setting once, then time the short ones again in further rounds
    over all settings, so that a change of the machine's load spreads over all of them
    instead of biasing the few measured while it lasted."""
    measured = [Measurement(s).trace() for s in settings]
    for _ in range(repeats - 1):
        for m in measured:
            if m.repeatable:
                m.trace()
    return [m.row() for m in measured]


def richardson(runs):
    """Reference values from three runs on doubling meshes (module docstring)."""
    reference = {}
    for q in QUANTITIES:
        a, b, c = (r[q] for r in runs)
        d1, d2 = a - b, b - c
        order = math.log2(d1 / d2) if d1 * d2 > 0 else None
        clean = order is not None and abs(order - ORDER) <= ORDER_SLACK
        value = c - d2 / (2.0**ORDER - 1.0) if clean else c
        reference[q] = {"value": value, "finest": c, "observed_order": order,
                        "method": "richardson" if clean else "finest",
                        "correction": abs(value - c) / abs(value),
                        "meshes": [r["elements"] for r in runs]}
    return reference


def with_errors(run, reference):
    """``run`` with its relative errors against ``reference`` (None if it failed)."""
    out = dict(run)
    errors = []
    for q in QUANTITIES:
        ref = reference[q]["value"]
        e = None if run[q] is None else abs(run[q] - ref) / abs(ref)
        out[f"error_{q}"] = e
        errors.append(e)
    out["error"] = None if None in errors else max(errors)
    return out


def pareto_front(runs):
    """The runs no other run beats in both wall time and error, by increasing time."""
    ok = sorted((r for r in runs if r["error"] is not None),
                key=lambda r: (r["wall_time"], r["error"]))
    front, best = [], math.inf
    for r in ok:
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def _label(setting, base):
    changed = [f"{k}={v:g}" for k, v in setting.items()
               if k in BASE and setting[k] != base[k]]
    return ", ".join(changed) or "base"


def run(quick: bool = False) -> dict:
    """Every setting of the study, the reference, errors, Pareto front and recommendation."""
    base = QUICK_BASE if quick else BASE
    repeats = QUICK_REPEATS if quick else REPEATS
    elements = QUICK_ELEMENTS if quick else ELEMENTS
    axes = QUICK_AXES if quick else AXES
    grid = QUICK_GRID if quick else GRID
    plan = []  # (axis, setting) in the order of the table

    def add(setting, axis):
        plan.append((axis, setting))

    for n in elements:
        add(base | {"elements": n}, "elements")
    for axis, values in axes.items():
        for v in values:
            add(base | AXIS_CONTEXT.get(axis, {}) | {axis: v}, axis)
    for n in grid["elements"]:
        for g in grid["gauss_points"]:
            for steps in grid["steps"]:
                add(base | steps | {"elements": n, "gauss_points": g}, "grid")
    if not quick:
        add(SCENE_DEFAULT, "scene default")
    unique = {tuple(sorted(s.items())): s for _, s in plan}
    rows = dict(zip(unique, measure_all(list(unique.values()), repeats)))
    runs = [dict(rows[tuple(sorted(s.items()))], axis=axis, label=_label(s, base))
            for axis, s in plan]

    meshes = QUICK_REFERENCE_ELEMENTS if quick else REFERENCE_ELEMENTS
    finest = [next(r for r in runs if r["axis"] == "elements" and r["elements"] == n)
              for n in meshes]
    if any(r["peak_force"] is None for r in finest):
        raise RuntimeError("a reference run failed: " + "; ".join(r["message"] for r in finest))
    reference = richardson(finest)
    runs = [with_errors(r, reference) for r in runs]

    accurate = [r for r in runs if r["error"] is not None and r["error"] < ACCURACY]
    cheapest = min(accurate, key=lambda r: r["wall_time"]) if accurate else None
    near = [] if cheapest is None else sorted(
        {r["label"]: r for r in accurate
         if r["wall_time"] <= (1 + TIE) * cheapest["wall_time"]}.values(),
        key=lambda r: r["wall_time"])
    base_run = next(r for r in runs if r["axis"] == "elements"
                    and r["elements"] == base["elements"])
    default_run = next((r for r in runs if r["axis"] == "scene default"), base_run)

    def cheapest_on(axis):
        ok = [r for r in runs if r["axis"] == axis and r["error"] is not None
              and r["error"] < ACCURACY]
        return None if not ok else min(ok, key=lambda r: r["wall_time"])

    def summary(r):
        if r is None:
            return None
        return {k: r[k] for k in ("label", *BASE, "error", *(f"error_{q}" for q in QUANTITIES),
                                  "wall_time", "points")}

    by_axis = {}
    for axis in ("elements", *axes):
        rows = [r for r in runs if r["axis"] == axis]
        knob = "elements" if axis == "elements" else axis
        by_axis[axis] = {"values": [r[knob] for r in rows],
                         "error": [r["error"] for r in rows],
                         "wall_time": [r["wall_time"] for r in rows],
                         "status": [r["status"] for r in rows],
                         "cheapest_accurate": summary(cheapest_on(axis))}

    work_ok = [r["work_relative_difference"] for r in runs
               if r["work_relative_difference"] is not None]
    key = {
        "reference": {q: reference[q]["value"] for q in QUANTITIES},
        "reference_method": {q: reference[q]["method"] for q in QUANTITIES},
        "observed_order": {q: reference[q]["observed_order"] for q in QUANTITIES},
        "reference_correction": {q: reference[q]["correction"] for q in QUANTITIES},
        "accuracy": ACCURACY,
        "cheapest_accurate": summary(cheapest),
        "as_cheap_within_timing_noise": [r["label"] for r in near if r is not cheapest],
        "base": summary(base_run),
        "scene_default": summary(default_run),
        "speedup_of_cheapest_over_scene_default": (
            None if cheapest is None else default_run["wall_time"] / cheapest["wall_time"]),
        "failed": [r["label"] for r in runs if r["error"] is None],
        "max_work_identity_difference": max(work_ok) if work_ok else None,
        "runs": len(unique),
    }
    columns = ("axis", "label", *BASE, "status", *QUANTITIES, "error_peak_force",
               "error_snap_off_u", "error_peeling_work", "error", "work_relative_difference",
               "points", "newton_iterations", "rejected_steps", "wall_time", "wall_time_min")
    # CSV cells must be numbers or text: a failed run's missing values become "".
    table = {c: [("" if r[c] is None else r[c]) for r in runs] for c in columns}
    parameters = {"scene": "gecko", "base": base, "elements": list(elements),
                  "axes": {k: list(v) for k, v in axes.items()},
                  "grid": {"elements": list(grid["elements"]),
                           "gauss_points": list(grid["gauss_points"]),
                           "steps": [s or "base" for s in grid["steps"]]},
                  "repeats": repeats, "repeat_below": REPEAT_BELOW, "accuracy": ACCURACY}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "reference": reference, "by_axis": by_axis,
            "pareto": [summary(r) for r in pareto_front(runs)], "runs": runs, "table": table}


def plot(result):
    """Errors against the number of elements (left) and error against wall time (right)."""
    runs, key = result["runs"], result["key"]
    fig, (left, right) = figure(2, width=6.0, height=5.2)
    mesh = [r for r in runs if r["axis"] == "elements" and r["error"] is not None]
    n = np.array([r["elements"] for r in mesh], dtype=float)
    for q, marker in zip(QUANTITIES, "osd"):
        left.loglog(n, [max(r[f"error_{q}"], 1e-12) for r in mesh], marker + "-", ms=4,
                    label=q.replace("_", " "))
    guide = n[n >= 150]
    if guide.size:
        left.loglog(guide, 2e-4 * (guide / 300.0) ** -2, "k:", lw=1, label="∝ n⁻²")
    left.axhline(ACCURACY, color="r", lw=0.8, ls="--", label="0.1 %")
    left.set(xlabel="elements", ylabel="relative error against the reference",
             title="mesh convergence (E = E0, to snap-off)")
    left.legend(fontsize="small")
    twin = left.twinx()
    twin.loglog(n, [r["wall_time"] for r in mesh], color="0.6", lw=1, ls="--")
    twin.set_ylabel("wall time (s), dashed grey", color="0.5")

    axes = list(dict.fromkeys(r["axis"] for r in runs))
    top = 1.0
    for i, axis in enumerate(axes):
        ok = [r for r in runs if r["axis"] == axis and r["error"] is not None]
        bad = [r for r in runs if r["axis"] == axis and r["error"] is None]
        color = f"C{i}"
        right.loglog([r["wall_time"] for r in ok], [max(r["error"], 1e-9) for r in ok], "o",
                     color=color, ms=4, alpha=0.8, label=axis.replace("_", " "))
        if bad:
            right.loglog([r["wall_time"] for r in bad], [top] * len(bad), "x", color=color,
                         ms=7, label=f"{axis.replace('_', ' ')}: failed")
    front = result["pareto"]
    right.step([r["wall_time"] for r in front], [max(r["error"], 1e-9) for r in front], "k-",
               where="post", lw=0.8, label="Pareto front")
    right.axhline(ACCURACY, color="r", lw=0.8, ls="--")
    for name, marker in (("scene_default", "*"), ("cheapest_accurate", "P")):
        r = key[name]
        if r is not None and r["error"] is not None:
            right.loglog(r["wall_time"], r["error"], marker, color="k", ms=12, mfc="none",
                         label=f"{name.replace('_', ' ')}: {r['label']}")
    right.set(xlabel="wall time of the continuation (s)", ylabel="largest relative error",
              title="what accuracy costs")
    handles, labels = right.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize="small")
    for ax in (left, right):
        ax.grid(alpha=0.3, which="both")
    return fig


def write(result, out_dir=None):
    """Write accuracy-cost.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
