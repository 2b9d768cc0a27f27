"""Lowest eigenpairs and negative counts against dense numpy and LAPACK's banded solver."""

import numpy as np
import pytest
import scipy.linalg

from peelcont.linalg import count_negative_eigenvalues, eigenvalue, lowest_eigenvalues
from peelcont.linalg.eigen import lowest_eigenpairs, residual_norms
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.subspace import RESIDUAL_FLOOR
from tests.linalg.matrices import banded, beam_like, random_banded


@pytest.mark.parametrize("n,kd", [(1, 0), (9, 0), (30, 1), (50, 5)])
def test_lowest_eigenvalues(n, kd):
    A = random_banded(n, kd, seed=2, shift=0.5)
    ab = banded(A, kd)
    w = np.linalg.eigvalsh(A)
    k = min(3, n)
    np.testing.assert_allclose(lowest_eigenvalues(ab, k), w[:k], rtol=0, atol=1e-12)
    assert eigenvalue(ab, n - 1) == pytest.approx(w[-1], abs=1e-12)
    assert lowest_eigenvalues(ab, 0).size == 0
    assert lowest_eigenvalues(ab, n + 5).size == n
    assert count_negative_eigenvalues(ab) == np.count_nonzero(w < 0)


def truth(ab, k):
    """LAPACK's k lowest eigenpairs (vectors as rows)."""
    w, v = scipy.linalg.eig_banded(ab, lower=True, select="i", select_range=(0, k - 1))
    return w, v.T


def factor(ab):
    lt, status, _, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert status == -1
    return lt, neg


def check_pairs(ab, values, vectors, k, atol):
    """Values against LAPACK, orthonormal rows, and eigenvectors up to sign — or the
    invariant subspace where eigenvalues are (nearly) multiple."""
    n = ab.shape[1]
    assert values.shape == (k,) and vectors.shape == (k, n)
    assert np.all(np.diff(values) >= 0)
    w, V = truth(ab, min(k + 1, n))
    np.testing.assert_allclose(values, w[:k], rtol=0, atol=atol)
    np.testing.assert_allclose(vectors @ vectors.T, np.eye(k), rtol=0, atol=1e-12)
    # the projector on the computed vectors against LAPACK's, which is well defined
    # if λ_{k−1} and λ_k are apart (else compare the eigenvalues only): by Davis–Kahan,
    # ‖P − P_exact‖₂ = ‖sin Θ‖₂ ≤ ‖R‖_F / δ, R the residuals and δ = λ_k − θ_{k−1}
    # (plus LAPACK's own error, ε ‖K‖ over the gap)
    norm = band_norm_inf(ab)
    if k < n and w[k] - w[k - 1] > 1e-6 * norm:
        P = vectors.T @ vectors - V[:k].T @ V[:k]
        rho = np.linalg.norm(residual_norms(ab, values, vectors))
        gap = w[k] - values[-1]
        assert np.linalg.norm(P, 2) <= 1.01 * rho / gap + 1e-13 * norm / gap
        assert np.abs(P).max() < 1e-5


@pytest.mark.parametrize("k", [1, 3, 10])
@pytest.mark.parametrize("given", [True, False])
def test_cold_spd_matches_lapack(k, given):
    ab = banded(beam_like(300, seed=11), 5)
    lt, neg = factor(ab) if given else (None, None)
    values, vectors = lowest_eigenpairs(ab, k, lt=lt, negative=neg)
    check_pairs(ab, values, vectors, k, 1e-14 * band_norm_inf(ab))


