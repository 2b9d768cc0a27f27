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

All kernels are ``@njit(cache=True, error_model="numpy")`` and compile on first call, never at import.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def ldlt_factor_inplace(a, growth_limit):
    """Overwrite lower banded ``a`` (kd+1, n) by D (row 0) and L (rows 1..kd).

    Parameters
    ----------
    a : (kd + 1, n) float64 array
        K in lower banded storage on entry; on exit ``a[0, j] = d_j`` and
        ``a[i, j] = L[j + i, j]`` for i >= 1.
    growth_limit : float
        Absolute bound on the element growth ``w_i² / |d_j|`` of one elimination step.

    Returns
    -------
    int
        -1 on success, else the column at which the growth bound was exceeded (the
        contents of ``a`` are then undefined).
    """
    kd = a.shape[0] - 1
    n = a.shape[1]
    for j in range(n):
        dj = a[0, j]
        m = min(kd, n - 1 - j)
        if m <= 0:
            continue
        if dj == 0.0:
            for i in range(1, m + 1):
                if a[i, j] != 0.0:
                    return j
            continue  # an exactly decoupled zero pivot: nothing to eliminate
        for p in range(1, m + 1):
            wp = a[p, j]
            if wp == 0.0:
                continue
            lp = wp / dj
            g = abs(wp * lp)
            if not (g <= growth_limit):  # also catches inf and nan
                return j
            for r in range(p, m + 1):
                a[r - p, j + p] -= a[r, j] * lp
        for i in range(1, m + 1):
            a[i, j] /= dj
    return -1


@njit(cache=True, error_model="numpy")
def ldlt_forward_inplace(ld, b):
    """Solve L y = b in place (b of shape (n, k)); L unit lower banded from the factor."""
    kd = ld.shape[0] - 1
    n = ld.shape[1]
    k = b.shape[1]
    for j in range(n):
        m = min(kd, n - 1 - j)
        for i in range(1, m + 1):
            lij = ld[i, j]
            if lij != 0.0:
                for c in range(k):
                    b[j + i, c] -= lij * b[j, c]


@njit(cache=True, error_model="numpy")
def ldlt_backward_inplace(ld, b):
    """Solve Lᵀ x = z in place (b of shape (n, k))."""
    kd = ld.shape[0] - 1
    n = ld.shape[1]
    k = b.shape[1]
    for j in range(n - 1, -1, -1):
        m = min(kd, n - 1 - j)
        for i in range(1, m + 1):
            lij = ld[i, j]
            if lij != 0.0:
                for c in range(k):
                    b[j, c] -= lij * b[j + i, c]


@njit(cache=True, error_model="numpy")
def ldlt_solve_inplace(ld, b):
    """Solve K x = b in place with K = L D Lᵀ (b of shape (n, k))."""
    ldlt_forward_inplace(ld, b)
    n = ld.shape[1]
    k = b.shape[1]
    for j in range(n):
        dj = ld[0, j]
        for c in range(k):
            b[j, c] /= dj
    ldlt_backward_inplace(ld, b)


@njit(cache=True, error_model="numpy")
def pivot_summary(d):
    """(negative count, zero count, min |d|, max |d|) of the pivots ``d``."""
    neg = 0
    zero = 0
    dmin = np.inf
    dmax = 0.0
    for j in range(d.shape[0]):
        v = d[j]
        if v < 0.0:
            neg += 1
        elif v == 0.0:
            zero += 1
        av = abs(v)
        if av < dmin:
            dmin = av
        if av > dmax:
            dmax = av
    return neg, zero, dmin, dmax
