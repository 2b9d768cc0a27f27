"""Which method answers: bounded work on penalty-stiff and clustered spectra, checked
against closed-form spectra and LAPACK's dense eigh (no timing assertions).

The matrices are exactly representable with spectra in closed form: μ_j = 2 − 2 cos(jπ/(m+1))
are the eigenvalues of the m × m chain T = tridiag(−1, 2, −1).

* penalty-stiff: unknown pairs (a_i, b_i) with T acting on the a's and c·T on the b's,
  each pair rotated by 45° (Q = [[1, 1], [1, −1]], K = Qᵀ D Q / 2: integers over 2,
  exact in floating point); spectrum {μ_j} ∪ {c μ_j}, the lowest ~1e-13 ‖K‖∞ for
  c = 2³⁶, like the shear-rigid tangent of issue 18;
* clustered: ``copies`` interleaved copies of T; every eigenvalue exactly multiple.
"""

import math

import numpy as np
import pytest

from peelcont.linalg import dense_to_banded
from peelcont.linalg.certify import certify_lowest
from peelcont.linalg.eigen import lowest_eigenpairs, residual_norms
from peelcont.linalg.eigensolver import METHODS, EigenCounts, EigenSolver
from peelcont.linalg.ldlt import ldlt_factor_banded
from peelcont.linalg.subspace import MAX_ITERATIONS

_EPS = np.finfo(float).eps


def chain_spectrum(m):
    return 2.0 - 2.0 * np.cos(np.arange(1, m + 1) * np.pi / (m + 1))


def chain(m):
    return 2.0 * np.eye(m) - np.eye(m, k=1) - np.eye(m, k=-1)


def penalty_stiff(m, c):
    """(K, its exact ascending spectrum): soft and c-stiff chains, pairs rotated."""
    n = 2 * m
    D = np.zeros((n, n))
    D[0::2, 0::2] = chain(m)
    D[1::2, 1::2] = c * chain(m)
    Q = np.zeros((n, n))
    for i in range(m):
        Q[2 * i:2 * i + 2, 2 * i:2 * i + 2] = [[1.0, 1.0], [1.0, -1.0]]
    mu = chain_spectrum(m)
    return Q.T @ D @ Q / 2.0, np.sort(np.concatenate([mu, c * mu]))


def clustered(m, copies):
    n = copies * m
    K = np.zeros((n, n))
    for j in range(copies):
        K[j::copies, j::copies] = chain(m)
    return K, np.sort(np.repeat(chain_spectrum(m), copies))


def _banded(K):
    kd = max(j for j in range(K.shape[0]) if np.any(np.diagonal(K, j)))
    ab = dense_to_banded(K, kd)
    lt, status, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert status == -1
    return ab, lt, float(norm), int(neg)


def _check(ab, values, vectors, exact, norm):
    """Against the closed form within the certified bound: Kahan's |θ_i − λ_i| ≤ ρ, ρ
    from residuals computed in floating point (each off by about (2 kd + 2) ε ‖K‖∞);
    and against LAPACK's dense eigh within that plus LAPACK's own n ε ‖K‖."""
    k = values.size
    kd = ab.shape[0] - 1
    rho = float(np.linalg.norm(residual_norms(ab, values, vectors)))
    bound = rho + math.sqrt(k) * (2 * kd + 2) * _EPS * norm
    assert np.all(np.abs(values - exact[:k]) <= bound), (values - exact[:k], bound)
    n = ab.shape[1]
    from peelcont.linalg import banded_to_dense

    w = np.linalg.eigvalsh(banded_to_dense(ab))
    assert np.all(np.abs(values - w[:k]) <= bound + n * _EPS * norm)
    np.testing.assert_allclose(vectors @ vectors.T, np.eye(k), rtol=0, atol=1e-10)


@pytest.mark.parametrize("c", [2.0 ** 20, 2.0 ** 30, 2.0 ** 36])
@pytest.mark.parametrize("k", [3, 5, 10])
def test_penalty_stiff_spectra_take_no_lapack_fallback(c, k):
    """Cold (Lanczos, refined by block inverse iteration where its K-residuals carry the
    stiff eigenvalues) and then warm from the result: right, certified, and never the
    LAPACK fallback; the warm call converges in a few steps."""
    K, exact = penalty_stiff(150, c)
    ab, lt, norm, neg = _banded(K)
    assert exact[0] < 1e-6 * norm  # stiff indeed (1e-13 at c = 2^36)
    solver = EigenSolver()
    values, vectors = solver(ab, k, lt=lt, negative=neg)
    assert solver.last_method in ("lanczos", "refined")
    _check(ab, values, vectors, exact, norm)
    guess = vectors + 1e-3 * np.cos(np.arange(ab.shape[1]))[None, :]
    values, vectors = solver(ab, k, lt=lt, negative=neg, guess=guess)
    assert solver.last_method == "warm"
    _check(ab, values, vectors, exact, norm)
    c_ = solver.counts
    assert c_.calls == 2 and c_.fallback == 0 and c_.dense == 0
    assert c_.block_iterations <= 2 * 4


