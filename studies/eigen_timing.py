"""Cost of the lowest eigenpairs per continuation point: cold Lanczos against warm starts.

Not a figure of the paper: the numbers behind
:func:`peelcont.linalg.eigen.lowest_eigenpairs` (the engine computes the ``K_EIGEN``
lowest eigenvalues of the free tangent at every accepted point). The matrices are real
gecko tangents, of the default strip (300 elements, n = 901) and of a ten times finer
one (n = 9001), at ``STEPS`` states along the tangent predictor from the initial
equilibrium, q = q₀ + λ dq/dλ with λ = 0, ``LIFT``, 2 ``LIFT``, …: consecutive ones are as
close as consecutive points of the branch (the eigenvectors turn by about 1e-3 per step)
and all are positive definite, as on the stable part of the branch.

Per matrix, with the engine's LDLᵀ of K already at hand:

- *cold*: ``lowest_eigenvalues(ab, k)``, shift-invert Lanczos from a fixed start vector
  (the path the engine took before warm starts);
- *warm, fixed guards*: ``lowest_eigenpairs(ab, k, lt=…, negative=…, guess=…)`` with the
  previous matrix's k eigenvectors as the guess, completed by two fixed guard vectors;
- *warm, kept guard*: the same with the previous call's guard row as well
  (``with_guards=True``, as the engine calls it): a block of k + 1 rows.

Each call is timed ``REPEATS`` times (the same inputs: the same bits every time) and the
table gives per warm variant the median over all calls, the block-inverse-iteration
steps and their mean number of shifted factorizations (row shifts, τ among them), and
the largest difference from the cold result relative to ‖K‖∞.

Run: ``python studies/eigen_timing.py [--quick]``; prints the table.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from peelcont.linalg import factor_symmetric_banded
from peelcont.linalg.eigen import lowest_eigenpairs, lowest_eigenvalues
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf
from peelcont.linalg.subspace import warm_eigenpairs

#: Mesh sizes (elements) of the gecko strip: n = 3 (elements + 1) − 2 unknowns.
ELEMENTS = (300, 3000)
ELEMENTS_QUICK = (300,)
#: Matrices in each sequence, and in the quick run.
STEPS = 40
STEPS_QUICK = 6
#: End lift between consecutive states [nm] (the branch's largest step is 0.25 nm).
LIFT = 0.1
#: Timed calls per matrix and method.
REPEATS = 5
#: Eigenpairs per call (the gecko scene's ``eigenvalues``).
K_EIGEN = 3


def tangent_sequence(elements: int, steps: int, lift: float = LIFT):
    """(ab, factorization) of the gecko tangent at ``steps`` states along the predictor."""
    from peelcont.model import PeelingProblem
    from peelcont.scene import load_scene

    problem = PeelingProblem(load_scene("gecko", [f"mesh.elements={elements}"]))
    q0, lam0 = problem.initial_state()
    ab = problem.linearize(q0, lam0).tangent
    dq = -factor_symmetric_banded(ab).solve(problem.dR_dlam(q0, lam0))
    out = []
    for j in range(steps):
        lam = lam0 + j * lift
        ab = problem.linearize(q0 + (lam - lam0) * dq, lam).tangent
        out.append((ab, factor_symmetric_banded(ab)))
    return out


def _median_call(f, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def time_sequence(sequence, k: int = K_EIGEN, repeats: int = REPEATS) -> dict:
    """Median µs per call, cold and in both warm variants, along one sequence (the first
    matrix, which has no guess, is not timed), with the warm paths' steps and their
    differences from the cold result."""
    cold_t = []
    variants = {"fixed": False, "kept": True}
    rec = {v: {"t": [], "steps": [], "factors": [], "diff": [], "fallbacks": 0}
           for v in variants}
    ab0, fact0 = sequence[0]
    _, first = lowest_eigenpairs(ab0, k, lt=fact0.lt, negative=fact0.negative_count,
                                 with_guards=True)
    guesses = {"fixed": first[:k], "kept": first}
    for ab, fact in sequence[1:]:
        lt, neg = fact.lt, fact.negative_count
        t_cold, cold = _median_call(lambda: lowest_eigenvalues(ab, k), repeats)
        cold_t.append(t_cold)
        norm = band_norm_inf(ab)
        for v, kept in variants.items():
            guess, r = guesses[v], rec[v]
            t, (values, vectors) = _median_call(
                lambda: lowest_eigenpairs(ab, k, lt=lt, negative=neg, guess=guess,
                                          with_guards=kept), repeats)
            res = warm_eigenpairs(ab, k, guess, (lt, 0.0, neg), norm, TOLERANCE)
            if res is None:
                r["fallbacks"] += 1
            else:
                r["steps"].append(res.iterations)
                r["factors"].append(len(res.shifts) - 1)  # the origin is the caller's
            r["t"].append(t)
            r["diff"].append(float(np.max(np.abs(values - cold)) / norm))
            guesses[v] = vectors
    out = {"n": int(sequence[0][0].shape[1]), "calls": len(cold_t),
           "cold_us": 1e6 * float(np.median(cold_t))}
    for v, r in rec.items():
        steps, factors = r["steps"], r["factors"]
        out[v] = {"warm_us": 1e6 * float(np.median(r["t"])),
                  "steps_median": float(np.median(steps)) if steps else float("nan"),
                  "steps_mean": float(np.mean(steps)) if steps else float("nan"),
                  "steps_max": int(max(steps)) if steps else 0,
                  "factorizations_mean": float(np.mean(factors)) if factors else float("nan"),
                  "fallbacks": r["fallbacks"], "max_diff_rel": float(max(r["diff"]))}
    return out


def run(quick: bool = False) -> dict:
    elements = ELEMENTS_QUICK if quick else ELEMENTS
    steps = STEPS_QUICK if quick else STEPS
    repeats = 2 if quick else REPEATS
    return {str(e): time_sequence(tangent_sequence(e, steps), K_EIGEN, repeats)
            for e in elements}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="n = 901 only, a few matrices")
    args = ap.parse_args(argv)
    res = run(args.quick)
    print(f"k = {K_EIGEN} lowest eigenpairs of the gecko tangent, {LIFT} nm apart; "
          "median µs per call")
    print(f"{'n':>6s} {'calls':>6s} {'cold [µs]':>10s} {'warm':>12s} {'[µs]':>6s} "
          f"{'speed-up':>9s} {'steps':>6s} {'mean':>5s} {'max':>4s} {'LDLᵀs':>6s} "
          f"{'fallbacks':>9s} {'|Δλ|/‖K‖':>9s}")
    for r in res.values():
        for v, label in (("fixed", "fixed guards"), ("kept", "kept guard")):
            w = r[v]
            print(f"{r['n']:6d} {r['calls']:6d} {r['cold_us']:10.0f} {label:>12s} "
                  f"{w['warm_us']:6.0f} {r['cold_us'] / w['warm_us']:9.1f} "
                  f"{w['steps_median']:6.1f} {w['steps_mean']:5.2f} {w['steps_max']:4d} "
                  f"{w['factorizations_mean']:6.2f} {w['fallbacks']:9d} "
                  f"{w['max_diff_rel']:9.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
