"""One Rayleigh–Ritz step of the block iteration: the inverted block, the pencil, the Ritz
pairs and their convergence test.

For a row x = (K − σI)⁻¹ v, K x = v + σ x holds to the solve's backward error,
O(ε ‖K‖ ‖x‖) times the element growth of the factorization, and replaces the product
with K; rows inverted with a factorization of large growth get an explicit banded
product. The Ritz pairs come from the pencil of :mod:`peelcont.linalg.small_eigen`; the
test is that of :mod:`peelcont.linalg.subspace`, repeated on explicit products with K.
"""

from __future__ import annotations

import math

from numba import njit

from peelcont.linalg.block_product import _dot, _dots, _matvec5, _residual_sq
from peelcont.linalg.block_solve import _nearest_shifts, _sweeps


@njit(cache=True, error_model="numpy")
def _products(ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, op, locked,
              step0, scratch):
    """One step's X and W = K X, the rows of XW = [X; W], and the upper triangles of
    M = X Xᵀ and H = X Wᵀ.

    X ← (K − σ_o I)⁻¹ V row by row, o = ``op[r]`` the slot whose shift is nearest θ_r
    (:func:`~peelcont.linalg.block_solve._sweeps`), except for the first ``locked`` rows, kept with W = K X from
    ``KV``; W = V + σ_o X where slot o is ``exact``, else an explicit product. With
    ``step0``, X = V and W = K V (the Rayleigh–Ritz of V itself).
    """
    p, n = V.shape
    _nearest_shifts(theta, sigmas, nshift, V, XW, op)
    if not step0:
        _sweeps(first, lts, op, XW, locked, p, scratch)
    for r in range(p):
        w = XW[p + r]
        if step0 or (r >= locked and not exact[op[r]]):
            _matvec5(ab, XW[r], w)
        elif r < locked:
            kv = KV[r]
            for q in range(n):
                w[q] = kv[q]
        else:
            x = XW[r]
            v = V[r]
            sr = sigmas[op[r]]
            for q in range(n):
                w[q] = v[q] + sr * x[q]
    for i in range(0, p, 2):  # two rows of X at a time (and M[i + 1, i], unused)
        if i + 1 < p:
            for j in range(i, p):
                M[i, j], H[i, j], M[i + 1, j], H[i + 1, j] = _dots(XW[i], XW[i + 1],
                                                                   XW[j], XW[p + j])
        else:
            M[i, i] = _dot(XW[i], XW[i])
            H[i, i] = _dot(XW[i], XW[p + i])


@njit(cache=True, error_model="numpy")
def _passes(theta, residual, k, sigmas, low, tol, floor):
    """(m, all): the number of leading pairs among the k first that pass the test of the
    module docstring, and whether all k pass. The scale is the distance to the origin's
    shift (slot 0), or to the low shift's (slot ``low``, −1 for none) if that is
    nearer; τ and the row shifts only accelerate."""
    lead = 0
    passed = True
    for i in range(k):
        t = theta[i]
        s = sigmas[0]
        if low > 0 and abs(t - sigmas[low]) < abs(t - s):
            s = sigmas[low]
        if residual[i] <= tol * max(abs(t - s), floor):
            if passed:
                lead += 1
        else:
            passed = False
    return lead, passed


@njit(cache=True, error_model="numpy", fastmath={"contract"})
def _update(XW, C, k, V, KV, theta, residual, scratch, sigmas, low, tol, floor, ab, KY):
    """The Ritz vectors Cᵀ X into the rows of V and C[:, :k]ᵀ W into KV (XW = [X; W],
    C from :func:`~peelcont.linalg.small_eigen._reduce`, p × (p + 1) with a zero last column), the residual norms
    ‖K y_i − θ_i y_i‖₂ of the k first and their test (:func:`_passes`). If all pass,
    the test again on explicit products K y_i (into KY): θ_i ← the Rayleigh quotients,
    the residuals ← ‖K y_i − θ_i y_i‖₂ / ‖y_i‖₂.

    Returns (m, all, confirmed): m and all as :func:`_passes` returns them, and
    whether all k pass the test again on explicit products (False if not made).
    """
    p = XW.shape[0] // 2
    n = XW.shape[1]
    # V ← Cᵀ X and KV ← C[:, :k]ᵀ W, two outputs per pass over up to five rows
    hp = (p + 1) // 2
    for job in range(hp + (k + 1) // 2):
        if job < hp:
            src, c = 0, 2 * job
            out = V[c]
            out2 = V[c + 1] if c + 1 < p else scratch
        else:
            src, c = p, 2 * (job - hp)
            out = KV[c]
            out2 = KV[c + 1] if c + 1 < k else scratch
        for q in range(n):
            out[q] = 0.0
            out2[q] = 0.0
        for j in range(0, p, 5):
            if j + 5 <= p:
                x0, x1, x2, x3, x4 = (XW[src + j], XW[src + j + 1],
                                      XW[src + j + 2], XW[src + j + 3],
                                      XW[src + j + 4])
                e0, e1, e2, e3, e4 = (C[j, c], C[j + 1, c], C[j + 2, c],
                                      C[j + 3, c], C[j + 4, c])
                f0, f1, f2, f3, f4 = (C[j, c + 1], C[j + 1, c + 1], C[j + 2, c + 1],
                                      C[j + 3, c + 1], C[j + 4, c + 1])
                for q in range(n):
                    g0, g1, g2, g3, g4 = x0[q], x1[q], x2[q], x3[q], x4[q]
                    out[q] += (e0 * g0 + e1 * g1) + (e2 * g2 + e3 * g3) + e4 * g4
                    out2[q] += (f0 * g0 + f1 * g1) + (f2 * g2 + f3 * g3) + f4 * g4
            else:
                for l in range(j, p):
                    x0 = XW[src + l]
                    e0 = C[l, c]
                    f0 = C[l, c + 1]
                    for q in range(n):
                        out[q] += e0 * x0[q]
                        out2[q] += f0 * x0[q]
    for i in range(k):
        residual[i] = math.sqrt(_residual_sq(V[i], KV[i], theta[i]))
    lead, passed = _passes(theta, residual, k, sigmas, low, tol, floor)
    if not passed:
        return lead, False, False
    for i in range(k):
        _matvec5(ab, V[i], KY[i])
        yy = _dot(V[i], V[i])
        theta[i] = _dot(V[i], KY[i]) / yy
        residual[i] = math.sqrt(_residual_sq(V[i], KY[i], theta[i]) / yy)
    return lead, True, _passes(theta, residual, k, sigmas, low, tol, floor)[1]
