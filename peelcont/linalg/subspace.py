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

A factorization costs about half the solves of a five-row block (the fast kernel of
:func:`shifted_ldlt`). On the gecko branch a warm start then takes 3 steps, sometimes 4
or 5, and one or two factorizations: about 0.12 ms per call at n = 901, 0.7 ms at
n = 9001. Pairs that have converged are *locked*: no longer inverted, they stay in the
Rayleigh–Ritz basis.

Rayleigh–Ritz. For a row x = (K − σI)⁻¹ v, K x = v + σ x holds to the solve's
backward error, O(ε ‖K‖ ‖x‖) times the element growth of the
factorization, and replaces the product with K; rows inverted with a factorization of
large growth (``EXACT_GROWTH``) get an explicit banded product. The p × p problem
H c = θ M c, M = X Xᵀ, H = X Wᵀ with W = K X, is reduced as LAPACK's ``dsygv`` reduces
it, after scaling the rows of X to unit norm (:func:`_reduce`).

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

Kernels and compile cost. The warm path runs on half-bandwidth 5, the strip's (a
narrower band is padded with zero diagonals, a wider one left to the other methods):
per step, one numba call for the solves, the products and the Gram matrices
(:func:`_products`, with the two-row sweeps of :func:`_sweeps`), one for the p × p
problem (:func:`_reduce`, Jacobi rotations) and one for the Ritz vectors, their
residuals and the test, repeated on explicit products when it passes (:func:`_update`);
the control (locking, row shifts, repairs) is Python on a few scalars. Numba's compile time grows faster than a function's size and a
jitted function recompiles every jitted function it calls, inlined, so the kernels are
of moderate size, each called from one place; the sweeps and the product also serve the
Lanczos path, and no kernel is compiled for other half-bandwidths unless one is met.

Everything is deterministic (fixed vectors, a fixed order of operations — the
reductions are reassociated to vectorize, in an order fixed by the length —, BLAS and
LAPACK calls whose shapes depend on the inputs only), so the same inputs give
bit-identical outputs on a machine.
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np
from numba import njit
from scipy.linalg.lapack import dpotrf, dtrtri

#: The half-bandwidth of the iteration's kernels (that of the strip's tangent); a
#: narrower band is padded with zero diagonals, a wider one is left to the caller's
#: other methods (:func:`warm_eigenpairs` returns None).
BAND = 5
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
#: a shift of its own, θ_i + ROW_SHIFT_FRACTION (θ_{i+1} − θ_i): one factorization, about
#: half a step's solves. Along the gecko branch 0.03 needs a quarter fewer of
#: these factorizations than 0.01 for a few more steps (at 0.05 the extra steps eat the
#: savings).
ROW_SHIFT_RATE = 0.03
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
#: Sweeps of Jacobi rotations at most for the p × p Rayleigh–Ritz problem (a handful
#: diagonalize it to rounding).
JACOBI_SWEEPS = 60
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


# --- the iteration's kernels (half-bandwidth 5) -------------------------------------------
#
# Numba's compile time grows faster than the size of a function, and a jitted function
# that calls another compiles it again, inlined: the iteration is a few functions of
# moderate size, each called from one place. Indices are written so that the compiler
# sees them non-negative (``a[j - 1]`` with j of unknown sign keeps a loop from
# vectorizing).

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


@njit(cache=True, error_model="numpy")
def _matvec5(ab, x, out):
    """out ← K x for K of half-bandwidth 5 (n > 10) in lower banded storage: one pass
    over the interior rows, each the sum of its eleven terms (vectorized along x)."""
    n = x.size
    d, c1, c2, c3, c4, c5 = ab[0], ab[1], ab[2], ab[3], ab[4], ab[5]
    for i in range(n - 10):  # row j = i + 5
        j = i + 5
        out[j] = (d[j] * x[j] + (c1[i + 4] * x[i + 4] + c1[j] * x[j + 1])
                  + (c2[i + 3] * x[i + 3] + c2[j] * x[j + 2])
                  + (c3[i + 2] * x[i + 2] + c3[j] * x[j + 3])
                  + (c4[i + 1] * x[i + 1] + c4[j] * x[j + 4])
                  + (c5[i] * x[i] + c5[j] * x[j + 5]))
    for e in range(10):  # the first and last five rows
        j = e if e < 5 else n - 10 + e
        s = ab[0, j] * x[j]
        for i in range(1, 6):
            if j >= i:
                s += ab[i, j - i] * x[j - i]
            if j + i < n:
                s += ab[i, j] * x[j + i]
        out[j] = s


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _dot(a, b):
    """a · b (reassociated: vectorized, in an order fixed by the length)."""
    s = 0.0
    for t in range(a.size):
        s += a[t] * b[t]
    return s


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _dots(a, b, c, d):
    """(a · c, a · d, b · c, b · d) in one pass (reassociated, as :func:`_dot`)."""
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    for t in range(a.size):
        at = a[t]
        bt = b[t]
        ct = c[t]
        dt = d[t]
        s1 += at * ct
        s2 += at * dt
        s3 += bt * ct
        s4 += bt * dt
    return s1, s2, s3, s4


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _residual_sq(y, ky, theta):
    """‖ky − θ y‖₂² (reassociated, as :func:`_dot`)."""
    s = 0.0
    for t in range(y.size):
        r = ky[t] - theta * y[t]
        s += r * r
    return s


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


