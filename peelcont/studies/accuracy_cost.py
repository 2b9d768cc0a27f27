"""Accuracy against cost across stiffness: mesh, quadrature, step caps, tolerance and cutoff.

The gecko strip (docs/theory.md §3) at E/E0 = 1/30, 1, 100 and 1e6 (E0 the scene's E),
traced from u = 0 to its snap-off point (``continuation.stop = "snap-off"``), with three
results: the peak force, the snap-off displacement u_s and the peeling work
W_peel = ∫ P du up to u_s (docs/theory.md §8).

**Shipped default.** The scene ``gecko`` as shipped, with only E and the stop changed: the
knobs below are read from the loaded scene (which takes the continuation defaults of
:mod:`peelcont.defaults`), never restated here. Its row is named "shipped default" in the
table and the figure.

**Base.** The knobs are varied one at a time from the shipped default, except where the
shipped mesh cannot resolve the process zone at that stiffness
(:func:`peelcont.model.adequacy.check_mesh`, docs/mesh.md): there a coarse mesh gives a
different branch (E/E0 = 1/30 on 300 elements snaps off early), and the other knobs are
varied from the shipped default with ``mesh.elements = "auto"`` instead.

**Knobs** (:data:`AXES`, fewer values at E/E0 = 1/30 where every run costs the most:
:data:`LEAN_AXES`; values equal to the base are not repeated):

- ``mesh.elements``: the shipped count, ``"auto"`` (the rule's count for the scene's
  ``mesh.target_error``), the rule's counts for other targets and multiples of the
  ``"auto"`` count (:data:`MESH`, :func:`mesh_values`);
- ``adhesion.gauss_points``; the Δu cap ``continuation.max_lambda_step`` (λ_max = 400 nm:
  none); ``continuation.max_step`` without the Δu cap; the Newton
  ``continuation.tolerance``; ``adhesion.cutoff`` (docs/cutoff.md: fold curves refuse a
  cutoff, branches run with it); ``continuation.eigenvalues`` (cost only: stability and
  the snap-off point come from the inertia of the LDLᵀ factorization).

**Combined settings.** Knobs whose errors add or cancel are not independent, so for each
stiffness and target error ε the study also measures the cheapest mesh meeting ε
combined with every other knob's fastest value that, alone, moved no result by more
than ε/4 against the base and ran faster than it in the first round
(:func:`combined_setting`); a combination is recommended only on its own measured
error and its own times.

**Reference.** Per stiffness, three doubling meshes ending at the rule's count for
:data:`REFERENCE_TARGET` (rounded up to a multiple of 16, at most
:data:`MAX_REFERENCE_ELEMENTS`), traced once with the Newton tolerance
:data:`REFERENCE_TOLERANCE`, the other knobs as shipped. Where the successive
differences shrink with an observed order log2(d1/d2) within :data:`ORDER_SLACK` of
the formal order 2 (linear elements, midpoint rule), the reference is the Richardson
extrapolation Q* = Q_f + d2/3 (d2 = Q_f − Q_m, the change from the middle mesh to the
finest) and its uncertainty δ = |d2|/3; otherwise Q_f itself with δ = |d2| (the last
change, a bound for convergence of order at least one). A coarsest
mesh with fewer than :data:`REFERENCE_ZONE_FACTOR` times the elements the process zone
needs is outside the asymptotic range and is dropped (the reference is then the finest
of the other two). The cap bounds the study's time. The error of a run is |Q − Q*|/|Q*|,
its largest over the three results its "error"; a run *meets* ε when every result's
error plus its reference's δ is at most ε, so a target the reference cannot resolve is
met by nothing, and said so.

**Timing.** ``branch.wall_time`` (the continuation alone; building the problem and
loading the compiled kernels precede its clock). Every setting is traced :data:`REPEATS`
times: once for its results (a combined setting right after the first round), then in
rounds over all settings of all stiffnesses (A, B, C, …, A, B, C, …), so a change of
the shared machine's load spreads over all of them; the median is the time, min–max
its spread (and the quartiles, in the files). Short settings (first run below
:data:`SHORT_TIME`) are traced :data:`SHORT_REPEATS` times. Settings meeting ε whose
median is at most the cheapest one's upper quartile are listed as ties: timing noise
cannot order them. A run that fails (or ends without a
snap-off point) has no error; it is timed once, listed and drawn apart as failed.

Run: ``peelcont study accuracy-cost [--quick]`` or ``python studies/accuracy_cost.py
[--quick] [--out DIR]``; writes ``accuracy-cost.csv`` (one row per setting and
stiffness), ``accuracy-cost.json`` (references, recommendations, Pareto fronts),
``accuracy-cost-recommendation.csv``, ``accuracy-cost.md`` (the recommendation as a
markdown table) and ``accuracy-cost.png`` (error against time per stiffness). Quick mode
(the test suite's, seconds): E/E0 = 100 only, coarse reference meshes, a few knobs.
"""

from __future__ import annotations

