"""What fold-pair detection costs per point on the gecko branch (issue 18: at most 5 %).

Two variants of the same run, side by side, interleaved, ``REPEATS`` times each:

- *with*: the engine as it is (the cubic Hermite dip test of dλ/ds at every accepted
  step, the branch re-solved inside a suspected step, and the location of a pair hidden
  behind a near-singular search; peelcont/continuation/pairs.py);
- *without*: the same run with the dip test answering "no dip" and a near-singular
  search whose interior state is unstable reported as before (a bracketed minimum).

The gecko scene's whole branch (its default settings, the lowest 3 eigenvalues) is
traced; the table shows the points, the fold pairs met, and the median wall time per
point of each variant, and their ratio. On a shared machine that ratio scatters by more
than the cost itself, so the time spent inside the pair examination is also measured
directly, in the "with" runs (a timer around each call). The kernels are compiled
before the first timed run.

Run from the repository root: ``python -m studies.benchmark_pairs`` (``--repeats N``).
"""

from __future__ import annotations

import argparse
import statistics
import time
from contextlib import contextmanager

import peelcont.continuation.stepper as stepper_module
from peelcont.continuation import continuation
from peelcont.continuation.pairs import Examination
from peelcont.model import PeelingProblem
from peelcont.runner import options_from_scene
from peelcont.scene import load_scene

REPEATS = 5


@contextmanager
def without_pairs():
    """The stepper with fold-pair detection switched off (restored on exit)."""
    examine, hidden = stepper_module.examine, stepper_module.Stepper._hidden_pair
    stepper_module.examine = lambda a, b, ctx: Examination("none")
    stepper_module.Stepper._hidden_pair = lambda self, p0, cur, end, sp, ctx: [sp]
    try:
        yield
    finally:
        stepper_module.examine, stepper_module.Stepper._hidden_pair = examine, hidden


@contextmanager
def timed_pairs(total):
    """The stepper with its pair examination timed: seconds spent in it added to
    ``total[0]`` (the dip test, and the solves of a suspected step)."""
    examine = stepper_module.examine

    def timed(a, b, ctx):
        t0 = time.perf_counter()
        try:
            return examine(a, b, ctx)
        finally:
            total[0] += time.perf_counter() - t0

    stepper_module.examine = timed
    try:
        yield
    finally:
        stepper_module.examine = examine


def trace(overrides=()):
    scene = load_scene("gecko", list(overrides))
    problem = PeelingProblem(scene)
    options = options_from_scene(scene)
    problem.initial_state()
    t0 = time.perf_counter()
    branch = continuation(problem, options, events=problem.terminal_events())
    return branch, time.perf_counter() - t0


def run(repeats: int = REPEATS, overrides=()):
    trace(overrides)  # compile the kernels
    rows = {"with": [], "without": [], "inside": []}
    info = {}
    for _ in range(repeats):
        for name in ("with", "without"):
            if name == "without":
                with without_pairs():
                    branch, wall = trace(overrides)
            else:
                total = [0.0]
                with timed_pairs(total):
                    branch, wall = trace(overrides)
                rows["inside"].append(total[0] / len(branch))
            rows[name].append(wall / len(branch))
            info[name] = (len(branch), branch.counters.fold_pairs,
                          branch.snap_off.lam if branch.snap_off else float("nan"))
    return rows, info


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=REPEATS)
    args = parser.parse_args(argv)
    rows, info = run(args.repeats)
    print(f"gecko branch, default settings, median of {args.repeats} interleaved runs")
    print(f"{'variant':<10} {'points':>7} {'pairs':>6} {'snap-off u [nm]':>16} "
          f"{'ms/point':>9}")
    med = {k: statistics.median(v) for k, v in rows.items()}
    for name in ("with", "without"):
        n, pairs, snap = info[name]
        print(f"{name:<10} {n:>7} {pairs:>6} {snap:>16.9f} {1e3 * med[name]:>9.4f}")
    print(f"difference of the medians: {100 * (med['with'] / med['without'] - 1):+.2f} % per "
          f"point (runs: with {1e3 * min(rows['with']):.4f}..{1e3 * max(rows['with']):.4f}, "
          f"without {1e3 * min(rows['without']):.4f}..{1e3 * max(rows['without']):.4f} ms)")
    print(f"time inside the pair examination: {1e6 * med['inside']:.2f} us per point, "
          f"{100 * med['inside'] / med['with']:.3f} % of a point")


if __name__ == "__main__":
    main()
