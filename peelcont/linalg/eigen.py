"""Lowest eigenpairs of a symmetric banded matrix (stability diagnostics, theory §8).

The inertia decides stability and comes free with the LDLᵀ; the eigenvalues tell *how*
stable a state is (how close the path comes to a fold: the near-singular points of
docs/theory.md §8). LAPACK's banded path (``dsbevx`` behind :func:`scipy.linalg.eig_banded`
with ``select='i'``) first reduces the band to tridiagonal form, which costs O(n² kd) —
more than everything else a continuation point costs — so the few lowest eigenpairs come
from

1. block inverse iteration from a warm start, the previous point's eigenvectors
   (:mod:`peelcont.linalg.subspace`), on the factorization of K the engine already has;
2. else shift-invert Lanczos from a fixed start vector (:mod:`peelcont.linalg.lanczos`),
   and where that alone is not certified (a penalty-stiff K, whose stiff eigenvalues
   enter the residuals of its Ritz vectors; a cluster seen once), block inverse
   iteration started from its Ritz vectors; and where a cluster straddles the k-th
   eigenvalue, the same for a few more pairs (``WIDEN``), of which the first k are kept;
3. else, and for small matrices, LAPACK.

Which of them gave each result is counted in an
:class:`~peelcont.linalg.eigensolver.EigenCounts` (``counts``), which the
:class:`~peelcont.linalg.eigensolver.EigenSolver` object keeps.

Each iterative result is *certified* before it is returned: Ritz pairs (θ_i, y_i) with
orthonormal y_i and residuals r_i = ‖K y_i − θ_i y_i‖₂ lie within ρ = (Σ r_i²)^½ of k
eigenvalues of K (Kahan's theorem for Rayleigh–Ritz: sorted θ_i and sorted eigenvalues
pair up within ρ), and one more LDLᵀ, of K − τI with τ above θ_{k−1} + ρ, counts the
eigenvalues below τ (Sylvester). If that count is k, those k eigenvalues are the lowest
ones and |θ_i − λ_i| ≤ ρ; anything else (a guess without any component along the
lowest eigenvector, a multiple eigenvalue that Lanczos saw once) moves on to the next
method. The count is made in :mod:`peelcont.linalg.certify`.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numba import njit

from peelcont.linalg.block_product import _matvec5, matvec_rows
from peelcont.linalg.certify import certify_lowest
from peelcont.linalg.lanczos import TOLERANCE, certified_shift, lanczos_eigenpairs, ritz_start
from peelcont.linalg.ldlt import ldlt_factor_banded
from peelcont.linalg.subspace import (BAND, GENERAL, GUARD_VECTORS, definite_warm,
                                      warm_eigenpairs, warm_prepared)

#: Below this size LAPACK is as fast and Lanczos has too little room.
LANCZOS_MIN_SIZE = 60
#: Lanczos is used for at most this many lowest eigenvalues.
LANCZOS_MAX_COUNT = 10
#: Where no k lowest pairs are certified, the cold path is tried for up to this many
#: more: an exactly or nearly multiple eigenvalue across λ_{k−1}, λ_k leaves no τ between
#: them for the count, but the k + 1 or k + 2 lowest (the whole cluster) are certified,
#: and their first k are the k lowest.
WIDEN = 2
#: Above this size the LAPACK fallback returns no eigenvectors: ``dsbevx`` forms the
#: n × n orthogonal matrix of its tridiagonal reduction to compute them (650 MB at
#: n = 9000). The engine uses eigenvectors only as the next point's warm start, and
#: starts cold without them.
LAPACK_VECTORS_MAX_SIZE = 2000
#: The factorization of K + 1e-10 ‖K‖∞ I stands for K's own when none is given (the
#: first shift the Lanczos search tries).
_ORIGIN_SHIFT = -1e-10
#: Growth bound of the factorization of K + 1e-10 ‖K‖∞ I (that of the Lanczos search).
_GROWTH = 1e8
_EMPTY_ROWS = np.zeros((0, 1))


def residual_norms(ab, values, vectors):
    """‖K y_i − θ_i y_i‖₂ for the rows y_i of ``vectors`` and θ_i of ``values``."""
    vectors = np.ascontiguousarray(vectors, dtype=float)
    KY = np.empty_like(vectors)
    if ab.shape[0] == 6 and ab.shape[1] > 10:  # the warm path's product
        for y, ky in zip(vectors, KY):
            _matvec5(ab, y, ky)
    else:
        matvec_rows(ab, vectors, KY)
    R = KY - np.asarray(values, dtype=float)[:, None] * vectors
    return np.sqrt(np.einsum("ij,ij->i", R, R))


def _origin(ab, lt, negative, norm):
    """(lt, σ, negative) for K − σI with σ at or just below zero, or None."""
    if lt is not None:
        return lt, 0.0, negative
    sigma = _ORIGIN_SHIFT * (norm if norm > 0 else 1.0)
    shifted = ab.copy()
    shifted[0] -= sigma
    lt0, status, _, neg, zeros, _, _ = ldlt_factor_banded(shifted, _GROWTH)
    if status != -1:
        return None
    return lt0, sigma, int(neg) + int(zeros.size)


def _cold(ab, k, origin, given, norm):
    """Certified (values, vectors, method, block iterations) from a cold start, or None.

    Shift-invert Lanczos from a fixed start vector (``method`` "lanczos"). Where Lanczos
    does not converge (a cluster at the k-th eigenvalue seen once from one start vector)
    or its result is not certified — on a penalty-stiff K the K-residuals of its Ritz
    vectors carry the stiff eigenvalues, ρ is then far above the gaps, or a multiple
    eigenvalue was seen once —, its k largest Ritz vectors start the block inverse
    iteration (``method`` "refined"), completed by fixed vectors (Lanczos's next Ritz
    vectors would keep the block inside the one copy of a cluster it saw): inverse
    iteration damps the stiff components at once, and a block holds a whole cluster.

    ``given``: whether ``origin`` is the caller's factor of K (else it is the one of
    K + 1e-10 ‖K‖∞ I, or None if that broke down: the first shift of the search, which
    is then known to fail unless it is positive definite).
    """
    if origin is not None and origin[2] == 0:
        lt, sigma = origin[0], origin[1]
    else:
        lt, sigma, found = certified_shift(ab, not given)
        if not found:
            return None
    values, vectors, next_value, ok, basis = lanczos_eigenpairs(lt, sigma, k, TOLERANCE,
                                                                basis=True)
    if ok:
        res = residual_norms(ab, values, vectors)
        if certify_lowest(ab, values, res, next_value, norm):
            return values, vectors, "lanczos", 0
    if basis is None:
        return None
    # the iteration's test is relative to the distance from the origin's shift (σ at or
    # just below zero, as on the warm path), not from Lanczos's, which may lie far below
    warm = warm_eigenpairs(ab, k, ritz_start(basis, k),
                           origin if origin is not None else (lt, sigma, 0), norm, TOLERANCE)
    if warm is not None and _certified(ab, warm, norm):
        return warm.values, warm.vectors, "refined", warm.iterations
    return None


def _certified(ab, warm, norm) -> bool:
    """Whether a block iteration's result is certified as the lowest pairs."""
    return certify_lowest(ab, warm.values, warm.residuals, warm.next_value, norm,
                          warm.tau, warm.tau_count, warm.tau_growth)


