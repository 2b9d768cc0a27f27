"""Lowest eigenpairs of a banded symmetric K by block inverse iteration from a warm start.

Along a branch the tangent K changes little from one accepted point to the next, so the
previous point's eigenvectors are already good approximations of the new ones (their
angles to the new eigenvectors are about 1e-3 on the gecko branch). Block inverse
iteration (subspace iteration on shift-inverted operators) refines a whole block of such
approximations at once:

    X = (K − σI)⁻¹ V,   Rayleigh–Ritz of K on span X,   V ← the Ritz vectors.

Each step costs one banded LDLᵀ solve per block vector, O(n kd), and a few dense
operations on the block, O(n p²). The component of a Ritz vector along an eigenvector
v_j outside the block shrinks by |λ − σ| / |λ_j − σ| per step, so the block carries
guard vectors beyond the k wanted ones: with g guards the wanted pairs converge at about
|λ_{k−1} − σ| / |λ_{k−1+g+1} − σ| per step instead of |λ_{k−1} − σ| / |λ_k − σ|. Rows of
the guess beyond the k-th are guards (up to ``GUARD_VECTORS``): the previous call's
guard Ritz vectors (:attr:`SubspaceResult.guards`, which the engine keeps with each
point's eigenvectors). A guess of k rows or fewer is completed by ``GUARD_VECTORS``
guards from :func:`~peelcont.linalg.start_vectors.fixed_vectors`. A guard that starts
as the previous point's approximation of the (k+1)-th eigenvector holds that direction
in the block from the first step, where a fixed vector must first be turned into it:
along the gecko branch, from the engine's extrapolated guesses, one kept guard converges
the pairs in about as many steps as two fixed ones, with a block of k + 1 rows instead
of k + 2 (``studies/benchmark_point_cost.py`` times the branch;
``studies/eigen_timing.py`` compares both variants call by call on tangents without
extrapolation). ``KEPT_GUARDS`` is how many the engine keeps.

The factorizations used — the *origin* (the LDLᵀ of K itself, or of K + 1e-10 ‖K‖∞ I,
which the engine already has at every point: its inverse favours the eigenvalues nearest
zero, the interesting ones near a fold), *row shifts* above wanted Ritz values and a
*low* shift below the spectrum — are chosen in :mod:`peelcont.linalg.shifts`.

A factorization costs about half the solves of a five-row block (the fast kernel of
:func:`~peelcont.linalg.shifted_ldlt.shifted_ldlt`). On the gecko branch a warm start then takes 3 steps, sometimes 4
or 5, and one or two factorizations (``studies/eigen_timing.py`` prints the time per call
against cold Lanczos). Pairs that have converged are *locked*: no longer inverted, they
stay in the Rayleigh–Ritz basis.

The pieces, one concept each: fixed start vectors (:mod:`~peelcont.linalg.start_vectors`),
orthonormalization (:mod:`~peelcont.linalg.orthonormal`), the factorizations of K − σI
(:mod:`~peelcont.linalg.shifted_ldlt`), block solves and products
(:mod:`~peelcont.linalg.block_solve`, :mod:`~peelcont.linalg.block_product`), one
Rayleigh–Ritz step (:mod:`~peelcont.linalg.rayleigh_ritz`) and its small dense
eigenproblem (:mod:`~peelcont.linalg.small_eigen`). This module holds the iteration.

Convergence. A wanted Ritz pair (θ, y), ‖y‖₂ = 1, is converged when

    ‖K y − θ y‖₂ ≤ tol · max(|θ − σ|, RESIDUAL_FLOOR · ‖K‖∞),

σ being the shift of the origin (or the low shift if it is nearer θ): relative to the
distance from the shift, as in the Lanczos test of :mod:`peelcont.linalg.lanczos`, with
an absolute floor (see ``RESIDUAL_FLOOR``) that decides on the gecko tangent, whose
lowest eigenvalues are 1e-8–1e-6 ‖K‖∞. This residual is of K itself; Lanczos tests the
residual of the inverted operator, which for the same ``tol`` leaves K-residuals larger
by the ratio of the nearby eigenvalues to |θ − σ| (up to ~2e-10 ‖K‖∞ on the gecko
tangent, against 1e-12 ‖K‖∞ here). What it implies for the eigenvalues is stated in
:func:`peelcont.linalg.eigen.lowest_eigenpairs`. The test is repeated on residuals from
an explicit product with K, and the values returned are the Rayleigh quotients of the
returned vectors. After ``MAX_ITERATIONS`` steps the iteration gives up (the caller
falls back to Lanczos, then LAPACK).

Kernels and compile cost. The warm path runs on half-bandwidth 5, the strip's (a
narrower band is padded with zero diagonals, a wider one left to the other methods).
A step is the solves, the products and the Gram matrices
(:func:`~peelcont.linalg.rayleigh_ritz._products`, with the two-row sweeps of
:func:`~peelcont.linalg.block_solve._sweeps`), the p × p problem
(:func:`~peelcont.linalg.small_eigen._reduce`, Jacobi rotations) and the Ritz vectors,
their residuals and the test, repeated on explicit products when it passes
(:func:`~peelcont.linalg.rayleigh_ritz._update`). The steps, their control (locking, the
row shifts of :func:`~peelcont.linalg.shifts._add_row_shifts`) and the repair of a
block that collapses before any row shift run in one numba call (:func:`_iterate`): a
warm start takes about two steps, and the Python between a dozen kernel calls cost as
much as a step's solves. With K's factor at hand the setup joins them in that call —
the block's allocation, for an indefinite K also its Cholesky QR, the Rayleigh–Ritz of
the guess and the low shift (:func:`_block_iteration`, one compiled entry for both).
Python keeps the repairs of a block that does not orthonormalize by Cholesky QR or
collapses later (Gram–Schmidt with fixed vectors, LAPACK), and the start without an
origin, all rare.
Numba's compile time grows faster than a function's size, and a jitted function
compiles the jitted functions it calls into itself, so the kernels stay of moderate
size; the sweeps and the product also serve the Lanczos path, and no kernel is
compiled for other half-bandwidths unless one is met.

Everything is deterministic (fixed vectors, a fixed order of operations — the
reductions are reassociated to vectorize, in an order fixed by the length —, BLAS and
LAPACK calls whose shapes depend on the inputs only), so the same inputs give
bit-identical outputs on a machine.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from peelcont.linalg.orthonormal import CHOLESKY_QR_LIMIT, _cholesky_qr, orthonormalize_rows
from peelcont.linalg.rayleigh_ritz import _products, _update
from peelcont.linalg.shifted_ldlt import factor_growth
from peelcont.linalg.shifts import (EXACT_GROWTH, KEPT_GUARD_SHIFT_RATE, LOW_SHIFT_RATIO,
                                    ROW_SHIFT_FRACTION, ROW_SHIFT_RATE, _add_row_shifts,
                                    _low_shift)
from peelcont.linalg.small_eigen import _reduce
from peelcont.linalg.start_vectors import _fixed_vectors

#: The half-bandwidth of the iteration's kernels (that of the strip's tangent); a
#: narrower band is padded with zero diagonals, a wider one is left to the caller's
#: other methods (:func:`warm_eigenpairs` returns None).
BAND = 5
#: Block vectors beyond the k wanted ones, at most (see the module docstring): fixed
#: vectors complete a guess of k rows or fewer with this many.
GUARD_VECTORS = 2
#: Guard rows worth keeping for the next call (``lowest_eigenpairs(with_guards=True)``):
#: one kept guard does the work of two fixed ones (module docstring).
KEPT_GUARDS = 1
#: Steps of block inverse iteration before giving up. A warm start from the previous
#: point of the gecko branch needs 2–4; much more means the guess was poor, and the cold
#: path is then about as cheap.
MAX_ITERATIONS = 10
#: The residual floor, relative to ‖K‖∞: below |θ − σ| = RESIDUAL_FLOOR ‖K‖∞ the test is
#: the absolute r ≤ tol · RESIDUAL_FLOOR · ‖K‖∞ = 1e-12 ‖K‖∞. It sits well above the
#: rounding level of a residual (ε ‖K‖) and low enough that the eigenvalue error r²/g
#: (g the gap to the rest of the spectrum) stays below LAPACK's own, ε ‖K‖, for any gap
#: g > (1e-12)² ‖K‖ / ε ≈ 5e-9 ‖K‖; the gecko tangent has eigenvalues of 1e-8–1e-6 ‖K‖,
#: so there the floor is what decides.
RESIDUAL_FLOOR = 1e-5


# --- the iteration ------------------------------------------------------------------------

def block_inverse_iteration(ab, norm, origin, guess, k, tol, floor, max_iter,
                            shift_fraction):
    """The k lowest Ritz pairs of K refined from ``guess``; see :func:`warm_eigenpairs`
    (K of half-bandwidth 5, n > 10).

    ``origin`` is (lt, σ, negative) or None. Returns (status, theta (p,), V (p, n),
    residual (p,), iterations, tau, tau_count, tau_growth, shifts): status 0 converged,
    1 not converged, 2 no low shift found, 3 unusable block; ``tau_count`` is the number
    of eigenvalues below τ (−1 if K − τI was not factored or broke down); ``shifts`` are
    the shifts used.
    """
    n = ab.shape[1]
    p, fixed, shift_rate = _block_start(guess, k, n)
    negative = -1 if origin is None else int(origin[2])
    if negative >= 0:
        # the usual cases (K's factor at hand, definite or not): one numba call
        (status, it, nshift, _, theta, V, residual, sigmas, tau, tau_count,
         tau_growth) = _block_iteration(ab, norm, origin[0], float(origin[1]),
                                        negative == 0, guess, fixed, k, p, tol, floor,
                                        max_iter, shift_fraction, shift_rate)
        if status != _REORTHONORMALIZE:
            return (status, theta, V, residual, it, tau, tau_count, tau_growth,
                    tuple(sigmas[:nshift].tolist()))
    (V, theta, residual, KV, XW, M, H, C, scratch, op, KY, lts, sigmas, exact,
     tau_out) = _workspace(n, p, k, guess, fixed)
    # the factorizations of K − σI in use: slot o has the shift sigmas[o], the factor
    # ``first`` (o = 0: the origin's, or the low shift's without one) or lts[o] and
    # exact[o]: whether K x = v + σ x may stand in for K x (growth at most EXACT_GROWTH)
    first = lts[0]
    nshift = 0

    def result(status, it):
        return (status, theta, V, residual, it, float(tau_out[0]), int(tau_out[1]),
                float(tau_out[2]), tuple(sigmas[:nshift].tolist()))

    # slot 0: the origin (or the low shift without one), the scale of the test; then the
    # low shift next to the origin; then the shifts of single rows, τ among them
    low_slot = -1
    if negative == 0:
        # (a definite block that collapsed in _block_iteration: again, with the repair)
        first = origin[0]
        sigmas[0], exact[0], nshift = origin[1], True, 1
    else:  # (without an origin, or an indefinite one again, with the repairs)
        if (not _cholesky_qr(V, CHOLESKY_QR_LIMIT) > 0.0
                and orthonormalize_rows(V, p - m) < 0):
            return result(3, 0)
        lt, sigma = (origin[0], float(origin[1])) if negative > 0 else (lts[0], 0.0)
        status, nshift, low_slot = _indefinite_start(
            ab, norm, lt, sigma, negative, lts, sigmas, exact, V, theta, KV, XW, M, H, C,
            op, scratch, k, residual, tol, floor, KY)
        if status != 0:
            return result(status, 0)
        if negative > 0:
            first = origin[0]
    it, locked, row_shifts = 1, 0, False
    while True:
        code, it, nshift, locked, row_shifts = _iterate(
            ab, norm, first, lts, sigmas, exact, nshift, V, theta, KV, XW, M, H, C, op,
            scratch, KY, residual, k, tol, floor, low_slot, shift_fraction, shift_rate,
            tau_out, max_iter, it, locked, row_shifts)
        if code != _REORTHONORMALIZE:
            return result(code, it)
        # X numerically rank deficient (now in V): re-orthonormalize and go on
        if orthonormalize_rows(V, p) < 0:
            return result(3, it)
        it += 1


def _block_start(guess, k, n):
    """(p, fixed, shift rate) of a block iteration from ``guess`` for k pairs: the block
    has p = k + g rows, the guess's first ones and then ``fixed`` vectors (g: the guess's
    rows beyond the k-th, up to ``GUARD_VECTORS``, or that many fixed vectors for a guess
    of k rows or fewer), and the rows' shift rate says whether the guards are the
    guess's own, kept from the previous call (see ``KEPT_GUARD_SHIFT_RATE``)."""
    rows = guess.shape[0]
    extra = rows - k
    p = k + (extra if 1 <= extra <= GUARD_VECTORS else GUARD_VECTORS)
    m = min(rows, p)
    shift_rate = KEPT_GUARD_SHIFT_RATE if m > k else ROW_SHIFT_RATE
    fixed = _fixed_vectors(n, 0, p - m) if m < p else _NO_ROWS
    return p, fixed, shift_rate


