"""Solves of a block of rows with LDLᵀ factors of K − σI, each row with its own shift.

Row r of the block is solved with the factorization whose shift is nearest its Ritz
value. The half-bandwidth 5 of the strip's tangent has its own sweeps (:func:`_sweeps`,
two rows at a time), which the Lanczos path shares; :func:`invert_rows` serves any
half-bandwidth.

Numba's compile time grows faster than the size of a function, and a jitted function
that calls another compiles it again, inlined: the kernels are of moderate size, each
called from one place. Indices are written so that the compiler sees them non-negative
(``a[j - 1]`` with j of unknown sign keeps a loop from vectorizing).
"""

from __future__ import annotations

import numpy as np
from numba import njit


def invert_rows(first, lts, sigmas, theta, V, XW, lo):
    """XW = [X; W] with X[r] = (K − σ_o I)⁻¹ V[r] and W[r] = K X[r] = V[r] + σ_o X[r] for
    the rows r ≥ ``lo`` (X[r] = V[r] for the others, W[r] left alone).

    Row r uses the factorization whose shift σ_o (``sigmas[o]``) is nearest its Ritz value
    θ_r (the first of equals): ``first`` for o = 0, else ``lts[o]``, factors in the
    layout of :mod:`peelcont.linalg.ldlt`, of any half-bandwidth; each row gets the same
    arithmetic whatever the others are (bit-identical to solving it alone). Returns the
    factor index of each row. (The iteration and the Lanczos path have their own
    sweeps for half-bandwidth 5: :func:`_sweeps`.)
    """
    return _invert_rows_generic(first, lts, sigmas, theta, V, XW, lo)


def solve_rows(lt, X):
    """X ← K⁻¹ X row by row, in place, with K = L D Lᵀ (``lt``)."""
    p = X.shape[0]
    XW = np.empty((2 * p, X.shape[1]))
    invert_rows(lt, lt[None], np.zeros(1), np.zeros(p), X, XW, 0)
    X[:] = XW[:p]


@njit(cache=True, error_model="numpy")
def _nearest_shifts(theta, sigmas, nshift, V, XW, op):
    """``op[r]``: the slot among the first ``nshift`` shifts nearest θ_r (the first on a
    tie); the rows of V copied into the first rows of XW (the right-hand sides)."""
    p, n = V.shape
    for r in range(p):  # (explicit loops: array assignments compile slowly)
        o = 0
        for j in range(1, nshift):
            if abs(theta[r] - sigmas[j]) < abs(theta[r] - sigmas[o]):
                o = j
        op[r] = o
        x = XW[r]
        v = V[r]
        for q in range(n):
            x[q] = v[q]


@njit(cache=True, error_model="numpy")
def _invert_rows_generic(first, lts, sigmas, theta, V, XW, lo):
    """:func:`invert_rows` for any half-bandwidth, one row at a time."""
    p, n = V.shape
    op = np.zeros(p, dtype=np.int64)
    _nearest_shifts(theta, sigmas, sigmas.size, V, XW, op)
    for r in range(lo, p):
        o = op[r]
        lt = first if o == 0 else lts[o]
        kd = lt.shape[1] - 1
        v = XW[r]
        for j in range(1, n):
            m = min(kd, j)
            s = 0.0
            for i in range(m, 1, -1):
                s += lt[j - i, i] * v[j - i]
            if m >= 1:
                v[j] = (v[j] - s) - lt[j - 1, 1] * v[j - 1]
        v[n - 1] /= lt[n - 1, 0]
        for j in range(n - 2, -1, -1):
            m = min(kd, n - 1 - j)
            s = 0.0
            for i in range(m, 1, -1):
                s += lt[j, i] * v[j + i]
            if m >= 1:
                v[j] = (v[j] / lt[j, 0] - s) - lt[j, 1] * v[j + 1]
            else:
                v[j] /= lt[j, 0]
    for r in range(lo, p):
        x = XW[r]
        w = XW[p + r]
        v = V[r]
        sr = sigmas[op[r]]
        for q in range(n):
            w[q] = v[q] + sr * x[q]
    return op



@njit(cache=True, error_model="numpy", fastmath={"contract"})
def _sweeps(first, lts, op, X, lo, p, scratch):
    """X[r] ← (K − σ_o I)⁻¹ X[r] in place for the rows ``lo ≤ r < p``, o = ``op[r]``, with
    the factor ``first`` (o = 0) or ``lts[o]`` (half-bandwidth 5, n > 10).

    Rows go two at a time (an odd one with ``scratch``). Each row of the sweeps is a dot
    product with the five previous unknowns held in registers, the one just computed
    entering last, so that the chain from row to row is one multiply-add and the two
    chains overlap.
    """
    n = X.shape[1]
    for r in range(lo, p, 2):
        a = op[r]
        b = op[r + 1] if r + 1 < p else a
        lt = first if a == 0 else lts[a]
        lt2 = first if b == 0 else lts[b]
        u = X[r]
        v = X[r + 1] if r + 1 < p else scratch
        for j in range(1, 5):
            s = u[j]
            t = v[j]
            for i in range(1, j + 1):
                s -= lt[j - i, i] * u[j - i]
                t -= lt2[j - i, i] * v[j - i]
            u[j] = s
            v[j] = t
        a1, a2, a3, a4, a5 = u[4], u[3], u[2], u[1], u[0]
        b1, b2, b3, b4, b5 = v[4], v[3], v[2], v[1], v[0]
        for i in range(n - 5):  # row j = i + 5 of L: L[j, j − m] = lt[j − m, m]
            j = i + 5
            y = (u[j] - (lt[i, 5] * a5 + lt[i + 1, 4] * a4 + lt[i + 2, 3] * a3
                         + lt[i + 3, 2] * a2)) - lt[i + 4, 1] * a1
            z = (v[j] - (lt2[i, 5] * b5 + lt2[i + 1, 4] * b4 + lt2[i + 2, 3] * b3
                         + lt2[i + 3, 2] * b2)) - lt2[i + 4, 1] * b1
            u[j] = y
            v[j] = z
            a5, a4, a3, a2, a1 = a4, a3, a2, a1, y
            b5, b4, b3, b2, b1 = b4, b3, b2, b1, z
        for j in range(n - 1, n - 6, -1):
            s = u[j] / lt[j, 0]
            t = v[j] / lt2[j, 0]
            for i in range(1, n - j):
                s -= lt[j, i] * u[j + i]
                t -= lt2[j, i] * v[j + i]
            u[j] = s
            v[j] = t
        a1, a2, a3, a4, a5 = u[n - 5], u[n - 4], u[n - 3], u[n - 2], u[n - 1]
        b1, b2, b3, b4, b5 = v[n - 5], v[n - 4], v[n - 3], v[n - 2], v[n - 1]
        for q in range(n - 5):
            j = n - 6 - q
            y = (u[j] / lt[j, 0] - (lt[j, 5] * a5 + lt[j, 4] * a4 + lt[j, 3] * a3
                                    + lt[j, 2] * a2)) - lt[j, 1] * a1
            z = (v[j] / lt2[j, 0] - (lt2[j, 5] * b5 + lt2[j, 4] * b4 + lt2[j, 3] * b3
                                     + lt2[j, 2] * b2)) - lt2[j, 1] * b1
            u[j] = y
            v[j] = z
            a5, a4, a3, a2, a1 = a4, a3, a2, a1, y
            b5, b4, b3, b2, b1 = b4, b3, b2, b1, z