@pytest.mark.parametrize("k", [1, 3, 10])
def test_warm_spd_matches_lapack(k):
    A = beam_like(300, seed=11)
    ab0 = banded(A, 5)
    ab1 = banded(A + 1e-3 * (beam_like(300, 12) - beam_like(300, 13)), 5)
    _, guess = lowest_eigenpairs(ab0, k)
    lt, neg = factor(ab1)
    values, vectors = lowest_eigenpairs(ab1, k, lt=lt, negative=neg, guess=guess)
    check_pairs(ab1, values, vectors, k, 1e-14 * band_norm_inf(ab1))


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("warm", [False, True])
def test_random_spd_and_indefinite(seed, warm):
    """Random band matrices: crowded spectra, positive definite and indefinite (the
    iterative paths may give up; the answer must be right anyway)."""
    for shift in (6.0, 0.0, -2.0):
        A = random_banded(200, 5, seed, shift)
        ab = banded(A, 5)
        lt, status, _, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
        lt, neg = (lt, neg) if status == -1 else (None, None)
        nearby = banded(A + 1e-3 * random_banded(200, 5, seed + 7), 5)
        guess = truth(nearby, 3)[1] if warm else None
        values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)
        check_pairs(ab, values, vectors, 3, 1e-12 * band_norm_inf(ab))


def test_nearly_singular():
    """Lowest eigenvalue 1e-10 ‖K‖: positive definite, the origin factor is K's own."""
    A = beam_like(200, seed=14)
    norm = np.abs(A).sum(1).max()
    A += (1e-10 * norm - np.linalg.eigvalsh(A)[0]) * np.eye(200)
    ab = banded(A, 5)
    lt, neg = factor(ab)
    assert neg == 0
    values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg)
    check_pairs(ab, values, vectors, 3, 1e-14 * norm)
    w0 = truth(ab, 1)[0][0]
    assert values[0] == pytest.approx(w0, rel=1e-3)
    _, guess = lowest_eigenpairs(banded(A + 1e-6 * np.diag(np.arange(200) / 200), 5), 3)
    values2, vectors2 = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)
    check_pairs(ab, values2, vectors2, 3, 1e-14 * norm)


@pytest.mark.parametrize("k", [2, 3, 4])
@pytest.mark.parametrize("split", [0.0, 1e-9])
def test_clustered_lowest_eigenvalues(k, split):
    """Two decoupled copies of one matrix: every eigenvalue double (or split by 1e-9);
    k = 3 cuts a pair in two, so only the values are compared there."""
    B = beam_like(70, seed=15)
    A = np.zeros((140, 140))
    A[:70, :70] = B
    A[70:, 70:] = B + split * np.eye(70)
    ab = banded(A, 5)
    lt, neg = factor(ab)
    nearby = banded(A + 1e-4 * np.diag(np.cos(np.arange(140.0))), 5)
    for guess in (None, truth(nearby, k)[1]):
        values, vectors = lowest_eigenpairs(ab, k, lt=lt, negative=neg, guess=guess)
        check_pairs(ab, values, vectors, k, 1e-13 * band_norm_inf(ab))


@pytest.mark.parametrize("n", [10, 59])
def test_small_matrices_use_lapack(n):
    A = random_banded(n, 3, seed=n, shift=1.0)
    ab = banded(A, 3)
    values, vectors = lowest_eigenpairs(ab, 3, guess=np.ones((3, n)))
    check_pairs(ab, values, vectors, 3, 1e-13)


def test_diagonal_and_trivial_sizes():
    ab = np.array([[3.0, -1.0, 2.0, -1.0]])
    values, vectors = lowest_eigenpairs(ab, 3)
    assert np.array_equal(values, [-1.0, -1.0, 2.0])
    np.testing.assert_array_equal(np.abs(vectors) @ np.diag(ab[0]) @ np.abs(vectors).T,
                                  np.diag(values))
    v0, y0 = lowest_eigenpairs(ab, 0)
    assert v0.shape == (0,) and y0.shape == (0, 4)
    assert lowest_eigenpairs(ab, 9)[0].size == 4


def bad_guesses(ab, k):
    """Guesses the warm path cannot use: exact eigenvectors further up (orthogonal to the
    wanted ones), rank deficient ones and those of a quite different matrix."""
    n = ab.shape[1]
    _, V = truth(ab, 2 * k + 2)
    other = truth(banded(random_banded(n, 5, seed=99, shift=7.0), 5), k)[1]
    repeated = np.repeat(V[k:k + 1], k, axis=0)
    zeros = np.zeros((k, n))
    return {"orthogonal": V[k:2 * k].copy(), "repeated": repeated, "zeros": zeros,
            "different matrix": other, "more rows": V[k + 1:2 * k + 2].copy()}