#: :func:`definite_warm`'s answer where :func:`warm_prepared` must decide.
GENERAL = object()


def definite_warm(ab, norm: float, lt, guess, k: int, tol: float):
    """:func:`warm_prepared` with the LDLᵀ factor ``lt`` of K itself as the origin (σ = 0,
    K positive definite), as the engine asks at every stable point: the same iteration
    on the same inputs (the same bits), handed back as the engine keeps it, without a
    :class:`SubspaceResult`.

    Returns (values, vectors, rows, iterations, residuals, next_value, tau, tau_count,
    tau_growth) as there; None where it does not converge (where :func:`warm_prepared`
    returns None); :data:`GENERAL` where :func:`warm_prepared` must decide (a block that
    collapsed and needs its repair, Ritz values out of order).
    """
    p, fixed, shift_rate = _block_start(guess, k, ab.shape[1])
    (status, it, _, ordered, theta, V, residual, _, tau, tau_count,
     tau_growth) = _block_iteration(ab, norm, lt, 0.0, True, guess, fixed, k, p, tol,
                                    RESIDUAL_FLOOR * norm, MAX_ITERATIONS,
                                    ROW_SHIFT_FRACTION, shift_rate)
    if status != 0:
        return GENERAL if status == _REORTHONORMALIZE else None
    if not ordered:
        return GENERAL
    rows = V[:k + KEPT_GUARDS]
    return (theta[:k], rows[:k], rows, it, residual[:k], theta[k], tau, tau_count,
            tau_growth)


