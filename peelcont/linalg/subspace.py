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

Compile cost. Numba compiles on first use, and a jitted function that calls others
compiles them all again, inlined: the iteration itself is therefore plain numpy and
LAPACK on the p × n block (a few µs per call, BLAS on the block and ``dsygv`` for the
p × p Rayleigh–Ritz problem), and numba is kept for a few leaf kernels that loop along the
band or the vectors: the solves of a run of block rows (:func:`solve_rows`), the banded
product (:func:`matvec_rows`), the shifted factorization with its count
(:func:`shifted_ldlt`), the products K X = V + σ X and the residual norms; each is
compiled only for the half-bandwidth it meets.

Everything is deterministic (fixed vectors, a fixed order of operations, BLAS and
LAPACK calls whose shapes depend on the inputs only), so the same inputs give
bit-identical outputs on a machine.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.linalg.lapack import dpotrf, dsygv, dtrtri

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
#: Below this smallest relative orthogonal part of a row, the orthonormalization of a
#: block goes row by row (Gram–Schmidt) instead of by two Cholesky QR passes, which
#: lose orthogonality as ε κ² for a block of condition κ.
CHOLESKY_QR_LIMIT = 1e-4
#: A Rayleigh–Ritz basis of unit rows whose Gram matrix has a squared Cholesky pivot
#: below this is numerically rank deficient.
RANK_TOLERANCE = 1e-12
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
#: Knuth's MMIX linear congruential generator (:func:`fixed_vectors`).
_LCG_A = np.uint64(6364136223846793005)
_LCG_C = np.uint64(1442695040888963407)
_SEED = np.uint64(0x9E3779B97F4A7C15)


# --- fixed vectors and orthonormalization ---------------------------------------------------

@functools.lru_cache(maxsize=8)
def _lcg_powers(n):
    """(a^i, c (1 + a + … + a^{i−1})) mod 2⁶⁴ for i = 1..n: x_i = a^i x_0 + that."""
    a = np.full(n, _LCG_A, dtype=np.uint64)
    powers = np.cumprod(a, dtype=np.uint64)
    sums = np.empty(n, dtype=np.uint64)
    sums[0] = 1
    sums[1:] = powers[:-1]
    sums = np.cumsum(sums, dtype=np.uint64) * _LCG_C
    powers.flags.writeable = False
    sums.flags.writeable = False
    return powers, sums


def fixed_vectors(n, first, count):
    """Rows ``first .. first + count − 1`` of a fixed family of unit vectors.

    Deterministic and without special structure (never orthogonal to a smooth mode):
    entries uniform in [−½, ½) from a 64-bit linear congruential generator (Knuth's
    MMIX constants) seeded by the row number, x_i = a x_{i−1} + c mod 2⁶⁴, evaluated for
    all i at once from the powers of a (the same integers as the sequential recurrence).
    The warm path asks for the same few at every point: they are cached.
    """
    return _fixed_vectors(int(n), int(first), int(count)).copy()


@functools.lru_cache(maxsize=32)
def _fixed_vectors(n, first, count):
    powers, sums = _lcg_powers(n)
    out = np.empty((count, n))
    with np.errstate(over="ignore"):
        for r in range(count):
            seed = _SEED * np.uint64(first + r + 1)
            x = powers * seed + sums
            out[r] = (x >> np.uint64(11)).astype(float) * 2.0 ** -53 - 0.5
    out /= np.sqrt(np.einsum("ij,ij->i", out, out))[:, None]
    out.flags.writeable = False
    return out


def orthonormalize_rows(V, first_fixed):
    """Orthonormalize the rows of V in place.

    A row whose part orthogonal to the previous ones is below ``DEFLATION`` of its norm
    (a rank-deficient or non-finite block) is replaced by the next of
    :func:`fixed_vectors`, numbered from ``first_fixed``. A well-conditioned block (every
    relative orthogonal part above ``CHOLESKY_QR_LIMIT``, the usual warm start) takes
    Cholesky QR — a second pass unless every relative orthogonal part was above ½ —,
    others modified Gram–Schmidt twice, row by row. Returns the number of rows replaced,
    or −1 if that did not give an orthonormal block.
    """
    worst = _cholesky_qr(V, CHOLESKY_QR_LIMIT)
    if worst > 0.5 or (worst > 0.0 and _cholesky_qr(V, 0.5) > 0.0):
        return 0
    return _gram_schmidt(V, first_fixed)


