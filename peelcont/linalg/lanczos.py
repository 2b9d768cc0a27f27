"""Lowest eigenpairs of a banded symmetric K by shift-invert Lanczos on its LDLᵀ.

LAPACK's banded eigensolver (``dsbevx``) first reduces the whole band to tridiagonal
form, O(n² kd), more than everything else one continuation point costs. The few lowest
eigenvalues need much less: with a shift σ below the spectrum (certified by the inertia
of K − σI: no negative pivot), the lowest eigenvalues of K are the largest of
A = (K − σI)⁻¹, which Lanczos finds in a few dozen products with A — each one banded
solve with the LDLᵀ of K − σI, O(n kd). With full reorthogonalization and a fixed start
vector the result is deterministic (a resumed run reproduces it bit for bit). This is
the *cold* path, used without a warm start; from the previous point's eigenvectors,
:mod:`peelcont.linalg.subspace` is several times cheaper.

Accuracy: the iteration stops when the wanted Ritz pairs (μ, y) of A have residuals
‖A y − μ y‖₂ ≤ ``tol`` · μ; the eigenvalue error of A is then at most that residual
squared over the gap to the rest of A's spectrum (Kato–Temple), which puts λ = σ + 1/μ
within about tol² relative of an eigenvalue of K for an isolated one. Lanczos from one
start vector sees one copy of a multiple eigenvalue, and a Ritz value can converge to an
eigenvalue above a missed one: :func:`peelcont.linalg.eigen.lowest_eigenpairs` certifies
the result by an inertia count, and falls back to LAPACK where Lanczos did not converge
(clustered eigenvalues, a shift that cannot be certified) or the count disagrees.

Compile cost: numba compiles only the banded solve (at half-bandwidth 5 the sweeps of
the warm path, :func:`~peelcont.linalg.block_solve._sweeps`; else
:func:`~peelcont.linalg.block_solve.invert_rows`); the loop over the Krylov dimension, the
full reorthogonalization (:func:`_orthogonalize`), the tridiagonal eigenproblem
(LAPACK's ``dstev``) and the Ritz vectors are numpy, BLAS and LAPACK.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.linalg.lapack import dstev

from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.block_solve import _sweeps, invert_rows

#: Krylov dimension at most; beyond it the LAPACK fallback is cheaper.
MAX_DIMENSION = 60
#: Relative Ritz residual at which a wanted eigenvalue counts as converged.
TOLERANCE = 1e-7
#: Growth bound of the LDLᵀ of K − σI (it is positive definite, so no growth at all).
_GROWTH = 1e8
#: The convergence test runs at every CHECK_EVERY-th Krylov dimension (and at the last).
CHECK_EVERY = 4
#: Ritz vectors beyond the k wanted ones in the start that Lanczos hands to a block
#: inverse iteration (that iteration's guard vectors).
GUARDS = 2


def _shifted(ab, sigma):
    out = ab.copy()
    out[0] -= sigma
    return out


@functools.lru_cache(maxsize=8)
def _start_vector(n):
    """A fixed vector with no special structure (deterministic, never orthogonal to a
    smooth mode); read-only, cached per size."""
    x = 0.5
    chaos = np.empty(n)
    for i in range(n):
        x = (x * 3.9 * (1.0 - x)) % 1.0  # logistic map: aperiodic, reproducible
        chaos[i] = x
    v = chaos - 0.47 + 0.1 * np.sin(0.37 * np.arange(n))
    v /= math.sqrt(float(v @ v))
    v.flags.writeable = False
    return v


def _orthogonalize(V, m, beta, x):
    """One Lanczos step after the solve x = A v_m: α = v_m · x, x ← x − α v_m − β_m v_{m−1},
    full reorthogonalization against v_0..v_m (classical Gram–Schmidt on the block, twice:
    twice is enough), β_{m+1} = ‖x‖ and v_{m+1} = x / β_{m+1} (if it is not zero).
    Returns (α, β_{m+1}). (BLAS on the block: no compile, and faster than a jitted loop
    beyond a few vectors.)"""
    vm = V[m]
    a = float(vm @ x)
    if m > 0:
        x -= a * vm + beta[m] * V[m - 1]
    else:
        x -= a * vm
    Vm = V[:m + 1]
    for _ in range(2):
        x -= (Vm @ x) @ Vm
    b = math.sqrt(float(x @ x))
    if b > 0.0 and m + 1 < V.shape[0]:
        np.divide(x, b, out=V[m + 1])
    return a, b


def _lanczos(lt, k, tol, m_max):
    """Largest k eigenvalues θ of A = (LDLᵀ)⁻¹ (descending) and their Ritz vectors.

    Returns (θ, vectors (k, n), next θ or 0, converged, start) with "next θ" the
    (k+1)-th largest Ritz value, a lower bound of A's (k+1)-th largest eigenvalue
    (interlacing), and ``basis`` = (Lanczos vectors, eigenvectors of the last tridiagonal
    problem solved, its dimension), or None if none was solved, converged or not: what
    :func:`ritz_start` makes the start of a block inverse iteration from.
    """
    n = lt.shape[0]
    V = np.zeros((m_max + 1, n))
    alpha = np.zeros(m_max)
    beta = np.zeros(m_max + 1)
    V[0] = _start_vector(n)
    XW = np.empty((2, n))
    factors, zero = lt[None], np.zeros(1)
    band5 = lt.shape[1] == 6 and n > 10  # the sweeps of the warm path
    op, scratch = np.zeros(1, dtype=np.int64), np.zeros(n)
    start = None
    for m in range(m_max):
        if band5:  # XW[0] = A v_m
            XW[0] = V[m]
            _sweeps(lt, factors, op, XW, 0, 1, scratch)
        else:
            invert_rows(lt, factors, zero, zero, V[m:m + 1], XW, 0)
        a, b = _orthogonalize(V, m, beta, XW[0])
        alpha[m] = a
        beta[m + 1] = b
        dim = m + 1
        if dim >= k + 2 and (dim % CHECK_EVERY == 0 or b == 0.0 or dim == m_max
                             or dim == n):
            vals, vecs, info = dstev(alpha[:dim], beta[1:dim])
            if info == 0:
                top = vals[::-1][:k]  # descending
                bound = np.abs(b * vecs[dim - 1, ::-1][:k])
                start = (vecs, dim)
                if (np.all(top > 0.0) and np.all(bound <= tol * top)) or b == 0.0:
                    C = vecs[:, ::-1][:, :k]
                    Y = C.T @ V[:dim]
                    Y /= np.sqrt(np.einsum("ij,ij->i", Y, Y))[:, None]
                    nxt = float(vals[dim - 1 - k]) if dim > k else 0.0
                    return top.copy(), Y, nxt, True, (V, vecs, dim)
        if b == 0.0 or dim == n:
            break
    if start is not None:
        start = (V, start[0], start[1])
    return np.zeros(k), np.zeros((k, n)), 0.0, False, start


def ritz_start(basis, count):
    """Unit Ritz vectors (rows) of the ``count`` largest Ritz values of a Lanczos run
    (its ``basis``, as :func:`lanczos_eigenpairs` returns it with ``basis=True``; fewer
    rows if the Krylov space is smaller), converged or not."""
    V, vecs, dim = basis
    C = vecs[:, ::-1][:, :min(count, dim)]
    Y = C.T @ V[:dim]
    Y /= np.sqrt(np.einsum("ij,ij->i", Y, Y))[:, None]
    return Y


def certified_shift(ab, skip_first):
    """A shift σ below the spectrum of K, with the LDLᵀ of K − σI that certifies it.

    Just below zero if K is positive definite (then the θ = 1/(λ − σ) are as well
    separated as the spectrum itself); otherwise lowered by factors of 4 until K − σI
    has no negative pivot, then bisected three times towards the lowest eigenvalue
    (each try is one O(n kd) factorization). ``skip_first`` skips the first try,
    σ = −1e-10 ‖K‖∞, when the caller already knows it fails. Returns (lt, σ, found).
    """
    ab = np.ascontiguousarray(ab, dtype=float)
    norm = float(band_norm_inf(ab))
    scale = norm if norm > 0 else 1.0
    step = 1e-10 * scale
    lo = 0.0  # a shift known to be above the lowest eigenvalue (none yet)
    if skip_first:
        lo = -step
        step *= 4.0

    def definite(sigma):
        lt, status, _, neg, zeros, _, _ = ldlt_factor_banded(_shifted(ab, sigma), _GROWTH)
        return lt, status == -1 and neg == 0 and zeros.size == 0

    lt = np.zeros((0, 0))
    found = False
    for _ in range(64):
        lt, found = definite(-step)
        if found:
            break
        lo = -step
        step *= 4.0
    if not found:
        return lt, 0.0, False
    sigma = -step
    if lo < 0.0:
        hi = sigma  # below the spectrum
        for _ in range(3):
            mid = 0.5 * (lo + hi)
            lt2, ok = definite(mid)
            if ok:
                hi, lt = mid, lt2
            else:
                lo = mid
        sigma = hi
    return lt, sigma, True


def lanczos_eigenpairs(lt, sigma: float, k: int, tol: float = TOLERANCE, basis=False):
    """The k lowest eigenpairs of K from the LDLᵀ ``lt`` of K − σI, σ below the spectrum.

    Returns
    -------
    values : (k,) ndarray
        σ + 1/θ for the k largest Ritz values θ of (K − σI)⁻¹, ascending.
    vectors : (k, n) ndarray
        Their Ritz vectors (orthonormal rows).
    next_value : float
        σ + 1/θ for the next Ritz value: an upper bound of K's (k+1)-th eigenvalue
        (inf if there is none).
    converged : bool
        False if Lanczos did not converge within ``MAX_DIMENSION`` (then the other
        outputs are meaningless).
    basis : tuple or None
        Only with ``basis=True``: the run's basis for :func:`ritz_start` (None if no
        tridiagonal problem was solved), converged or not.
    """
    lt = np.ascontiguousarray(lt, dtype=float)
    n = lt.shape[0]
    theta, Y, nxt, ok, run = _lanczos(lt, int(k), float(tol), min(MAX_DIMENSION, n))
    with np.errstate(divide="ignore"):
        values = sigma + 1.0 / theta
    next_value = sigma + 1.0 / nxt if nxt > 0.0 else np.inf
    if basis:
        return values, Y, next_value, bool(ok), run
    return values, Y, next_value, bool(ok)


def lowest_eigenvalues_lanczos(ab, k: int, tol: float = TOLERANCE):
    """The ``k`` lowest eigenvalues (ascending) of K, or None if Lanczos did not converge.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage.
    k : int
        How many; must be well below n (the caller falls back to LAPACK otherwise).
    """
    ab = np.ascontiguousarray(ab, dtype=float)
    lt, sigma, found = certified_shift(ab, False)
    if not found:
        return None
    vals, _, _, ok = lanczos_eigenpairs(lt, sigma, int(k), float(tol))
    return vals if ok else None
