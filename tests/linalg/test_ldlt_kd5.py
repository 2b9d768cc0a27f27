"""The unrolled kd = 5 LDLᵀ and bordered sweeps against the generic loops and dense numpy."""

import numpy as np
import pytest

from peelcont.linalg.ldlt import (_bordered_scalar_generic, _bordered_scalar5,
                                  _ldlt_factor_generic, ldlt_bordered_scalar,
                                  ldlt_factor_banded, ldlt_factor_bordered_scalar)
from tests.linalg.matrices import banded, random_banded

EPS = np.finfo(float).eps
SIZES = [1, 2, 3, 4, 5, 6, 7, 8, 11, 12, 900]


def spd(n, seed):
    return random_banded(n, 5, seed, shift=40.0)  # diagonally dominant: SPD


def dominant_indefinite(n, seed):
    """Diagonally dominant with diagonal entries of both signs: no pivot gets small (the
    Schur complements stay dominant), about half the eigenvalues negative."""
    A = random_banded(n, 5, seed)
    signs = np.where(np.random.default_rng(seed + 1).random(n) < 0.5, -1.0, 1.0)
    return A + np.diag(40.0 * signs)


def with_garbage_corner(ab):
    """The unused bottom-right triangle of the banded storage filled with nan (ignored)."""
    ab = ab.copy()
    n = ab.shape[1]
    for i in range(ab.shape[0]):
        ab[i, max(n - i, 0):] = np.nan
    return ab


def dense_factor(lt):
    n = lt.shape[0]
    L = np.eye(n)
    for i in range(1, lt.shape[1]):
        for j in range(n - i):
            L[j + i, j] = lt[j, i]
    return L, lt[:, 0].copy()


def assert_same_factorization(got, ref, rtol=1e-12):
    lt, status, norm, neg, zeros, dmin, dmax = got
    lt_r, status_r, norm_r, neg_r, zeros_r, dmin_r, dmax_r = ref
    assert status == status_r
    if status == -2:
        return
    assert norm == pytest.approx(norm_r, rel=1e-15)
    if status != -1:
        return
    assert neg == neg_r
    np.testing.assert_array_equal(zeros, zeros_r)
    assert dmin == pytest.approx(dmin_r, rel=rtol)
    assert dmax == pytest.approx(dmax_r, rel=rtol)
    scale = np.abs(lt_r).max(axis=0)
    np.testing.assert_allclose(lt, lt_r, rtol=rtol, atol=1e-14 * scale.max())


@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("kind", ["spd", "indefinite"])
def test_factor_matches_generic_and_dense(n, kind):
    A = spd(n, n) if kind == "spd" else dominant_indefinite(n, n)
    ab = with_garbage_corner(banded(A, 5))
    got = ldlt_factor_banded(ab, 1e8)
    assert_same_factorization(got, _ldlt_factor_generic(ab, 1e8))
    lt, status, norm, neg, zeros, dmin, dmax = got
    assert status == -1 and zeros.size == 0
    assert lt.shape == (n, 6)
    # the layout: entries below the end of the matrix are zero
    for j in range(max(n - 5, 0), n):
        assert np.all(lt[j, n - j:] == 0.0)
    L, d = dense_factor(lt)
    np.testing.assert_allclose(L @ np.diag(d) @ L.T, A, rtol=0,
                               atol=50 * EPS * np.abs(A).sum(1).max())
    assert norm == pytest.approx(np.abs(A).sum(1).max(), rel=1e-14)
    w = np.linalg.eigvalsh(A)
    assert neg == np.count_nonzero(w < 0)
    if kind == "indefinite" and n == 900:
        assert 300 < neg < 600
    assert dmin == pytest.approx(np.abs(d).min()) and dmax == pytest.approx(np.abs(d).max())