import contextlib
import logging
import math
import statistics
import sys
import time
from fractions import Fraction

import numpy as np

from peelcont import api
from peelcont.io import atomic_write_text
from peelcont.model.adequacy import check_mesh, elements_for
from peelcont.scene import load_scene
from peelcont.studies._common import output_dir, study_main, write_csv, write_study

NAME = "accuracy-cost"
SCENE = "gecko"

#: The three results.
QUANTITIES = ("peak_force", "snap_off_u", "peeling_work")

#: Stiffness ratios E/E0 of the study (E0 the scene's E), and of its quick mode.
RATIOS = (1 / 30, 1.0, 100.0, 1e6)
QUICK_RATIOS = (100.0,)

#: Target errors of the recommendation.
TARGETS = (1e-2, 1e-3, 1e-4)

#: Knob → scene key.
KNOBS = {"elements": "mesh.elements", "gauss_points": "adhesion.gauss_points",
         "max_step": "continuation.max_step",
         "max_lambda_step": "continuation.max_lambda_step",
         "tolerance": "continuation.tolerance", "cutoff": "adhesion.cutoff",
         "eigenvalues": "continuation.eigenvalues"}

#: One knob at a time: axis → values (on top of the base; the mesh: :func:`mesh_values`).
AXES = {
    "gauss_points": (1, 2, 8),
    "max_lambda_step": (1.0, 5.0, 400.0),
    "max_step": (2.0, 10.0),
    "tolerance": (1e-6, 1e-7, 1e-10, 1e-12),
    "cutoff": (2.0, 5.0, 10.0),
    "eigenvalues": (0, 1),
}
#: The soft strip's runs cost the most (a finer mesh, more points, more Newton
#: iterations per point): fewer values at :data:`LEAN_RATIOS`.
LEAN_RATIOS = (1 / 30,)
LEAN_AXES = {
    "gauss_points": (2,),
    "max_lambda_step": (400.0,),
    "tolerance": (1e-6, 1e-10),
    "cutoff": (5.0, 10.0),
    "eigenvalues": (0,),
}
QUICK_AXES = {
    "gauss_points": (1, 2, 8),
    "max_lambda_step": (400.0,),
    "tolerance": (1e-6,),
    "cutoff": (10.0,),
    "eigenvalues": (0,),
}
#: Settings shared by an axis (the Δu cap would otherwise bind before max_step).
AXIS_CONTEXT = {"max_step": {"max_lambda_step": 400.0}}

#: Mesh axis: the rule's counts for these targets, and these multiples of "auto".
MESH = {"targets": (1e-2, 1e-4), "factors": (0.5, 2.0)}
LEAN_MESH = {"targets": (1e-4,), "factors": (1.5,)}
QUICK_MESH = {"targets": (1e-2,), "factors": ()}

#: Reference meshes: the rule's count for this target, at most this many elements.
REFERENCE_TARGET = 2e-5
MAX_REFERENCE_ELEMENTS = 3200
QUICK_REFERENCE_TARGET = 1e-4
QUICK_MAX_REFERENCE_ELEMENTS = 600
#: The coarsest reference mesh resolves the process zone this many times over (the
#: asymptotic range; just adequate meshes still trace a rough path), or is dropped.
REFERENCE_ZONE_FACTOR = 2.0
#: Newton tolerance of the reference runs.
REFERENCE_TOLERANCE = 1e-10

#: Formal order of the mesh convergence, and how far the observed order may stray from it.
ORDER = 2.0
ORDER_SLACK = 0.5

#: Timed runs of every setting (the median is reported), and of the settings whose first
#: run took less than SHORT_TIME seconds (their relative noise is the largest).
REPEATS = 3
SHORT_REPEATS = 7
SHORT_TIME = 1.0
QUICK_REPEATS = 3
QUICK_SHORT_REPEATS = 3

#: A knob joins a combined setting when, alone, it moves no result by more than this
#: fraction of the target error against the base.
COMBINE_SHARE = 0.25

SHIPPED = "shipped default"


# --- settings ------------------------------------------------------------------------

def shipped_default() -> dict:
    """The knobs of the scene as shipped (read from the loaded scene, its continuation
    section defaulting to :mod:`peelcont.defaults`)."""
    scene = load_scene(SCENE)
    a, c = scene.adhesion, scene.continuation
    return {"elements": scene.mesh.elements, "gauss_points": a.gauss_points,
            "max_step": c.max_step, "max_lambda_step": c.max_lambda_step,
            "tolerance": c.tolerance, "cutoff": a.cutoff, "eigenvalues": c.eigenvalues}


def e0() -> float:
    """E0: the scene's Young's modulus [GPa]."""
    return load_scene(SCENE).material.E


def ratio_label(ratio: float) -> str:
    """``1/30``, ``1``, ``100``, ``1e+06``: E/E0 as written in the tables."""
    if ratio < 1:
        f = Fraction(ratio).limit_denominator(1000)
        return f"{f.numerator}/{f.denominator}"
    return f"{ratio:g}"


