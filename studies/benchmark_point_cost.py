"""What a converged point costs against its linearizations, and what each effect switch saves.

Not a figure of the paper: a developer's table. The gecko scene (docs/theory.md §3) to
snap-off, warm (the numba cache populated, the kernels loaded), at
:attr:`Settings.elements`:

*Time per point*: the continuation's CPU time (``time.process_time`` around
``continuation``; its wall time, ``branch.wall_time``, is shown beside it) over its
converged points, with no eigenvalues and with the default 3 per point. CPU time, not
wall time, because on a shared machine a process waiting for a core gathers wall time
that is no work of its own; every time of this table is CPU time.

*Linearization*: one ``problem.linearize`` (assembly, the state scattered to all DOFs,
the free-DOF extraction) followed by ``factor_solve_bordered`` as the corrector calls it
(the LDLᵀ of K_qq and the bordered solve of R and ∂R/∂λ in one sweep), timed call by
call at states sampled along the branch (cycled, so that no cache hits). The engine
does this once per counted linearization; the kernels' share of a point is
``linearizations per point × time of one linearization``.

*Ratio*: time per point over that share. What the ratio exceeds 1 by is the work
outside the kernels and the factorization: the predictor, the tangent's extra bordered
solve, the guards, the event tests, the eigenvalue refresh, the bookkeeping and the
Python in between.

*In-run ratio*: the same ratio from one trace alone, for a host whose speed drifts
between the trace and the separately timed calls. Inside the trace every
``problem.linearize`` and every ``factor_solve_bordered`` of the engine is timed (wall
clock), and the ratio is the continuation's wall time over their sum: numerator and
denominator come from the same seconds. The two timers per call add their own cost to
the numerator only.

*Effect switches*: the same numbers for ``adhesion.section_rotation = false``,
``adhesion.upper_face = false``, ``adhesion.gauss_points = 1``, ``adhesion.cos_factor =
false``, ``adhesion.moment = false`` and ``beam.shear = false``, each with its saving
against the default (1 − t / t_default) per point and per linearization, and its points
and Newton iterations per point (a switch changes the branch, and with it the number of
points to snap-off).

*Shear stiffness*: where the shear-rigid beam's extra linearizations come from. The
shear-flexible element with its shear stiffness raised to GA_s = c · EA (through
``material.nu``, which sets only the shear modulus: k_s G h = c EA), c =
:data:`SHEAR_STIFFNESS`, beside the default and the shear-rigid element itself (the
same element with the penalty GA_pen = 100 EA, docs/theory.md §4; at c = 100 the two
agree): per case the linearizations and Newton corrections per point, and how many
points the predictor alone reached (no correction). Counts, not times: one trace each.

Every configuration is measured once per round, rounds repeated ``repeats`` times with
the order of the configurations rotated from round to round (interleaved, so that the
load of a shared machine falls on all alike); each number is the median over the
rounds, and each saving the median of the round-by-round savings.

Run: ``python studies/benchmark_point_cost.py [--quick] [--out DIR]``; prints the
table, writes ``benchmark_point_cost.json`` and ``benchmark_point_cost.csv`` to
``studies/output``.
"""

from __future__ import annotations

import logging
import math
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.append(_ROOT)

from peelcont.studies._common import output_dir, write_csv, write_json  # noqa: E402

log = logging.getLogger(__name__)

OUTPUT = Path(__file__).resolve().parent / "output"
NAME = "benchmark_point_cost"
SCENE = "gecko"
SNAP_OFF = 'continuation.stop="snap-off"'
#: Eigenvalues per point of the default scene (``continuation.eigenvalues``).
DEFAULT_EIGENVALUES = 3
#: Targets: time per point / its linearizations, with 0 and with 3 eigenvalues.
TARGETS = {0: 1.5, DEFAULT_EIGENVALUES: 2.0}
#: The default and each effect switch: label → scene overrides.
SWITCHES = {
    "default": (),
    "section_rotation = false": ("adhesion.section_rotation=false",),
    "upper_face = false": ("adhesion.upper_face=false",),
    "gauss_points = 1": ("adhesion.gauss_points=1",),
    "cos_factor = false": ("adhesion.cos_factor=false",),
    "moment = false": ("adhesion.moment=false",),
    "beam.shear = false": ("beam.shear=false",),
}

#: The shear stiffness GA_s / EA of the shear-flexible element in the shear-stiffness
#: section (the gecko strip's own is about 0.35; the shear-rigid penalty is 100).
SHEAR_STIFFNESS = (1.0, 10.0, 100.0)


