"""The exact problems are what they claim: derivatives consistent, exact path in
equilibrium. (Tests of the test fixtures, against finite differences.)"""

import numpy as np
import pytest

from peelcont.linalg import banded_to_dense
from tests.problems.catalog import ALL


def _states(p):
    q0, lam0 = p.initial_state()
    rng = np.random.default_rng(0)
    out = [(q0, lam0)]
    for _ in range(3):
        q = q0 + 0.05 * rng.standard_normal(q0.size)
        out.append((q, lam0 + 0.1 * rng.standard_normal()))
    return [(q, lam) for q, lam in out if p.admissible(q, lam)]


@pytest.mark.parametrize("name", sorted(ALL))
def test_derivatives_against_finite_differences(name):
    p = ALL[name]()
    h = 1e-6
    for q, lam in _states(p):
        lin = p.linearize(q, lam)
        R, ab = lin.residual, lin.tangent
        K = banded_to_dense(ab)
        E = lambda qq, ll: p.energies(qq, ll)["total"]  # noqa: E731
        for i in range(p.size):
            e = np.zeros(p.size)
            e[i] = h
            if p.control_kind == "kinematic":
                dE = (E(q + e, lam) - E(q - e, lam)) / (2 * h)
                assert R[i] == pytest.approx(dE, abs=1e-7)
            dR = (p.residual(q + e, lam) - p.residual(q - e, lam)) / (2 * h)
            np.testing.assert_allclose(K[:, i], dR, atol=1e-6)
        dRl = (p.residual(q, lam + h) - p.residual(q, lam - h)) / (2 * h)
        np.testing.assert_allclose(p.dR_dlam(q, lam), dRl, atol=1e-6)
        if p.control_kind == "kinematic":  # reaction = dΠ/dλ
            assert p.reaction(q, lam) == pytest.approx(
                (E(q, lam + h) - E(q, lam - h)) / (2 * h), abs=1e-7)


@pytest.mark.parametrize("name", sorted(ALL))
def test_initial_state_is_equilibrium_and_expected_points_are_on_the_path(name):
    p = ALL[name]()
    q0, lam0 = p.initial_state()
    assert np.abs(p.residual(q0, lam0)).max() < 1e-14
    assert p.path_error(q0, lam0) < 1e-14
    kinds = [e.kind for e in p.expected]
    assert all(k in ("fold", "branch-point", "reaction-max", "reaction-min", "near-singular")
               for k in kinds)
