"""The small dense eigenproblem of the block iteration: hand-written Jacobi against
``scipy.linalg.eigh``, on the whole-branch time.

Not a figure of the paper: the measurement behind the choice made in
:mod:`peelcont.linalg.small_eigen`. Every step of the warm block inverse iteration
(:mod:`peelcont.linalg.subspace`) solves one p × p pencil H c = θ M c, p = k + 2. Two
implementations with the same contract (upper triangles in, θ ascending and
M-orthonormal coefficients out, False for a numerically rank-deficient M):

- *jacobi*: :func:`peelcont.linalg.small_eigen._reduce`, one numba call (scaling,
  Cholesky, cyclic Jacobi rotations);
- *eigh*: :func:`reduce_eigh` below — the same scaling and rank test (LAPACK's
  ``dpotrf``), then ``scipy.linalg.eigh(H, M)`` (LAPACK ``dsygvd``).

Two measurements, side by side in one run:

1. the whole gecko branch (default scene, ``K`` lowest eigenvalues per point) traced
   with each implementation in turn, ``ROUNDS`` rounds with the order alternated,
   continuation wall time (``branch.wall_time``) and its median, with the pencils
   solved and the largest relative eigenvalue difference between the two branches
   (their points are the same);
2. the pencils themselves: the ones a branch solves, recorded, then each solved
   ``REPEATS`` times by both (median µs per call, by p).

Run: ``python studies/eigen_pencil.py [--quick]``; prints the tables.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
import scipy.linalg
from scipy.linalg.lapack import dpotrf

import peelcont.linalg.subspace as subspace
from peelcont.linalg.small_eigen import RANK_TOLERANCE, _reduce

#: Eigenvalues per point (the gecko scene's default).
K = 3
#: Branches per implementation (alternating), and in the quick run.
ROUNDS = 5
ROUNDS_QUICK = 2
#: Timed solves of each recorded pencil.
REPEATS = 5
#: Recorded pencils timed (the first ones of the branch).
PENCILS = 2000


def reduce_eigh(M, H, theta, C):
    """The contract of :func:`~peelcont.linalg.small_eigen._reduce` by
    ``scipy.linalg.eigh``: same scaling to a unit diagonal of M and the same rank test
    (a squared pivot of the scaled Cholesky factor at most ``RANK_TOLERANCE``)."""
    p = M.shape[0]
    m = np.diagonal(M).copy()
    if not np.all((m > 0.0) & (m < np.inf)):
        return False
    d = 1.0 / np.sqrt(m)
    s = np.outer(d, d)
    Ms = np.triu(M) * s
    Hs = np.triu(H) * s
    if not np.isfinite(Hs).all():
        return False
    U, info = dpotrf(Ms, lower=0, clean=0)
    if info != 0 or not np.all(np.diagonal(U) ** 2 > RANK_TOLERANCE):
        return False
    try:
        w, Z = scipy.linalg.eigh(Hs, Ms, lower=False, check_finite=False)
    except np.linalg.LinAlgError:
        return False
    theta[:] = w
    C[:, :p] = d[:, None] * Z
    return True


IMPLEMENTATIONS = {"jacobi": _reduce, "eigh": reduce_eigh}


def _trace(k: int):
    from peelcont.continuation import continuation
    from peelcont.model import PeelingProblem
    from peelcont.runner import options_from_scene
    from peelcont.scene import load_scene

    scene = load_scene("gecko", [])
    options = options_from_scene(scene).with_changes(n_eigenvalues=k)
    return continuation(PeelingProblem(scene), options)


def _with(name, fn):
    """Run ``fn()`` with the block iteration using implementation ``name``; returns
    (result, pencils solved)."""
    impl = IMPLEMENTATIONS[name]
    calls = [0]

    def counted(M, H, theta, C):
        calls[0] += 1
        return impl(M, H, theta, C)

    saved = subspace._reduce
    subspace._reduce = counted
    try:
        return fn(), calls[0]
    finally:
        subspace._reduce = saved


def whole_branch(rounds: int, k: int = K) -> dict:
    """Median continuation time [s] of the whole gecko branch per implementation."""
    _with("jacobi", lambda: _trace(k))  # warm: kernels loaded
    _with("eigh", lambda: _trace(k))
    names = list(IMPLEMENTATIONS)
    walls = {name: [] for name in names}
    pencils, eig, points = {}, {}, {}
    for r in range(rounds):
        for name in (names if r % 2 == 0 else names[::-1]):
            branch, calls = _with(name, lambda: _trace(k))
            walls[name].append(branch.wall_time)
            pencils[name] = calls
            eig[name] = branch.lowest_eigenvalues
            points[name] = len(branch)
    same = points["jacobi"] == points["eigh"]
    diff = (float(np.max(np.abs(eig["jacobi"] - eig["eigh"]) / np.abs(eig["jacobi"])))
            if same else float("nan"))
    return {name: {"median_s": statistics.median(walls[name]), "walls": walls[name],
                   "pencils": pencils[name], "points": points[name]} for name in names} | {
        "max_diff_rel": diff}


def pencil_calls(k: int = K, limit: int = PENCILS) -> list:
    """The first ``limit`` pencils (M, H upper triangles as given) of a gecko branch."""
    recorded = []

    def record(M, H, theta, C):
        if len(recorded) < limit:
            recorded.append((M.copy(), H.copy(), theta.size, C.shape))
        return _reduce(M, H, theta, C)

    saved = subspace._reduce
    subspace._reduce = record
    try:
        _trace(k)
    finally:
        subspace._reduce = saved
    return recorded


def per_call(recorded, repeats: int) -> dict:
    """Median µs per solve by p, per implementation (the same pencils, alternating)."""
    by_p = {}
    for M, H, p, cshape in recorded:
        by_p.setdefault(p, []).append((M, H, cshape))
    out = {}
    for p, items in sorted(by_p.items()):
        times = {name: [] for name in IMPLEMENTATIONS}
        for M, H, cshape in items:
            for name, impl in IMPLEMENTATIONS.items():
                best = []
                for _ in range(repeats):
                    Mc, Hc = M.copy(), H.copy()
                    theta, C = np.zeros(p), np.zeros(cshape)
                    t0 = time.perf_counter()
                    impl(Mc, Hc, theta, C)
                    best.append(time.perf_counter() - t0)
                times[name].append(statistics.median(best))
        out[p] = {"count": len(items)} | {name: 1e6 * statistics.median(t)
                                          for name, t in times.items()}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer rounds")
    args = ap.parse_args(argv)
    rounds = ROUNDS_QUICK if args.quick else ROUNDS
    wb = whole_branch(rounds)
    print(f"whole gecko branch, k = {K} eigenvalues per point, continuation wall time, "
          f"median of {rounds}")
    print(f"{'pencil solver':>14s} {'median [s]':>11s} {'all runs [s]':>32s} "
          f"{'pencils':>8s} {'points':>7s}")
    for name in IMPLEMENTATIONS:
        r = wb[name]
        runs = " ".join(f"{w:.3f}" for w in r["walls"])
        print(f"{name:>14s} {r['median_s']:11.3f} {runs:>32s} {r['pencils']:8d} "
              f"{r['points']:7d}")
    print(f"largest relative eigenvalue difference between the two branches: "
          f"{wb['max_diff_rel']:.1e}")
    calls = per_call(pencil_calls(), 3 if args.quick else REPEATS)
    print(f"\nthe branch's first {PENCILS} pencils, median µs per solve")
    print(f"{'p':>3s} {'count':>6s} {'jacobi [µs]':>12s} {'eigh [µs]':>10s} {'ratio':>6s}")
    for p, r in calls.items():
        print(f"{p:3d} {r['count']:6d} {r['jacobi']:12.1f} {r['eigh']:10.1f} "
              f"{r['eigh'] / r['jacobi']:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
