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
``GUARD_VECTORS`` vectors beyond the k wanted ones, the first rows of the guess
completed by :func:`fixed_vectors`: the wanted pairs then converge at about
|λ_{k−1} − σ| / |λ_{k+2} − σ| per step instead of |λ_{k−1} − σ| / |λ_k − σ|.

Shifts. Each block vector is inverted with the factorization whose shift is nearest to
its Ritz value, among at most k + 2 of three kinds:

* the *origin*, the LDLᵀ of K itself (or of K + 1e-10 ‖K‖∞ I), which the engine already
  has at every point: its inverse favours the eigenvalues nearest zero, the interesting
  ones near a fold;
* *row shifts* just above wanted Ritz values, factored after the first step: σ_i =
  θ_i + ``ROW_SHIFT_FRACTION`` (θ_{i+1} − θ_i) for the k-th pair, and for any other wanted
  pair that the shifts so far serve slowly (``ROW_SHIFT_RATE``). A pair then converges
  at about |λ_i − σ_i| / |λ_j − σ_i|, λ_j the nearest eigenvalue outside the block: a
  few per cent of the rate from the origin alone on the gecko tangent. The shift above
  the k-th pair is τ: its factorization also counts the eigenvalues below τ, which
  certifies the result (:mod:`peelcont.linalg.eigen`);
* a *low* shift just below the lowest Ritz value, certified below the spectrum by an
  LDLᵀ without negative pivot — only when K has a negative eigenvalue far below the
  others (past a snap the lowest one is about −0.2 while the next ones are ~1e-4: seen
  from any single shift below the spectrum those would all look alike).

A factorization costs about a quarter of a step (the fast kernel of
:func:`shifted_ldlt`). On the gecko branch a warm start then takes 2–4 steps, mostly 3,
of about 30 µs each at n = 901 (five solves and the Rayleigh–Ritz). Pairs that have
converged are *locked*: no longer inverted, they stay in the Rayleigh–Ritz basis.

Rayleigh–Ritz. For a row x = (K − σI)⁻¹ v, K x = v + σ x holds to the solve's
backward error, O(ε ‖K‖ ‖x‖) times the element growth of the
factorization, and replaces the product with K; rows inverted with a factorization of
large growth (``EXACT_GROWTH``) get an explicit banded product.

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

All kernels are ``@njit(cache=True)``; everything is deterministic (fixed vectors, a
fixed order of operations), so the same inputs give bit-identical outputs on a machine.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

#: Block vectors beyond the k wanted ones (see the module docstring).
GUARD_VECTORS = 2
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
#: Row shifts σ_i = θ_i + ROW_SHIFT_FRACTION (θ_{i+1} − θ_i) after the first step: near θ_i
#: for fast convergence, well below θ_{i+1}; for i = k − 1 (τ) below θ_k, an upper bound
#: of λ_k, so that K − τI counts k eigenvalues below τ and certifies the result.
ROW_SHIFT_FRACTION = 0.02
#: After the first step, a wanted pair that no shift serves at a rate below this (its
#: distance to the nearest shift over that of the largest Ritz value of the block) gets
#: a shift of its own, θ_i + ROW_SHIFT_FRACTION (θ_{i+1} − θ_i): one factorization, about a
#: quarter of a step, against the step or two it saves at the start of the gecko branch.
ROW_SHIFT_RATE = 0.01
#: A guess row whose part orthogonal to the previous rows is below this fraction of its
#: norm is replaced by a fixed vector (a rank-deficient guess).
DEFLATION = 1e-8
#: Trial factorizations of K − σI while looking for a low shift below the spectrum.
LOW_SHIFT_TRIALS = 6
#: The low shift is used when the lowest Ritz value is negative and farther from zero
#: than the largest wanted one: the factorization of K itself would then favour the
#: eigenvalues just above the wanted ones over it.
LOW_SHIFT_RATIO = 1.0
#: Element growth w² / |d| of one elimination step, relative to ‖K − σI‖∞, beyond which a
#: factorization of K − σI counts as a breakdown (that of K itself, GROWTH_LIMIT).
_GROWTH = 1e8
#: Up to this growth an indefinite factorization still stands in for products with K
#: (K x = v + σ x): its backward error, about kd · ε · growth · ‖K‖, stays well below the
#: residual floor. The final test on explicit products catches any excess.
EXACT_GROWTH = 100.0
_EPS = 2.220446049250313e-16