@dataclass(frozen=True)
class Settings:
    """Sizes and repeats of one run.

    Parameters
    ----------
    repeats : int
        Interleaved rounds (each number is a median over them).
    elements : int
        Mesh of the gecko branches.
    calls : int
        Linearizations timed per configuration and round.
    sample_states : int
        States along each branch the linearization is timed at.
    """

    repeats: int
    elements: int
    calls: int
    sample_states: int

    def __post_init__(self):
        if min(self.repeats, self.calls) < 1 or self.sample_states < 2:
            raise ValueError("repeats and calls must be >= 1, sample_states >= 2")


FULL = Settings(repeats=11, elements=300, calls=500, sample_states=12)
QUICK = Settings(repeats=2, elements=60, calls=40, sample_states=4)


def _median(values) -> float:
    return float(statistics.median(values))


def _trace(overrides, n_eigenvalues, timed=False):
    """Problem and branch of the gecko scene with ``overrides`` to snap-off, warm; the
    continuation's CPU time [s] is ``branch.cpu_time``. ``timed``: every
    ``problem.linearize`` and ``factor_solve_bordered`` of the run is timed, their sum of
    wall times in ``branch.kernel_time`` (see the module docstring)."""
    import peelcont.continuation.pseudo_arclength as engine
    from peelcont.continuation import continuation
    from peelcont.model import PeelingProblem
    from peelcont.runner import options_from_scene
    from peelcont.scene import load_scene

    scene = load_scene(SCENE, list(overrides))
    options = options_from_scene(scene).with_changes(n_eigenvalues=n_eigenvalues)
    problem = PeelingProblem(scene)
    problem.initial_state()
    spent = [0.0]
    solve = engine.factor_solve_bordered
    if timed:
        clock = time.perf_counter

        def timing(f):  # f, its wall time added to spent[0]
            def timed_call(*args, **kwargs):
                t = clock()
                out = f(*args, **kwargs)
                spent[0] += clock() - t
                return out
            return timed_call

        problem.linearize = timing(problem.linearize)  # the instance's, for this run only
        engine.factor_solve_bordered = timing(solve)
    try:
        t0 = time.process_time()
        branch = continuation(problem, options)
        branch.cpu_time = time.process_time() - t0
    finally:
        engine.factor_solve_bordered = solve
    branch.kernel_time = spent[0] if timed else math.nan
    return problem, branch


class Configuration:
    """One scene configuration: its branch's states and a timed linearization there."""

    def __init__(self, overrides, s: Settings):
        from peelcont.continuation.pseudo_arclength import PseudoArclength
        from peelcont.runner import options_from_scene

        self.overrides = tuple(overrides) + (SNAP_OFF, f"mesh.elements={s.elements}")
        problem, branch = _trace(self.overrides, 0)
        self.problem = problem
        options = options_from_scene(problem.scene)
        self.options = options
        metric = PseudoArclength(problem, options.with_changes(n_eigenvalues=0)).metric
        picks = np.unique(np.linspace(1, len(branch) - 1, s.sample_states).round()
                          .astype(int))
        self.states = []
        for i in picks:
            q, lam = branch.state(int(i)), float(branch.lam[i])
            tq = np.asarray(branch.states[i] - branch.states[i - 1], dtype=float)
            tl = float(branch.lam[i] - branch.lam[i - 1])
            tq, tl = metric.normalize(tq, tl)
            c, d = metric.border(tq, tl)
            self.states.append((q, lam, c, float(d)))

    def linearization(self, calls: int) -> float:
        """CPU seconds of one linearize + factor_solve_bordered, over ``calls`` calls."""
        from peelcont.linalg.bordered import factor_solve_bordered

        problem, opts, states = self.problem, self.options, self.states
        t0 = time.process_time()
        for i in range(calls):
            q, lam, c, d = states[i % len(states)]
            lin = problem.linearize(q, lam)
            factor_solve_bordered(lin.tangent, lin.dR_dlam, c, d, -lin.residual, 0.0,
                                  method=opts.bordered_solver,
                                  factorization=opts.factorization)
        return (time.process_time() - t0) / calls

    def branch(self, n_eigenvalues: int) -> dict:
        _, b = _trace(self.overrides, n_eigenvalues, timed=True)
        c = b.counters
        return {"wall_time": b.wall_time, "cpu_time": b.cpu_time, "points": len(b),
                "kernel_time": b.kernel_time,
                "linearizations": c.linearizations, "newton_iterations": c.newton_iterations,
                "eigen_solves": c.eigen_solves, "status": b.status,
                "snap_off_u": None if b.snap_off is None else float(b.snap_off.lam)}