def _cholesky_qr(V, limit):
    """V ← L⁻¹ V with L Lᵀ = V Vᵀ if every pivot L_jj exceeds ``limit`` times the norm
    of row j: returns the smallest such ratio, or 0 (V unchanged). One pass loses
    orthogonality as ε κ(V)², hence the limit."""
    G = V @ V.copy().T  # a general product: BLAS's syrk is slower at this shape
    if not math.isfinite(float(G.sum())):
        return 0.0
    L, info = dpotrf(G, lower=1)
    if info != 0:
        return 0.0
    worst = min(l / math.sqrt(g) for l, g in zip(L.diagonal().tolist(),
                                                 G.diagonal().tolist()))
    if not worst > limit:
        return 0.0
    Linv, info = dtrtri(L, lower=1)
    if info != 0:
        return 0.0
    V[:] = Linv @ V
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


# --- banded kernels -----------------------------------------------------------------------

def invert_rows(first, lts, sigmas, theta, V, XW, lo):
    """XW = [X; W] with X[r] = (K − σ_o I)⁻¹ V[r] and W[r] = K X[r] = V[r] + σ_o X[r] for
    the rows r ≥ ``lo`` (X[r] = V[r] for the others, W[r] left alone).

    Row r uses the factorization whose shift σ_o (``sigmas[o]``) is nearest its Ritz value
    θ_r (the first of equals): ``first`` for o = 0, else ``lts[o]``, factors in the
    layout of :mod:`peelcont.linalg.ldlt`. Consecutive rows with the same factor share a
    sweep; each row gets the same arithmetic whatever the others are (bit-identical to
    solving it alone). Returns the factor index of each row.
    """
    n, kd1 = first.shape
    if kd1 == 6 and n > 5:
        return _invert_rows5(first, lts, sigmas, theta, V, XW, lo)
    return _invert_rows_generic(first, lts, sigmas, theta, V, XW, lo)


def solve_rows(lt, X):
    """X ← K⁻¹ X row by row, in place, with K = L D Lᵀ (``lt``)."""
    p = X.shape[0]
    XW = np.empty((2 * p, X.shape[1]))
    invert_rows(lt, lt[None], np.zeros(1), np.zeros(p), X, XW, 0)
    X[:] = XW[:p]


@njit(cache=True, error_model="numpy")
def _invert_rows5(first, lts, sigmas, theta, V, XW, lo):
    """:func:`invert_rows` for half-bandwidth 5, two rows at a time.

    The rows of the triangular sweeps are written as dot products with the five previous
    unknowns held in registers, the one just computed entering last: the chain from one
    row to the next is a single multiply-add, about 5× faster than the generic sweep,
    and two independent chains share the loads of the factor (a row without a partner is
    paired with a scratch row).
    """
    p, n = V.shape
    op = np.zeros(p, dtype=np.int64)
    for r in range(p):  # (explicit loops: array assignments compile slowly)
        o = 0
        for j in range(1, sigmas.size):
            if abs(theta[r] - sigmas[j]) < abs(theta[r] - sigmas[o]):
                o = j
        op[r] = o
        x = XW[r]
        v = V[r]
        for q in range(n):
            x[q] = v[q]
    scratch = np.zeros(n)
    r = lo
    while r < p:
        o = op[r]
        lt = first if o == 0 else lts[o]
        u = XW[r]
        pair = r + 1 < p and op[r + 1] == o
        v = XW[r + 1] if pair else scratch
        r += 2 if pair else 1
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
    for r in range(lo, p):
        x = XW[r]
        w = XW[p + r]
        v = V[r]
        sr = sigmas[op[r]]
        for q in range(n):
            w[q] = v[q] + sr * x[q]
    return op


@njit(cache=True, error_model="numpy")
def _invert_rows_generic(first, lts, sigmas, theta, V, XW, lo):
    """:func:`invert_rows` for any half-bandwidth, one row at a time."""
    p, n = V.shape
    op = np.zeros(p, dtype=np.int64)
    for r in range(p):  # (explicit loops: array assignments compile slowly)
        o = 0
        for j in range(1, sigmas.size):
            if abs(theta[r] - sigmas[j]) < abs(theta[r] - sigmas[o]):
                o = j
        op[r] = o
        x = XW[r]
        v = V[r]
        for q in range(n):
            x[q] = v[q]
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


