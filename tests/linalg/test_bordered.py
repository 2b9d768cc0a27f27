"""Bordered solves at, next to and far from an exact fold, against dense LAPACK solves.

The fold case is the one that matters: K exactly singular (a free-free chain, pivots
1, ..., 1, 0) while the bordered matrix [[K, b], [cᵀ, d]] is nonsingular. Plain block
elimination divides by the zero pivot; the deflated variants must stay accurate.
"""

import numpy as np
import pytest

from peelcont.linalg import factor_symmetric_banded, solve_bordered
from tests.linalg.matrices import banded, free_free_laplacian, random_banded

METHODS = ["deflated", "bed", "elimination"]
ROBUST = ["deflated", "bed"]


def _system(A, seed, d=0.0):
    n = A.shape[0]
    rng = np.random.default_rng(seed)
    b, c, f = rng.standard_normal((3, n))
    g = 0.7
    M = np.block([[A, b[:, None]], [c[None, :], np.array([[d]])]])
    return b, c, d, f, g, M, np.linalg.solve(M, np.r_[f, g])


def _relerr(sol, exact):
    return np.abs(np.r_[sol.x, sol.y] - exact).max() / np.abs(exact).max()


@pytest.mark.parametrize("factor", ["auto", "lu"])
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("n,kd,shift", [(30, 2, 5.0), (60, 5, 0.3), (1, 0, 2.0)])
def test_regular_systems(method, factor, n, kd, shift):
    A = random_banded(n, kd, seed=n, shift=shift)
    fact = factor_symmetric_banded(banded(A, kd), method=factor)
    b, c, d, f, g, M, exact = _system(A, 1, d=0.4)
    sol = solve_bordered(fact, b, c, d, f, g, method=method)
    assert _relerr(sol, exact) < 1e-12 * np.linalg.cond(M)
    assert sol.det_sign == np.sign(np.linalg.det(M))


@pytest.mark.parametrize("factor", ["auto", "lu"])
@pytest.mark.parametrize("method", ROBUST)
@pytest.mark.parametrize("mu", [0.0, 1e-15, 1e-13, 1e-11, 1e-9, 1e-6, 1e-3])
def test_fold_fallback_stays_accurate(method, factor, mu):
    n = 60
    A = free_free_laplacian(n) + mu * np.eye(n)
    fact = factor_symmetric_banded(banded(A, 1), method=factor)
    b, c, d, f, g, M, exact = _system(A, 5)
    sol = solve_bordered(fact, b, c, d, f, g, method=method)
    # cond(M) ~ 3e4 here: every variant must be at the level of a dense LU solve
    assert _relerr(sol, exact) < 1e-15 * np.linalg.cond(M) * 10
    assert sol.det_sign == np.sign(np.linalg.det(M))
    assert not sol.singular


def test_plain_elimination_is_wrong_at_exact_fold_and_loses_digits_next_to_it():
    n = 60
    A = free_free_laplacian(n)
    b, c, d, f, g, M, exact = _system(A, 5)
    sol = solve_bordered(factor_symmetric_banded(banded(A, 1)), b, c, d, f, g,
                         method="elimination")
    assert _relerr(sol, exact) > 1e-3  # the regularized zero pivot dominates
    A = A + 1e-12 * np.eye(n)
    b, c, d, f, g, M, exact = _system(A, 5)
    sol = solve_bordered(factor_symmetric_banded(banded(A, 1)), b, c, d, f, g,
                         method="elimination")
    assert _relerr(sol, exact) > 1e-9  # what the deflation is for


def test_exact_fold_deflates_the_zero_pivot():
    A = free_free_laplacian(10)
    b, c, d, f, g, M, exact = _system(A, 2)
    sol = solve_bordered(factor_symmetric_banded(banded(A, 1)), b, c, d, f, g)
    assert sol.deflated == 1 and sol.method == "deflated"


def test_singular_bordered_matrix_is_reported():
    # the border row orthogonal to the null vector of [K b]: M singular
    A = free_free_laplacian(8)
    b = np.zeros(8)
    c = np.zeros(8)
    sol = solve_bordered(factor_symmetric_banded(banded(A, 1)), b, c, 1.0, np.ones(8), 0.0)
    assert sol.singular