# --- vector kernels -----------------------------------------------------------------------

@njit(cache=True, error_model="numpy", fastmath={"reassoc"})
def _dot(a, b):
    """a · b, vectorized: the partial sums are grouped as the compiled loop dictates,
    which is fixed for a given machine (bit-identical results there, whatever the
    alignment of the arrays)."""
    s = 0.0
    for i in range(a.size):
        s += a[i] * b[i]
    return s


@njit(cache=True, error_model="numpy")
def fixed_vectors(n, first, count):
    """Rows ``first .. first + count − 1`` of a fixed family of unit vectors.

    Deterministic and without special structure (never orthogonal to a smooth mode):
    entries uniform in [−½, ½) from a 64-bit linear congruential generator (Knuth's
    MMIX constants) seeded by the row number.
    """
    out = np.empty((count, n))
    scale = 1.0 / 18446744073709551616.0
    for r in range(count):
        x = np.uint64(0x9E3779B97F4A7C15) * np.uint64(first + r + 1)
        for i in range(n):
            x = x * np.uint64(6364136223846793005) + np.uint64(1442695040888963407)
            out[r, i] = float(x >> np.uint64(11)) * (scale * 2048.0) - 0.5
        out[r] /= np.sqrt(_dot(out[r], out[r]))
    return out


@njit(cache=True, error_model="numpy")
def _solve5(lt, v):
    """v ← K⁻¹ v in place for K = L D Lᵀ of half-bandwidth 5 (n > 5).

    The rows of the triangular sweeps are written as dot products with the five previous
    unknowns held in registers, the one just computed entering last: the chain from one
    row to the next is a single multiply-add, about 5× faster than the generic sweep.
    """
    n = lt.shape[0]
    for j in range(1, 5):  # L y = b, first rows
        s = v[j]
        for i in range(1, j + 1):
            s -= lt[j - i, i] * v[j - i]
        v[j] = s
    w1, w2, w3, w4, w5 = v[4], v[3], v[2], v[1], v[0]
    for j in range(5, n):
        y = (v[j] - (lt[j - 5, 5] * w5 + lt[j - 4, 4] * w4 + lt[j - 3, 3] * w3
                     + lt[j - 2, 2] * w2)) - lt[j - 1, 1] * w1
        v[j] = y
        w5, w4, w3, w2, w1 = w4, w3, w2, w1, y
    for j in range(n - 1, n - 6, -1):  # D Lᵀ x = y, last rows
        s = v[j] / lt[j, 0]
        for i in range(1, n - j):
            s -= lt[j, i] * v[j + i]
        v[j] = s
    w1, w2, w3, w4, w5 = v[n - 5], v[n - 4], v[n - 3], v[n - 2], v[n - 1]
    for j in range(n - 6, -1, -1):
        y = (v[j] / lt[j, 0] - (lt[j, 5] * w5 + lt[j, 4] * w4 + lt[j, 3] * w3
                                + lt[j, 2] * w2)) - lt[j, 1] * w1
        v[j] = y
        w5, w4, w3, w2, w1 = w4, w3, w2, w1, y


