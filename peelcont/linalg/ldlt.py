"""Banded symmetric LDLᵀ without pivoting, with its inertia (numba).

K = L D Lᵀ with L unit lower triangular of the same half-bandwidth kd as K and D
diagonal. Without pivoting the band is preserved and the cost is O(n kd²) for the
factorization and O(n kd) per solve, with no fill-in and no dense matrix. By Sylvester's
law of inertia, L D Lᵀ is a congruence, so the number of negative pivots d_j is the number
of negative eigenvalues of K; it comes for free with the factorization that the Newton
corrector needs anyway, which is why stability (docs/theory.md §8) costs nothing extra.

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
being eliminated and the rows it updates are contiguous in memory (faster
than working in the (kd + 1, n) layout, whose inner loops stride through memory).

The beam's tangent has kd = 5, and for it the factorization and the bordered sweeps are
unrolled (:func:`_ldlt_factor5`, :func:`_bordered_scalar5`): the trailing 5 × 5 Schur
complement and the five entries before the one being solved for live in registers, which
makes the factorization and the fused bordered solve several times faster than the
generic loops. The factorization does the generic arithmetic in the generic
order; other kd take the generic loops.

All kernels are ``@njit(cache=True)`` and compile on first call, never at import.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_EPS = 2.220446049250313e-16
_TINY = 2.2250738585072014e-308
_HUGE = 1.7976931348623157e308
#: Status of the kd = 5 kernels for "not handled here: take the generic loop" (a
#: growth limit that is not finite). The choice between the unrolled and the generic
#: kernels is made in Python, so that a run on the strip's kd = 5 never compiles the
#: generic loops (a large part of an empty cache's start-up).
_GENERIC = -3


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
def _eliminate_rows(a, j0, limit):
    """Eliminate columns j0, …, n − 1 of ``a`` (the factor's layout, rows j0.. holding the
    Schur complement) in place, scaling each column into L; -1, or the column where the
    growth bound was exceeded (or a zero pivot had something to eliminate)."""
    n, kd1 = a.shape
    kd = kd1 - 1
    for j in range(j0, n):
        dj = a[j, 0]
        m = min(kd, n - 1 - j)
        if m <= 0:
            continue
        if dj == 0.0:
            for i in range(1, m + 1):
                if a[j, i] != 0.0:
                    return j
            continue  # an exactly decoupled zero pivot: nothing to eliminate
        inv = 1.0 / dj
        for p in range(1, m + 1):
            wp = a[j, p]
            if wp == 0.0:
                continue
            lp = wp * inv
            if not (abs(wp * lp) <= limit):  # also catches inf and nan
                return j
            row = a[j + p]
            for r in range(p, m + 1):
                row[r - p] -= a[j, r] * lp
        for i in range(1, m + 1):
            a[j, i] *= inv
    return -1


@njit(cache=True, error_model="numpy")
def _pivot_pass(a, j0, tiny, zeros, nz, neg, dmin, dmax):
    """Regularize the zero pivots of rows j0.. to ``tiny`` (their indices appended to
    ``zeros``), count the negative ones, track min and max |pivot|."""
    for j in range(j0, a.shape[0]):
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
    return nz, neg, dmin, dmax


@njit(cache=True, error_model="numpy")
def _ldlt_factor_generic(ab, growth_rel):
    """:func:`ldlt_factor_banded` for any kd."""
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
    # (constant arguments cast to int64: numba compiles a jitted callee once for each
    # literal value it is called with, and with it everything that callee calls)
    status = _eliminate_rows(a, np.int64(0), limit)
    if status != -1:
        return a, status, norm, 0, zeros[:0], 0.0, 0.0
    tiny = _EPS * (norm if norm > 0 else 1.0)
    nz, neg, dmin, dmax = _pivot_pass(a, np.int64(0), tiny, zeros, np.int64(0), np.int64(0),
                                      np.inf, 0.0)
    return a, -1, norm, neg, zeros[:nz], dmin, dmax


@njit(cache=True, error_model="numpy")
def _norm5(ab):
    """(status, ‖K‖∞) of a kd = 5 band with n ≥ 6 in one read-only pass: -1, or -2 on a
    non-finite entry. The row sums are carried in registers (p_k: the part of row j − 1 + k
    left of the diagonal seen so far), added in the order of the generic pass (the same
    bits)."""
    n = ab.shape[1]
    p1 = p2 = p3 = p4 = p5 = 0.0
    norm = 0.0
    for j in range(n - 5):
        v0, v1, v2, v3, v4, v5 = ab[0, j], ab[1, j], ab[2, j], ab[3, j], ab[4, j], ab[5, j]
        a1, a2, a3, a4, a5 = abs(v1), abs(v2), abs(v3), abs(v4), abs(v5)
        r = p1 + abs(v0)
        r += a1
        r += a2
        r += a3
        r += a4
        r += a5
        if not (r <= _HUGE):  # a non-finite entry of column j (or an overflowing sum)
            if not (np.isfinite(v0) and np.isfinite(v1) and np.isfinite(v2)
                    and np.isfinite(v3) and np.isfinite(v4) and np.isfinite(v5)):
                return -2, np.nan
        if r > norm:
            norm = r
        p1, p2, p3, p4, p5 = p2 + a1, p3 + a2, p4 + a3, p5 + a4, a5
    for j in range(n - 5, n):  # the short last columns, m = n − 1 − j < 5
        m = n - 1 - j
        r = p1
        for i in range(m + 1):
            v = ab[i, j]
            if not np.isfinite(v):
                return -2, np.nan
            r += abs(v)
        if r > norm:
            norm = r
        a1 = abs(ab[1, j]) if m >= 1 else 0.0
        a2 = abs(ab[2, j]) if m >= 2 else 0.0
        a3 = abs(ab[3, j]) if m >= 3 else 0.0
        a4 = abs(ab[4, j]) if m >= 4 else 0.0
        p1, p2, p3, p4, p5 = p2 + a1, p3 + a2, p4 + a3, p5 + a4, 0.0
    return -1, norm


@njit(cache=True, error_model="numpy")
def _ldlt_factor5(ab, growth_rel):
    """:func:`ldlt_factor_banded` for kd = 5, n ≥ 6: the generic elimination unrolled,
    with the trailing 5 × 5 Schur complement in registers, read straight from ``ab`` (no
    copy) and the pivots regularized, counted and bounded as they come; the last five
    columns by the generic loop. The same arithmetic in the same order."""
    n = ab.shape[1]
    lt = np.empty((n, 6))
    zeros = np.empty(n, dtype=np.int64)
    status, norm = _norm5(ab)
    if status == -2:
        return lt, -2, np.nan, 0, zeros[:0], 0.0, 0.0
    limit = growth_rel * max(norm, _TINY)
    if not (limit <= _HUGE):  # inf or nan: the generic loop, whose zero skips then matter
        return lt, _GENERIC, norm, 0, zeros[:0], 0.0, 0.0
    tiny = _EPS * (norm if norm > 0 else 1.0)
    neg = np.int64(0)  # (not a literal 0: see _ldlt_factor_generic)
    nz = np.int64(0)
    dmin = np.inf
    dmax = 0.0
    # s_ab = S[j + b, j + a] (a ≤ b) of the Schur complement before column j
    s00 = ab[0, 0]
    s01, s02, s03, s04 = ab[1, 0], ab[2, 0], ab[3, 0], ab[4, 0]
    s11 = ab[0, 1]
    s12, s13, s14 = ab[1, 1], ab[2, 1], ab[3, 1]
    s22 = ab[0, 2]
    s23, s24 = ab[1, 2], ab[2, 2]
    s33 = ab[0, 3]
    s34 = ab[1, 3]
    s44 = ab[0, 4]
    for j in range(n - 5):
        d = s00
        w1, w2, w3, w4, w5 = s01, s02, s03, s04, ab[5, j]
        if d != 0.0:
            inv = 1.0 / d
            l1, l2, l3, l4, l5 = w1 * inv, w2 * inv, w3 * inv, w4 * inv, w5 * inv
            lt[j, 1] = l1
            lt[j, 2] = l2
            lt[j, 3] = l3
            lt[j, 4] = l4
            lt[j, 5] = l5
            if not ((abs(w1 * l1) <= limit) & (abs(w2 * l2) <= limit)
                    & (abs(w3 * l3) <= limit) & (abs(w4 * l4) <= limit)
                    & (abs(w5 * l5) <= limit)):
                # the generic test, which skips zero entries (1/d may overflow)
                if ((w1 != 0.0 and not (abs(w1 * l1) <= limit))
                        or (w2 != 0.0 and not (abs(w2 * l2) <= limit))
                        or (w3 != 0.0 and not (abs(w3 * l3) <= limit))
                        or (w4 != 0.0 and not (abs(w4 * l4) <= limit))
                        or (w5 != 0.0 and not (abs(w5 * l5) <= limit))):
                    return lt, j, norm, 0, zeros[:0], 0.0, 0.0
                if w1 == 0.0:
                    l1 = 0.0
                if w2 == 0.0:
                    l2 = 0.0
                if w3 == 0.0:
                    l3 = 0.0
                if w4 == 0.0:
                    l4 = 0.0
                if w5 == 0.0:
                    l5 = 0.0
            lt[j, 0] = d
            if d < 0.0:
                neg += 1
            ad = abs(d)
        else:
            if w1 != 0.0 or w2 != 0.0 or w3 != 0.0 or w4 != 0.0 or w5 != 0.0:
                return lt, j, norm, 0, zeros[:0], 0.0, 0.0
            # an exactly decoupled zero pivot: nothing to eliminate, regularized
            l1 = l2 = l3 = l4 = l5 = 0.0
            lt[j, 0] = tiny
            lt[j, 1] = w1
            lt[j, 2] = w2
            lt[j, 3] = w3
            lt[j, 4] = w4
            lt[j, 5] = w5
            zeros[nz] = j
            nz += 1
            ad = tiny
        if ad < dmin:
            dmin = ad
        if ad > dmax:
            dmax = ad
        c1, c2, c3 = ab[4, j + 1], ab[3, j + 2], ab[2, j + 3]
        c4, c5 = ab[1, j + 4], ab[0, j + 5]
        s00, s01, s02, s03, s04 = (s11 - w1 * l1, s12 - w2 * l1, s13 - w3 * l1,
                                   s14 - w4 * l1, c1 - w5 * l1)
        s11, s12, s13, s14 = s22 - w2 * l2, s23 - w3 * l2, s24 - w4 * l2, c2 - w5 * l2
        s22, s23, s24 = s33 - w3 * l3, s34 - w4 * l3, c3 - w5 * l3
        s33, s34 = s44 - w4 * l4, c4 - w5 * l4
        s44 = c5 - w5 * l5
    j0 = n - 5  # the last five columns, in the factor's layout
    lt[j0, 0], lt[j0, 1], lt[j0, 2], lt[j0, 3], lt[j0, 4] = s00, s01, s02, s03, s04
    lt[j0 + 1, 0], lt[j0 + 1, 1], lt[j0 + 1, 2], lt[j0 + 1, 3] = s11, s12, s13, s14
    lt[j0 + 2, 0], lt[j0 + 2, 1], lt[j0 + 2, 2] = s22, s23, s24
    lt[j0 + 3, 0], lt[j0 + 3, 1] = s33, s34
    lt[j0 + 4, 0] = s44
    for j in range(j0, n):
        for i in range(n - j, 6):
            lt[j, i] = 0.0
    status = _eliminate_rows(lt, j0, limit)
    if status != -1:
        return lt, status, norm, 0, zeros[:0], 0.0, 0.0
    nz, neg, dmin, dmax = _pivot_pass(lt, j0, tiny, zeros, nz, neg, dmin, dmax)
    return lt, -1, norm, neg, zeros[:nz], dmin, dmax


def _kd5(ab) -> bool:
    return ab.shape[0] == 6 and ab.shape[1] >= 6


def ldlt_factor_banded(ab, growth_rel):
    """Copy, check and factor K in one pass (the hot path of every Newton iteration).

    Specialized for kd = 5 (unrolled, :func:`_ldlt_factor5`); any other kd, and n < 6,
    takes the generic loop (:func:`_ldlt_factor_generic`).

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
    if not ab.flags.c_contiguous:  # (one compiled layout)
        ab = np.ascontiguousarray(ab)
    if _kd5(ab):
        out = _ldlt_factor5(ab, growth_rel)
        if out[1] != _GENERIC:
            return out
    return _ldlt_factor_generic(ab, growth_rel)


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
def _backward_vector(lt, z):
    """z ← L⁻ᵀ z in place for one vector (the generic bordered solves' backward sweep)."""
    n, kd1 = lt.shape
    kd = kd1 - 1
    for j in range(n - 1, -1, -1):
        m = min(kd, n - 1 - j)
        acc = z[j]
        for i in range(1, m + 1):
            acc -= lt[j, i] * z[j + i]
        z[j] = acc