def reference_ldlt(A, growth_rel, kd=5):
    """Dense right-looking LDLᵀ in numpy with the growth rule of the kernels: status (-1
    or the breakdown column), L, d."""
    n = A.shape[0]
    S = A.copy()
    norm = np.abs(A).sum(1).max()
    limit = growth_rel * max(norm, np.finfo(float).tiny)
    L = np.eye(n)
    for j in range(n):
        m = min(kd, n - 1 - j)
        dj = S[j, j]
        w = S[j + 1:j + 1 + m, j].copy()
        if m == 0 or not np.any(w != 0.0):
            continue
        if dj == 0.0:
            return j, None, None
        with np.errstate(over="ignore", invalid="ignore"):
            l = w * (1.0 / dj)
            if not np.all(np.abs(w * l)[w != 0.0] <= limit):
                return j, None, None
        S[j + 1:j + 1 + m, j + 1:j + 1 + m] -= np.outer(l, w)
        L[j + 1:j + 1 + m, j] = l
    return -1, L, np.diag(S).copy()


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("n", [9, 60, 900])
@pytest.mark.parametrize("growth", [1e8, 10.0, 1.0, 0.3])
def test_general_indefinite_matches_generic_and_reference(n, seed, growth):
    """Random indefinite bands, not dominant: pivots of any size, and with the smaller
    growth bounds a breakdown at some column; both paths and the numpy reference agree on
    it, and a success reconstructs K with the right inertia."""
    A = random_banded(n, 5, 100 * n + seed, shift=0.5 * seed - 1.0)
    ab = banded(A, 5)
    got = ldlt_factor_banded(ab, growth)
    assert_same_factorization(got, _ldlt_factor_generic(ab, growth), rtol=1e-9)
    lt, status, norm, neg = got[:4]
    status_ref, L_ref, d_ref = reference_ldlt(A, growth)
    assert status == status_ref
    if status == -1:
        L, d = dense_factor(lt)
        np.testing.assert_allclose(d, d_ref, rtol=1e-8, atol=1e-10 * norm)
        np.testing.assert_allclose(L, L_ref, rtol=1e-8, atol=1e-10)
        growth_seen = max(1.0, np.max(np.abs(L) ** 2 * np.abs(d)[None, :]) / norm)
        np.testing.assert_allclose(L @ np.diag(d) @ L.T, A, rtol=0,
                                   atol=100 * EPS * growth_seen * norm)
        w = np.linalg.eigvalsh(A)
        if np.abs(w).min() > 1e-8 * norm:
            assert neg == np.count_nonzero(w < 0)