def measure(s: Settings) -> dict:
    """Interleaved rounds over every configuration: branches with 0 and 3 eigenvalues and
    the linearization; per configuration the lists of the rounds."""
    configs = {label: Configuration(ov, s) for label, ov in SWITCHES.items()}
    for cfg in configs.values():  # load every kernel before the clock starts
        cfg.linearization(2)
    _trace((SNAP_OFF, "mesh.elements=40"), DEFAULT_EIGENVALUES)
    labels = list(configs)
    rounds = {label: {"lin": [], "0": [], str(DEFAULT_EIGENVALUES): []} for label in labels}
    for r in range(s.repeats):
        order = labels[r % len(labels):] + labels[:r % len(labels)]
        for label in order:
            cfg, out = configs[label], rounds[label]
            for k in (0, DEFAULT_EIGENVALUES):
                out[str(k)].append(cfg.branch(k))
            out["lin"].append(cfg.linearization(s.calls))
        log.info("round %d of %d", r + 1, s.repeats)
    return rounds


def shear_stiffness(s: Settings) -> dict:
    """Counts of the gecko branch to snap-off with GA_s = c · EA (shear-flexible element,
    c in :data:`SHEAR_STIFFNESS`) and with the shear-rigid element: label → counts."""
    from peelcont.scene import load_scene

    scene = load_scene(SCENE, [])
    k_s = scene.material.shear_factor
    cases = {f"default, GA_s = {scene.GA_s / scene.EA:.2g} EA": ()}
    cases.update({f"GA_s = {c:g} EA": (f"material.nu={k_s / (2.0 * c) - 1.0!r}",)
                  for c in SHEAR_STIFFNESS})
    cases["shear-rigid element"] = ("beam.shear=false",)
    out = {}
    for label, overrides in cases.items():
        _, b = _trace(overrides + (SNAP_OFF, f"mesh.elements={s.elements}"), 0)
        c = b.counters
        out[label] = {"points": len(b), "linearizations": c.linearizations,
                      "newton_iterations": c.newton_iterations,
                      "predictor_only": int(np.count_nonzero(b.newton_iterations == 0)),
                      "snap_off_u": None if b.snap_off is None else float(b.snap_off.lam)}
    return out


def summarize(rounds: dict) -> dict:
    """Medians per configuration and the savings against the default."""
    out = {}
    base = rounds["default"]
    for label, rr in rounds.items():
        row = {"linearization": _median(rr["lin"]),
               "linearization_saving": _median(1.0 - np.divide(rr["lin"], base["lin"]))}
        for k in ("0", str(DEFAULT_EIGENVALUES)):
            runs = rr[k]
            last = runs[-1]
            per_point = [b["cpu_time"] / b["points"] for b in runs]
            base_pp = [b["cpu_time"] / b["points"] for b in base[k]]
            lin_pp = last["linearizations"] / last["points"]
            kernels = [lin_pp * t for t in rr["lin"]]
            row[k] = {"per_point": _median(per_point),
                      "kernels_per_point": _median(kernels),
                      "ratio": _median(np.divide(per_point, kernels)),
                      "in_run_ratio": _median(b["wall_time"] / b["kernel_time"]
                                              for b in runs),
                      "saving": _median(1.0 - np.divide(per_point, base_pp)),
                      "linearizations_per_point": lin_pp,
                      "newton_per_point": last["newton_iterations"] / last["points"],
                      "points": last["points"], "status": last["status"],
                      "snap_off_u": last["snap_off_u"],
                      "eigen_solves": last["eigen_solves"],
                      "wall_time": _median(b["wall_time"] for b in runs),
                      "wall_per_point": _median(b["wall_time"] / b["points"] for b in runs),
                      "spread": [float(min(per_point)), float(max(per_point))]}
        k3 = str(DEFAULT_EIGENVALUES)
        row["eigen_per_point"] = _median(
            (a["cpu_time"] - b["cpu_time"]) / a["points"] for a, b in zip(rr[k3], rr["0"]))
        out[label] = row
    return out


def _row(section, quantity, value, unit, note="", target="", status=""):
    return {"section": section, "quantity": quantity, "value": float(value), "unit": unit,
            "target": target, "status": status, "note": note}