@njit(cache=True, error_model="numpy")
def matvec_rows(ab, X, out):
    """out[i] ← K X[i] for the rows of X, K in lower banded storage (kd + 1, n); one pass
    per diagonal and direction, so that each loop vectorizes."""
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    d = ab[0]
    for r in range(X.shape[0]):
        x = X[r]
        o = out[r]
        for j in range(n):
            o[j] = d[j] * x[j]
        for i in range(1, min(kd, n - 1) + 1):
            a = ab[i]
            for j in range(n - i):
                o[j + i] += a[j] * x[j]
            for j in range(n - i):
                o[j] += a[j] * x[j + i]


# --- factorizations of K − σI --------------------------------------------------------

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


def factor_growth(lt, scale):
    """The element growth max w² / |d| = l² |d| of the LDLᵀ factor ``lt``, relative to
    ``scale`` (at least 1), as :func:`shifted_ldlt` measures it."""
    if not scale > 0.0:
        return np.inf
    g = float(np.max(lt[:, 1:] * lt[:, 1:] * np.abs(lt[:, :1]), initial=0.0))
    return max(g / scale, 1.0)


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
    return math.nan


# --- Rayleigh–Ritz ------------------------------------------------------------------------

def ritz(XW, k):
    """Rayleigh–Ritz of K on span X given W = K X, the rows of XW = [X; W] (2p × n).

    Returns (θ ascending (p,), Y (p, n) the Ritz vectors, K Y[:k]), or None if X is
    numerically rank deficient (a squared Cholesky pivot of the Gram matrix of the unit
    rows below ``RANK_TOLERANCE``) or not finite. The p × p problem H c = θ M c is
    solved by LAPACK's ``dsygv`` (by the Cholesky factor of M, equivariant under the
    scaling of the rows); [M H] = X [X; W]ᵀ is one product.
    """
    p = XW.shape[0] // 2
    X, W = XW[:p], XW[p:]
    G = X @ XW.T
    M = np.asfortranarray(G[:, :p])  # dsygv leaves M = UᵀU's U in it
    theta, C, info = dsygv(G[:, p:], M, uplo="U", overwrite_b=1)  # H_ij = x_i · K x_j
    if info != 0:                                                  # for i ≤ j
        return None
    # the pivots scale with the rows: U_jj / ‖x_j‖ are those of the unit rows
    pivot = min(u * u / g for u, g in zip(M.diagonal().tolist(), G.diagonal().tolist()))
    if not pivot > RANK_TOLERANCE:
        return None
    return theta, C.T @ X, C[:, :k].T @ W


def rayleigh_ritz(ab, V, theta):
    """Rayleigh–Ritz of K on the rows of V, in place: V ← Ritz vectors, theta ← Ritz
    values (ascending). Returns the residual norms (all rows), or None if the block is
    numerically rank deficient."""
    p = V.shape[0]
    XW = np.empty((2 * p, V.shape[1]))
    XW[:p] = V
    matvec_rows(ab, V, XW[p:])
    out = ritz(XW, p)
    if out is None:
        return None
    theta[:], V[:], KY = out
    return residual_rows(V, KY, theta, False)


@njit(cache=True, error_model="numpy")
def residual_rows(Y, KY, theta, rayleigh):
    """‖K y_i − θ_i y_i‖₂ for the rows i < len(θ) of Y, given KY = K Y.

    With ``rayleigh``, θ_i is first replaced (in place) by the Rayleigh quotient
    y_i · K y_i / y_i · y_i and the residual is divided by ‖y_i‖₂."""
    k = theta.size
    n = Y.shape[1]
    out = np.empty(k)
    for i in range(k):
        y = Y[i]
        ky = KY[i]
        yy = 1.0
        if rayleigh:
            yy = 0.0
            yky = 0.0
            for t in range(n):
                yy += y[t] * y[t]
                yky += y[t] * ky[t]
            theta[i] = yky / yy
        th = theta[i]
        s = 0.0
        for t in range(n):
            r = ky[t] - th * y[t]
            s += r * r
        out[i] = np.sqrt(s / yy)
    return out


# --- the iteration ------------------------------------------------------------------------