@njit(cache=True, error_model="numpy")
def _solve5_pair(lt, u, v):
    """:func:`_solve5` on two vectors at once: two independent chains share the loads
    of the factor (about 1.4× faster than one after the other). Same arithmetic, so the
    same bits as two single solves."""
    n = lt.shape[0]
    for j in range(1, 5):
        s = u[j]
        t = v[j]
        for i in range(1, j + 1):
            c = lt[j - i, i]
            s -= c * u[j - i]
            t -= c * v[j - i]
        u[j] = s
        v[j] = t
    a1, a2, a3, a4, a5 = u[4], u[3], u[2], u[1], u[0]
    b1, b2, b3, b4, b5 = v[4], v[3], v[2], v[1], v[0]
    for j in range(5, n):
        c5 = lt[j - 5, 5]
        c4 = lt[j - 4, 4]
        c3 = lt[j - 3, 3]
        c2 = lt[j - 2, 2]
        c1 = lt[j - 1, 1]
        y = (u[j] - (c5 * a5 + c4 * a4 + c3 * a3 + c2 * a2)) - c1 * a1
        z = (v[j] - (c5 * b5 + c4 * b4 + c3 * b3 + c2 * b2)) - c1 * b1
        u[j] = y
        v[j] = z
        a5, a4, a3, a2, a1 = a4, a3, a2, a1, y
        b5, b4, b3, b2, b1 = b4, b3, b2, b1, z
    for j in range(n - 1, n - 6, -1):
        d = lt[j, 0]
        s = u[j] / d
        t = v[j] / d
        for i in range(1, n - j):
            c = lt[j, i]
            s -= c * u[j + i]
            t -= c * v[j + i]
        u[j] = s
        v[j] = t
    a1, a2, a3, a4, a5 = u[n - 5], u[n - 4], u[n - 3], u[n - 2], u[n - 1]
    b1, b2, b3, b4, b5 = v[n - 5], v[n - 4], v[n - 3], v[n - 2], v[n - 1]
    for j in range(n - 6, -1, -1):
        d = lt[j, 0]
        c5 = lt[j, 5]
        c4 = lt[j, 4]
        c3 = lt[j, 3]
        c2 = lt[j, 2]
        c1 = lt[j, 1]
        y = (u[j] / d - (c5 * a5 + c4 * a4 + c3 * a3 + c2 * a2)) - c1 * a1
        z = (v[j] / d - (c5 * b5 + c4 * b4 + c3 * b3 + c2 * b2)) - c1 * b1
        u[j] = y
        v[j] = z
        a5, a4, a3, a2, a1 = a4, a3, a2, a1, y
        b5, b4, b3, b2, b1 = b4, b3, b2, b1, z


@njit(cache=True, error_model="numpy")
def solve_pair(lt, u, v):
    """u ← K⁻¹ u and v ← K⁻¹ v in place (bit-identical to two :func:`solve_vector`)."""
    if lt.shape[1] == 6 and lt.shape[0] > 5:
        _solve5_pair(lt, u, v)
    else:
        solve_vector(lt, u)
        solve_vector(lt, v)


@njit(cache=True, error_model="numpy")
def solve_vector(lt, v):
    """v ← K⁻¹ v in place, K = L D Lᵀ in the layout of :mod:`peelcont.linalg.ldlt`."""
    n, kd1 = lt.shape
    kd = kd1 - 1
    if kd == 5 and n > 5:
        _solve5(lt, v)
        return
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


@njit(cache=True, error_model="numpy")
def matvec_into(ab, x, out):
    """out ← K x for K in lower banded storage (kd + 1, n); one pass per diagonal and
    direction, so that each loop vectorizes."""
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    d = ab[0]
    for j in range(n):
        out[j] = d[j] * x[j]
    for i in range(1, min(kd, n - 1) + 1):
        a = ab[i]
        for j in range(n - i):
            out[j + i] += a[j] * x[j]
        for j in range(n - i):
            out[j] += a[j] * x[j + i]


@njit(cache=True, error_model="numpy")
def orthonormalize_rows(V, first_fixed):
    """Orthonormalize the rows of V in place (modified Gram–Schmidt, twice).

    A row whose part orthogonal to the previous ones is below ``DEFLATION`` of its norm
    (a rank-deficient or non-finite block) is replaced by the next of
    :func:`fixed_vectors`, numbered from ``first_fixed``. Returns the number of rows
    replaced, or −1 if that did not give an orthonormal block.
    """
    p, n = V.shape
    replaced = 0
    for i in range(p):
        for attempt in range(4):
            v = V[i]
            before = np.sqrt(_dot(v, v))
            ok = np.isfinite(before) and before > 0.0
            if ok:
                for _ in range(2):
                    for j in range(i):
                        c = _dot(V[j], v)
                        vj = V[j]
                        for t in range(n):
                            v[t] -= c * vj[t]
                after = np.sqrt(_dot(v, v))
                ok = np.isfinite(after) and after > DEFLATION * before
            if ok:
                inv = 1.0 / after
                for t in range(n):
                    v[t] *= inv
                break
            if attempt == 3:
                return -1
            V[i] = fixed_vectors(n, first_fixed + replaced, 1)[0]
            replaced += 1
    return replaced