def table_rows(summary: dict, s: Settings, quick: bool) -> list:
    us = 1e6
    d = summary["default"]
    rows = []
    sec = f"gecko to snap-off, {s.elements} elements"
    rows.append(_row(sec, "linearization (linearize + LDLᵀ + bordered solve)",
                     us * d["linearization"], "µs",
                     f"median of {s.repeats} rounds of {s.calls} calls at "
                     f"{s.sample_states} states of the branch"))
    for k in (0, DEFAULT_EIGENVALUES):
        r = d[str(k)]
        bound = TARGETS[k]
        met = r["ratio"] <= bound
        rows += [
            _row(sec, f"time per point, {k} eigenvalues", us * r["per_point"], "µs",
                 f"{r['points']} points, spread {us * r['spread'][0]:.0f}–"
                 f"{us * r['spread'][1]:.0f} µs (wall {us * r['wall_per_point']:.0f} µs); "
                 f"snap-off at u = {r['snap_off_u']:.3f} nm"),
            _row(sec, f"its linearizations, {k} eigenvalues", us * r["kernels_per_point"], "µs",
                 f"{r['linearizations_per_point']:.3f} linearizations per point × "
                 f"{us * d['linearization']:.1f} µs"),
            _row(sec, f"point / its linearizations, {k} eigenvalues", r["ratio"], "×",
                 "median of the rounds' ratios", f"≤ {bound:g} ×",
                 "quick" if quick else ("met" if met else "not met")),
            _row(sec, f"in-run point / its linearizations, {k} eigenvalues",
                 r["in_run_ratio"], "×",
                 "median over the rounds of one trace's wall time over its own timed "
                 "linearizations", f"≤ {bound:g} ×",
                 "quick" if quick else ("met" if r["in_run_ratio"] <= bound else "not met")),
        ]
    rows.append(_row(sec, "eigenvalue refresh per point (3 lowest)", us * d["eigen_per_point"],
                     "µs", "(time with 3 eigenvalues − time with none) / points"))
    for k in (0, DEFAULT_EIGENVALUES):
        sec = f"effect switches, {k} eigenvalues, {s.elements} elements"
        for label, row in summary.items():
            r = row[str(k)]
            note = (f"{r['points']} points, {r['linearizations_per_point']:.3f} "
                    f"linearizations and {r['newton_per_point']:.3f} Newton corrections "
                    f"per point; one linearization {us * row['linearization']:.1f} µs")
            if label != "default":
                note = (f"saving {100 * r['saving']:+.1f} % per point, "
                        f"{100 * row['linearization_saving']:+.1f} % per linearization; "
                        + note)
            rows.append(_row(sec, label, us * r["per_point"], "µs", note))
    return rows


def shear_rows(counts: dict, s: Settings) -> list:
    """Table rows of :func:`shear_stiffness`."""
    sec = f"shear stiffness, 0 eigenvalues, {s.elements} elements"
    rows = []
    for label, c in counts.items():
        u = "—" if c["snap_off_u"] is None else f"{c['snap_off_u']:.3f} nm"
        per_point = c["linearizations"] / c["points"]
        rows.append(_row(sec, label, per_point, "lin",
                         f"{per_point:.3f} linearizations per point; "
                         f"{c['newton_iterations'] / c['points']:.3f}"
                         f" Newton corrections per point, {c['predictor_only']} of "
                         f"{c['points']} points from the predictor alone; snap-off at {u}"))
    return rows


def format_table(rows, quick) -> str:
    width = max(len(r["quantity"]) for r in rows)
    lines = [f"peelcont point cost{' (quick)' if quick else ''}"]
    section = None
    for r in rows:
        if r["section"] != section:
            section = r["section"]
            lines.append(f"\n[{section}]")
        v = r["value"]
        value = f"{v:.0f}" if abs(v) >= 100 else f"{v:.3g}"
        extra = "  ".join(x for x in (r["target"], r["status"].upper() if r["status"] else "",
                                      r["note"]) if x)
        lines.append(f"  {r['quantity']:<{width}}  {value:>8} {r['unit']:<3} {extra}".rstrip())
    return "\n".join(lines)


def run(quick: bool = False) -> dict:
    from studies.benchmark import machine

    s = QUICK if quick else FULL
    info = machine()
    rounds = measure(s)
    summary = summarize(rounds)
    shear = shear_stiffness(s)
    rows = table_rows(summary, s, quick) + shear_rows(shear, s)
    columns = ("section", "quantity", "value", "unit", "target", "status", "note")
    return {"name": NAME, "quick": quick, "settings": asdict(s), "machine": info,
            "summary": summary, "shear_stiffness": shear, "rows": rows,
            "table": {c: [r[c] for r in rows] for c in columns}}


def write(result, out_dir=None):
    out = output_dir(OUTPUT if out_dir is None else out_dir)
    summary = {k: v for k, v in result.items() if k != "table"}
    return [write_csv(out / f"{NAME}.csv", result["table"]),
            write_json(out / f"{NAME}.json", summary)]


def main(argv=None):
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small mesh, few repeats")
    parser.add_argument("--out", default=None, help="output folder (default studies/output)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    log.setLevel(logging.INFO)
    start = time.perf_counter()
    result = run(quick=args.quick)
    paths = write(result, args.out)
    print(format_table(result["rows"], result["quick"]))
    print(f"\nrun: {time.perf_counter() - start:.1f} s; wrote "
          + ", ".join(str(p) for p in paths))
    return 0


if __name__ == "__main__":
    sys.exit(main())
