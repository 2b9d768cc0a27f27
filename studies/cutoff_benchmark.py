"""Benchmark: the smooth adhesion cutoff at 2, 5 and 10 nm against no cutoff, side by side.

``python studies/cutoff_benchmark.py [--repeats N]`` traces the gecko strip (default
scene, 300 elements, no eigenvalues) to its snap-off with each cutoff and prints, per
cutoff: the quadrature points evaluated at the snap-off state (of all on L_c), the
median time of one linearization there (medians of N blocks of 200 calls) and of the
whole trace (median of N runs, with the spread min–max), the energy identity and the
error of W and of the snap-off u against no cutoff. The points beyond the cutoff are
skipped before any kernel is evaluated; the beam and the factorization cost the same.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from peelcont.api import trace_scene

CUTOFFS = (None, 10.0, 5.0, 2.0)


def evaluated_points(problem, q, lam):
    """Quadrature points with r_M − h/2 below the cutoff (the ones the loop evaluates)."""
    u = problem.full_displacement(q, lam).reshape(-1, 3)
    m = problem.mesh
    ne = m.gauss_xi.shape[0]
    rM = problem.y0 + (1 - m.gauss_xi) * u[:ne, 1, None] + m.gauss_xi * u[1:ne + 1, 1, None]
    return int(np.count_nonzero(rM - 0.5 * problem.h < problem.cutoff)), rM.size


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args(argv)
    rows, ref = [], None
    for c in CUTOFFS:
        overrides = {"continuation.stop": "snap-off"}
        if c is not None:
            overrides["adhesion.cutoff"] = c
        runs = [trace_scene("gecko", overrides, options={"n_eigenvalues": 0})
                for _ in range(args.repeats)]
        t = runs[0]
        b, prob = t.branch, t.problem
        so = b.snap_off
        q, lam = so.state, so.lam
        n_eval, n_all = evaluated_points(prob, q, lam)
        blocks = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            for _ in range(200):
                prob.linearize(q, lam)
            blocks.append((time.perf_counter() - start) / 200)
        walls = [r.wall_time for r in runs]
        ref = ref or b
        rows.append((c, n_eval, n_all, statistics.median(blocks), statistics.median(walls),
                     min(walls), max(walls), b.work_relative_difference,
                     b.peeling_work / ref.peeling_work - 1, so.lam / ref.snap_off.lam - 1,
                     len(b)))
    base_lin, base_wall = rows[0][3], rows[0][4]
    print(f"{'cutoff':>7} {'points':>11} {'lin. [us]':>9} {'speed-up':>8} "
          f"{'trace [s]':>9} {'(min-max)':>13} {'speed-up':>8} {'identity':>9} "
          f"{'dW/W':>9} {'du_snap/u':>9} {'points':>6}")
    for c, ne, na, lin, wall, lo, hi, ident, dw, du, n in rows:
        name = "none" if c is None else f"{c:g} nm"
        print(f"{name:>7} {ne:5d}/{na:<5d} {1e6 * lin:9.1f} {base_lin / lin:8.2f} "
              f"{wall:9.3f} {f'{lo:.3f}-{hi:.3f}':>13} {base_wall / wall:8.2f} "
              f"{ident:9.1e} {dw:9.1e} {du:9.1e} {n:6d}")


if __name__ == "__main__":
    main()