@njit(cache=True, error_model="numpy")
def _bordered_scalar_generic(lt, b, c, e, f, g):
    """:func:`ldlt_bordered_scalar` for any kd."""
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
    _backward_vector(lt, z)
    sign = 1 if S > 0 else (-1 if S < 0 else 0)
    if neg % 2:
        sign = -sign
    rcond = abs(S) / sabs if sabs > 0 else (1.0 if S != 0 else 0.0)
    return z, y, sign, rcond, bh, S


@njit(cache=True, error_model="numpy")
def _backward5_corrected(lt, z, bh, y):
    """z ← L⁻ᵀ D⁻¹ (z − y bh) in place for kd = 5 (z the forward sweep of the right-hand
    side): the backward half of :func:`_bordered_scalar5`, the five entries after a row
    kept in registers."""
    n = lt.shape[0]
    for j in range(n - 1, max(n - 6, -1), -1):  # rows with fewer than five after them
        acc = (z[j] - bh[j] * y) / lt[j, 0]
        for i in range(n - 1 - j, 0, -1):
            acc -= lt[j, i] * z[j + i]
        z[j] = acc
    if n > 5:
        x1, x2, x3, x4, x5 = z[n - 5], z[n - 4], z[n - 3], z[n - 2], z[n - 1]
        for j in range(n - 6, -1, -1):
            acc = ((z[j] - bh[j] * y) / lt[j, 0] - lt[j, 5] * x5 - lt[j, 4] * x4
                   - lt[j, 3] * x3 - lt[j, 2] * x2 - lt[j, 1] * x1)
            z[j] = acc
            x5, x4, x3, x2, x1 = x4, x3, x2, x1, acc