# --- small dense kernels ------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _cholesky(M):
    """Lower Cholesky factor of the small SPD matrix M, or an empty array if a pivot is
    not safely positive (relative to a unit diagonal)."""
    p = M.shape[0]
    L = np.zeros((p, p))
    for j in range(p):
        s = M[j, j]
        for t in range(j):
            s -= L[j, t] * L[j, t]
        if not (s > 1e-12):
            return np.zeros((0, 0))
        d = np.sqrt(s)
        L[j, j] = d
        for i in range(j + 1, p):
            s = M[i, j]
            for t in range(j):
                s -= L[i, t] * L[j, t]
            L[i, j] = s / d
    return L


@njit(cache=True, error_model="numpy")
def _generalized_eigh(H, M):
    """Eigenvalues (ascending) and M-orthonormal eigenvectors (columns) of H c = θ M c,
    M symmetric positive definite with a unit diagonal; empty arrays if M is not."""
    p = H.shape[0]
    L = _cholesky(M)
    if L.shape[0] == 0:
        return np.zeros(0), np.zeros((0, 0))
    # B = L⁻¹ H L⁻ᵀ: T = L⁻¹ H, then B = L⁻¹ Tᵀ
    T = H.copy()
    for c in range(p):
        for i in range(p):
            s = T[i, c]
            for t in range(i):
                s -= L[i, t] * T[t, c]
            T[i, c] = s / L[i, i]
    B = T.T.copy()
    for c in range(p):
        for i in range(p):
            s = B[i, c]
            for t in range(i):
                s -= L[i, t] * B[t, c]
            B[i, c] = s / L[i, i]
    for i in range(p):
        for j in range(i + 1, p):
            a = 0.5 * (B[i, j] + B[j, i])
            B[i, j] = a
            B[j, i] = a
    w, Z = np.linalg.eigh(B)
    C = Z.copy()  # C = L⁻ᵀ Z
    for c in range(p):
        for i in range(p - 1, -1, -1):
            s = C[i, c]
            for t in range(i + 1, p):
                s -= L[t, i] * C[t, c]
            C[i, c] = s / L[i, i]
    return w, C


# --- factorizations of K − σI --------------------------------------------------------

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
def _eliminate5(ab, sigma, limit, lt):
    """:func:`_eliminate_generic` for kd = 5, n > 10, with the trailing 5 × 5 Schur
    complement held in registers (about 4× faster); the same arithmetic."""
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
    for j in range(5):
        dj = a[j, 0]
        if dj < 0.0:
            neg += 1
        elif not (dj > 0.0):
            return -1, np.inf
        m = 4 - j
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
            for p in range(6):
                lt[n - 5 + j, p] = a[j, p]
    return neg, growth


@njit(cache=True, error_model="numpy")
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
    scale = norm + abs(sigma)
    if not scale > 0.0:
        scale = 1.0
    limit = _GROWTH * scale
    if ab.shape[0] == 6 and ab.shape[1] > 10:
        neg, growth = _eliminate5(ab, sigma, limit, lt)
    else:
        neg, growth = _eliminate_generic(ab, sigma, limit, lt)
    return neg, max(growth / scale, 1.0)


@njit(cache=True, error_model="numpy")
def factor_growth(lt, scale):
    """The element growth max w² / |d| = l² |d| of the LDLᵀ factor ``lt``, relative to
    ``scale`` (at least 1), as :func:`shifted_ldlt` measures it."""
    n, kd1 = lt.shape
    g = 0.0
    for j in range(n):
        d = abs(lt[j, 0])
        for i in range(1, min(kd1 - 1, n - 1 - j) + 1):
            v = lt[j, i] * lt[j, i] * d
            if v > g:
                g = v
    return max(g / scale, 1.0) if scale > 0.0 else np.inf


@njit(cache=True, error_model="numpy")
def _low_shift(ab, norm, theta0, gap, lt):
    """σ < λ_min(K) with the LDLᵀ of K − σI (into ``lt``) certifying it; NaN if not found.

    θ0 is the lowest Ritz value of the guess, an upper bound of λ_min, and ``gap`` the
    distance to the next one. The search starts at σ = θ0 − 1e-3 gap — the lowest pair
    then converges at about 1e-3 per step — and moves 10× farther down after each
    failure. (A Ritz value from a guess within an angle δ of the eigenvector is within
    about δ² of it, far closer than its residual suggests: that weighs the guess's error
    in the stiff modes with their eigenvalues.)
    """
    delta = 1e-3 * gap
    for _ in range(LOW_SHIFT_TRIALS):
        sigma = theta0 - delta
        neg, _ = shifted_ldlt(ab, sigma, norm, lt)
        if neg == 0:
            return sigma
        delta *= 10.0
    return np.nan