#: :func:`_iterate`'s request to re-orthonormalize the block (in Python, where the
#: repairs of a rank-deficient block are).
_REORTHONORMALIZE = 4
_NO_ROWS = np.zeros((0, 1))
_NO_ROWS.flags.writeable = False  # typed as the read-only fixed vectors are


@njit(cache=True, error_model="numpy")
def _workspace(n, p, k, guess, fixed):
    """The arrays of a block iteration of p rows for k pairs, V the first rows of
    ``guess`` and then the rows of ``fixed``: (V, θ, residual, KV, XW, M, H, C, scratch,
    op, KY, lts, sigmas, exact, tau_out). ``lts`` has a factor slot per shift (slot 0
    for the low shift without an origin), ``tau_out`` is (τ, its count, its growth)."""
    V = np.empty((p, n))
    m = min(guess.shape[0], p)
    for r in range(p):
        src = guess[r] if r < m else fixed[r - m]
        v = V[r]
        for q in range(n):
            v[q] = src[q]
    theta = np.zeros(p)
    residual = np.empty(p)  # (the k first set by each step)
    KV = np.empty((k, n))
    XW = np.empty((2 * p, n))
    M = np.empty((p, p))
    H = np.empty((p, p))
    C = np.zeros((p, p + 1))
    scratch = np.zeros(n)
    op = np.zeros(p, dtype=np.int64)
    KY = np.empty((k, n))
    lts = np.empty((k + 2, n, BAND + 1))
    sigmas = np.zeros(k + 2)
    exact = np.zeros(k + 2, dtype=np.bool_)
    tau_out = np.empty(3)
    tau_out[0], tau_out[1], tau_out[2] = np.nan, -1.0, np.inf
    return V, theta, residual, KV, XW, M, H, C, scratch, op, KY, lts, sigmas, exact, tau_out