def _lapack(ab, k, vectors):
    """The k lowest eigenvalues (and eigenvectors as rows) by LAPACK; above
    ``LAPACK_VECTORS_MAX_SIZE`` the vectors are an empty (0, n) array."""
    n = ab.shape[1]
    if ab.shape[0] == 1:  # diagonal matrix
        order = np.argsort(ab[0], kind="stable")[:k]
        vecs = np.zeros((k, n))
        vecs[np.arange(k), order] = 1.0
        return ab[0][order].copy(), vecs
    if not vectors:
        return eigenvalue_range(ab, 0, k - 1), None
    if n > LAPACK_VECTORS_MAX_SIZE:
        return eigenvalue_range(ab, 0, k - 1), np.empty((0, n))
    w, v = scipy.linalg.eig_banded(ab, lower=True, select="i", select_range=(0, k - 1),
                                   check_finite=False)
    return w, np.ascontiguousarray(v.T)


@njit(cache=True, error_model="numpy")
def _inspect(ab, lt, guess):
    """(‖K‖∞, the negative pivots of ``lt``, whether ``guess`` is finite) in one pass
    each; ‖K‖∞ with the additions of :func:`~peelcont.linalg.ldlt.band_norm_inf` in the
    same order (the same bits), one diagonal at a time."""
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    s = np.zeros(n)
    for i in range(min(kd, n - 1), 0, -1):  # row j: the columns j − kd .. j − 1 first
        a = ab[i]
        t = s[i:]  # (an offset view: indices the compiler sees non-negative vectorize)
        for j in range(n - i):
            t[j] += abs(a[j])
    d = ab[0]
    for j in range(n):
        s[j] += abs(d[j])
    for i in range(1, min(kd, n - 1) + 1):  # then its own column
        a = ab[i]
        for j in range(n - i):
            s[j] += abs(a[j])
    norm = 0.0
    for j in range(n):
        if s[j] > norm:
            norm = s[j]
    negative = 0
    for j in range(lt.shape[0]):
        if lt[j, 0] < 0.0:
            negative += 1
    finite = True
    for r in range(guess.shape[0]):
        g = guess[r]
        for j in range(g.size):
            if not abs(g[j]) < np.inf:
                finite = False
    return norm, negative, finite


