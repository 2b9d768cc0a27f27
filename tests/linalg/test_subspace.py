"""Kernels and iteration of the warm-started block inverse iteration against dense numpy."""

import numpy as np
import pytest

from peelcont.linalg import banded_matvec, banded_to_dense
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.subspace import (MAX_ITERATIONS, RESIDUAL_FLOOR, factor_growth,
                                      fixed_vectors, invert_rows, matvec_rows,
                                      orthonormalize_rows, shifted_ldlt, solve_rows,
                                      warm_eigenpairs)
from tests.linalg.matrices import banded, free_free_laplacian, random_banded


def beam_like(n, seed, lowest=1e-5, noise=1e-7):
    """A stiff, beam-like SPD matrix of half-bandwidth 5 (a squared chain of springs plus
    a little band noise) with lowest eigenvalue ``lowest``: well separated lowest
    eigenvalues, like the tangent of a bent strip."""
    L = free_free_laplacian(n)
    B = L @ L + 0.05 * L + noise * random_banded(n, 5, seed)
    return B + (lowest - np.linalg.eigvalsh(B)[0]) * np.eye(n)


@pytest.mark.parametrize("n,kd", [(40, 5), (300, 5), (7, 5), (50, 2), (30, 1)])
def test_solves_match_dense(n, kd):
    A = random_banded(n, kd, seed=n, shift=3.0 * kd + 3.0)  # diagonally dominant: SPD
    ab = banded(A, kd)
    lt = ldlt_factor_banded(ab, 1e8)[0]
    rng = np.random.default_rng(n)
    B = rng.standard_normal((4, n))
    X = B.copy()
    solve_rows(lt, X)  # four rows: two pairs
    np.testing.assert_allclose(X, np.linalg.solve(A, B.T).T, rtol=1e-12, atol=1e-14)
    for i in range(4):  # each row gets the same bits as when solved alone
        y = B[i:i + 1].copy()
        solve_rows(lt, y)
        assert np.array_equal(y[0], X[i])
    # the shift nearest each row's Ritz value picks its factor; locked rows are copied
    shifted = ab.copy()
    shifted[0] -= 0.5
    lt2 = ldlt_factor_banded(shifted, 1e8)[0]
    XW = np.empty((8, n))
    op = invert_rows(lt, np.array([lt, lt2]), np.array([0.0, 0.5]),
                     np.array([9.0, 0.1, 0.4, 0.2]), B, XW, 1)
    assert list(op) == [1, 0, 1, 0]
    assert np.array_equal(XW[0], B[0])
    for r in (1, 2, 3):
        sigma = 0.5 if op[r] else 0.0
        Ar = A - sigma * np.eye(n)
        np.testing.assert_allclose(XW[r], np.linalg.solve(Ar, B[r]), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(XW[4 + r], A @ XW[r], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("kd", [0, 1, 5])
def test_matvec_matches_banded_matvec(kd):
    ab = banded(random_banded(33, kd, seed=4), kd)
    X = np.array([np.sin(np.arange(33.0)), np.cos(np.arange(33.0))])
    out = np.empty_like(X)
    matvec_rows(ab, X, out)
    np.testing.assert_allclose(out, banded_matvec(ab, X.T).T, rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("n,kd", [(60, 5), (11, 5), (8, 5), (40, 3), (25, 1)])
@pytest.mark.parametrize("shift", [-2.0, 0.3, 4.0])
def test_shifted_ldlt_counts_and_factors(n, kd, shift):
    A = random_banded(n, kd, seed=n + kd)
    ab = banded(A, kd)
    w = np.linalg.eigvalsh(A)
    norm = band_norm_inf(ab)
    neg, growth = shifted_ldlt(ab, shift, norm, np.zeros((0, kd + 1)))
    assert neg == -1 or neg == np.count_nonzero(w < shift)
    assert growth >= 1.0
    lt = np.empty((n, kd + 1))
    neg2, growth2 = shifted_ldlt(ab, shift, norm, lt)
    assert (neg2, growth2) == (neg, growth)
    if neg >= 0:
        shifted = ab.copy()
        shifted[0] -= shift
        ref = ldlt_factor_banded(shifted, 1e8)[0]
        np.testing.assert_allclose(lt, ref, rtol=1e-10, atol=1e-12)
        assert factor_growth(lt, norm + abs(shift)) == pytest.approx(growth, rel=1e-12)


def test_shifted_ldlt_fails_on_a_zero_pivot():
    ab = banded(free_free_laplacian(20), 1)  # last pivot exactly zero
    assert shifted_ldlt(ab, 0.0, 4.0, np.zeros((0, 2)))[0] == -1


def test_fixed_vectors_are_the_sequential_generator():
    """The vectorized recurrence against the plain 64-bit LCG, step by step."""
    n, first = 40, 2
    x = (0x9E3779B97F4A7C15 * (first + 1)) % 2**64
    ref = []
    for _ in range(n):
        x = (x * 6364136223846793005 + 1442695040888963407) % 2**64
        ref.append((x >> 11) * 2.0 ** -53 - 0.5)
    ref = np.array(ref)
    np.testing.assert_allclose(fixed_vectors(n, first, 1)[0], ref / np.linalg.norm(ref),
                               rtol=1e-15, atol=0)


def test_fixed_vectors_are_deterministic_unit_and_distinct():
    a = fixed_vectors(500, 0, 3)
    assert np.array_equal(a, fixed_vectors(500, 0, 3))
    assert np.array_equal(a[1:], fixed_vectors(500, 1, 2))
    np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1.0, rtol=1e-14)
    G = a @ a.T
    assert np.abs(G - np.diag(np.diag(G))).max() < 0.2  # far from parallel


def test_orthonormalize_replaces_dependent_rows():
    n = 50
    V = np.zeros((4, n))
    V[0] = np.cos(np.arange(n))
    V[1] = 2.0 * V[0]          # dependent
    V[2] = np.nan              # not finite
    V[3] = np.sin(np.arange(n))
    replaced = orthonormalize_rows(V, 0)
    assert replaced == 2
    np.testing.assert_allclose(V @ V.T, np.eye(4), atol=1e-14)


@pytest.mark.parametrize("tilt", [1e-2, 1e-6])
def test_orthonormalize_keeps_the_span(tilt):
    """A well-conditioned block (Cholesky QR) and an ill-conditioned one (Gram–Schmidt):
    orthonormal rows spanning the same space, the first row's direction kept."""
    n = 60
    V = fixed_vectors(n, 3, 4)
    V[2] = V[1] + tilt * V[2]
    V0 = V.copy()
    assert orthonormalize_rows(V, 0) == 0
    np.testing.assert_allclose(V @ V.T, np.eye(4), atol=1e-14)
    np.testing.assert_allclose(V[0], V0[0] / np.linalg.norm(V0[0]), rtol=0, atol=1e-14)
    P = V.T @ V  # projector on the new span: it reproduces the old rows
    np.testing.assert_allclose(V0 @ P, V0, rtol=0, atol=1e-12)


@pytest.mark.parametrize("n", [80, 200])
def test_warm_start_converges_in_a_few_steps(n):
    A0 = beam_like(n, seed=1)
    A1 = A0 + 1e-3 * (beam_like(n, seed=2) - beam_like(n, seed=3))
    _, V0 = np.linalg.eigh(A0)
    ab = banded(A1, 5)
    lt, _, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    res = warm_eigenpairs(ab, 3, V0[:, :3].T.copy(), (lt, 0.0, neg), norm, TOLERANCE)
    assert res is not None and res.iterations <= 6
    w, V = np.linalg.eigh(A1)
    np.testing.assert_allclose(res.values, w[:3], rtol=0, atol=1e-14 * norm)
    floor = RESIDUAL_FLOOR * norm
    assert np.all(res.residuals <= TOLERANCE * np.maximum(np.abs(res.values), floor))
    np.testing.assert_allclose(np.abs(np.sum(res.vectors * V[:, :3].T, axis=1)), 1.0,
                               rtol=0, atol=1e-10)
    assert res.next_value >= w[3] - 1e-14 * norm  # a guard's Ritz value: above λ_k
    assert res.tau_count == 3 and w[2] < res.tau < w[3]
    assert res.shifts[0] == 0.0


def test_warm_start_past_a_snap_uses_a_low_shift():
    """One eigenvalue far below the others (as past a snap): the origin's factorization
    alone cannot hold it, the low shift does."""
    n = 150
    A = beam_like(n, seed=5)
    A[70, 70] -= 1.0  # one eigenvalue at about −0.26, the rest interlaced above
    w, V = np.linalg.eigh(A)
    assert w[0] < -0.1 and 0 < w[1] < 1e-2, w[:3]
    ab = banded(A, 5)
    lt, _, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert neg == 1
    guess = (V[:, :3] + 1e-4 * fixed_vectors(n, 7, 3).T).T.copy()
    res = warm_eigenpairs(ab, 3, guess, (lt, 0.0, neg), norm, TOLERANCE)
    assert res is not None and len(res.shifts) >= 3  # origin, low shift, τ (and others)
    assert res.shifts[1] < w[0]  # the low shift, certified below the spectrum
    np.testing.assert_allclose(res.values, w[:3], rtol=0, atol=1e-14 * norm)


def test_warm_start_without_a_factor():
    A = beam_like(100, seed=6)
    w, V = np.linalg.eigh(A)
    ab = banded(A, 5)
    res = warm_eigenpairs(ab, 2, V[:, :2].T.copy(), None, band_norm_inf(ab), TOLERANCE)
    assert res is not None
    np.testing.assert_allclose(res.values, w[:2], rtol=0, atol=1e-14 * band_norm_inf(ab))


def test_exact_eigenvectors_further_up_converge_and_are_rejected():
    """A guess of exact eigenvectors further up (as after a crossing, or a guess orthogonal
    to the wanted ones): the iteration converges, to a wrong set; the count at τ says
    so, and :func:`~peelcont.linalg.eigen.certify_lowest` rejects it."""
    from peelcont.linalg.eigen import certify_lowest

    A = beam_like(120, seed=8)
    w, V = np.linalg.eigh(A)
    ab = banded(A, 5)
    lt, _, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    res = warm_eigenpairs(ab, 3, V[:, 3:6].T.copy(), (lt, 0.0, neg), norm, TOLERANCE)
    assert res is not None and res.iterations <= MAX_ITERATIONS
    assert not np.allclose(res.values, w[:3], rtol=0, atol=1e-12 * norm)
    assert res.tau_count > 3
    assert not certify_lowest(ab, res.values, res.residuals, res.next_value, norm,
                              res.tau, res.tau_count, res.tau_growth)


def test_dense_round_trip_of_the_helpers():
    A = beam_like(64, seed=9)
    assert np.array_equal(banded_to_dense(banded(A, 5)), A)


def test_eigen_timing_study_quick():
    """The timing study at its cheap resolution: every warm call converges (no fallback)
    in a few steps and agrees with the cold path to rounding (no timing assertions)."""
    from studies import eigen_timing

    (res,) = eigen_timing.run(quick=True).values()
    assert res["n"] == 901 and res["calls"] == eigen_timing.STEPS_QUICK - 1
    assert res["fallbacks"] == 0 and 1 <= res["steps_max"] <= 6
    assert res["max_diff_rel"] <= 1e-15
    assert res["cold_us"] > 0 and res["warm_us"] > 0