@njit(cache=True, error_model="numpy")
def _block_iteration(ab, norm, lt, sigma, definite, guess, fixed, k, p, tol, floor,
                     max_iter, shift_fraction, shift_rate):
    """:func:`block_inverse_iteration` with K − σI factored (``lt``: the origin), in one
    call: (status, steps, nshift, whether the k first Ritz values ascend, θ, V, residual,
    sigmas, τ, its count, its growth), status as there or ``_REORTHONORMALIZE`` (the
    caller starts again on the path that repairs it). (The one compiled entry for the
    warm start at a stable point as well, :func:`definite_warm`, which takes its parts
    of the result in Python: numba links a jitted callee's code into each caller's
    module and generates it there again, so a second entry would compile the whole
    iteration twice.)

    ``definite``: K − σI is positive definite. Inverse iteration then needs only a
    basis: a rank-deficient V gives a rank-deficient X = (K − σI)⁻¹ V, which the
    Rayleigh–Ritz step detects and repairs; ``_REORTHONORMALIZE`` where the block
    collapsed after row shifts. Otherwise the block is orthonormalized by Cholesky QR
    (``_REORTHONORMALIZE`` where that fails), and the Rayleigh–Ritz pairs of the guess
    decide whether a low shift below the spectrum joins the origin. (One compiled entry
    for both, with :func:`_indefinite_start` and :func:`_iterate` inlined.)"""
    n = ab.shape[1]
    (V, theta, residual, KV, XW, M, H, C, scratch, op, KY, lts, sigmas, exact,
     tau_out) = _workspace(n, p, k, guess, fixed)
    # (constant arguments cast to int64 and bool_ here and below: numba compiles a
    # jitted callee, and everything it calls, once more for each literal argument)
    status, it, nshift, low_slot = np.int64(0), np.int64(0), np.int64(1), np.int64(-1)
    if definite:
        sigmas[0] = sigma
        exact[0] = True
    elif not _cholesky_qr(V, CHOLESKY_QR_LIMIT) > 0.0:
        status, nshift = np.int64(_REORTHONORMALIZE), np.int64(0)
    else:
        status, nshift, low_slot = _indefinite_start(
            ab, norm, lt, sigma, np.int64(1), lts, sigmas, exact, V, theta, KV, XW, M, H,
            C, op, scratch, k, residual, tol, floor, KY)
    if status == 0:
        status, it, nshift, _, _ = _iterate(
            ab, norm, lt, lts, sigmas, exact, nshift, V, theta, KV, XW, M, H, C, op,
            scratch, KY, residual, k, tol, floor, low_slot, shift_fraction, shift_rate,
            tau_out, max_iter, np.int64(1), np.int64(0), np.bool_(False))
    ordered = status == 0
    for i in range(k - 1):
        if theta[i] > theta[i + 1]:
            ordered = False
    return (status, it, nshift, ordered, theta, V, residual, sigmas, tau_out[0],
            int(tau_out[1]), tau_out[2])