def overrides(ratio: float, setting: dict, shipped: dict) -> dict:
    """Scene overrides of ``setting`` at E = ratio·E0: E, the stop, and every knob that
    differs from the shipped default."""
    out = {"material.E": ratio * e0(), "continuation.stop": "snap-off"}
    for knob, key in KNOBS.items():
        if setting[knob] != shipped[knob]:
            out[key] = setting[knob]
    return out


def _fmt(value) -> str:
    return value if isinstance(value, str) else f"{value:g}"


def label(setting: dict, shipped: dict, elements: int | None = None) -> str:
    """The setting as its differences from the shipped default ("shipped default" if none).

    ``elements``: the resolved count of ``"auto"``, shown beside it.
    """
    names = {"elements": "n", "gauss_points": "gauss", "max_step": "max_step",
             "max_lambda_step": "Δu cap", "tolerance": "tol", "cutoff": "cutoff",
             "eigenvalues": "eig"}
    parts = []
    for knob, name in names.items():
        v = setting[knob]
        if v == shipped[knob]:
            continue
        if knob == "elements" and v == "auto":
            parts.append(f"n=auto ({elements})" if elements else "n=auto")
        elif knob == "max_lambda_step" and v >= 400.0:
            parts.append("no Δu cap")
        elif knob == "cutoff":
            parts.append(f"cutoff {v:g} nm")
        else:
            parts.append(f"{name}={_fmt(v)}")
    return ", ".join(parts) or SHIPPED


def _round4(n: float) -> int:
    """``n`` rounded up to a multiple of 4 (L_c = 3L/4 on a node)."""
    return max(4, 4 * math.ceil(n / 4 - 1e-9))


def axes_for(ratio: float, quick: bool = False) -> tuple[dict, dict]:
    """The knob axes and the mesh plan (:data:`MESH`) at one stiffness."""
    if quick:
        return QUICK_AXES, QUICK_MESH
    if any(math.isclose(ratio, r) for r in LEAN_RATIOS):
        return LEAN_AXES, LEAN_MESH
    return AXES, MESH


def mesh_values(scene, shipped: dict, plan: dict) -> list:
    """The mesh axis at one stiffness: shipped, "auto", the rule's counts for
    ``plan["targets"]`` and ``plan["factors"]`` × the "auto" count."""
    auto = elements_for(scene)
    values = [shipped["elements"], "auto"]
    for t in plan["targets"]:
        values.append(elements_for(scene, t))
    for f in plan["factors"]:
        values.append(_round4(f * auto))
    ints = sorted({v for v in values if v != "auto" and v != auto})
    return ints + ["auto"]