def _check_inputs(ab, k, lt, negative, guess):
    """The checked inputs and ‖K‖∞: (ab, k, lt, negative, guess, norm)."""
    ab = np.ascontiguousarray(ab, dtype=float)
    if ab.ndim != 2 or ab.shape[0] < 1:
        raise ValueError(f"ab must be lower banded storage of shape (kd + 1, n), got "
                         f"shape {ab.shape}")
    kd1, n = ab.shape
    k = min(int(k), n)
    if lt is not None:
        lt = np.ascontiguousarray(lt, dtype=float)
        if lt.shape != (n, kd1):
            raise ValueError(f"lt must be the (n, kd + 1) = ({n}, {kd1}) LDLᵀ factor of "
                             f"ab, got shape {lt.shape}")
    elif negative is not None:
        raise ValueError("negative is the negative pivot count of lt: give lt as well")
    if guess is not None:
        guess = np.ascontiguousarray(guess, dtype=float)
        if guess.ndim != 2 or guess.shape[1] != n:
            raise ValueError(f"guess must have shape (m, {n}), got shape {guess.shape}")
        if guess.shape[0] == 0:
            guess = None
    norm, count, finite = _inspect(ab, _EMPTY_ROWS if lt is None else lt,
                                   _EMPTY_ROWS if guess is None else guess)
    if lt is not None:
        if negative is None:
            negative = count
        elif int(negative) != count:
            raise ValueError(f"negative = {negative} but lt has {count} negative pivots")
        negative = int(negative)
    if not finite:
        raise ValueError("guess has non-finite entries")
    return ab, k, lt, negative, guess, float(norm)


def _iterative(ab, k) -> bool:
    n = ab.shape[1]
    return n >= LANCZOS_MIN_SIZE and 0 < k <= LANCZOS_MAX_COUNT and ab.shape[0] > 1