@pytest.mark.parametrize("n", [3, 6, 7, 12, 900])
@pytest.mark.parametrize("where", ["first", "middle", "tail", "last"])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_entry(n, where, value):
    A = spd(n, 3)
    ab = banded(A, 5)
    j = {"first": 0, "middle": n // 2, "tail": max(n - 3, 0), "last": n - 1}[where]
    i = min(2, n - 1 - j)
    ab[i, j] = value
    assert ldlt_factor_banded(ab, 1e8)[1] == -2
    assert _ldlt_factor_generic(ab, 1e8)[1] == -2
    out = ldlt_factor_bordered_scalar(ab, 1e8, np.ones(n), np.ones(n), 1.0, np.ones(n), 0.0,
                                      1e-4)
    assert out[1] == -2 and not out[7]


def test_non_finite_entry_beats_an_earlier_breakdown():
    A = spd(900, 4)
    A[10, :] = A[:, 10] = 0.0
    A[11, 10] = A[10, 11] = 1.0  # zero pivot with something to eliminate: breakdown at 10
    ab = banded(A, 5)
    assert ldlt_factor_banded(ab, 1e8)[1] == 10
    ab[3, 700] = np.nan
    assert ldlt_factor_banded(ab, 1e8)[1] == -2


def decouple(A, j):
    """Row and column j of A set to zero: an exactly zero pivot, nothing to eliminate."""
    A = A.copy()
    A[j, :] = 0.0
    A[:, j] = 0.0
    return A


@pytest.mark.parametrize("n,j,below", [(900, 0, 1), (900, 17, 1), (900, 17, 5), (900, 500, 3),
                                       (900, 895, 1), (900, 897, 2), (900, 898, 1),
                                       (7, 0, 5), (7, 1, 4), (7, 4, 2), (12, 6, 5),
                                       (4, 1, 2)])
def test_zero_pivot_with_entry_below_breaks_down_at_its_column(n, j, below):
    A = decouple(spd(n, 5), j)
    A[j + below, j] = A[j, j + below] = 0.7
    ab = banded(A, 5)
    got = ldlt_factor_banded(ab, 1e8)
    assert got[1] == j
    assert _ldlt_factor_generic(ab, 1e8)[1] == j
    out = ldlt_factor_bordered_scalar(ab, 1e8, np.ones(n), np.ones(n), 1.0, np.ones(n), 0.0,
                                      1e-4)
    assert out[1] == j and not out[7]


@pytest.mark.parametrize("n,j", [(900, 33), (900, 896), (10, 2), (6, 0)])
@pytest.mark.parametrize("pivot", [1e-20, -1e-20, 1e-310])
def test_tiny_pivot_with_entry_below_breaks_down_at_its_column(n, j, pivot):
    """w² / |d| beyond 1e8 ‖K‖∞; with d subnormal, 1 / d overflows."""
    A = decouple(spd(n, 6), j)
    A[j, j] = pivot
    A[j + 1, j] = A[j, j + 1] = 1e-3
    ab = banded(A, 5)
    assert ldlt_factor_banded(ab, 1e8)[1] == j
    assert _ldlt_factor_generic(ab, 1e8)[1] == j
    assert ldlt_factor_banded(ab, 1e30)[1] == _ldlt_factor_generic(ab, 1e30)[1]


@pytest.mark.parametrize("n,js", [(900, [0]), (900, [40, 41]), (900, [250, 896]),
                                  (900, [899]), (900, [895, 897, 899]), (6, [0, 5]),
                                  (7, [3]), (5, [2]), (1, [0])])
def test_exactly_zero_decoupled_pivot_is_regularized(n, js):
    A = dominant_indefinite(n, 7)
    for j in js:
        A = decouple(A, j)
    ab = banded(A, 5)
    got = ldlt_factor_banded(ab, 1e8)
    assert_same_factorization(got, _ldlt_factor_generic(ab, 1e8))
    lt, status, norm, neg, zeros, dmin, dmax = got
    assert status == -1
    np.testing.assert_array_equal(zeros, js)
    norm_dense = np.abs(A).sum(1).max()
    tiny = EPS * (norm_dense if norm_dense > 0 else 1.0)
    for j in js:
        assert lt[j, 0] == pytest.approx(tiny, rel=1e-14)
        assert np.all(lt[j, 1:] == 0.0)
    assert dmin == pytest.approx(tiny, rel=1e-14)
    L, d = dense_factor(lt)
    Areg = A.copy()
    Areg[js, js] = lt[js, 0]
    np.testing.assert_allclose(L @ np.diag(d) @ L.T, Areg, rtol=0, atol=50 * EPS * norm_dense)
    w = np.linalg.eigvalsh(A)
    assert neg == np.count_nonzero(w < -1e-12 * max(norm_dense, 1.0))


def test_zero_matrix():
    for n in (3, 900):
        ab = np.zeros((6, n))
        got = ldlt_factor_banded(ab, 1e8)
        assert_same_factorization(got, _ldlt_factor_generic(ab, 1e8))
        lt, status, norm, neg, zeros, dmin, dmax = got
        assert status == -1 and norm == 0.0 and neg == 0 and zeros.size == n
        assert np.all(lt[:, 0] == EPS) and dmin == dmax == EPS


@pytest.mark.parametrize("growth", [np.inf, 0.0, -1.0, np.nan, 1e-300])
@pytest.mark.parametrize("n", [8, 900])
def test_unusual_growth_bounds_match_generic(growth, n):
    for A in (spd(n, 8), np.diag(np.arange(1.0, n + 1)), decouple(spd(n, 8), n // 2)):
        ab = banded(A, 5)
        assert_same_factorization(ldlt_factor_banded(ab, growth),
                                  _ldlt_factor_generic(ab, growth))


def test_fortran_ordered_and_strided_input():
    A = dominant_indefinite(900, 9)
    ab = banded(A, 5)
    ref = _ldlt_factor_generic(ab, 1e8)
    assert_same_factorization(ldlt_factor_banded(np.asfortranarray(ab), 1e8), ref)
    wide = np.zeros((6, 1800))
    wide[:, ::2] = ab
    assert_same_factorization(ldlt_factor_banded(wide[:, ::2], 1e8), ref)


def dense_bordered(A, b, c, e, f, g):
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A
    M[:n, n] = b
    M[n, :n] = c
    M[n, n] = e
    sol = np.linalg.solve(M, np.append(f, g))
    cond = np.abs(M).sum(0).max() * np.abs(np.linalg.inv(M)).sum(0).max()  # κ₁
    return sol[:n], sol[n], int(np.linalg.slogdet(M)[0]), cond


@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("kind", ["spd", "indefinite"])
def test_bordered_matches_generic_and_dense(n, kind):
    A = spd(n, 20 + n) if kind == "spd" else dominant_indefinite(n, 20 + n)
    rng = np.random.default_rng(n)
    b, c, f = rng.standard_normal((3, n))
    e, g = 0.3, -1.2
    lt = ldlt_factor_banded(banded(A, 5), 1e8)[0]
    x, y, sign, rc = ldlt_bordered_scalar(lt, b, c, e, f, g)
    x5, y5, sign5, rc5 = _bordered_scalar5(lt, b, c, e, f, g)[:4]
    assert np.array_equal(x, x5) and y == y5 and (sign, rc) == (sign5, rc5)
    xg, yg, signg, rcg = _bordered_scalar_generic(lt, b, c, e, f, g)[:4]
    scale = np.abs(xg).max()
    np.testing.assert_allclose(x, xg, rtol=0, atol=1e-13 * scale)
    assert y == pytest.approx(yg, rel=1e-12, abs=1e-13 * scale)
    assert sign == signg
    assert rc == pytest.approx(rcg, rel=1e-10)
    xd, yd, signd, cond = dense_bordered(A, b, c, e, f, g)
    tol = 1e-14 * cond * max(np.abs(xd).max(), abs(yd))
    np.testing.assert_allclose(x, xd, rtol=0, atol=tol)
    assert y == pytest.approx(yd, abs=tol)
    assert sign == signd
    for arr in (b, c, f):  # inputs untouched
        assert np.all(np.isfinite(arr))


@pytest.mark.parametrize("n", [6, 7, 900])
def test_fused_factor_and_bordered(n):
    A = dominant_indefinite(n, 30 + n)
    ab = banded(A, 5)
    rng = np.random.default_rng(n + 1)
    b, c, f = rng.standard_normal((3, n))
    before = ab.copy(), b.copy(), c.copy(), f.copy()
    out = ldlt_factor_bordered_scalar(ab, 1e8, b, c, 0.3, f, 0.0, 1e-4)
    lt, status, norm, neg, zeros, dmin, dmax, solved, x, y, sign, rc, finite = out[:13]
    assert status == -1 and solved and finite
    assert_same_factorization(out[:7], _ldlt_factor_generic(ab, 1e8))
    xd, yd, signd, cond = dense_bordered(A, b, c, 0.3, f, 0.0)
    tol = 1e-14 * cond * max(np.abs(xd).max(), abs(yd))
    np.testing.assert_allclose(x, xd, rtol=0, atol=tol)
    assert y == pytest.approx(yd, abs=tol) and sign == signd
    for arr, arr0 in zip((ab, b, c, f), before):
        np.testing.assert_array_equal(arr, arr0)
    # a regularized pivot or a small pivot ratio: no fused solve
    assert not ldlt_factor_bordered_scalar(banded(decouple(A, n // 2), 5), 1e8, b, c, 0.3, f,
                                           0.0, 1e-4)[7]
    assert not ldlt_factor_bordered_scalar(ab, 1e8, b, c, 0.3, f, 0.0, 1.0)[7]


@pytest.mark.parametrize("kd", [5, 3])
@pytest.mark.parametrize("n", [6, 7, 40, 900])
@pytest.mark.parametrize("kind", ["spd", "indefinite"])
def test_unit_corner_from_a_kept_forward_sweep_is_the_full_solve(kd, n, kind):
    """The tangent from the corrector's kept forward sweep (solve_unit_corner) equals
    the separate bordered solve for [0; 1] bit for bit, and the dense solve to its
    conditioning."""
    from peelcont.linalg.bordered import (factor_solve_bordered, solve_bordered,
                                          solve_unit_corner)

    A = spd(n, 20 + n) if kind == "spd" else dominant_indefinite(n, 20 + n)
    if kd < 5:  # the same matrix cut to a narrower band
        A = np.where(np.abs(np.subtract.outer(np.arange(n), np.arange(n))) <= kd, A, 0.0)
    rng = np.random.default_rng(n + kd)
    b, c, f = rng.standard_normal((3, n))
    fact, sol = factor_solve_bordered(banded(A, kd), b, c, 0.3, f, -0.7)
    u = solve_unit_corner(fact, sol)
    assert u is not None
    ref = solve_bordered(fact, b, c, 0.3, np.zeros(n), 1.0)
    assert np.array_equal(u.x, ref.x) and np.array_equal(u.y, ref.y)
    assert (u.det_sign, u.rcond, u.finite, u.deflated) == (ref.det_sign, ref.rcond, True, 0)
    xd, yd, signd, cond = dense_bordered(A, b, c, 0.3, np.zeros(n), 1.0)
    tol = 1e-14 * cond * max(np.abs(xd).max(), abs(yd))
    np.testing.assert_allclose(u.x, xd, rtol=0, atol=tol)
    assert u.det_sign == signd


def test_unit_corner_needs_the_fused_solve():
    """No kept forward sweep (a deflated or generic solve): None, solve in full."""
    from peelcont.linalg.bordered import (factor_solve_bordered, solve_bordered,
                                          solve_unit_corner)
    from peelcont.linalg.factorization import factor_symmetric_banded

    n = 40
    A = spd(n, 60)
    b, c, f = np.random.default_rng(1).standard_normal((3, n))
    fact = factor_symmetric_banded(banded(A, 5))
    assert solve_unit_corner(fact, solve_bordered(fact, b, c, 0.3, f, 0.0)) is None
    fact, sol = factor_solve_bordered(banded(A, 5), b, c, 0.3, f, 0.0, method="bed")
    assert solve_unit_corner(fact, sol) is None