# (inlined into _block_iteration, its one jitted caller: see there)
@njit(cache=True, error_model="numpy", inline="always")
def _indefinite_start(ab, norm, lt, sigma, negative, lts, sigmas, exact, V, theta, KV, XW,
                      M, H, C, op, scratch, k, residual, tol, floor, KY):
    """The shifts of a block V (orthonormal) for an indefinite K: the Rayleigh–Ritz of V
    itself, then slot 0 the origin (``lt``, σ; ``negative > 0``, its negative count) and,
    where the lowest Ritz value is negative and farther from zero than the k-th (or
    without an origin, ``negative < 0``), a low shift below the spectrum after it.
    Returns (status, nshift, low slot): status 0, or 2 (no low shift found) or 3 (the
    block is numerically rank deficient)."""
    if not _rayleigh_ritz(ab, lts[0], lts, sigmas, np.int64(0), exact, V, theta, KV, XW,
                          M, H, C, op, np.int64(0), np.bool_(True), scratch, k, residual,
                          np.int64(-1), tol, floor, KY)[0]:
        return 3, 0, -1
    need_low = negative < 0 or (
        theta[0] < 0.0 and abs(theta[0]) > LOW_SHIFT_RATIO * abs(theta[k - 1]))
    nshift = 0
    if negative > 0:
        sigmas[0] = sigma
        exact[0] = factor_growth(lt, norm + abs(sigma)) <= EXACT_GROWTH
        nshift = 1
    low_slot = -1
    if need_low:
        s = _low_shift(ab, norm, theta[0], max(theta[1] - theta[0], floor), lts[nshift])
        if not math.isfinite(s):
            return 2, nshift, -1
        if nshift:
            low_slot = 1
        sigmas[nshift], exact[nshift] = s, True
        nshift += 1
    return 0, nshift, low_slot