@njit(cache=True, error_model="numpy")
def _bordered_scalar5(lt, b, c, e, f, g):
    """:func:`ldlt_bordered_scalar` for kd = 5: both sweeps row by row (each entry of the
    result as a dot product with the five before it, held in registers), the Schur
    complement accumulated in the forward sweep and the scaling by D fused into the
    backward one. The forward sweep and S are the generic arithmetic in the same order;
    the backward sweep subtracts the five terms farthest first (the one that waits for
    the entry just computed last), which changes the result by rounding only."""
    n = lt.shape[0]
    bh = np.empty(n)
    ch = np.empty(n)
    z = np.empty(n)
    S = e
    sabs = abs(e)
    r = g
    neg = 0
    for k in range(min(5, n)):  # rows with fewer than five entries of L left of them
        yb = b[k]
        yc = c[k]
        yf = f[k]
        for j in range(k):
            lkj = lt[j, k - j]
            if lkj != 0.0:
                yb -= lkj * bh[j]
                yc -= lkj * ch[j]
                yf -= lkj * z[j]
        bh[k] = yb
        ch[k] = yc
        z[k] = yf
        dk = lt[k, 0]
        t = yc / dk
        u = t * yb
        S -= u
        sabs += abs(u)
        r -= t * yf
        if dk < 0.0:
            neg += 1
    if n > 5:
        b1, b2, b3, b4, b5 = bh[4], bh[3], bh[2], bh[1], bh[0]
        c1, c2, c3, c4, c5 = ch[4], ch[3], ch[2], ch[1], ch[0]
        f1, f2, f3, f4, f5 = z[4], z[3], z[2], z[1], z[0]
        for k in range(5, n):
            l5, l4, l3 = lt[k - 5, 5], lt[k - 4, 4], lt[k - 3, 3]
            l2, l1 = lt[k - 2, 2], lt[k - 1, 1]
            yb = b[k] - l5 * b5 - l4 * b4 - l3 * b3 - l2 * b2 - l1 * b1
            yc = c[k] - l5 * c5 - l4 * c4 - l3 * c3 - l2 * c2 - l1 * c1
            yf = f[k] - l5 * f5 - l4 * f4 - l3 * f3 - l2 * f2 - l1 * f1
            bh[k] = yb
            z[k] = yf
            dk = lt[k, 0]
            t = yc / dk
            u = t * yb
            S -= u
            sabs += abs(u)
            r -= t * yf
            if dk < 0.0:
                neg += 1
            b5, b4, b3, b2, b1 = b4, b3, b2, b1, yb
            c5, c4, c3, c2, c1 = c4, c3, c2, c1, yc
            f5, f4, f3, f2, f1 = f4, f3, f2, f1, yf
    y = r / S
    _backward5_corrected(lt, z, bh, y)
    sign = 1 if S > 0 else (-1 if S < 0 else 0)
    if neg % 2:
        sign = -sign
    rcond = abs(S) / sabs if sabs > 0 else (1.0 if S != 0 else 0.0)
    return z, y, sign, rcond, bh, S


