"""The warm-started block inverse iteration against dense numpy."""

import numpy as np
import pytest

from peelcont.linalg import banded_to_dense
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.start_vectors import fixed_vectors
from peelcont.linalg.subspace import MAX_ITERATIONS, RESIDUAL_FLOOR, warm_eigenpairs
from tests.linalg.matrices import banded, beam_like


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


def test_warm_start_without_afactor5():
    A = beam_like(100, seed=6)
    w, V = np.linalg.eigh(A)
    ab = banded(A, 5)
    res = warm_eigenpairs(ab, 2, V[:, :2].T.copy(), None, band_norm_inf(ab), TOLERANCE)
    assert res is not None
    np.testing.assert_allclose(res.values, w[:2], rtol=0, atol=1e-14 * band_norm_inf(ab))


def test_exact_eigenvectors_further_up_converge_and_are_rejected():
    """A guess of exact eigenvectors further up (as after a crossing, or a guess orthogonal
    to the wanted ones): the iteration converges, to a wrong set; the count at τ says
    so, and :func:`~peelcont.linalg.certify.certify_lowest` rejects it."""
    from peelcont.linalg.certify import certify_lowest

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
    assert res["cold_us"] > 0
    for variant in ("fixed", "kept"):  # fixed guard vectors, and the previous call's
        r = res[variant]
        assert r["fallbacks"] == 0 and 1 <= r["steps_max"] <= 6
        assert r["max_diff_rel"] <= 1e-15
        assert r["warm_us"] > 0