@njit(cache=True, error_model="numpy")
def _rayleigh_ritz(ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, C, op,
                   locked, step0, scratch, k, residual, low, tol, floor, KY):
    """V, θ, KV ← one step's Ritz pairs and their tests: (ok, m, all, confirmed), m, all
    and confirmed those of :func:`~peelcont.linalg.rayleigh_ritz._update`; ok False if X
    is numerically rank deficient (then X is in XW, V and θ are unchanged). ``step0``:
    the Rayleigh–Ritz of V itself, which tests nothing."""
    _products(ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, op, locked,
              step0, scratch)
    if not _reduce(M, H, theta, C):
        return False, 0, False, False
    lead, passed, confirmed = _update(XW, C, k, V, KV, theta, residual, scratch, sigmas,
                                      low, -1.0 if step0 else tol, floor, ab, KY)
    return True, lead, passed, confirmed


# (inlined into _block_iteration, its one jitted caller: see there)
@njit(cache=True, error_model="numpy", inline="always")
def _iterate(ab, norm, first, lts, sigmas, exact, nshift, V, theta, KV, XW, M, H, C, op,
             scratch, KY, residual, k, tol, floor, low, shift_fraction, shift_rate, tau_out,
             max_iter, it, locked, row_shifts):
    """The steps ``it`` … ``max_iter`` of :func:`block_inverse_iteration` on its arrays, in
    one call: (code, step, nshift, locked, row_shifts), code 0 converged, 1 not
    converged, or ``_REORTHONORMALIZE`` (X numerically rank deficient after row shifts:
    X is in V, to be re-orthonormalized before the next step; the other values resume
    the iteration there)."""
    p = V.shape[0]
    n = V.shape[1]
    while it <= max_iter:
        ok, lead, passed, confirmed = _rayleigh_ritz(
            ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, C, op, locked,
            np.bool_(False), scratch, k, residual, low, tol, floor, KY)
        if not ok and not row_shifts and _rayleigh_ritz(
                ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, C, op,
                np.int64(0), np.bool_(True), scratch, k, residual, low, tol, floor, KY)[0]:
            # X numerically rank deficient before any row shift: the rows collapse onto
            # an eigenvalue far nearer the origin than the others (a near-null mode).
            # The Ritz pairs of the block itself place a shift at every wanted pair.
            nshift = _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, nshift,
                                     shift_fraction, 0.0, tau_out, np.bool_(False))
            row_shifts = True
            locked = 0
            it += 1
            continue
        if not ok:
            for r in range(p):
                v = V[r]
                x = XW[r]
                for q in range(n):
                    v[q] = x[q]
            return _REORTHONORMALIZE, it, nshift, 0, row_shifts
        locked = min(lead, k - 1)  # the k-th pair iterates on, with the guards
        if passed:  # and the test again, on explicit products with K
            if confirmed:
                return 0, it, nshift, locked, row_shifts
            locked = 0
        if not row_shifts:  # (a rank-deficient first step must not skip them)
            nshift = _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, nshift,
                                     shift_fraction, shift_rate, tau_out, np.bool_(True))
            row_shifts = True
        it += 1
    return 1, max_iter, nshift, locked, row_shifts


# --- the driver -------------------------------------------------------------------------