@njit(cache=True, error_model="numpy")
def _unit_corner_generic(lt, bh, y):
    """The backward half of :func:`_bordered_scalar_generic` for the right-hand side
    [0; 1], given its forward sweep of b (``bh``) and y = 1/S: the same arithmetic as
    the whole solve with f = 0, g = 1, whose forward sweep of f gives zeros."""
    n = lt.shape[0]
    z = np.empty(n)
    for j in range(n):
        z[j] = (0.0 - bh[j] * y) / lt[j, 0]
    _backward_vector(lt, z)
    return z, _all_finite(z, y)


@njit(cache=True, error_model="numpy")
def _unit_corner5(lt, bh, y):
    """:func:`_unit_corner_generic` for kd = 5: the backward sweep of
    :func:`_bordered_scalar5` with f = 0."""
    z = np.zeros(lt.shape[0])
    _backward5_corrected(lt, z, bh, y)
    return z, _all_finite(z, y)


def ldlt_unit_corner(lt, bh, S):
    """x, y of [[K, b], [cᵀ, e]] [x; y] = [0; 1], and whether both are finite (checked in
    the sweep's call), from a solve of the same bordered
    matrix by :func:`ldlt_bordered_scalar_kept` (its forward sweep ``bh`` of b and its
    Schur complement ``S``): only the backward sweep is left, y = 1/S. Bit for bit what
    :func:`ldlt_bordered_scalar` gives for f = 0, g = 1 (its forward sweep of f = 0 is
    zeros, the rest the same arithmetic); det_sign and rcond are the first solve's."""
    y = 1.0 / S
    if lt.shape[1] == 6:
        x, finite = _unit_corner5(lt, bh, y)
    else:
        x, finite = _unit_corner_generic(lt, bh, y)
    return x, y, finite


