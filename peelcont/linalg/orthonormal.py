"""Orthonormalization of a block of rows: Cholesky QR, with Gram–Schmidt as the fallback.

A well-conditioned block (the usual warm start: the previous point's eigenvectors) takes
one or two Cholesky QR passes; one pass loses orthogonality as ε κ² for a block of
condition κ, so an ill-conditioned block goes row by row (modified Gram–Schmidt, twice),
and a row with (numerically) nothing left orthogonal to the previous ones is replaced by
a fixed vector (:mod:`peelcont.linalg.start_vectors`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from peelcont.linalg.start_vectors import fixed_vectors

#: A guess row whose part orthogonal to the previous rows is below this fraction of its
#: norm is replaced by a fixed vector (a rank-deficient guess).
DEFLATION = 1e-8
#: Below this smallest relative orthogonal part of a row, the orthonormalization of a
#: block goes row by row (Gram–Schmidt) instead of by two Cholesky QR passes, which
#: lose orthogonality as ε κ² for a block of condition κ.
CHOLESKY_QR_LIMIT = 1e-4


def orthonormalize_rows(V, first_fixed):
    """Orthonormalize the rows of V in place.

    A row whose part orthogonal to the previous ones is below ``DEFLATION`` of its norm
    (a rank-deficient or non-finite block) is replaced by the next of
    :func:`~peelcont.linalg.start_vectors.fixed_vectors`, numbered from ``first_fixed``. A well-conditioned block (every
    relative orthogonal part above ``CHOLESKY_QR_LIMIT``, the usual warm start) takes
    Cholesky QR — a second pass unless every relative orthogonal part was above ½ —,
    others modified Gram–Schmidt twice, row by row. Returns the number of rows replaced,
    or −1 if that did not give an orthonormal block.
    """
    worst = _cholesky_qr(V, CHOLESKY_QR_LIMIT)
    if worst > 0.5 or (worst > 0.0 and _cholesky_qr(V, 0.5) > 0.0):
        return 0
    return _gram_schmidt(V, first_fixed)


@njit(cache=True, error_model="numpy")
def _cholesky_qr(V, limit):
    """V ← L⁻¹ V with L Lᵀ = V Vᵀ if every pivot L_jj exceeds ``limit`` times the norm
    of row j: returns the smallest such ratio, or 0 (V unchanged). One pass loses
    orthogonality as ε κ(V)², hence the limit. (A block has a few rows: plain loops, no
    BLAS call to pay for.)"""
    p, n = V.shape
    G = np.empty((p, p))
    total = 0.0
    for i in range(p):
        vi = V[i]
        for j in range(i + 1):
            vj = V[j]
            s = 0.0
            for q in range(n):
                s += vi[q] * vj[q]
            G[i, j] = s
            G[j, i] = s
            total += s
    if not abs(total) < np.inf:
        return 0.0
    L = np.zeros((p, p))
    worst = np.inf
    for j in range(p):
        d = G[j, j]
        for r in range(j):
            d -= L[j, r] * L[j, r]
        if not d > 0.0:
            return 0.0
        L[j, j] = math.sqrt(d)
        for i in range(j + 1, p):
            s = G[i, j]
            for r in range(j):
                s -= L[i, r] * L[j, r]
            L[i, j] = s / L[j, j]
        worst = min(worst, L[j, j] / math.sqrt(G[j, j]))
    if not worst > limit:
        return 0.0
    for i in range(p):  # L Y = V by forward substitution, row i from the new rows < i
        vi = V[i]
        for r in range(i):
            lir = L[i, r]
            vr = V[r]
            for q in range(n):
                vi[q] -= lir * vr[q]
        inv = 1.0 / L[i, i]
        for q in range(n):
            vi[q] *= inv
    return worst


def _gram_schmidt(V, first_fixed):
    p, n = V.shape
    replaced = 0
    for i in range(p):
        for attempt in range(4):
            v = V[i]
            before = math.sqrt(float(v @ v))
            ok = math.isfinite(before) and before > 0.0
            if ok:
                for _ in range(2):
                    for j in range(i):
                        v -= float(V[j] @ v) * V[j]
                after = math.sqrt(float(v @ v))
                ok = math.isfinite(after) and after > DEFLATION * before
            if ok:
                v *= 1.0 / after
                break
            if attempt == 3:
                return -1
            V[i] = fixed_vectors(n, first_fixed + replaced, 1)[0]
            replaced += 1
    return replaced
