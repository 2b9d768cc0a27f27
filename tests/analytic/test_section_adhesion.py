"""Inclined section (S6, §5): W, F and M_c against direct quadrature of their integrals.

The references integrate through the thickness in 30 digits: W = ∫ T(r_M + ξc) dξ,
F = −∂W/∂r_M = ∫ B(r_M + ξc) dξ and M_c = −∂W/∂θ = −sin θ ∫ ξ B(r_M + ξc) dξ,
so they share nothing with the closed forms or the series under test.
"""

import math

import mpmath as mp
import numpy as np
import pytest

from peelcont.analytic import section_adhesion, traction, traction_derivative
from peelcont.analytic.section_adhesion import SERIES_THRESHOLD


def _reference(r_m, theta, h):
    mp.mp.dps = 30
    a, r0 = mp.mpf("0.1"), mp.mpf("0.4")
    r_m, theta, h = mp.mpf(r_m), mp.mpf(theta), mp.mpf(h)
    c = mp.cos(theta)

    def t(r):
        return a / (2 * mp.pi * r0**3) * ((r0 / r) ** 9 / 45 - (r0 / r) ** 3 / 3)

    def b(r):
        return a / (2 * mp.pi * r0**4) * ((r0 / r) ** 10 / 5 - (r0 / r) ** 4)

    nodes = [-h / 2, 0, h / 2]
    energy = mp.quad(lambda xi: t(r_m + xi * c), nodes)
    force = mp.quad(lambda xi: b(r_m + xi * c), nodes)
    moment = -mp.sin(theta) * mp.quad(lambda xi: xi * b(r_m + xi * c), nodes)
    return float(energy), float(force), float(moment)


def _theta_at(rho, r_m, h):
    """Rotation at which ρ = h|cos θ| / (2 r_M) takes the value ``rho``."""
    return math.acos(2.0 * rho * r_m / h)


CASES = [
    # (r_M, θ, h): flat, tilted, near vertical on both sides of the series switch,
    # exactly vertical, past vertical, thin and thick sections
    (5.2547, 0.0, 10.0),
    (5.3, 5e-4, 10.0),
    (5.6, 0.3, 10.0),
    (6.0, 1.2, 10.0),
    (6.0, _theta_at(1.5 * SERIES_THRESHOLD, 6.0, 10.0), 10.0),
    (6.0, _theta_at(0.7 * SERIES_THRESHOLD, 6.0, 10.0), 10.0),
    (6.0, math.pi / 2, 10.0),
    (6.0, math.pi / 2 + 1e-3, 10.0),
    (6.0, 2.5, 10.0),
    (0.6, 1.0, 0.5),
    (0.6, math.pi / 2 - 1e-5, 0.5),
    (30.0, -0.7, 50.0),
]


@pytest.mark.parametrize("r_m, theta, h", CASES)
def test_against_quadrature(r_m, theta, h):
    energy, force, moment = section_adhesion(r_m, theta, h)
    ref = _reference(r_m, theta, h)
    scale = abs(ref[2]) + 1e-12 * abs(ref[1]) * h  # M_c vanishes at θ = 0 and π/2
    assert float(energy) == pytest.approx(ref[0], rel=1e-10)
    assert float(force) == pytest.approx(ref[1], rel=1e-10)
    assert abs(float(moment) - ref[2]) <= 1e-9 * scale


@pytest.mark.parametrize("r_m, h", [(5.5, 10.0), (0.6, 0.5), (40.0, 50.0)])
def test_continuous_across_series_switch(r_m, h):
    below = _theta_at(SERIES_THRESHOLD * (1 - 1e-9), r_m, h)
    above = _theta_at(SERIES_THRESHOLD * (1 + 1e-9), r_m, h)
    for series, closed in zip(section_adhesion(r_m, below, h), section_adhesion(r_m, above, h)):
        assert float(series) == pytest.approx(float(closed), rel=5e-11)


@pytest.mark.parametrize("r_m, h", [(5.5, 10.0), (0.6, 0.5)])
def test_vertical_section_limit(r_m, h):
    """cos θ = 0: W = h T(r_M), F = −h T'(r_M), M_c = 0 (docs/theory.md §5 hazards)."""
    energy, force, moment = section_adhesion(r_m, math.pi / 2, h)
    assert float(energy) == pytest.approx(h * traction(r_m), rel=1e-14)
    assert float(force) == pytest.approx(-h * traction_derivative(r_m, 1), rel=1e-14)
    assert abs(float(moment)) < 1e-14 * abs(float(force)) * h


def test_flat_section_is_face_difference():
    r_m, h = 5.3, 10.0
    energy, force, moment = section_adhesion(r_m, 0.0, h)
    assert float(force) == pytest.approx(traction(r_m - h / 2) - traction(r_m + h / 2), rel=1e-14)
    assert float(moment) == 0.0


def test_broadcasts_mixed_branches():
    r_m = np.array([[5.3], [6.0]])
    theta = np.array([0.0, 1.0, math.pi / 2, 2.0])
    energy, force, moment = section_adhesion(r_m, theta, 10.0)
    assert energy.shape == force.shape == moment.shape == (2, 4)
    assert np.all(np.isfinite(energy) & np.isfinite(force) & np.isfinite(moment))
    # W is even in cos θ: θ and π − θ see the same section
    e2, f2, m2 = section_adhesion(r_m, math.pi - theta, 10.0)
    np.testing.assert_allclose(e2, energy, rtol=1e-12)
    np.testing.assert_allclose(f2, force, rtol=1e-12)
