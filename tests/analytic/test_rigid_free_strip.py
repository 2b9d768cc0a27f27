"""Free rigid strip (S8b): its branch from u = 0 and the peak force P∞,free."""

import numpy as np
import pytest
from scipy.integrate import quad

from peelcont.analytic import (
    equilibrium_gap,
    free_strip_branch,
    rigid_free_rotation,
    rigid_free_strip,
    traction,
)

from .theory_values import assert_matches_theory

GECKO = dict(length=200.0, adhesive_length=150.0)


@pytest.fixture(scope="module")
def peak():
    return rigid_free_strip(**GECKO)


@pytest.fixture(scope="module")
def branch():
    return free_strip_branch(**GECKO)


@pytest.mark.parametrize("field, stated", [("force", "5.529"), ("u", "0.133"),
                                           ("v", "-0.028")])
def test_peak_matches_theory(peak, field, stated):
    """docs/theory.md §6 / (S8b): 5.529 N/m at u ≈ 0.133 nm, v ≈ −0.028 nm."""
    assert_matches_theory(getattr(peak, field), stated, approximate=True)


def test_peak_geometry(peak):
    assert peak.u == pytest.approx(peak.v + peak.angle * GECKO["length"], rel=1e-14)
    assert peak.v < 0 < peak.angle


def _integrals(state):
    """∫T dx and ∫T (L − x) dx of (S8b) by adaptive quadrature."""
    r_eq, L, Lc = equilibrium_gap(), GECKO["length"], GECKO["adhesive_length"]

    def t(x):
        return traction(r_eq + state.v + state.angle * x)

    points = [d / state.angle for d in (0.01, 0.1, 1.0) if d / state.angle < Lc]
    opts = dict(points=points or None, limit=400)
    force = quad(t, 0.0, Lc, epsabs=0, epsrel=1e-11, **opts)[0]
    scale = quad(lambda x: abs(t(x)) * (L - x), 0.0, Lc, epsabs=0, epsrel=1e-6, **opts)[0]
    # the moment vanishes at equilibrium: ask for an absolute tolerance
    moment = quad(lambda x: t(x) * (L - x), 0.0, Lc, epsabs=1e-11 * scale, epsrel=0, **opts)[0]
    return force, moment, scale


@pytest.mark.parametrize("index", [0, 10, 25, 30, 40, 60])
def test_branch_states_are_equilibria(branch, index):
    state = branch[index]
    force, moment, scale = _integrals(state)
    assert abs(moment) < 1e-9 * scale
    assert state.force == pytest.approx(-force, rel=1e-9)


def test_branch_starts_at_rest_and_peaks_once(branch, peak):
    first = branch[0]
    assert first.u < 1e-3 and first.force < 1e-2
    forces = np.array([s.force for s in branch])
    us = np.array([s.u for s in branch])
    assert np.all(np.diff(us) > 0)
    assert np.all(np.array([s.v for s in branch]) < 0)
    k = int(np.argmax(forces))
    assert np.all(np.diff(forces[: k + 1]) > 0) and np.all(np.diff(forces[k:]) < 0)
    assert forces.max() <= peak.force * (1 + 1e-12)


def test_below_hinged_strip(peak):
    """Freeing the left corner lowers the peak below P∞,2 (S8), which assumes v = 0."""
    hinged = rigid_free_rotation(height=10.0, **GECKO)
    assert peak.force < hinged.force


@pytest.mark.parametrize("gamma", [0.1, 10.0])
def test_scales_with_hamaker(peak, gamma):
    scaled = rigid_free_strip(**GECKO, hamaker=0.1 * gamma)
    assert scaled.force == pytest.approx(gamma * peak.force, rel=1e-9)
    assert scaled.u == pytest.approx(peak.u, rel=1e-6)
    assert scaled.v == pytest.approx(peak.v, rel=1e-6)


def test_rejects_unordered_angles():
    with pytest.raises(ValueError):
        free_strip_branch(**GECKO, alphas=[1e-3, 1e-4])
