"""Shift-invert Lanczos against LAPACK's banded eigensolver."""

import numpy as np
import pytest

from peelcont.linalg import banded_matvec
from peelcont.linalg.eigen import eigenvalue_range, lowest_eigenvalues
from peelcont.linalg.lanczos import (certified_shift, lanczos_eigenpairs,
                                     lowest_eigenvalues_lanczos)


def random_banded(rng, n, kd, shift):
    ab = rng.standard_normal((kd + 1, n))
    ab[0] = np.abs(ab[0]) * 3 + shift
    return ab


@pytest.mark.parametrize("shift", [2.0, 0.0, -1.5])   # definite, near-singular, indefinite
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lanczos_matches_lapack(seed, shift):
    rng = np.random.default_rng(seed)
    ab = random_banded(rng, 400, 5, shift)
    for k in (1, 3):
        ref = eigenvalue_range(ab, 0, k - 1)
        got = lowest_eigenvalues_lanczos(ab, k)
        if got is None:          # allowed, the caller falls back; but say how often
            pytest.skip("Lanczos did not converge on this random spectrum")
        assert np.abs(got - ref).max() <= 1e-10 * np.abs(ab).max()
        assert np.array_equal(lowest_eigenvalues(ab, k), got)


def test_lanczos_is_deterministic():
    ab = random_banded(np.random.default_rng(5), 300, 5, 0.5)
    a = lowest_eigenvalues_lanczos(ab, 3)
    b = lowest_eigenvalues_lanczos(ab.copy(), 3)
    assert a is not None and np.array_equal(a, b)


def test_gecko_tangent_eigenvalues():
    from peelcont.model import PeelingProblem
    from peelcont.scene import load_scene

    p = PeelingProblem(load_scene("gecko"))
    q, lam = p.initial_state()
    ab = p.linearize(q + 0.01 * np.sin(np.arange(p.size)), 0.0).tangent
    ref = eigenvalue_range(ab, 0, 2)
    got = lowest_eigenvalues_lanczos(ab, 3)
    assert got is not None
    assert np.abs(got - ref).max() <= 1e-12 * np.abs(ab).max()


@pytest.mark.parametrize("shift", [2.0, -1.5])
def test_lanczos_eigenpairs_vectors_and_bound(shift):
    rng = np.random.default_rng(3)
    ab = random_banded(rng, 300, 5, shift)
    lt, sigma, found = certified_shift(ab, False)
    assert found
    values, vectors, next_value, ok = lanczos_eigenpairs(lt, sigma, 3)
    if not ok:
        pytest.skip("Lanczos did not converge on this random spectrum")
    ref = eigenvalue_range(ab, 0, 3)
    np.testing.assert_allclose(values, ref[:3], rtol=0, atol=1e-10 * np.abs(ab).max())
    np.testing.assert_allclose(vectors @ vectors.T, np.eye(3), rtol=0, atol=1e-12)
    assert next_value >= ref[3] - 1e-10 * np.abs(ab).max()  # interlacing: an upper bound
    res = np.linalg.norm(banded_matvec(ab, vectors.T).T - values[:, None] * vectors, axis=1)
    assert np.all(res <= 1e-4 * np.abs(ab).max())


def test_certified_shift_can_skip_a_known_failure():
    ab = random_banded(np.random.default_rng(4), 200, 5, -1.0)  # indefinite
    a = certified_shift(ab, False)
    b = certified_shift(ab, True)
    assert a[2] and b[2] and a[1] == b[1] and np.array_equal(a[0], b[0])
    assert a[1] < eigenvalue_range(ab, 0, 0)[0]


def test_orthogonalize_is_a_lanczos_step_with_full_reorthogonalization():
    """α, β and v_{m+1} of one step against their definitions, on a nearly dependent x
    (the reorthogonalization must remove what the three-term recurrence leaves)."""
    from peelcont.linalg.lanczos import _orthogonalize

    n, m = 80, 6
    rng = np.random.default_rng(4)
    V = np.zeros((m + 2, n))
    V[:m + 1] = np.linalg.qr(rng.standard_normal((n, m + 1)))[0].T
    beta = np.zeros(m + 2)
    beta[m] = 0.3
    x = V[:m + 1].T @ rng.standard_normal(m + 1) + 1e-9 * rng.standard_normal(n)
    x0 = x.copy()
    a, b = _orthogonalize(V, m, beta, x)
    assert a == pytest.approx(V[m] @ x0, rel=1e-14)
    r = x0 - V[:m + 1].T @ (V[:m + 1] @ x0)  # the part orthogonal to v_0..v_m
    assert b == pytest.approx(np.linalg.norm(r), rel=1e-5)
    np.testing.assert_allclose(V[:m + 2] @ V[:m + 2].T, np.eye(m + 2), rtol=0, atol=1e-12)
    np.testing.assert_allclose(V[m + 1], r / np.linalg.norm(r), rtol=0, atol=1e-5)