@pytest.mark.parametrize("k", [1, 3])
def test_bad_guesses_still_give_the_right_answer(k):
    ab = banded(beam_like(250, seed=16), 5)
    lt, neg = factor(ab)
    for name, guess in bad_guesses(ab, k).items():
        values, vectors = lowest_eigenpairs(ab, k, lt=lt, negative=neg, guess=guess)
        check_pairs(ab, values, vectors, k, 1e-14 * band_norm_inf(ab))


def test_bit_determinism():
    A = beam_like(400, seed=17)
    ab = banded(A, 5)
    _, guess = lowest_eigenpairs(banded(A + 1e-4 * np.eye(400), 5), 3)
    lt, neg = factor(ab)
    outs = [lowest_eigenpairs(ab.copy(), 3, lt=lt.copy(), negative=neg, guess=guess.copy())
            for _ in range(3)]
    outs += [lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)]
    for values, vectors in outs[1:]:
        assert values.tobytes() == outs[0][0].tobytes()
        assert vectors.tobytes() == outs[0][1].tobytes()
    cold = [lowest_eigenpairs(ab.copy(), 3) for _ in range(2)]
    assert cold[0][0].tobytes() == cold[1][0].tobytes()
    assert cold[0][1].tobytes() == cold[1][1].tobytes()


@pytest.mark.parametrize("k", [1, 3])
def test_walk_along_slowly_varying_matrices(k):
    """K(t) = K0 + t E walked with warm starts matches LAPACK and the cold path within
    the certified bound √k · tol · max(|θ|, floor), and much closer in practice."""
    n = 200
    K0 = beam_like(n, seed=18)
    E = beam_like(n, seed=19) - beam_like(n, seed=20)
    guess = None
    for t in np.linspace(0.0, 0.02, 12):
        ab = banded(K0 + t * E, 5)
        lt, neg = factor(ab)
        values, vectors = lowest_eigenpairs(ab, k, lt=lt, negative=neg, guess=guess)
        cold = lowest_eigenpairs(ab, k, lt=lt, negative=neg)[0]
        norm = band_norm_inf(ab)
        bound = np.sqrt(k) * TOLERANCE * np.maximum(np.abs(values), RESIDUAL_FLOOR * norm)
        assert np.all(np.abs(values - cold) <= bound)
        check_pairs(ab, values, vectors, k, 1e-14 * norm)
        guess = vectors


def test_indefinite_walk_past_a_snap():
    n = 150
    K0 = beam_like(n, seed=21)
    K0[70, 70] -= 1.0
    guess = None
    for t in np.linspace(0.0, 0.05, 6):
        A = K0.copy()
        A[70, 70] -= t
        ab = banded(A, 5)
        lt, neg = factor(ab)
        assert neg == 1
        values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)
        check_pairs(ab, values, vectors, 3, 1e-14 * band_norm_inf(ab))
        guess = vectors


def test_input_errors():
    ab = banded(beam_like(80, seed=22), 5)
    lt, neg = factor(ab)
    with pytest.raises(ValueError, match="lt must be"):
        lowest_eigenpairs(ab, 3, lt=lt[:, :3], negative=neg)
    with pytest.raises(ValueError, match="negative pivots"):
        lowest_eigenpairs(ab, 3, lt=lt, negative=neg + 1)
    with pytest.raises(ValueError, match="give lt"):
        lowest_eigenpairs(ab, 3, negative=0)
    # fewer rows than k, or none, are no error: fixed vectors complete the block
    np.testing.assert_allclose(lowest_eigenpairs(ab, 3, guess=np.ones((2, 80)))[0],
                               lowest_eigenpairs(ab, 3, guess=np.empty((0, 80)))[0],
                               rtol=0, atol=1e-14 * band_norm_inf(ab))
    with pytest.raises(ValueError, match="guess must"):
        lowest_eigenpairs(ab, 3, guess=np.ones((3, 79)))
    with pytest.raises(ValueError, match="non-finite"):
        lowest_eigenpairs(ab, 3, guess=np.full((3, 80), np.nan))
    with pytest.raises(ValueError, match="lower banded"):
        lowest_eigenpairs(ab[0], 3)