def ldlt_bordered_scalar_kept(lt, b, c, e, f, g):
    """:func:`ldlt_bordered_scalar` that also returns the forward sweep of b and the
    Schur complement S, with which :func:`ldlt_unit_corner` solves for [0; 1]."""
    if lt.shape[1] == 6:
        return _bordered_scalar5(lt, b, c, e, f, g)
    return _bordered_scalar_generic(lt, b, c, e, f, g)


def ldlt_bordered_scalar(lt, b, c, e, f, g):
    """Border width 1, no pivot deflated: block elimination in the LDLᵀ basis, fused.

    Solves [[K, b], [cᵀ, e]] [x; y] = [f; g] with K = L D Lᵀ by one forward sweep of
    (b, c, f), the Schur complement S = e − Σ ĉ_j b̂_j / d_j and one backward sweep
    (specialized for kd = 5, :func:`_bordered_scalar5`).

    Returns (x, y, det_sign, rcond) with det_sign the sign of det of the bordered matrix
    and rcond = |S| / Σ|terms of S| (the cancellation in the Schur complement).
    """
    return ldlt_bordered_scalar_kept(lt, b, c, e, f, g)[:4]


def ldlt_factor_bordered_scalar(ab, growth_rel, b, c, e, f, g, min_pivot_ratio):
    """:func:`ldlt_factor_banded` and, where nothing needs deflating, the fused bordered
    solve :func:`ldlt_bordered_scalar` — one call per Newton iteration.

    The solve is done only when the factorization succeeded with no regularized pivot
    and ``min |d| / max |d| >= min_pivot_ratio`` (the caller's condition for the plain
    fused solve); otherwise ``solved`` is False and the caller takes its general path.

    Returns
    -------
    (lt, status, norm, negative, zeros, dmin, dmax, solved, x, y, det_sign, rcond,
    finite, bh, S) with the first seven as in :func:`ldlt_factor_banded`, the next
    four as in :func:`ldlt_bordered_scalar`, ``finite`` whether x and y are finite and
    the last two as in :func:`ldlt_bordered_scalar_kept`.
    """
    lt, status, norm, neg, zeros, dmin, dmax = ldlt_factor_banded(ab, growth_rel)
    if not (status == -1 and zeros.size == 0 and dmax > 0.0
            and dmin >= min_pivot_ratio * dmax):
        return (lt, status, norm, neg, zeros, dmin, dmax, False, _EMPTY, 0.0, 0, 0.0, False,
                _EMPTY, 0.0)
    x, y, sign, rc, bh, S = ldlt_bordered_scalar_kept(lt, b, c, e, f, g)
    return (lt, status, norm, neg, zeros, dmin, dmax, True, x, y, sign, rc,
            _all_finite(x, y), bh, S)


#: (Two numba calls from Python, not one jitted function calling both: numba compiles a
#: jitted caller together with the callees it inlines, which for the unrolled kd = 5
#: factor costs far more compile time on an empty cache than the one Python call it
#: saves per use.)
_EMPTY = np.empty(0)


@njit(cache=True, error_model="numpy")
def _all_finite(x, y):
    """No inf or nan in the array x and the number y (np.all(np.isfinite(x)) pays a numpy
    dispatch and a temporary at every call, which at a strip's sizes costs more than the
    loop)."""
    if not np.isfinite(y):
        return False
    for i in range(x.size):
        if not np.isfinite(x[i]):
            return False
    return True