def test_wider_border():
    A = random_banded(25, 3, 4, 0.5)
    rng = np.random.default_rng(0)
    B, C = rng.standard_normal((2, 25, 2))
    E = np.array([[0.3, 0.1], [-0.2, 0.5]])
    f, g = rng.standard_normal(25), np.array([1.0, -1.0])
    M = np.block([[A, B], [C.T, E]])
    exact = np.linalg.solve(M, np.r_[f, g])
    fact = factor_symmetric_banded(banded(A, 3))
    for method in METHODS:
        sol = solve_bordered(fact, B, C, E, f, g, method=method)
        np.testing.assert_allclose(np.r_[sol.x, sol.y], exact, rtol=0, atol=1e-11)
        assert sol.det_sign == np.sign(np.linalg.det(M))


@pytest.mark.parametrize("mu", [0.0, 1e-15, 1e-12])
def test_unit_corner_from_a_deflated_solve_is_the_full_solve(mu):
    """Next to and at a fold the corrector's solve is deflated; the tangent's solve of the
    same matrix for [0; 1] from its Deflation (solve_unit_corner) is the separate full
    solve bit for bit (refinement included), and the dense solve to its conditioning."""
    from peelcont.linalg.bordered import solve_unit_corner

    n = 60
    A = free_free_laplacian(n) + mu * np.eye(n)
    fact = factor_symmetric_banded(banded(A, 1))
    b, c, d, f, g, M, _ = _system(A, 7)
    sol = solve_bordered(fact, b, c, d, f, g)
    u = solve_unit_corner(fact, sol)
    ref = solve_bordered(fact, b, c, d, np.zeros(n), 1.0)
    assert ref.deflated == 1 and sol.deflation is not None
    assert u is not None and u.deflated == ref.deflated
    assert np.array_equal(u.x, ref.x) and np.array_equal(u.y, ref.y)
    assert (u.det_sign, u.rcond) == (ref.det_sign, ref.rcond)
    exact = np.linalg.solve(M, np.r_[np.zeros(n), 1.0])
    assert _relerr(u, exact) < 1e-15 * np.linalg.cond(M) * 10
    assert u.det_sign == np.sign(np.linalg.det(M))


def test_a_small_pivot_above_the_deflation_threshold_is_solved_in_full():
    """Between the deflation threshold and REFINE_BELOW the solve is fused and refined,
    and keeps nothing to reuse: the tangent is solved in full (None)."""
    from peelcont.linalg.bordered import solve_unit_corner

    n = 60
    A = free_free_laplacian(n) + 1e-6 * np.eye(n)
    fact = factor_symmetric_banded(banded(A, 1))
    b, c, d, f, g, _, _ = _system(A, 7)
    sol = solve_bordered(fact, b, c, d, f, g)
    assert sol.deflated == 0 and sol.deflation is None
    assert solve_unit_corner(fact, sol) is None


def test_a_deflated_solve_for_another_right_hand_side_reuses_its_sweeps():
    """The refinement of a deflated solve corrects with the solve's own Deflation: the
    same numbers as the full solve of the residual (tested through a second solve of
    the same matrix with another right-hand side)."""
    from peelcont.linalg.bordered import _deflated_ldlt, _deflated_solve

    n = 40
    A = free_free_laplacian(n)
    fact = factor_symmetric_banded(banded(A, 1))
    b, c, d, f, g, _, _ = _system(A, 3)
    B, C, E = b[:, None], c[:, None], np.array([[d]])
    first = _deflated_ldlt(fact, B, C, E, f, np.array([g]), 1, 1e-8)
    assert first.deflation is not None
    f2 = np.random.default_rng(9).standard_normal(n)
    again = _deflated_solve(fact, first.deflation, fact.forward(f2.reshape(-1, 1))[:, 0],
                            np.array([-0.3]))
    full = _deflated_ldlt(fact, B, C, E, f2, np.array([-0.3]), 1, 1e-8)
    assert np.array_equal(again.x, full.x) and np.array_equal(again.y, full.y)
    assert (again.det_sign, again.rcond, again.deflated) == (full.det_sign, full.rcond,
                                                             full.deflated)
