"""The small dense eigenproblem of Rayleigh–Ritz: the p × p pencil H c = θ M c.

The block iteration reduces K on the span of its p ≤ k + 2 rows X to H = X K Xᵀ and
M = X Xᵀ. The pencil is reduced as LAPACK's ``dsygv`` reduces it, after scaling to a
unit diagonal of M, and diagonalized by cyclic Jacobi rotations, in one numba call
(:func:`_reduce`).

Why not ``scipy.linalg.eigh(H, M)``: for p ≤ 12 the work is a few thousand flops, and
the cost of a call is its overhead. ``studies/eigen_pencil.py`` times both on the whole
gecko branch, side by side (and per pencil): the hand-written call is the faster one,
with the same eigenvalues to rounding.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: A Rayleigh–Ritz basis of unit rows whose Gram matrix has a squared Cholesky pivot
#: below this is numerically rank deficient.
RANK_TOLERANCE = 1e-12
#: Sweeps of Jacobi rotations at most for the p × p Rayleigh–Ritz problem (a handful
#: diagonalize it to rounding).
JACOBI_SWEEPS = 60


@njit(cache=True, error_model="numpy")
def _reduce(M, H, theta, C):
    """The p × p Rayleigh–Ritz problem H c = θ M c (the upper triangles of M and H are
    given; both are overwritten): θ ascending into ``theta`` and the coefficients into
    the columns of C (p × (p + 1), the last column left alone); False if M is
    numerically singular (a squared pivot of the scaled Cholesky factor at most
    ``RANK_TOLERANCE``) or not finite, or Jacobi does not converge.

    The reduction is that of LAPACK's ``dsygv``, after scaling to a unit diagonal of M
    (D, which makes it equivariant under the scaling of the rows): M = UᵀU,
    A = U⁻ᵀ H U⁻¹; A is diagonalized by cyclic Jacobi rotations (Numerical Recipes'
    ``jacobi``: after four sweeps an off-diagonal entry negligible next to both its
    diagonal entries is set to zero), A = Z Λ Zᵀ, and C = D U⁻¹ Z has M-orthonormal
    columns.
    """
    p = M.shape[0]
    U = np.empty((p, p))
    Ui = np.empty((p, p))
    A = np.empty((p, p))
    Z = np.empty((p, p))
    d = np.empty(p)
    order = np.empty(p, dtype=np.int64)
    for i in range(p):
        m = M[i, i]
        if not (m > 0.0 and m < np.inf):
            return False
        d[i] = 1.0 / math.sqrt(m)
    for i in range(p):  # scaled, both triangles
        for j in range(i, p):
            s = d[i] * d[j]
            M[i, j] *= s
            H[i, j] *= s
            M[j, i] = M[i, j]
            H[j, i] = H[i, j]
    for j in range(p):  # M = UᵀU
        s = M[j, j]
        for l in range(j):
            s -= U[l, j] * U[l, j]
        if not s > RANK_TOLERANCE:
            return False
        u0 = math.sqrt(s)
        U[j, j] = u0
        for m2 in range(j + 1, p):
            t = M[j, m2]
            for l in range(j):
                t -= U[l, j] * U[l, m2]
            U[j, m2] = t / u0
    for j in range(p):  # U⁻¹, upper triangular
        Ui[j, j] = 1.0 / U[j, j]
        for i in range(j - 1, -1, -1):
            t = 0.0
            for l in range(i + 1, j + 1):
                t += U[i, l] * Ui[l, j]
            Ui[i, j] = -t / U[i, i]
        for i in range(j + 1, p):
            Ui[i, j] = 0.0
    for i in range(p):  # Z ← H U⁻¹, then A = U⁻ᵀ (H U⁻¹) from its upper triangle
        for j in range(p):
            t = 0.0
            for l in range(j + 1):
                t += H[i, l] * Ui[l, j]
            Z[i, j] = t
    for i in range(p):
        for j in range(i, p):
            t = 0.0
            for l in range(i + 1):
                t += Ui[l, i] * Z[l, j]
            A[i, j] = t
            A[j, i] = t
    for i in range(p):  # Jacobi rotations: A ← diagonal, Z ← eigenvectors
        for j in range(p):
            Z[i, j] = 1.0 if i == j else 0.0
    for sweep in range(JACOBI_SWEEPS + 1):
        off = 0.0
        for i in range(p - 1):
            for j in range(i + 1, p):
                off += abs(A[i, j])
        if off == 0.0:
            break
        if sweep == JACOBI_SWEEPS or not off < np.inf:
            return False
        for i in range(p - 1):
            for j in range(i + 1, p):
                apq = A[i, j]
                if apq == 0.0:
                    continue
                aii = A[i, i]
                ajj = A[j, j]
                g = 100.0 * abs(apq)
                if sweep > 3 and abs(aii) + g == abs(aii) and abs(ajj) + g == abs(ajj):
                    A[i, j] = 0.0
                    A[j, i] = 0.0
                    continue
                h = ajj - aii
                if abs(h) + g == abs(h):
                    t = apq / h
                else:
                    th = 0.5 * h / apq
                    t = 1.0 / (abs(th) + math.sqrt(th * th + 1.0))
                    if th < 0.0:
                        t = -t
                cs = 1.0 / math.sqrt(t * t + 1.0)
                sn = t * cs
                tau = sn / (1.0 + cs)
                A[i, i] = aii - t * apq
                A[j, j] = ajj + t * apq
                A[i, j] = 0.0
                A[j, i] = 0.0
                for r in range(p):
                    if r != i and r != j:
                        ari = A[r, i]
                        arj = A[r, j]
                        A[r, i] = ari - sn * (arj + ari * tau)
                        A[i, r] = A[r, i]
                        A[r, j] = arj + sn * (ari - arj * tau)
                        A[j, r] = A[r, j]
                for r in range(p):
                    zri = Z[r, i]
                    zrj = Z[r, j]
                    Z[r, i] = zri - sn * (zrj + zri * tau)
                    Z[r, j] = zrj + sn * (zri - zrj * tau)
    for i in range(p):  # ascending, stable
        j = i
        while j > 0 and A[order[j - 1], order[j - 1]] > A[i, i]:
            order[j] = order[j - 1]
            j -= 1
        order[j] = i
    for c in range(p):  # C = D U⁻¹ Z, its columns in that order
        o = order[c]
        theta[c] = A[o, o]
        for i in range(p):
            t = 0.0
            for l in range(i, p):
                t += Ui[i, l] * Z[l, o]
            C[i, c] = d[i] * t
    return True