class SubspaceResult(NamedTuple):
    """Converged lowest Ritz pairs of a warm-started block inverse iteration.

    Attributes
    ----------
    values : (k,) ndarray
        Rayleigh quotients of ``vectors``, ascending.
    vectors : (k, n) ndarray
        Orthonormal rows.
    residuals : (k,) ndarray
        ‖K y − θ y‖₂ of each row (explicit products with K).
    next_value : float
        The Ritz value after the k-th (a guard's): an upper bound of λ_k, K's (k+1)-th
        lowest eigenvalue (Cauchy interlacing).
    guards : (g, n) ndarray
        The block's first ``KEPT_GUARDS`` guard rows: Ritz vectors above the k-th, not
        converged, the start of the next call's guard rows (append them to its
        guess).
    iterations : int
        Steps of block inverse iteration.
    shifts : tuple of float
        The shifts of the factorizations used (origin, low shift, row shifts: as they
        apply).
    tau, tau_count, tau_growth : float, int, float
        τ, the number of eigenvalues of K below it (−1 if not counted) and the element
        growth of that count (see :func:`shifted_ldlt`).
    rows : (k + g, n) ndarray
        ``vectors`` followed by ``guards`` (a view of the block when its Ritz values
        came in order, else a copy).
    """

    values: np.ndarray
    vectors: np.ndarray
    residuals: np.ndarray
    next_value: float
    iterations: int
    shifts: tuple
    tau: float
    tau_count: int
    tau_growth: float
    guards: np.ndarray
    rows: np.ndarray


def warm_eigenpairs(ab, k, guess, origin, norm, tol, max_iter=MAX_ITERATIONS):
    """The k lowest Ritz pairs of K refined from ``guess``; None if they do not converge.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage (float64, C-contiguous).
    k : int
        Number of wanted pairs, 1 ≤ k, k + GUARD_VECTORS ≤ n.
    guess : (m, n) ndarray
        Approximate eigenvectors as rows, m ≥ 1 (typically the previous point's, with
        their guard rows). The block is its first k + g rows (g: the guess's rows
        beyond the k-th, up to ``GUARD_VECTORS``), completed by :func:`fixed_vectors`.
    origin : tuple (lt, sigma, negative) or None
        An LDLᵀ factor of K − σI with σ at (or just below) zero and its negative pivot
        count, if there is one; ``negative == 0`` certifies σ below the spectrum.
    norm : float
        ‖K‖∞ (the scale of the residual floor).
    tol : float
        Relative residual of the convergence test (module docstring).
    max_iter : int
        Steps at most.
    """
    ab = np.ascontiguousarray(ab, dtype=float)
    guess = np.ascontiguousarray(guess, dtype=float)
    kd1, n = ab.shape
    if kd1 > BAND + 1 or n <= 2 * BAND:
        return None
    if origin is not None:
        origin = (np.ascontiguousarray(origin[0], dtype=float), float(origin[1]),
                  int(origin[2]))
    if kd1 < BAND + 1:  # zero diagonals: the same factors, solves and counts
        ab = np.concatenate([ab, np.zeros((BAND + 1 - kd1, n))])
        if origin is not None:
            lt = np.zeros((n, BAND + 1))
            lt[:, :kd1] = origin[0]
            origin = (lt,) + origin[1:]
    return warm_prepared(ab, k, guess, origin, norm, tol, max_iter)


def warm_prepared(ab, k, guess, origin, norm, tol, max_iter=MAX_ITERATIONS):
    """:func:`warm_eigenpairs` of inputs as the iteration takes them: ``ab`` of
    half-bandwidth :data:`BAND` and n > 2 BAND, ``guess`` and the origin's factor
    C-contiguous float64 (a caller whose inputs are its own, the engine's factorization,
    skips the conversions)."""
    (status, theta, V, residual, iterations, tau, tau_count, tau_growth,
     shifts) = block_inverse_iteration(ab, float(norm), origin, guess, int(k), float(tol),
                                       RESIDUAL_FLOOR * float(norm), int(max_iter),
                                       ROW_SHIFT_FRACTION)
    if status != 0:
        return None
    values, vectors, residuals = theta[:k], V[:k], residual[:k]
    guards, rows = V[k:k + KEPT_GUARDS], V[:k + KEPT_GUARDS]
    th = values.tolist()
    if th != sorted(th):  # the Rayleigh quotients of the Ritz vectors, out of order
        order = np.argsort(values, kind="stable")
        values, vectors, residuals = values[order], vectors[order], residuals[order]
        rows = np.concatenate((vectors, guards))
    return SubspaceResult(values, vectors, residuals, float(theta[k]), int(iterations),
                          shifts, tau, tau_count, tau_growth, guards, rows)