def _scale_shift(theta, sigmas, low):
    """The shift that measures θ in the convergence test: the origin's (slot 0), or the
    low shift's (slot ``low``, −1 for none) if that is nearer; τ only accelerates."""
    if low > 0 and abs(theta - sigmas[low]) < abs(theta - sigmas[0]):
        return sigmas[low]
    return sigmas[0]


def _converged(theta, residual, k, sigmas, low, tol, floor):
    """Whether each of the k first pairs passes the test of the module docstring."""
    return [r <= tol * max(abs(t - _scale_shift(t, sigmas, low)), floor)
            for t, r in zip(theta[:k].tolist(), residual[:k].tolist())]


class _Shifts:
    """The factorizations of K − σI in use, at most ``slots``: their σ, whether
    K x = v + σ x may stand in for the product with K (growth at most
    ``EXACT_GROWTH``), and the factors — ``first`` for slot 0 (the caller's, or
    ``lts[0]``), ``lts[i]`` for the others."""

    def __init__(self, n, kd1, slots):
        self.lts = np.empty((slots, n, kd1))
        self.first = self.lts[0]
        self.sigmas, self.exact = [], []
        self.array = np.zeros(0)

    def next_factor(self):
        """Where the factor of the next shift goes."""
        return self.lts[len(self.sigmas)]

    def add(self, sigma, exact, lt=None):
        """Add a shift whose factor is in :meth:`next_factor` (or is ``lt``, slot 0)."""
        if lt is not None:
            self.first = lt
        self.sigmas.append(float(sigma))
        self.exact.append(bool(exact))
        self.array = np.array(self.sigmas)


def _closest(theta, sigmas):
    best = 0
    for j in range(1, len(sigmas)):
        if abs(theta - sigmas[j]) < abs(theta - sigmas[best]):
            best = j
    return best


def _add_row_shifts(ab, norm, theta, k, shifts, shift_fraction):
    """Factor K − σ_i I just above the wanted Ritz values θ_i that the existing shifts
    serve slowly (always for i = k − 1: that σ is τ), unless θ_{i+1} − θ_i is at the
    rounding level. Returns (τ, its negative count or −1, its growth)."""
    theta = theta.tolist()
    tau, tau_count, tau_growth = math.nan, -1, math.inf
    tiny = 1e3 * _EPS * norm
    for i in range(k):
        gap = theta[i + 1] - theta[i]
        if not gap > tiny:
            continue
        near = shifts.sigmas[_closest(theta[i], shifts.sigmas)]
        rate = abs(theta[i] - near) / max(abs(theta[-1] - near), tiny)
        if i < k - 1 and rate <= ROW_SHIFT_RATE:
            continue
        s = theta[i] + shift_fraction * gap
        neg, growth = shifted_ldlt(ab, s, norm, shifts.next_factor())
        if i == k - 1:
            tau, tau_count, tau_growth = s, neg, growth
        if neg >= 0:
            shifts.add(s, growth <= EXACT_GROWTH)
    return tau, tau_count, tau_growth


def _apply_inverse(ab, shifts, V, theta, KV, locked):
    """X ← (K − σ_o I)⁻¹ V row by row (row i with the factorization whose shift is
    nearest its Ritz value θ_i) and W ← K X, as XW = [X; W]; locked rows are copied
    (X = V, W = K V from the previous step)."""
    p, n = V.shape
    XW = np.empty((2 * p, n))
    op = invert_rows(shifts.first, shifts.lts, shifts.array, theta, V, XW, locked)
    if locked:
        XW[p:p + locked] = KV[:locked]
    if not all(shifts.exact):
        for r in range(locked, p):
            if not shifts.exact[op[r]]:
                matvec_rows(ab, XW[r:r + 1], XW[p + r:p + r + 1])
    return XW


