"""Factorizations of K − σI without pivoting: the shifts of the block iteration and the
inertia counts that certify its result.

Sylvester's law of inertia: the number of negative pivots of an LDLᵀ of K − σI is the
number of eigenvalues of K below σ. One factorization costs O(n kd²), about half the
solves of a five-row block at kd = 5 (:func:`_eliminate5`, with the trailing Schur
complement in registers), so the iteration factors at a few shifts per call and counts
once to certify.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: Element growth w² / |d| of one elimination step, relative to ‖K − σI‖∞, beyond which a
#: factorization of K − σI counts as a breakdown (that of K itself, GROWTH_LIMIT).
_GROWTH = 1e8



@njit(cache=True, error_model="numpy")
def _eliminate_in_place(a, limit, store):
    """Eliminate the rows of ``a`` (the factor's layout, ``a[j, i]`` = S[j + i, j]) in
    place; ``(negative pivots, largest element growth)``, or ``(-1, inf)`` on a zero or
    non-finite pivot or growth above ``limit``. ``store`` scales the columns into L."""
    n, kd1 = a.shape
    kd = kd1 - 1
    growth = 0.0
    neg = 0
    for j in range(n):
        dj = a[j, 0]
        if dj < 0.0:
            neg += 1
        elif not (dj > 0.0):  # zero or nan
            return -1, np.inf
        m = min(kd, n - 1 - j)
        inv = 1.0 / dj
        for p in range(1, m + 1):
            wp = a[j, p]
            lp = wp * inv
            g = abs(wp * lp)
            if not (g <= limit):
                return -1, np.inf
            if g > growth:
                growth = g
            for r in range(p, m + 1):
                a[j + p, r - p] -= a[j, r] * lp
        if store:
            for p in range(1, m + 1):
                a[j, p] *= inv
    return neg, growth


@njit(cache=True, error_model="numpy")
def _eliminate_generic(ab, sigma, limit, lt):
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    store = lt.shape[0] == n
    a = lt if store else np.empty((n, kd + 1))
    for j in range(n):
        m = min(kd, n - 1 - j)
        a[j, 0] = ab[0, j] - sigma
        for i in range(1, kd + 1):
            a[j, i] = ab[i, j] if i <= m else 0.0
    return _eliminate_in_place(a, limit, store)


@njit(cache=True, error_model="numpy")
def _eliminate5(ab, sigma, limit, lt):
    """:func:`_eliminate_generic` for kd = 5, n > 10, with the trailing 5 × 5 Schur
    complement held in registers (faster than the generic loop); the same arithmetic."""
    n = ab.shape[1]
    store = lt.shape[0] == n
    # s_ab = S[j + b, j + a] (a ≤ b) of the Schur complement before column j
    s00 = ab[0, 0] - sigma
    s01, s02, s03, s04 = ab[1, 0], ab[2, 0], ab[3, 0], ab[4, 0]
    s11 = ab[0, 1] - sigma
    s12, s13, s14 = ab[1, 1], ab[2, 1], ab[3, 1]
    s22 = ab[0, 2] - sigma
    s23, s24 = ab[1, 2], ab[2, 2]
    s33 = ab[0, 3] - sigma
    s34 = ab[1, 3]
    s44 = ab[0, 4] - sigma
    growth = 0.0
    neg = 0
    for j in range(n - 5):
        d = s00
        if d < 0.0:
            neg += 1
        elif not (d > 0.0):
            return -1, np.inf
        inv = 1.0 / d
        w1, w2, w3, w4, w5 = s01, s02, s03, s04, ab[5, j]
        l1, l2, l3, l4, l5 = w1 * inv, w2 * inv, w3 * inv, w4 * inv, w5 * inv
        g = max(max(abs(w1 * l1), abs(w2 * l2)),
                max(max(abs(w3 * l3), abs(w4 * l4)), abs(w5 * l5)))
        if not (g <= limit):
            return -1, np.inf
        if g > growth:
            growth = g
        if store:
            lt[j, 0] = d
            lt[j, 1] = l1
            lt[j, 2] = l2
            lt[j, 3] = l3
            lt[j, 4] = l4
            lt[j, 5] = l5
        c1, c2, c3, c4 = ab[4, j + 1], ab[3, j + 2], ab[2, j + 3], ab[1, j + 4]
        c5 = ab[0, j + 5] - sigma
        s00, s01, s02, s03, s04 = (s11 - w1 * l1, s12 - w2 * l1, s13 - w3 * l1,
                                   s14 - w4 * l1, c1 - w5 * l1)
        s11, s12, s13, s14 = s22 - w2 * l2, s23 - w3 * l2, s24 - w4 * l2, c2 - w5 * l2
        s22, s23, s24 = s33 - w3 * l3, s34 - w4 * l3, c3 - w5 * l3
        s33, s34 = s44 - w4 * l4, c4 - w5 * l4
        s44 = c5 - w5 * l5
    a = np.zeros((5, 6))  # the last five columns, in the factor's layout
    a[0, 0], a[0, 1], a[0, 2], a[0, 3], a[0, 4] = s00, s01, s02, s03, s04
    a[1, 0], a[1, 1], a[1, 2], a[1, 3] = s11, s12, s13, s14
    a[2, 0], a[2, 1], a[2, 2] = s22, s23, s24
    a[3, 0], a[3, 1] = s33, s34
    a[4, 0] = s44
    tail_neg, tail_growth = _eliminate_in_place(a, limit, store)
    if tail_neg < 0:
        return -1, np.inf
    if store:
        for j in range(5):
            for p in range(6):
                lt[n - 5 + j, p] = a[j, p]
    return neg + tail_neg, max(growth, tail_growth)


def shifted_ldlt(ab, sigma, norm, lt):
    """LDLᵀ of K − σI without pivoting, its negative pivot count and element growth.

    The elimination of :func:`peelcont.linalg.ldlt.ldlt_factor_banded` (same layout of
    the factor), without its copies and checks and specialized for kd = 5, because the
    warm path factors or counts once or twice per call; unlike it, an exactly zero pivot
    is a failure (σ is then an eigenvalue to working precision).

    Parameters
    ----------
    ab : (kd + 1, n) array
        K in lower banded storage.
    sigma : float
    norm : float
        ‖K‖∞; s = ‖K‖∞ + |σ| bounds ‖K − σI‖∞.
    lt : (n, kd + 1) array or (0, kd + 1) array
        Receives the factor; an empty array only counts.

    Returns
    -------
    negative : int
        Negative pivots = eigenvalues of K below σ (Sylvester), or −1 for a zero or
        non-finite pivot or an element growth w² / |d| beyond 1e8 s.
    growth : float
        The largest w² / |d| relative to s (at least 1): the count is exact for a matrix
        within about (kd + 1)² ε · growth · s of K.
    """
    sigma = float(sigma)
    scale = float(norm) + abs(sigma)
    if not scale > 0.0:
        scale = 1.0
    limit = _GROWTH * scale
    if ab.shape[0] == 6 and ab.shape[1] > 10:
        neg, growth = _eliminate5(ab, sigma, limit, lt)
    else:
        neg, growth = _eliminate_generic(ab, sigma, limit, lt)
    return int(neg), max(growth / scale, 1.0)


@njit(cache=True, error_model="numpy")
def factor_growth(lt, scale):
    """The element growth max w² / |d| = l² |d| of the LDLᵀ factor ``lt``, relative to
    ``scale`` (at least 1), as :func:`shifted_ldlt` measures it."""
    if not scale > 0.0:
        return np.inf
    g = 0.0
    for j in range(lt.shape[0]):
        d = abs(lt[j, 0])
        for i in range(1, lt.shape[1]):
            w = lt[j, i] * lt[j, i] * d
            if w > g:
                g = w
            elif w != w:  # a NaN factor
                return np.nan
    return max(g / scale, 1.0)