def lowest_eigenpairs(ab: np.ndarray, k: int, *, lt=None, negative=None, guess=None,
                      second_guess=None, counts=None, with_guards=False):
    """The ``k`` lowest eigenvalues of K and orthonormal eigenvectors.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage.
    k : int
        Number of eigenpairs; clipped to n. ``k = 0`` returns empty arrays.
    lt : (n, kd + 1) ndarray, optional
        The LDLᵀ factor of K itself, as returned by
        :func:`~peelcont.linalg.ldlt.ldlt_factor_banded` (``LDLTFactorization.lt``).
        If K is positive definite (``negative == 0``) it is the shift-invert operator
        and no factorization of a shifted K is needed, except the one that certifies
        the result.
    negative : int, optional
        Its negative pivot count (counted from ``lt`` if omitted; must agree with it).
    guess : (m, n) ndarray, optional
        Approximate eigenvectors as rows (m ≥ k for a good start), typically the
        ``vectors`` this function returned at the previous point. Its first k rows and the
        guard rows after them (up to ``GUARD_VECTORS``; a guess of k rows or fewer gets
        that many fixed vectors, see :mod:`peelcont.linalg.subspace`) start a block
        inverse iteration (for a half-bandwidth up to 5, the strip's); without a guess
        (or an empty one), or if that fails, shift-invert Lanczos runs from a fixed
        start vector, and LAPACK after it.
    second_guess : (m, n) ndarray, optional
        Another start, tried (warm) if ``guess`` does not give a certified result: e.g.
        the previous point's vectors themselves when ``guess`` extrapolates them — an
        extrapolation converges in a step or two, onto the pairs it continues, and where
        another eigenvalue has come down past them only the count catches it.
    counts : EigenCounts, optional
        Receives which method gave the result (see
        :class:`peelcont.linalg.eigensolver.EigenCounts`).
    with_guards : bool, optional
        Append to ``vectors``, after the k eigenvectors, the guard rows of the block
        inverse iteration when it gave the result (:attr:`SubspaceResult.guards`: Ritz
        vectors above the k-th, not converged). Passed back as the next call's
        ``guess``, they start its guard rows closer than fixed vectors do, which saves
        steps (:mod:`peelcont.linalg.subspace`).

    Returns
    -------
    values : (k,) ndarray
        Ascending eigenvalues.
    vectors : (k, n) ndarray
        Orthonormal eigenvectors as rows (for a multiple eigenvalue, an orthonormal
        basis of its invariant subspace) — or, where the iterative paths fail on a
        matrix larger than ``LAPACK_VECTORS_MAX_SIZE``, an empty (0, n) array: LAPACK
        would build an n × n matrix for them (a guess with no rows is a cold start).
        With ``with_guards``, (k + g, n), g ≤ ``GUARD_VECTORS``: the guard rows
        follow.

    Notes
    -----
    Accuracy. Iterative results are certified (module docstring): |θ_i − λ_i| ≤ ρ,
    ρ² = Σ r_j² the sum of the squared residuals r_j = ‖K y_j − θ_j y_j‖₂. The warm path
    stops when every r_i ≤ ``TOLERANCE`` · max(|θ_i − σ|, 1e-5 ‖K‖∞), σ the shift at the
    origin (or the low shift, if nearer; :mod:`peelcont.linalg.subspace`), so
    ρ ≤ √k · 1e-7 · max(|θ − σ|, 1e-5 ‖K‖∞) — on the gecko tangent, whose lowest
    eigenvalues are below 1e-5 ‖K‖∞, ρ ≤ √k · 1e-12 ‖K‖∞. For an eigenvalue isolated
    by a gap g from the rest of the spectrum the error is at most r_i² / g (Kato–Temple),
    below LAPACK's own (ε ‖K‖) for g > 5e-9 ‖K‖∞, and the eigenvector is within an
    angle r_i / g. Along the gecko branch to snap-off warm and LAPACK eigenvalues differ
    by at most 1.3e-15 ‖K‖∞. The Lanczos path stops on the relative residual
    ``TOLERANCE`` of the inverted operator (:mod:`peelcont.linalg.lanczos`), to about the
    same eigenvalues.

    Determinism. Fixed start vectors and a fixed order of operations: the same inputs
    give bit-identical outputs (on one machine: numba compiles for its CPU).

    Raises
    ------
    ValueError
        For arrays of the wrong shape, a ``negative`` that disagrees with ``lt`` or a
        non-finite guess.
    """
    retry = second_guess is not None and second_guess is not guess
    ab, k, lt, negative, guess, norm = _check_inputs(ab, k, lt, negative, guess)
    return _lowest(ab, k, lt, negative, guess, second_guess if retry else None, norm,
                   counts, with_guards)