# --- the iteration ------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _nearest(theta, sigmas, count):
    o = 0
    for j in range(1, count):
        if abs(theta - sigmas[j]) < abs(theta - sigmas[o]):
            o = j
    return o


@njit(cache=True, error_model="numpy")
def _apply_inverse(ab, first, lts, sigmas, exact, V, KV, op, locked, X, W):
    """X ← (K − σ_o I)⁻¹ V row by row (row i with factor op[i]: ``first`` for o = 0,
    else ``lts[o]``) and W ← K X, both then scaled so that the rows of X have unit norm.
    Locked rows are copied (X = V, W = K V from the previous step). Returns False on a
    zero or non-finite row."""
    p, n = V.shape
    for i in range(p):
        X[i] = V[i]
    i = locked
    while i < p:  # consecutive rows with the same factor share a sweep
        o = op[i]
        lt = first if o == 0 else lts[o]
        if i + 1 < p and op[i + 1] == o:
            solve_pair(lt, X[i], X[i + 1])
            i += 2
        else:
            solve_vector(lt, X[i])
            i += 1
    for i in range(p):
        x = X[i]
        w = W[i]
        if i < locked:
            w[:] = KV[i]
        elif exact[op[i]]:
            s = sigmas[op[i]]
            v = V[i]
            for t in range(n):
                w[t] = v[t] + s * x[t]
        else:
            matvec_into(ab, x, w)
        nx = np.sqrt(_dot(x, x))
        if not (np.isfinite(nx) and nx > 0.0):
            return False
        inv = 1.0 / nx
        for t in range(n):
            x[t] *= inv
            w[t] *= inv
    return True


@njit(cache=True, error_model="numpy")
def _ritz(X, W, M, H, Y, KY, k):
    """Rayleigh–Ritz of K on span X given W = K X: Y ← the Ritz vectors, KY[:k] ← K
    times the k first. Returns the Ritz values (ascending), or an empty array if X is
    numerically rank deficient."""
    p, n = X.shape
    for i in range(p):
        for j in range(i, p):
            M[i, j] = _dot(X[i], X[j])
            M[j, i] = M[i, j]
            H[i, j] = _dot(X[i], W[j])
            H[j, i] = H[i, j]
    w, C = _generalized_eigh(H, M)
    if w.size == 0:
        return w
    for a in range(p):
        y = Y[a]
        y[:] = 0.0
        for i in range(p):
            c = C[i, a]
            xi = X[i]
            for t in range(n):
                y[t] += c * xi[t]
        if a < k:
            ky = KY[a]
            ky[:] = 0.0
            for i in range(p):
                c = C[i, a]
                wi = W[i]
                for t in range(n):
                    ky[t] += c * wi[t]
    return w


@njit(cache=True, error_model="numpy")
def _residual(y, ky, theta, r):
    """‖K y − θ y‖₂ with ky = K y (r is workspace)."""
    for t in range(y.size):
        r[t] = ky[t] - theta * y[t]
    return np.sqrt(_dot(r, r))


@njit(cache=True, error_model="numpy")
def _scale_shift(theta, sigmas, low):
    """The shift that measures θ in the convergence test: the origin's (slot 0), or the
    low shift's (slot ``low``, −1 for none) if that is nearer; τ only accelerates."""
    if low > 0 and abs(theta - sigmas[low]) < abs(theta - sigmas[0]):
        return sigmas[low]
    return sigmas[0]


@njit(cache=True, error_model="numpy")
def _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, count, shift_fraction):
    """Factor K − σ_i I just above the wanted Ritz values θ_i that the existing shifts
    serve slowly (always for i = k − 1: that σ is τ), unless θ_{i+1} − θ_i is at the
    rounding level. Returns (count, τ, its negative count or −1, its growth)."""
    p = theta.size
    tau, tau_count, tau_growth = np.nan, -1, np.inf
    tiny = 1e3 * _EPS * norm
    for i in range(k):
        gap = theta[i + 1] - theta[i]
        if not gap > tiny:
            continue
        near = sigmas[_nearest(theta[i], sigmas, count)]
        rate = abs(theta[i] - near) / max(abs(theta[p - 1] - near), tiny)
        if i < k - 1 and rate <= ROW_SHIFT_RATE:
            continue
        s = theta[i] + shift_fraction * gap
        neg, growth = shifted_ldlt(ab, s, norm, lts[count])
        if i == k - 1:
            tau, tau_count, tau_growth = s, neg, growth
        if neg >= 0:
            sigmas[count] = s
            exact[count] = growth <= EXACT_GROWTH
            count += 1
    return count, tau, tau_count, tau_growth