def test_gecko_tangent_warm_matches_cold():
    from peelcont.model import PeelingProblem
    from peelcont.scene import load_scene

    p = PeelingProblem(load_scene("gecko"))
    q, _ = p.initial_state()
    wiggle = 0.01 * np.sin(np.arange(p.size))
    ab0 = p.linearize(q + wiggle, 0.0).tangent
    ab1 = p.linearize(q + 1.02 * wiggle, 0.0).tangent
    _, guess = lowest_eigenpairs(ab0, 3)
    lt, neg = factor(ab1)
    values, vectors = lowest_eigenpairs(ab1, 3, lt=lt, negative=neg, guess=guess)
    check_pairs(ab1, values, vectors, 3, 1e-14 * band_norm_inf(ab1))
    assert np.array_equal(lowest_eigenvalues(ab1, 3), lowest_eigenpairs(ab1, 3)[0])


def test_lapack_fallback_of_a_large_matrix_gives_no_vectors(monkeypatch):
    """Above LAPACK_VECTORS_MAX_SIZE the LAPACK fallback returns the values only (its
    vectors would need an n × n matrix); an empty result as the next guess starts cold."""
    import peelcont.linalg.eigen as eigen

    monkeypatch.setattr(eigen, "LAPACK_VECTORS_MAX_SIZE", 100)
    ab = banded(beam_like(120, seed=23), 5)
    k = eigen.LANCZOS_MAX_COUNT + 1  # beyond Lanczos: LAPACK directly
    values, vectors = lowest_eigenpairs(ab, k)
    assert vectors.shape == (0, 120)
    np.testing.assert_allclose(values, truth(ab, k)[0], rtol=0,
                               atol=1e-14 * band_norm_inf(ab))
    values3, vectors3 = lowest_eigenpairs(ab, 3, guess=vectors)
    check_pairs(ab, values3, vectors3, 3, 1e-14 * band_norm_inf(ab))
    small = banded(beam_like(90, seed=24), 5)
    assert lowest_eigenpairs(small, k)[1].shape == (k, 90)


def _forbid_cold_path(monkeypatch):
    """Make the cold path of lowest_eigenpairs raise, to see that a warm start answered."""
    import peelcont.linalg.eigen as eig_mod

    def no_cold(*args, **kwargs):
        raise AssertionError("went cold")

    monkeypatch.setattr(eig_mod, "_cold", no_cold)


def test_a_guess_on_the_wrong_pairs_falls_back_to_the_second_guess(monkeypatch):
    """A start whose block (the k wanted rows and the two guard rows) spans eigenvectors
    0, 1, 3, 4, 5 exactly is an invariant subspace: it converges at once onto pairs 0, 1,
    3; the count rejects them (λ_2 lies below), and the second start, the true lowest
    vectors slightly perturbed, is tried warm before any cold solve."""
    A = beam_like(300, seed=21)
    ab = banded(A, 5)
    w, V = np.linalg.eigh(A)
    lt, neg = factor(ab)
    wrong = V[:, [0, 1, 3, 4, 5]].T.copy()
    rng = np.random.default_rng(5)
    near = V[:, :3].T + 1e-4 * rng.standard_normal((3, 300))

    _forbid_cold_path(monkeypatch)
    values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=wrong,
                                        second_guess=near)
    check_pairs(ab, values, vectors, 3, 1e-14 * band_norm_inf(ab))
    assert values == pytest.approx(w[:3], rel=1e-9)
    # without the second start the cold path answers (here: is called)
    with pytest.raises(AssertionError, match="went cold"):
        lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=wrong)


def test_the_same_array_as_both_guesses_is_one_warm_start(monkeypatch):
    """Passing the previous vectors as guess and as second_guess (no extrapolation was
    possible) starts warm from them once (not never)."""
    A = beam_like(300, seed=11)
    _, guess = lowest_eigenpairs(banded(A, 5), 3)
    ab = banded(A + 1e-3 * (beam_like(300, 12) - beam_like(300, 13)), 5)
    lt, neg = factor(ab)

    _forbid_cold_path(monkeypatch)
    values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess,
                                        second_guess=guess)
    check_pairs(ab, values, vectors, 3, 1e-14 * band_norm_inf(ab))
