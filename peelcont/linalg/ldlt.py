"""Banded symmetric LDLᵀ without pivoting, with its inertia (numba).

K = L D Lᵀ with L unit lower triangular of the same half-bandwidth kd as K and D
diagonal. Without pivoting the band is preserved and the cost is O(n kd²) for the
factorization and O(n kd) per solve, with no fill-in and no dense matrix. By Sylvester's
law of inertia, L D Lᵀ is a congruence, so the number of negative pivots d_j is the number
of negative eigenvalues of K; it comes for free with the factorization that the Newton
corrector needs anyway, which is why stability (SPEC §8) costs nothing extra.

Symmetric indefinite elimination without pivoting is backward stable only while the
entries of the Schur complements stay bounded. The factorization therefore watches the
*element growth* of each elimination step, ``w_i² / |d_j|`` for the sub-diagonal entries
``w_i`` of column j, against ``growth_limit · ‖K‖∞``: a zero or tiny pivot that still has
to eliminate non-zero entries makes that ratio blow up, and the factorization reports a
breakdown instead of returning garbage (the caller then falls back to banded LU, see
:mod:`peelcont.linalg.factorization`). A tiny pivot with nothing left to eliminate (the
last one, typically, at an exact fold of a structure whose leading sub-blocks are stable)
is harmless and is kept: the bordered solver deflates it (:mod:`peelcont.linalg.bordered`).

Storage of the factor: ``lt`` of shape (n, kd + 1), ``lt[j, 0] = d_j`` and
``lt[j, i] = L[j + i, j]`` — the transpose of LAPACK's band layout, so that the column
being eliminated and the rows it updates are contiguous in memory (about 1.7× faster
than working in the (kd + 1, n) layout at kd = 5).

All kernels are ``@njit(cache=True)`` and compile on first call, never at import.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_EPS = 2.220446049250313e-16
_TINY = 2.2250738585072014e-308


@njit(cache=True, error_model="numpy")
def band_norm_inf(ab):
    """‖K‖∞ (largest absolute row sum) of K in lower banded storage (kd + 1, n), O(n kd)."""
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    s = np.zeros(n)
    for j in range(n):
        s[j] += abs(ab[0, j])
        m = min(kd, n - 1 - j)
        for i in range(1, m + 1):
            a = abs(ab[i, j])
            s[j + i] += a
            s[j] += a
    out = 0.0
    for j in range(n):
        if s[j] > out:
            out = s[j]
    return out


@njit(cache=True, error_model="numpy")
def ldlt_factor_banded(ab, growth_rel):
    """Copy, check and factor K in one pass (the hot path of every Newton iteration).

    Parameters
    ----------
    ab : (kd + 1, n) array
        K in LAPACK lower banded storage (not modified; the unused bottom-right
        triangle is ignored).
    growth_rel : float
        Bound on the element growth ``w² / |d|`` of one elimination step, relative to
        ‖K‖∞.

    Returns
    -------
    lt : (n, kd + 1) array
        The factor (see the module docstring). Zero pivots with nothing left to
        eliminate are replaced by eps·‖K‖∞ (eps if K = 0).
    status : int
        -1 success, -2 a non-finite entry, else the column where the growth bound was
        exceeded (``lt`` is then undefined).
    norm : float
        ‖K‖∞.
    negative : int
        Negative pivots.
    zeros : int array
        Indices of the regularized zero pivots.
    dmin, dmax : float
        Smallest and largest |pivot| (after regularization).
    """
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    a = np.empty((n, kd + 1))
    zeros = np.empty(n, dtype=np.int64)
    # copy, finiteness check and absolute row sums (‖K‖∞, as band_norm_inf) in one pass
    s = np.zeros(n)
    for j in range(n):
        m = min(kd, n - 1 - j)
        for i in range(m + 1):
            v = ab[i, j]
            if not np.isfinite(v):
                return a, -2, np.nan, 0, zeros[:0], 0.0, 0.0
            a[j, i] = v
            av = abs(v)
            s[j] += av
            if i > 0:
                s[j + i] += av
        for i in range(m + 1, kd + 1):
            a[j, i] = 0.0
    norm = 0.0
    for j in range(n):
        if s[j] > norm:
            norm = s[j]
    limit = growth_rel * max(norm, _TINY)
    for j in range(n):
        dj = a[j, 0]
        m = min(kd, n - 1 - j)
        if m <= 0:
            continue
        if dj == 0.0:
            for i in range(1, m + 1):
                if a[j, i] != 0.0:
                    return a, j, norm, 0, zeros[:0], 0.0, 0.0
            continue  # an exactly decoupled zero pivot: nothing to eliminate
        inv = 1.0 / dj
        for p in range(1, m + 1):
            wp = a[j, p]
            if wp == 0.0:
                continue
            lp = wp * inv
            if not (abs(wp * lp) <= limit):  # also catches inf and nan
                return a, j, norm, 0, zeros[:0], 0.0, 0.0
            row = a[j + p]
            for r in range(p, m + 1):
                row[r - p] -= a[j, r] * lp
        for i in range(1, m + 1):
            a[j, i] *= inv
    tiny = _EPS * (norm if norm > 0 else 1.0)
    neg = 0
    nz = 0
    dmin = np.inf
    dmax = 0.0
    for j in range(n):
        v = a[j, 0]
        if v == 0.0:
            a[j, 0] = tiny
            v = tiny
            zeros[nz] = j
            nz += 1
        elif v < 0.0:
            neg += 1
        av = abs(v)
        if av < dmin:
            dmin = av
        if av > dmax:
            dmax = av
    return a, -1, norm, neg, zeros[:nz], dmin, dmax


@njit(cache=True, error_model="numpy")
def ldlt_forward_inplace(lt, b):
    """Solve L y = b in place (b of shape (n, k))."""
    n, kd1 = lt.shape
    k = b.shape[1]
    for j in range(n):
        m = min(kd1 - 1, n - 1 - j)
        for i in range(1, m + 1):
            lij = lt[j, i]
            if lij != 0.0:
                for c in range(k):
                    b[j + i, c] -= lij * b[j, c]


@njit(cache=True, error_model="numpy")
def ldlt_backward_inplace(lt, b):
    """Solve Lᵀ x = z in place (b of shape (n, k))."""
    n, kd1 = lt.shape
    k = b.shape[1]
    for j in range(n - 1, -1, -1):
        m = min(kd1 - 1, n - 1 - j)
        for i in range(1, m + 1):
            lij = lt[j, i]
            if lij != 0.0:
                for c in range(k):
                    b[j, c] -= lij * b[j + i, c]


@njit(cache=True, error_model="numpy")
def ldlt_solve_inplace(lt, b):
    """Solve K x = b in place with K = L D Lᵀ (b of shape (n, k))."""
    ldlt_forward_inplace(lt, b)
    n = lt.shape[0]
    k = b.shape[1]
    for j in range(n):
        dj = lt[j, 0]
        for c in range(k):
            b[j, c] /= dj
    ldlt_backward_inplace(lt, b)


@njit(cache=True, error_model="numpy")
def ldlt_bordered_scalar(lt, b, c, e, f, g):
    """Border width 1, no pivot deflated: block elimination in the LDLᵀ basis, fused.

    Solves [[K, b], [cᵀ, e]] [x; y] = [f; g] with K = L D Lᵀ by one forward sweep of
    (b, c, f), the Schur complement S = e − Σ ĉ_j b̂_j / d_j and one backward sweep.

    Returns (x, y, det_sign, rcond) with det_sign the sign of det of the bordered matrix
    and rcond = |S| / Σ|terms of S| (the cancellation in the Schur complement).
    """
    n, kd1 = lt.shape
    kd = kd1 - 1
    bh = b.copy()
    ch = c.copy()
    z = f.copy()
    for j in range(n):
        m = min(kd, n - 1 - j)
        bj = bh[j]
        cj = ch[j]
        fj = z[j]
        for i in range(1, m + 1):
            lij = lt[j, i]
            if lij != 0.0:
                bh[j + i] -= lij * bj
                ch[j + i] -= lij * cj
                z[j + i] -= lij * fj
    S = e
    sabs = abs(e)
    r = g
    neg = 0
    for j in range(n):
        dj = lt[j, 0]
        t = ch[j] / dj
        u = t * bh[j]
        S -= u
        sabs += abs(u)
        r -= t * z[j]
        if dj < 0.0:
            neg += 1
    y = r / S
    for j in range(n):
        z[j] = (z[j] - bh[j] * y) / lt[j, 0]
    for j in range(n - 1, -1, -1):
        m = min(kd, n - 1 - j)
        acc = z[j]
        for i in range(1, m + 1):
            acc -= lt[j, i] * z[j + i]
        z[j] = acc
    sign = 1 if S > 0 else (-1 if S < 0 else 0)
    if neg % 2:
        sign = -sign
    rcond = abs(S) / sabs if sabs > 0 else (1.0 if S != 0 else 0.0)
    return z, y, sign, rcond


@njit(cache=True, error_model="numpy")
def ldlt_factor_bordered_scalar(ab, growth_rel, b, c, e, f, g, min_pivot_ratio):
    """:func:`ldlt_factor_banded` and, where nothing needs deflating, the fused bordered
    solve :func:`ldlt_bordered_scalar` — one call per Newton iteration.

    The solve is done only when the factorization succeeded with no regularized pivot
    and ``min |d| / max |d| >= min_pivot_ratio`` (the caller's condition for the plain
    fused solve); otherwise ``solved`` is False and the caller takes its general path.

    Returns
    -------
    (lt, status, norm, negative, zeros, dmin, dmax, solved, x, y, det_sign, rcond,
    finite) with the first seven as in :func:`ldlt_factor_banded`, the next five as in
    :func:`ldlt_bordered_scalar` and ``finite`` whether x and y are finite.
    """
    lt, status, norm, neg, zeros, dmin, dmax = ldlt_factor_banded(ab, growth_rel)
    if status != -1 or zeros.size > 0 or not (dmax > 0.0 and dmin >= min_pivot_ratio * dmax):
        return (lt, status, norm, neg, zeros, dmin, dmax, False, np.empty(0), 0.0, 0, 0.0,
                False)
    x, y, sign, rc = ldlt_bordered_scalar(lt, b, c, e, f, g)
    finite = np.isfinite(y)
    for i in range(x.size):
        if not np.isfinite(x[i]):
            finite = False
            break
    return lt, status, norm, neg, zeros, dmin, dmax, True, x, y, sign, rc, finite