@njit(cache=True, error_model="numpy")
def block_inverse_iteration(ab, norm, lt_origin, sigma_origin, negative_origin, guess, k,
                            tol, floor, max_iter, shift_fraction):
    """The k lowest Ritz pairs of K refined from ``guess``; see :func:`warm_eigenpairs`.

    ``negative_origin < 0`` means there is no factorization at the origin
    (``lt_origin`` is then ignored). Returns (status, theta (p,), V (p, n),
    residual (p,), iterations, tau, tau_count, tau_growth, shifts, count):
    status 0 converged, 1 not converged, 2 no low shift found, 3 unusable block;
    ``tau_count`` is the number of eigenvalues below τ (−1 if K − τI was not
    factored or broke down); ``shifts[:count]`` are the shifts used.
    """
    n = ab.shape[1]
    kd1 = ab.shape[0]
    p = k + GUARD_VECTORS
    V = np.empty((p, n))
    m = min(guess.shape[0], p)
    for i in range(m):
        V[i] = guess[i]
    if m < p:
        V[m:] = fixed_vectors(n, 0, p - m)
    theta = np.zeros(p)
    residual = np.full(p, np.inf)
    # slot 0: the origin (or the low shift without one), the scale of the test; then the
    # low shift next to the origin; then the shifts of single rows, τ among them
    slots = k + 2
    sigmas = np.zeros(slots)
    exact = np.zeros(slots, dtype=np.bool_)
    lts = np.empty((slots, n, kd1))
    first = lts[0]
    tau, tau_count, tau_growth = np.nan, -1, np.inf
    if orthonormalize_rows(V, p - m) < 0:
        return 3, theta, V, residual, 0, tau, tau_count, tau_growth, sigmas, 0
    count = 0
    low_slot = -1
    if negative_origin == 0:
        first = lt_origin
        sigmas[0] = sigma_origin
        exact[0] = True
        count = 1
    else:
        res = rayleigh_ritz(ab, V, theta)
        if res.size == 0:
            return 3, theta, V, residual, 0, tau, tau_count, tau_growth, sigmas, 0
        need_low = negative_origin < 0 or (
            theta[0] < 0.0 and abs(theta[0]) > LOW_SHIFT_RATIO * abs(theta[k - 1]))
        if negative_origin > 0:
            first = lt_origin
            sigmas[0] = sigma_origin
            exact[0] = factor_growth(lt_origin, norm + abs(sigma_origin)) <= EXACT_GROWTH
            count = 1
        if need_low:
            s = _low_shift(ab, norm, theta[0], max(theta[1] - theta[0], floor), lts[count])
            if not np.isfinite(s):
                return 2, theta, V, residual, 0, tau, tau_count, tau_growth, sigmas, count
            if count == 1:
                low_slot = 1
            sigmas[count] = s
            exact[count] = True
            count += 1
    X = np.empty((p, n))
    W = np.empty((p, n))
    KV = np.zeros((p, n))
    r = np.empty(n)
    M = np.empty((p, p))
    H = np.empty((p, p))
    op = np.zeros(p, dtype=np.int64)
    locked = 0
    for it in range(1, max_iter + 1):
        for i in range(p):
            op[i] = _nearest(theta[i], sigmas, count) if count > 1 else 0
        if not _apply_inverse(ab, first, lts, sigmas, exact, V, KV, op, locked, X, W):
            return 3, theta, V, residual, it, tau, tau_count, tau_growth, sigmas, count
        w = _ritz(X, W, M, H, V, KV, k)
        if w.size == 0:  # X numerically rank deficient: re-orthonormalize and go on
            V[:] = X
            locked = 0
            if orthonormalize_rows(V, p) < 0:
                return 3, theta, V, residual, it, tau, tau_count, tau_growth, sigmas, count
            continue
        for a in range(p):
            theta[a] = w[a]
        done = True
        locked = 0
        for a in range(k):
            residual[a] = _residual(V[a], KV[a], w[a], r)
            if residual[a] <= tol * max(abs(w[a] - _scale_shift(w[a], sigmas, low_slot)),
                                        floor):
                if locked == a:
                    locked = a + 1
            else:
                done = False
        if locked == k:
            locked = k - 1  # the k-th pair keeps iterating with the guards
        if done:
            # the test again, on explicit products with K and the Rayleigh quotients
            for a in range(k):
                y = V[a]
                matvec_into(ab, y, r)
                yy = _dot(y, y)
                th = _dot(y, r) / yy
                theta[a] = th
                for t in range(n):
                    r[t] -= th * y[t]
                residual[a] = np.sqrt(_dot(r, r) / yy)
                scale = abs(th - _scale_shift(th, sigmas, low_slot))
                if not (residual[a] <= tol * max(scale, floor)):
                    done = False
            if done:
                return 0, theta, V, residual, it, tau, tau_count, tau_growth, sigmas, count
            locked = 0
        if it == 1:
            count, tau, tau_count, tau_growth = _add_row_shifts(
                ab, norm, theta, k, lts, sigmas, exact, count, shift_fraction)
    return 1, theta, V, residual, max_iter, tau, tau_count, tau_growth, sigmas, count