@njit(cache=True, error_model="numpy")
def _products(ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, op, locked,
              step0, scratch):
    """One step's X and W = K X, the rows of XW = [X; W], and the upper triangles of
    M = X Xᵀ and H = X Wᵀ.

    X ← (K − σ_o I)⁻¹ V row by row, o = ``op[r]`` the slot whose shift is nearest θ_r
    (:func:`_sweeps`), except for the first ``locked`` rows, kept with W = K X from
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
    C from :func:`_reduce`, p × (p + 1) with a zero last column), the residual norms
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


# --- the iteration ------------------------------------------------------------------------

def _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, nshift, shift_fraction,
                    shift_rate, tau_out):
    """Factor K − σ_i I just above the wanted Ritz values θ_i that the existing shifts
    serve slowly (always for i = k − 1: that σ is τ), unless θ_{i+1} − θ_i is at the
    rounding level, into the slots from ``nshift`` on. τ, its negative count (−1 if not factored or broken down)
    and its growth go into ``tau_out``; returns the new number of shifts."""
    theta = theta.tolist()
    tiny = 1e3 * _EPS * norm
    for i in range(k):
        gap = theta[i + 1] - theta[i]
        if not gap > tiny:
            continue
        t = theta[i]
        near = float(sigmas[0])
        for s in sigmas[1:nshift].tolist():
            if abs(t - s) < abs(t - near):
                near = s
        rate = abs(t - near) / max(abs(theta[-1] - near), tiny)
        if i < k - 1 and rate <= shift_rate:
            continue
        s = t + shift_fraction * gap
        scale = norm + abs(s)
        neg, growth = _eliminate5(ab, s, _GROWTH * scale, lts[nshift])
        growth = max(growth / scale, 1.0)
        if i == k - 1:
            tau_out[:] = s, neg, growth
        if neg >= 0:
            sigmas[nshift], exact[nshift] = s, growth <= EXACT_GROWTH
            nshift += 1
    return nshift


def block_inverse_iteration(ab, norm, origin, guess, k, tol, floor, max_iter,
                            shift_fraction):
    """The k lowest Ritz pairs of K refined from ``guess``; see :func:`warm_eigenpairs`
    (K of half-bandwidth 5, n > 10).

    ``origin`` is (lt, σ, negative) or None. Returns (status, theta (p,), V (p, n),
    residual (p,), iterations, tau, tau_count, tau_growth, shifts): status 0 converged,
    1 not converged, 2 no low shift found, 3 unusable block; ``tau_count`` is the number
    of eigenvalues below τ (−1 if K − τI was not factored or broke down); ``shifts`` are
    the shifts used.
    """
    n = ab.shape[1]
    p = k + GUARD_VECTORS
    m = min(guess.shape[0], p)
    V = np.empty((p, n))
    V[:m] = guess[:m]
    if m < p:
        V[m:] = _fixed_vectors(n, 0, p - m)
    theta = np.zeros(p)
    residual = np.empty(p)  # (the k first set by each step)
    KV = np.empty((k, n))
    XW = np.empty((2 * p, n))
    M, H = np.empty((p, p)), np.empty((p, p))
    C = np.zeros((p, p + 1))
    scratch = np.zeros(n)
    op = np.zeros(p, dtype=np.int64)
    KY = np.empty((k, n))
    # the factorizations of K − σI in use: slot o has the shift sigmas[o], the factor
    # ``first`` (o = 0: the origin's, or the low shift's without one) or lts[o] and
    # exact[o]: whether K x = v + σ x may stand in for K x (growth at most EXACT_GROWTH)
    lts = np.empty((k + 2, n, BAND + 1))
    first = lts[0]
    sigmas = np.zeros(k + 2)
    exact = np.zeros(k + 2, dtype=np.bool_)
    tau_out = [math.nan, -1, math.inf]  # τ, its count and growth (_add_row_shifts)
    nshift = 0

    def result(status, it):
        return (status, theta, V, residual, it, float(tau_out[0]), int(tau_out[1]),
                float(tau_out[2]), tuple(sigmas[:nshift].tolist()))

    def rayleigh_ritz(locked, step0):  # V, θ, KV ← a step's Ritz pairs and their tests
        # (m, all, confirmed) of _update; None if X is numerically rank deficient (then X
        # is in XW, V and θ are unchanged); step 0 tests nothing (tol < 0)
        _products(ab, first, lts, sigmas, nshift, exact, V, theta, KV, XW, M, H, op, locked,
                  step0, scratch)
        if not _reduce(M, H, theta, C):
            return None
        return _update(XW, C, k, V, KV, theta, residual, scratch, sigmas, low_slot,
                       -1.0 if step0 else tol, floor, ab, KY)

    # slot 0: the origin (or the low shift without one), the scale of the test; then the
    # low shift next to the origin; then the shifts of single rows, τ among them
    low_slot = -1
    negative = -1 if origin is None else int(origin[2])
    if negative == 0:
        # inverse iteration needs only a basis: a rank-deficient V gives a rank-deficient
        # X = (K − σI)⁻¹ V, which the Rayleigh–Ritz step detects and repairs
        first = origin[0]
        sigmas[0], exact[0], nshift = origin[1], True, 1
    else:
        if (not _cholesky_qr(V, CHOLESKY_QR_LIMIT) > 0.0
                and orthonormalize_rows(V, p - m) < 0):
            return result(3, 0)
        if rayleigh_ritz(0, True) is None:  # the Rayleigh–Ritz of the guess
            return result(3, 0)
        need_low = negative < 0 or (
            theta[0] < 0.0 and abs(theta[0]) > LOW_SHIFT_RATIO * abs(theta[k - 1]))
        if negative > 0:
            first = origin[0]
            sigma = float(origin[1])
            sigmas[0] = sigma
            exact[0] = factor_growth(first, norm + abs(sigma)) <= EXACT_GROWTH
            nshift = 1
        if need_low:
            s = _low_shift(ab, norm, theta[0], max(theta[1] - theta[0], floor),
                           lts[nshift])
            if not math.isfinite(s):
                return result(2, 0)
            if nshift:
                low_slot = 1
            sigmas[nshift], exact[nshift] = s, True
            nshift += 1
    locked = 0
    for it in range(1, max_iter + 1):
        test = rayleigh_ritz(locked, False)
        if test is None:  # X numerically rank deficient: re-orthonormalize and go on
            V[:] = XW[:p]
            locked = 0
            if orthonormalize_rows(V, p) < 0:
                return result(3, it)
            continue
        lead, passed, confirmed = test
        locked = min(lead, k - 1)  # the k-th pair iterates on, with the guards
        if passed:  # and the test again, on explicit products with K
            if confirmed:
                return result(0, it)
            locked = 0
        if it == 1:
            nshift = _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, nshift,
                                     shift_fraction, ROW_SHIFT_RATE, tau_out)
    return result(1, max_iter)


# --- the driver -------------------------------------------------------------------------

class SubspaceResult(NamedTuple):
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
    kd1, n = ab.shape
    if kd1 > BAND + 1 or n <= 2 * BAND:
        return None
    if origin is not None:
        origin = (np.ascontiguousarray(origin[0], dtype=float), float(origin[1]),
                  int(origin[2]))
    if kd1 < BAND + 1:  # zero diagonals: the same factors, solves and counts
        ab = np.concatenate([ab, np.zeros((BAND + 1 - kd1, n))])
        if origin is not None:
            lt = np.zeros((n, BAND + 1))
            lt[:, :kd1] = origin[0]
            origin = (lt,) + origin[1:]
    (status, theta, V, residual, iterations, tau, tau_count, tau_growth,
     shifts) = block_inverse_iteration(ab, float(norm), origin, guess, int(k), float(tol),
                                       RESIDUAL_FLOOR * float(norm), int(max_iter),
                                       ROW_SHIFT_FRACTION)
    if status != 0:
        return None
    values, vectors, residuals = theta[:k], V[:k], residual[:k]
    th = values.tolist()
    if th != sorted(th):  # the Rayleigh quotients of the Ritz vectors, out of order
        order = np.argsort(values, kind="stable")
        values, vectors, residuals = values[order], vectors[order], residuals[order]
    return SubspaceResult(values, vectors, residuals, float(theta[k]), int(iterations),
                          shifts, tau, tau_count, tau_growth)