def factored_lowest_eigenpairs(fact, k: int, *, guess=None, second_guess=None, counts=None,
                               with_guards=False):
    """:func:`lowest_eigenpairs` of the matrix an
    :class:`~peelcont.linalg.factorization.LDLTFactorization` factored, with its factor,
    negative count and ‖K‖∞ as they are (the same results, bit for bit): the engine's
    call at every point, whose inputs are its own.

    Unlike :func:`lowest_eigenpairs` it checks nothing of what the factorization already
    vouches for (the shapes of K and its factor, the count, the norm) and does not scan
    the guesses for non-finite entries: they must be (m, n) float64 arrays, C-contiguous,
    or None (a guess with no rows is none). A non-finite guess gives no wrong result:
    the iteration repairs a block that does not orthonormalize or gives it up for the
    next start, and only certified pairs are returned.
    """
    ab = fact.ab
    k = min(int(k), ab.shape[1])
    if guess is not None and guess.shape[0] == 0:
        guess = None
    if second_guess is guess or (second_guess is not None and second_guess.shape[0] == 0):
        second_guess = None
    rejected = 0
    if guess is not None and _direct(fact, k):
        warm = _warm_direct(fact, k, guess)
        if warm is not None:
            values, vectors, rows, iterations = warm
            if counts is not None:  # (_counted, written out)
                counts.record("warm", iterations, 0)
            return values, rows if with_guards else vectors
        rejected, guess = 1, None  # (tried: on with the second guess, as _lowest would)
    return _lowest(ab, k, fact.lt, fact.negative_count, guess, second_guess, fact.norm,
                   counts, with_guards, checked=True, rejected=rejected)


def _direct(fact, k) -> bool:
    """Whether the warm start of ``fact``'s matrix can go straight to the block iteration
    (:func:`_warm_direct`): an iterative size, the iteration's own half-bandwidth, and the
    factor and matrix as the iteration takes them (C-contiguous float64)."""
    ab, lt = fact.ab, fact.lt
    return (_iterative(ab, k) and ab.shape[0] == BAND + 1 and ab.shape[1] > 2 * BAND
            and ab.dtype == np.float64 and ab.flags.c_contiguous
            and lt.dtype == np.float64 and lt.flags.c_contiguous)


def _warm_direct(fact, k, guess):
    """The warm start of :func:`_lowest` from ``guess`` with the factor of K as the
    origin, without its input conversions (:func:`_direct` says they are not needed):
    (values, vectors, rows, iterations) of the certified pairs, or None where the
    iteration does not converge or its pairs are not certified. The same iteration and
    certificate on the same inputs as there: the same bits."""
    if fact.negative_count == 0:  # (a stable point: the iteration without its driver)
        warm = definite_warm(fact.ab, float(fact.norm), fact.lt, guess, k, TOLERANCE)
        if warm is None:
            return None
        if warm is not GENERAL:
            (values, vectors, rows, iterations, residuals, next_value, tau, tau_count,
             tau_growth) = warm
            if not certify_lowest(fact.ab, values, residuals, next_value, fact.norm, tau,
                                  tau_count, tau_growth):
                return None
            return values, vectors, rows, iterations
    origin = (fact.lt, 0.0, int(fact.negative_count))
    warm = warm_prepared(fact.ab, k, guess, origin, fact.norm, TOLERANCE)
    if warm is None or not _certified(fact.ab, warm, fact.norm):
        return None
    return warm.values, warm.vectors, warm.rows, warm.iterations