@pytest.mark.parametrize("copies,k", [(2, 1), (2, 2), (2, 3), (2, 4), (2, 7), (2, 10),
                                      (3, 1), (3, 2), (3, 3), (3, 8)])
def test_clustered_spectra_take_no_lapack_fallback(copies, k):
    """Exactly multiple eigenvalues, the cluster inside the k lowest or across λ_{k−1},
    λ_k: Lanczos sees one copy of each, the block iteration completes the cluster
    (widening the block where it straddles the k-th), never the LAPACK fallback."""
    K, exact = clustered(100, copies)
    ab, lt, norm, neg = _banded(K)
    solver = EigenSolver()
    values, vectors = solver(ab, k, lt=lt, negative=neg)
    assert solver.last_method in ("lanczos", "refined", "widened")
    np.testing.assert_allclose(values, exact[:k], rtol=0, atol=1e-14 * norm)
    np.testing.assert_allclose(vectors @ vectors.T, np.eye(k), rtol=0, atol=1e-10)
    residual = residual_norms(ab, values, vectors)
    assert np.all(residual <= 1e-9 * norm)  # eigenvectors, whatever basis of a cluster
    assert solver.counts.fallback == 0


def test_the_issue_18_certification_lowers_tau_past_a_loose_bound():
    """A certified set whose guard Ritz value (the bound of λ_k) is far too high: the
    first τ, halfway to it, counts more than k; τ moves down and certifies. A wrong
    set (a pair missing) is still rejected whatever τ."""
    m = 120
    T = chain(m)
    w, V = np.linalg.eigh(T)
    ab = dense_to_banded(T, 1)
    k = 3
    values, vectors = w[:k].copy(), V[:, :k].T.copy()
    residuals = residual_norms(ab, values, vectors)
    loose = 50.0 * w[k]  # a guard far from converged: far above λ_k
    assert 0.5 * (values[-1] + loose) > w[k + 1]  # the midpoint counts more than k
    assert certify_lowest(ab, values, residuals, loose, 4.0)
    wrong = w[[0, 1, 3]].copy()
    wrong_vectors = V[:, [0, 1, 3]].T.copy()
    assert not certify_lowest(ab, wrong, residual_norms(ab, wrong, wrong_vectors), loose,
                              4.0)


def test_counts_record_add_and_reject_unknown_methods():
    a = EigenCounts()
    a.record("warm", 3)
    a.record("refined", 2, rejected=1)
    b = EigenCounts()
    b.record("fallback")
    a.add(b)
    assert a.to_dict() == {"calls": 3, "dense": 0, "warm": 1, "second_guess": 0,
                           "lanczos": 0, "refined": 1, "widened": 0, "fallback": 1,
                           "block_iterations": 5, "rejected_starts": 1}
    assert set(METHODS) <= set(a.to_dict())
    with pytest.raises(ValueError, match="method must be one of"):
        a.record("magic")


def test_solver_returns_what_lowest_eigenpairs_returns():
    """The object adds counts only: the same bits as the function, per call."""
    K, _ = penalty_stiff(60, 2.0 ** 20)
    ab, lt, _, neg = _banded(K)
    solver = EigenSolver()
    v1, V1 = solver(ab, 4, lt=lt, negative=neg)
    v2, V2 = lowest_eigenpairs(ab, 4, lt=lt, negative=neg)
    assert np.array_equal(v1, v2) and np.array_equal(V1, V2)
    v3, _ = solver(ab[:, :30].copy(), 2)  # below LANCZOS_MIN_SIZE: LAPACK by design
    assert solver.last_method == "dense" and solver.counts.dense == 1
    assert solver.counts.calls == 2
    assert solver.counts.block_iterations <= MAX_ITERATIONS


@pytest.mark.parametrize("lowest", [1e-13, 1e-15])
@pytest.mark.parametrize("k", [3, 10])
def test_a_near_null_mode_keeps_the_warm_path(lowest, k):
    """An eigenvalue at ~1e-16 ‖K‖∞ (as on the kendall-angle branch): every row of the
    first step collapses onto its mode; the block's own Ritz pairs place the row shifts,
    the warm start converges in a few steps and is certified (τ lowered past the loose
    bound of a guard), without Lanczos or LAPACK."""
    from tests.linalg.matrices import banded, beam_like

    n = 300
    A0 = beam_like(n, seed=31, lowest=lowest)
    A1 = A0 + 1e-4 * (beam_like(n, 32, lowest=0.0) - beam_like(n, 33, lowest=0.0))
    A1 += (lowest - np.linalg.eigvalsh(A1)[0]) * np.eye(n)
    guess = np.linalg.eigh(A0)[1][:, :k].T.copy()
    ab = banded(A1, 5)
    lt, _, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    solver = EigenSolver()
    values, vectors = solver(ab, k, lt=lt, negative=neg, guess=guess)
    assert solver.last_method == "warm" and solver.counts.block_iterations <= 4
    w = np.linalg.eigvalsh(A1)
    np.testing.assert_allclose(values, w[:k], rtol=0, atol=1e-14 * norm)
