"""Benchmark: the fold curve in E against tracing the eight Table 1 branches, side by side.

The fold curve of the gecko strip (300 elements) in E from E/E0 = 0.1 to 1e4, its own
trace of the E0 branch to the snap-off fold included, against the eight Fig 8a / Table 1
branches traced to their snap-off points (``peeling-work``'s strips), in one process,
alternating, each timed ``REPEATS`` times; prints the medians and the linearization
counts. Run: ``python studies/benchmark_fold_curve.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time

E0 = 2.0
REPEATS = 3


def fold_curve():
    from peelcont.codim2 import continue_fold

    t = time.perf_counter()
    c = continue_fold("gecko", "material.E", 0.1 * E0, 1e4 * E0, log_scale=True)
    return time.perf_counter() - t, c.linearizations, len(c.points)


def branches():
    from peelcont.studies._branches import FIG8A_RATIOS, _past_snap_off, _trace, fig8a_strip

    t = time.perf_counter()
    lin = 0
    for r in FIG8A_RATIOS:  # not the cached trace_to_snap_off: every repeat traces anew
        tr = _trace(fig8a_strip(r), "detached", _past_snap_off)
        lin += tr.branch.counters.linearizations
    return time.perf_counter() - t, lin, len(FIG8A_RATIOS)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=REPEATS)
    args = p.parse_args(argv)
    fold_curve(), branches()  # compile and warm the caches
    runs = {"fold curve (E/E0 0.1 … 1e4)": [], "8 Table 1 branches": []}
    for _ in range(args.repeats):
        runs["fold curve (E/E0 0.1 … 1e4)"].append(fold_curve())
        runs["8 Table 1 branches"].append(branches())
    print(f"{'what':32s} {'median s':>9s} {'linearizations':>15s} {'points/branches':>16s}")
    for name, rs in runs.items():
        print(f"{name:32s} {statistics.median(r[0] for r in rs):9.2f} {rs[0][1]:15d} "
              f"{rs[0][2]:16d}")


if __name__ == "__main__":
    main()