@njit(cache=True, error_model="numpy")
def rayleigh_ritz(ab, V, theta):
    """Rayleigh–Ritz of K on the orthonormal rows of V, in place: V ← Ritz vectors,
    theta ← Ritz values (ascending). Returns the residual norms (all rows), or an empty
    array if the block is not orthonormal enough."""
    p, n = V.shape
    W = np.empty((p, n))
    for i in range(p):
        matvec_into(ab, V[i], W[i])
    KY = np.empty((p, n))
    w = _ritz(V.copy(), W, np.empty((p, p)), np.empty((p, p)), V, KY, p)
    if w.size == 0:
        return w
    r = np.empty(n)
    residual = np.empty(p)
    for a in range(p):
        theta[a] = w[a]
        residual[a] = _residual(V[a], KY[a], w[a], r)
    return residual


# --- the driver -------------------------------------------------------------------------

@dataclass(frozen=True)
class SubspaceResult:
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
    iterations : int
        Steps of block inverse iteration.
    shifts : tuple of float
        The shifts of the factorizations used (origin, low shift, row shifts: as they
        apply).
    tau, tau_count, tau_growth : float, int, float
        τ, the number of eigenvalues of K below it (−1 if not counted) and the element
        growth of that count (see :func:`shifted_ldlt`).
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


def warm_eigenpairs(ab, k, guess, origin, norm, tol, max_iter=MAX_ITERATIONS):
    """The k lowest Ritz pairs of K refined from ``guess``; None if they do not converge.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage (float64, C-contiguous).
    k : int
        Number of wanted pairs, 1 ≤ k, k + GUARD_VECTORS ≤ n.
    guess : (m, n) ndarray
        Approximate eigenvectors as rows, m ≥ 1 (typically the previous point's). The
        block is its first ``k + GUARD_VECTORS`` rows, completed by
        :func:`fixed_vectors`.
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
    kd1 = ab.shape[0]
    if origin is None:
        lt, sigma, negative = np.zeros((0, kd1)), 0.0, -1
    else:
        lt, sigma, negative = origin
    (status, theta, V, residual, iterations, tau, tau_count, tau_growth, sigmas,
     count) = block_inverse_iteration(ab, float(norm), lt, float(sigma), int(negative),
                                      guess, int(k), float(tol),
                                      RESIDUAL_FLOOR * float(norm), int(max_iter),
                                      ROW_SHIFT_FRACTION)
    if status != 0:
        return None
    order = np.argsort(theta[:k], kind="stable")
    return SubspaceResult(values=theta[:k][order], vectors=V[:k][order],
                          residuals=residual[:k][order], next_value=float(theta[k]),
                          iterations=int(iterations),
                          shifts=tuple(float(s) for s in sigmas[:count]),
                          tau=float(tau), tau_count=int(tau_count),
                          tau_growth=float(tau_growth))