def reference_meshes(scene, quick: bool = False) -> list[int]:
    """Doubling meshes of the reference (module docstring), the finest last."""
    target = QUICK_REFERENCE_TARGET if quick else REFERENCE_TARGET
    cap = QUICK_MAX_REFERENCE_ELEMENTS if quick else MAX_REFERENCE_ELEMENTS
    finest = min(16 * math.ceil(elements_for(scene, target) / 16), cap)
    meshes = [finest // 4, finest // 2, finest]
    if meshes[0] < REFERENCE_ZONE_FACTOR * check_mesh(scene).elements_needed:
        meshes = meshes[1:]
    return meshes


def base_setting(scene_shipped, shipped: dict) -> tuple[dict, str]:
    """The setting the knobs vary from, and why (module docstring)."""
    mesh = check_mesh(scene_shipped)
    if mesh.adequate:
        return dict(shipped), SHIPPED
    return shipped | {"elements": "auto"}, (
        f"{SHIPPED} with mesh.elements = \"auto\": the shipped {shipped['elements']} "
        f"elements resolve the process zone with {mesh.elements_per_zone:.2g} elements "
        f"(at least 6 needed)")


# --- measuring -----------------------------------------------------------------------

class _Collect(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages = []

    def emit(self, record):
        self.messages.append(record.getMessage())


@contextlib.contextmanager
def collected_warnings():
    """The package's warnings during the block, collected instead of printed (a study
    traces every setting several times; each row keeps its run's warnings)."""
    logger = logging.getLogger("peelcont")
    handler, propagate = _Collect(), logger.propagate
    logger.addHandler(handler)
    logger.propagate = False
    try:
        yield handler.messages
    finally:
        logger.removeHandler(handler)
        logger.propagate = propagate


class Measurement:
    """One setting at one stiffness: its scene, its first run's results, its wall times."""

    def __init__(self, ratio, setting, shipped, options=None):
        self.ratio = ratio
        self.setting = dict(setting)
        self.scene = load_scene(SCENE, overrides(ratio, setting, shipped))
        self.options = options
        self.times = []
        self.result = None

    def trace(self):
        """Trace to snap-off once more; the first run's results are kept."""
        with collected_warnings() as warnings:
            branch = api.trace(self.scene, options=self.options)
        self.times.append(branch.wall_time)
        if self.result is None:
            self.result = results(branch) | {"warnings": list(dict.fromkeys(warnings))}
        return self

    @property
    def ok(self) -> bool:
        return self.result is not None and self.result["status"] == "finished"

    @property
    def short(self) -> bool:
        return bool(self.times) and self.times[0] < SHORT_TIME

    def row(self) -> dict:
        mesh = check_mesh(self.scene)
        times = self.times
        return {"E_ratio": self.ratio, "E_ratio_label": ratio_label(self.ratio),
                **self.setting, "elements_resolved": self.scene.elements,
                "elements_per_zone": mesh.elements_per_zone, "mesh_adequate": mesh.adequate,
                "rule_error_estimate": mesh.estimated_error, **self.result,
                "wall_time": statistics.median(times), "wall_time_min": min(times),
                "wall_time_max": max(times),
                "wall_time_q1": float(np.percentile(times, 25)),
                "wall_time_q3": float(np.percentile(times, 75)), "repeats": len(times),
                "wall_times": list(times)}


def results(branch) -> dict:
    """The three results of a traced branch (None where it failed), and its counters."""
    so = branch.snap_off
    ok = branch.status == "finished" and so is not None
    return {
        "status": "finished" if ok else (branch.status if branch.status != "finished"
                                         else "no snap-off"),
        "message": branch.message,
        "peak_force": branch.peak_reaction if ok else None,
        "snap_off_u": so.lam if ok else None,
        "peeling_work": branch.peeling_work if ok else None,
        "work_relative_difference": branch.work_relative_difference if ok else None,
        "points": len(branch), "newton_iterations": branch.counters.newton_iterations,
        "rejected_steps": branch.counters.rejected_steps,
    }


def _progress(quick, text, start):
    if not quick:
        print(f"{NAME}: {text} ({time.perf_counter() - start:.0f} s)", file=sys.stderr,
              flush=True)


def timing_rounds(measurements, repeats: int, short_repeats: int, report=None) -> None:
    """Trace every successful measurement until it has ``repeats`` times
    (``short_repeats`` if its first run was short), interleaved: one round over all of
    them, then the next. ``report(text)`` after each round."""
    rounds = max(repeats, short_repeats)
    for k in range(rounds):
        for m in measurements:
            if m.ok and len(m.times) < (short_repeats if m.short else repeats):
                m.trace()
        if report is not None:
            report(f"timing round {k + 1}/{rounds} done")


# --- analysis (pure functions of rows) -----------------------------------------------

def richardson(runs: list[dict]) -> dict:
    """Reference values and uncertainties from runs on doubling meshes (module docstring).

    ``runs``: two or three dicts with the :data:`QUANTITIES` and ``elements``, coarsest
    first. Returns per quantity its value, finest value, observed order (None with two
    runs or non-monotone differences), method ("richardson" or "finest") and relative
    uncertainty δ.
    """
    reference = {}
    for q in QUANTITIES:
        values = [r[q] for r in runs]
        c = values[-1]
        d2 = values[-1] - values[-2]
        order = None
        if len(values) == 3:
            d1 = values[1] - values[0]
            order = math.log2(d1 / d2) if d1 * d2 > 0 else None
        clean = order is not None and abs(order - ORDER) <= ORDER_SLACK
        value = c + d2 / (2.0**ORDER - 1.0) if clean else c
        delta = abs(d2) / (2.0**ORDER - 1.0) if clean else abs(d2)
        reference[q] = {"value": value, "finest": c, "observed_order": order,
                        "method": "richardson" if clean else "finest",
                        "uncertainty": delta / abs(value),
                        "meshes": [r["elements"] for r in runs]}
    return reference


def with_errors(run: dict, reference: dict) -> dict:
    """``run`` with its relative errors against ``reference``: ``error`` (the largest)
    and ``error_bound`` (the largest error plus its reference's uncertainty); None for
    a failed run."""
    out = dict(run)
    bounds = []
    for q in QUANTITIES:
        ref = reference[q]["value"]
        e = None if run[q] is None else abs(run[q] - ref) / abs(ref)
        out[f"error_{q}"] = e
        bounds.append(None if e is None else (e, e + reference[q]["uncertainty"]))
    out["error"] = None if None in bounds else max(b[0] for b in bounds)
    out["error_bound"] = None if None in bounds else max(b[1] for b in bounds)
    return out


def pareto_front(runs: list[dict]) -> list[dict]:
    """The runs no other run beats in both median time and error, by increasing time."""
    ok = sorted((r for r in runs if r["error"] is not None),
                key=lambda r: (r["wall_time"], r["error"]))
    front, best = [], math.inf
    for r in ok:
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def meets(run: dict, target: float) -> bool:
    """Whether ``run`` meets ``target`` with its reference's uncertainty included."""
    return run["error_bound"] is not None and run["error_bound"] <= target


def cheapest(runs: list[dict], target: float):
    """The cheapest run meeting ``target`` and the runs tied with it.

    Ties: runs meeting the target whose median time is at most the cheapest's upper
    quartile (within its timing noise, one outlier left out). Returns ``(None, [])``
    when nothing meets it.
    """
    ok = [r for r in runs if meets(r, target)]
    if not ok:
        return None, []
    best = min(ok, key=lambda r: (r["wall_time"], r["error"]))
    ties = sorted((r for r in ok if r is not best
                   and r["wall_time"] <= best["wall_time_q3"]),
                  key=lambda r: r["wall_time"])
    return best, ties


def combined_setting(runs: list[dict], base_run: dict, target: float):
    """The cheapest mesh meeting ``target`` combined with every other knob's fastest
    value that alone stays within ``COMBINE_SHARE · target`` of the base, or None when
    no mesh meets it or no other knob is faster than the base's value.

    ``runs``: the one-knob rows of one stiffness (``axis``, knobs, results, times).
    """
    mesh = [r for r in runs if (r["axis"] == "elements" or r["base"]) and meets(r, target)]
    if not mesh:
        return None
    best = min(mesh, key=lambda r: r["wall_time"])
    setting = {k: best[k] for k in KNOBS}
    changed = False
    for axis in dict.fromkeys(r["axis"] for r in runs):
        if axis not in KNOBS or axis == "elements":
            continue
        fine = [r for r in runs if r["axis"] == axis and r["error"] is not None
                and r["wall_time"] < base_run["wall_time"]
                and max(abs(r[q] - base_run[q]) / abs(base_run[q]) for q in QUANTITIES)
                <= COMBINE_SHARE * target]
        if fine:
            pick = min(fine, key=lambda r: r["wall_time"])
            for knob in KNOBS:
                if knob != "elements" and pick[knob] != base_run[knob]:
                    setting[knob] = pick[knob]
                    changed = True
    return setting if changed else None


# --- the study -----------------------------------------------------------------------

def _plan(ratio, shipped, quick):
    """The reference meshes and the one-knob candidates (axis, setting) at one stiffness."""
    scene = load_scene(SCENE, overrides(ratio, shipped, shipped))
    base, why = base_setting(scene, shipped)
    candidates = [("shipped", dict(shipped))]
    if base != shipped:
        candidates.append(("base", base))
    axes, mesh = axes_for(ratio, quick)
    for n in mesh_values(scene, shipped, mesh):
        candidates.append(("elements", base | {"elements": n}))
    for axis, values in axes.items():
        for v in values:
            candidates.append((axis, base | AXIS_CONTEXT.get(axis, {}) | {axis: v}))
    return {"base": base, "base_reason": why,
            "reference_meshes": reference_meshes(scene, quick), "candidates": candidates}


def _key(ratio, setting):
    return (ratio, tuple((k, setting[k]) for k in KNOBS))


def _reference(ratio, plan, shipped):
    """Trace the reference meshes once; their rows and the reference."""
    rows = []
    for n in plan["reference_meshes"]:
        setting = shipped | {"elements": n, "tolerance": REFERENCE_TOLERANCE,
                             "eigenvalues": 0}
        m = Measurement(ratio, setting, shipped, options={"state_stride": 10**6}).trace()
        rows.append(m.row())
    failed = [r for r in rows if r["status"] != "finished"]
    if failed:
        raise RuntimeError(f"a reference run failed at E/E0 = {ratio_label(ratio)}: "
                           + "; ".join(f"{r['elements']}: {r['message']}" for r in failed))
    return rows, richardson(rows)


def _rows(measurements, plans, shipped, references):
    """Rows of every (axis, setting) with errors, labels and the shipped/base flags."""
    rows = []
    for ratio, plan in plans.items():
        for axis, setting in plan["candidates"] + plan.get("combined", []):
            m = measurements[_key(ratio, setting)]
            row = m.row()
            row |= {"axis": axis, "label": label(setting, shipped, m.scene.elements),
                    "shipped": setting == shipped, "base": setting == plan["base"]}
            rows.append(with_errors(row, references[ratio]))
    return rows


def _dedupe(rows):
    """One row per (stiffness, setting), the first axis it appeared on."""
    seen, out = set(), []
    for r in rows:
        k = _key(r["E_ratio"], r)
        if k not in seen:
            seen.add(k)
            out.append(r)
    return out


def run(quick: bool = False) -> dict:
    """References, every setting's errors and times, Pareto fronts and recommendations."""
    start = time.perf_counter()
    shipped = shipped_default()
    ratios = QUICK_RATIOS if quick else RATIOS
    repeats = QUICK_REPEATS if quick else REPEATS
    short_repeats = QUICK_SHORT_REPEATS if quick else SHORT_REPEATS
    plans = {ratio: _plan(ratio, shipped, quick) for ratio in ratios}

    ref_rows, references = {}, {}
    for ratio, plan in plans.items():
        ref_rows[ratio], references[ratio] = _reference(ratio, plan, shipped)
        _progress(quick, f"reference at E/E0 = {ratio_label(ratio)} done", start)

    measurements = {}
    for ratio, plan in plans.items():
        for _, setting in plan["candidates"]:
            k = _key(ratio, setting)
            if k not in measurements:
                measurements[k] = Measurement(ratio, setting, shipped)
    for m in measurements.values():
        m.trace()
    _progress(quick, f"first round of {len(measurements)} settings done", start)

    # combined settings from the first round's errors and times
    first = _rows(measurements, plans, shipped, references)
    for ratio, plan in plans.items():
        rows = [r for r in first if r["E_ratio"] == ratio]
        base_run = next(r for r in rows if r["base"])
        plan["combined"] = []
        for target in TARGETS:
            setting = combined_setting(rows, base_run, target) if base_run["error"] \
                is not None else None
            if setting is not None and setting not in [s for _, s in plan["combined"]]:
                plan["combined"].append(("combined", setting))
                k = _key(ratio, setting)
                if k not in measurements:
                    measurements[k] = Measurement(ratio, setting, shipped).trace()
    timing_rounds(list(measurements.values()), repeats, short_repeats,
                  lambda text: _progress(quick, text, start))

    rows = _dedupe(_rows(measurements, plans, shipped, references))
    result = _result(quick, ratios, repeats, plans, ref_rows, references, rows, shipped)
    result["key"]["study_time"] = time.perf_counter() - start
    return result


def _summary(r):
    if r is None:
        return None
    keys = ("label", *KNOBS, "elements_resolved", "error", "error_bound",
            *(f"error_{q}" for q in QUANTITIES), "wall_time", "wall_time_min",
            "wall_time_max", "wall_time_q1", "wall_time_q3", "repeats", "points", "status")
    return {k: r[k] for k in keys}


def recommendations(rows, ratios):
    """Per stiffness label and target: the cheapest setting meeting it, its ties, and the
    shipped default's time and error for comparison."""
    out = {}
    for ratio in ratios:
        mine = [r for r in rows if r["E_ratio"] == ratio]
        shipped = next(r for r in mine if r["shipped"])
        per = {}
        for target in TARGETS:
            best, ties = cheapest(mine, target)
            per[f"{target:.0e}"] = {
                "target": target, "setting": _summary(best),
                "ties": [t["label"] for t in ties],
                "speedup_over_shipped": (None if best is None or shipped["error"] is None
                                         else shipped["wall_time"] / best["wall_time"]),
                "shipped_meets": meets(shipped, target),
            }
        out[ratio_label(ratio)] = per
    return out


def _line(rec):
    best = rec["setting"]
    if best is None:
        return "none meets it (or the reference cannot resolve it)"
    ties = f"; ties: {_ties(rec['ties'])}" if rec["ties"] else ""
    return (f"{best['label']} [{best['elements_resolved']} elements]: error "
            f"{best['error']:.1e}, {best['wall_time']:.3g} s "
            f"({best['wall_time_min']:.3g}–{best['wall_time_max']:.3g}){ties}")


def _ties(labels, shown: int = 3) -> str:
    """Tie labels separated by " / ", the first ``shown`` of them and how many more."""
    more = f" (+{len(labels) - shown} more)" if len(labels) > shown else ""
    return " / ".join(labels[:shown]) + more


def markdown(recs, rows) -> str:
    """The recommendation as a markdown table (one row per stiffness and target)."""
    lines = ["| E/E0 | target | cheapest setting meeting it | elements | error | "
             "median time (min–max) | ties within timing noise | shipped default |",
             "|---|---|---|---|---|---|---|---|"]
    for ratio, per in recs.items():
        shipped = next(r for r in rows if r["E_ratio_label"] == ratio and r["shipped"])
        ship = ("failed" if shipped["error"] is None else
                f"error {shipped['error']:.1e}, {shipped['wall_time']:.3g} s")
        for target, rec in per.items():
            b = rec["setting"]
            if b is None:
                cells = ["not resolved", "", "", "", ""]
            else:
                cells = [b["label"], str(b["elements_resolved"]), f"{b['error']:.1e}",
                         f"{b['wall_time']:.3g} s ({b['wall_time_min']:.3g}–"
                         f"{b['wall_time_max']:.3g})", _ties(rec["ties"]) or "—"]
            lines.append(f"| {ratio} | {target} | " + " | ".join(cells) + f" | {ship} |")
    return "\n".join(lines) + "\n"


def _result(quick, ratios, repeats, plans, ref_rows, references, rows, shipped):
    recs = recommendations(rows, ratios)
    per_ratio = {}
    for ratio in ratios:
        label_ = ratio_label(ratio)
        mine = [r for r in rows if r["E_ratio"] == ratio]
        ship = next(r for r in mine if r["shipped"])
        per_ratio[label_] = {
            "E": ratio * e0(), "base": plans[ratio]["base"],
            "base_reason": plans[ratio]["base_reason"],
            "reference": references[ratio],
            "reference_runs": [{k: r[k] for k in (
                "elements", "tolerance", *QUANTITIES, "work_relative_difference", "points",
                "newton_iterations", "wall_time", "warnings")} for r in ref_rows[ratio]],
            "shipped_default": _summary(ship),
            "pareto": [_summary(r) for r in pareto_front(mine)],
            "failed": [{"label": r["label"], "status": r["status"], "message": r["message"]}
                       for r in mine if r["error"] is None],
        }
    work = [r["work_relative_difference"] for r in rows
            if r["work_relative_difference"] is not None]
    key = {"recommendation": {ratio: {t: _line(rec) for t, rec in per.items()}
                              for ratio, per in recs.items()},
           "shipped_default": {ratio_label(r): _shipped_line(per_ratio[ratio_label(r)])
                               for r in ratios},
           "reference": {ratio_label(r): {q: f"{v['value']:.10g} ({v['method']} of "
                                             f"{'/'.join(map(str, v['meshes']))}, "
                                             f"δ = {v['uncertainty']:.1e})"
                                          for q, v in references[r].items()}
                         for r in ratios},
           "failed_runs": sum(len(p["failed"]) for p in per_ratio.values()),
           "max_work_identity_difference": max(work) if work else None,
           "settings": len(rows),
           "traces": sum(r["repeats"] for r in rows)
           + sum(len(v) for v in ref_rows.values())}
    for r in rows:
        r["recommended_for"] = " ".join(
            t for t, rec in recs[r["E_ratio_label"]].items()
            if rec["setting"] is not None and rec["setting"]["label"] == r["label"])
    columns = ("E_ratio", "axis", "label", *KNOBS, "elements_resolved", "elements_per_zone",
               "rule_error_estimate", "status", *QUANTITIES,
               *(f"error_{q}" for q in QUANTITIES), "error", "error_bound",
               "work_relative_difference", "points", "newton_iterations", "rejected_steps",
               "wall_time", "wall_time_min", "wall_time_max", "wall_time_q1", "wall_time_q3",
               "repeats", "recommended_for")
    table = {c: [_csv_cell(r[c]) for r in rows] for c in columns}
    parameters = {"scene": SCENE, "E0": e0(), "ratios": list(ratios),
                  "shipped_default": shipped, "targets": list(TARGETS),
                  "axes": {ratio_label(r): {k: list(v) for k, v in axes_for(r, quick)[0].items()}
                           for r in ratios},
                  "mesh": {ratio_label(r): axes_for(r, quick)[1] for r in ratios},
                  "axis_context": AXIS_CONTEXT, "repeats": repeats,
                  "short_repeats": QUICK_SHORT_REPEATS if quick else SHORT_REPEATS,
                  "short_time": SHORT_TIME,
                  "reference_target": QUICK_REFERENCE_TARGET if quick else REFERENCE_TARGET,
                  "reference_tolerance": REFERENCE_TOLERANCE,
                  "combine_share": COMBINE_SHARE}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "stiffness": per_ratio, "recommendation": recs,
            "markdown": markdown(recs, rows), "runs": rows, "table": table}


def _shipped_line(p):
    s = p["shipped_default"]
    if s["error"] is None:
        return f"failed ({s['status']})"
    return (f"error {s['error']:.1e}, {s['wall_time']:.3g} s "
            f"({s['wall_time_min']:.3g}–{s['wall_time_max']:.3g})")


def _csv_cell(value):
    """CSV cells are numbers or text: None becomes "", booleans 0/1."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return int(value)
    return value


# --- figure --------------------------------------------------------------------------

AXIS_STYLE = {"shipped": ("k", "*"), "base": ("k", "D"), "elements": ("C0", "o"),
              "gauss_points": ("C1", "s"), "max_lambda_step": ("C2", "^"),
              "max_step": ("C3", "v"), "tolerance": ("C4", "<"), "cutoff": ("C5", ">"),
              "eigenvalues": ("C6", "p"), "combined": ("C8", "h")}


def plot(result):
    """Per stiffness: error against median time (min–max bars), the Pareto front with its
    points labelled, the shipped default starred, the targets dashed, the reference's
    uncertainty shaded; failed runs in a row of their own below."""
    from matplotlib.figure import Figure

    ratios = list(result["stiffness"])
    ncols = 2 if len(ratios) > 1 else 1
    nrows = math.ceil(len(ratios) / ncols)
    fig = Figure(figsize=(7.0 * ncols, 5.6 * nrows), layout="constrained")
    grid = fig.add_gridspec(2 * nrows, ncols, height_ratios=[6, 1] * nrows)
    for i, ratio in enumerate(ratios):
        row, col = divmod(i, ncols)
        ax = fig.add_subplot(grid[2 * row, col])
        bad_ax = fig.add_subplot(grid[2 * row + 1, col], sharex=ax)
        _panel(ax, bad_ax, result, ratio)
    handles = [fig.axes[0].plot([], [], m, color=c, ls="none", ms=6)[0]
               for c, m in AXIS_STYLE.values()]
    labels = [SHIPPED if a == "shipped" else "base (auto mesh)" if a == "base"
              else a.replace("_", " ") for a in AXIS_STYLE]
    fig.legend(handles, labels, loc="outside lower center", ncols=5, fontsize="small")
    return fig


def _panel(ax, bad_ax, result, ratio):
    from matplotlib.ticker import NullFormatter

    runs = [r for r in result["runs"] if r["E_ratio_label"] == ratio]
    info = result["stiffness"][ratio]
    ok = [r for r in runs if r["error"] is not None]
    for axis, (color, marker) in AXIS_STYLE.items():
        mine = [r for r in ok if r["axis"] == axis]
        if not mine:
            continue
        t = np.array([r["wall_time"] for r in mine])
        xerr = [t - [r["wall_time_min"] for r in mine],
                np.array([r["wall_time_max"] for r in mine]) - t]
        ax.errorbar(t, [r["error"] for r in mine], xerr=xerr, fmt=marker, color=color,
                    ms=9 if axis == "shipped" else 5, elinewidth=0.7, capsize=2,
                    alpha=0.85)
    front = [r for r in ok if r["label"] in {p["label"] for p in info["pareto"]}]
    front.sort(key=lambda r: r["wall_time"])
    ax.step([r["wall_time"] for r in front], [r["error"] for r in front], "k-", lw=0.7,
            where="post")
    for j, r in enumerate(front, 1):
        ax.annotate(str(j), (r["wall_time"], r["error"]), fontsize=7, weight="bold",
                    xytext=(3, 3), textcoords="offset points")
    if front:
        ax.text(0.99, 0.98, "Pareto front (median time, error):\n" + "\n".join(
            f"{j}  {r['label']}  ({r['wall_time']:.3g} s, {r['error']:.1e})"
            for j, r in enumerate(front, 1)), transform=ax.transAxes, ha="right",
            va="top", multialignment="left", fontsize=6, family="monospace",
            bbox={"facecolor": "white", "alpha": 0.85, "lw": 0.5})
    ship = next((r for r in ok if r["shipped"]), None)
    if ship is not None:
        ax.annotate(SHIPPED, (ship["wall_time"], ship["error"]), fontsize=7,
                    xytext=(6, -12), textcoords="offset points")
    for target in TARGETS:
        ax.axhline(target, color="r", lw=0.6, ls="--")
    delta = max(v["uncertainty"] for v in info["reference"].values())
    ax.axhspan(1e-300, delta, color="0.85", zorder=0)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    low = min([r["error"] for r in ok] + [delta])
    ax.set_ylim(max(low / 3, 1e-12), 2.0)
    ax.set(ylabel="largest relative error",
           title=f"E/E0 = {ratio} (E = {info['E']:.3g} GPa); grey: reference uncertainty")
    ax.grid(alpha=0.3, which="both")
    ax.tick_params(labelbottom=False)
    bad = [r for r in runs if r["error"] is None]
    bad_ax.set_yticks([])
    bad_ax.set_ylabel("failed", rotation=0, ha="right", va="center")
    bad_ax.set_xlabel("median wall time of the continuation (s)")
    for j, r in enumerate(bad):
        color, marker = AXIS_STYLE.get(r["axis"], ("k", "x"))
        bad_ax.plot(r["wall_time"], 0, "x", color=color, ms=7)
        bad_ax.annotate(f"{r['label']}: {r['status']}", (r["wall_time"], 0), fontsize=6,
                        xytext=(4, 3 - 8 * (j % 2)), textcoords="offset points")
    if not bad:
        bad_ax.text(0.5, 0.5, "no failed run", transform=bad_ax.transAxes, ha="center",
                    va="center", fontsize=7, color="0.4")
    bad_ax.set_ylim(-1, 1)


def write(result, out_dir=None):
    """Write accuracy-cost.csv, .json, .png, -recommendation.csv and .md into ``out_dir``."""
    paths = write_study(NAME, result, out_dir, plot)
    out = output_dir(out_dir)
    rec = {c: [] for c in ("E_ratio", "target", "label", *KNOBS, "elements_resolved",
                           "error", "error_bound", "wall_time", "wall_time_min",
                           "wall_time_max", "repeats", "ties")}
    for ratio, per in result["recommendation"].items():
        for target, r in per.items():
            b = r["setting"] or {}
            rec["E_ratio"].append(ratio)
            rec["target"].append(r["target"])
            rec["ties"].append(" / ".join(r["ties"]))
            rec["label"].append(b.get("label", "not resolved"))
            for c in ("elements_resolved", *KNOBS, "error", "error_bound", "wall_time",
                      "wall_time_min", "wall_time_max", "repeats"):
                rec[c].append(_csv_cell(b.get(c)))
    paths.append(write_csv(out / f"{NAME}-recommendation.csv", rec))
    paths.append(atomic_write_text(out / f"{NAME}.md", result["markdown"]))
    return paths


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