def _lowest(ab, k, lt, negative, guess, second_guess, norm, counts, with_guards,
            checked=False, rejected=0):
    """:func:`lowest_eigenpairs` of checked inputs; ``second_guess`` is tried (checked
    only then, unless ``checked``) where ``guess`` gives no certified result;
    ``rejected`` starts guesses already tried and rejected."""
    n = ab.shape[1]
    if k <= 0:
        return np.empty(0), np.empty((0, n))
    if not _iterative(ab, k):
        return _counted(counts, "dense", 0, *_lapack(ab, k, vectors=True))
    origin = _origin(ab, lt, negative, norm)
    for method, start in (("warm", guess), ("second_guess", second_guess)):
        if start is None:
            continue
        if start is second_guess and not checked:  # checked only when it is needed
            start = _check_inputs(ab, k, None, None, start)[4]
            if start is None:
                continue
        warm = warm_eigenpairs(ab, k, start, origin, norm, TOLERANCE)
        if warm is not None and _certified(ab, warm, norm):
            vectors = warm.rows if with_guards else warm.vectors
            return _counted(counts, method, warm.iterations, warm.values, vectors,
                            rejected)
        rejected += 1
    cold = _cold(ab, k, origin, lt is not None, norm)
    if cold is not None:
        values, vectors, method, iterations = cold
        return _counted(counts, method, iterations, values, vectors, rejected)
    for extra in range(1, WIDEN + 1):  # a cluster across λ_{k−1}, λ_k: take it whole
        if k + extra + GUARD_VECTORS > n:
            break
        cold = _cold(ab, k + extra, origin, lt is not None, norm)
        if cold is not None:
            return _counted(counts, "widened", cold[3], cold[0][:k], cold[1][:k], rejected)
    return _counted(counts, "fallback", 0, *_lapack(ab, k, vectors=True), rejected)


def _counted(counts, method, iterations, values, vectors, rejected=0):
    """(values, vectors), with the call recorded in ``counts`` if given."""
    if counts is not None:
        counts.record(method, iterations, rejected)
    return values, vectors


def lowest_eigenvalues(ab: np.ndarray, k: int) -> np.ndarray:
    """The ``k`` lowest eigenvalues (ascending) of K in lower banded storage.

    Shift-invert Lanczos, certified, else LAPACK (see :func:`lowest_eigenpairs`, which
    also gives the eigenvectors and can start from the previous point's).

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
    k : int
        Number of eigenvalues; clipped to n. ``k = 0`` returns an empty array.
    """
    ab, k, _, _, _, norm = _check_inputs(ab, k, None, None, None)
    if k <= 0:
        return np.empty(0)
    if _iterative(ab, k):
        cold = _cold(ab, k, _origin(ab, None, None, norm), False, norm)
        if cold is not None:
            return cold[0]
    return _lapack(ab, k, vectors=False)[0]


def eigenvalue_range(ab: np.ndarray, first: int, last: int) -> np.ndarray:
    """Eigenvalues with ascending indices ``first..last`` (0-based) of K."""
    ab = np.asarray(ab, dtype=float)
    if ab.shape[0] == 1:  # diagonal matrix: LAPACK's banded path needs kd >= 0 anyway
        return np.sort(ab[0])[first:last + 1]
    return scipy.linalg.eig_banded(ab, lower=True, eigvals_only=True, select="i",
                                   select_range=(first, last), check_finite=False)


def eigenvalue(ab: np.ndarray, index: int) -> float:
    """The eigenvalue of ascending index ``index`` (0 = lowest)."""
    if index < LANCZOS_MAX_COUNT:
        return float(lowest_eigenvalues(ab, index + 1)[index])
    return float(eigenvalue_range(ab, index, index)[0])


def count_negative_eigenvalues(ab: np.ndarray) -> int:
    """Number of negative eigenvalues by bisection in LAPACK (an independent check of the
    LDLᵀ inertia, and the inertia of the LU fallback)."""
    ab = np.asarray(ab, dtype=float)
    if ab.shape[0] == 1:
        return int(np.count_nonzero(ab[0] < 0.0))
    w = scipy.linalg.eig_banded(ab, lower=True, eigvals_only=True, select="v",
                                select_range=(-np.inf, 0.0), check_finite=False)
    return int(np.count_nonzero(w < 0.0))
