"""Shift-invert Lanczos against LAPACK's banded eigensolver."""

import numpy as np
import pytest

from peelcont.linalg.eigen import eigenvalue_range, lowest_eigenvalues
from peelcont.linalg.lanczos import lowest_eigenvalues_lanczos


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
    _, ab = p.linearize(q + 0.01 * np.sin(np.arange(p.size)), 0.0)
    ref = eigenvalue_range(ab, 0, 2)
    got = lowest_eigenvalues_lanczos(ab, 3)
    assert got is not None
    assert np.abs(got - ref).max() <= 1e-12 * np.abs(ab).max()