def block_inverse_iteration(ab, norm, origin, guess, k, tol, floor, max_iter,
                            shift_fraction):
    """The k lowest Ritz pairs of K refined from ``guess``; see :func:`warm_eigenpairs`.

    ``origin`` is (lt, σ, negative) or None. Returns (status, theta (p,), V (p, n),
    residual (p,), iterations, tau, tau_count, tau_growth, shifts): status 0 converged,
    1 not converged, 2 no low shift found, 3 unusable block; ``tau_count`` is the number
    of eigenvalues below τ (−1 if K − τI was not factored or broke down); ``shifts`` are
    the shifts used.
    """
    kd1, n = ab.shape
    p = k + GUARD_VECTORS
    m = min(guess.shape[0], p)
    V = np.empty((p, n))
    V[:m] = guess[:m]
    if m < p:
        V[m:] = _fixed_vectors(n, 0, p - m)
    theta = np.zeros(p)
    residual = np.full(p, np.inf)
    shifts = _Shifts(n, kd1, k + 2)
    tau, tau_count, tau_growth = math.nan, -1, math.inf

    def result(status, it):
        return (status, theta, V, residual, it, tau, tau_count, tau_growth,
                tuple(shifts.sigmas))

    # slot 0: the origin (or the low shift without one), the scale of the test; then the
    # low shift next to the origin; then the shifts of single rows, τ among them
    low_slot = -1
    negative = -1 if origin is None else int(origin[2])
    if negative == 0:
        # inverse iteration needs only a basis: a rank-deficient V gives a rank-deficient
        # X = (K − σI)⁻¹ V, which the Rayleigh–Ritz step detects and repairs
        shifts.add(origin[1], True, origin[0])
    else:
        if (not _cholesky_qr(V, CHOLESKY_QR_LIMIT) > 0.0
                and orthonormalize_rows(V, p - m) < 0):
            return result(3, 0)
        if rayleigh_ritz(ab, V, theta) is None:
            return result(3, 0)
        need_low = negative < 0 or (
            theta[0] < 0.0 and abs(theta[0]) > LOW_SHIFT_RATIO * abs(theta[k - 1]))
        if negative > 0:
            lt, sigma = origin[0], float(origin[1])
            shifts.add(sigma, factor_growth(lt, norm + abs(sigma)) <= EXACT_GROWTH, lt)
        if need_low:
            s = _low_shift(ab, norm, theta[0], max(theta[1] - theta[0], floor),
                           shifts.next_factor())
            if not math.isfinite(s):
                return result(2, 0)
            if shifts.sigmas:
                low_slot = 1
            shifts.add(s, True)
    KV = np.zeros((k, n))
    locked = 0
    for it in range(1, max_iter + 1):
        XW = _apply_inverse(ab, shifts, V, theta, KV, locked)
        out = ritz(XW, k)
        if out is None:  # X numerically rank deficient: re-orthonormalize and go on
            V = XW[:p].copy()
            locked = 0
            if orthonormalize_rows(V, p) < 0:
                return result(3, it)
            continue
        theta, V, KV = out
        residual[:k] = residual_rows(V, KV, theta[:k], False)
        passed = _converged(theta, residual, k, shifts.sigmas, low_slot, tol, floor)
        locked = 0
        while locked < k - 1 and passed[locked]:  # the k-th pair iterates on, with the
            locked += 1                            # guards
        if all(passed):
            # the test again, on explicit products with K and the Rayleigh quotients
            KY = np.empty((k, n))
            matvec_rows(ab, V[:k], KY)
            th = theta[:k].copy()
            residual[:k] = residual_rows(V, KY, th, True)
            theta[:k] = th
            if all(_converged(theta, residual, k, shifts.sigmas, low_slot, tol, floor)):
                return result(0, it)
            locked = 0
        if it == 1:
            tau, tau_count, tau_growth = _add_row_shifts(ab, norm, theta, k, shifts,
                                                         shift_fraction)
    return result(1, max_iter)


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
    ab = np.ascontiguousarray(ab, dtype=float)
    guess = np.ascontiguousarray(guess, dtype=float)
    (status, theta, V, residual, iterations, tau, tau_count, tau_growth,
     shifts) = block_inverse_iteration(ab, float(norm), origin, guess, int(k), float(tol),
                                       RESIDUAL_FLOOR * float(norm), int(max_iter),
                                       ROW_SHIFT_FRACTION)
    if status != 0:
        return None
    order = np.argsort(theta[:k], kind="stable")
    return SubspaceResult(values=theta[:k][order], vectors=V[:k][order],
                          residuals=residual[:k][order], next_value=float(theta[k]),
                          iterations=int(iterations), shifts=shifts, tau=float(tau),
                          tau_count=int(tau_count), tau_growth=float(tau_growth))
