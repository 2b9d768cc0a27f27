"""Lennard-Jones laws (S3–S5): each against the integral or derivative that defines it."""

import math

import mpmath as mp
import numpy as np
import pytest
from scipy.integrate import quad

from peelcont.analytic import (
    body_force,
    traction,
    traction_derivative,
    traction_potential,
    traction_star,
)

DISTANCES = [0.2, 0.25, 0.3, 0.5, 1.0, 3.0, 20.0]
PARAMS = [(0.1, 0.4), (1.0, 0.3)]


@pytest.mark.parametrize("hamaker, r0", PARAMS)
@pytest.mark.parametrize("r", DISTANCES)
def test_traction_is_integral_of_body_force(r, hamaker, r0):
    """(S4): T(r) = ∫_r^∞ B ds."""
    expected, _ = quad(body_force, r, np.inf, args=(hamaker, r0), epsabs=0, epsrel=1e-12)
    assert traction(r, hamaker, r0) == pytest.approx(expected, rel=1e-9, abs=1e-14)


@pytest.mark.parametrize("hamaker, r0", PARAMS)
@pytest.mark.parametrize("r", DISTANCES)
def test_potential_is_integral_of_traction(r, hamaker, r0):
    """(S5): V' = T with V(∞) = 0, i.e. −V(r) = ∫_r^∞ T ds."""
    expected, _ = quad(traction, r, np.inf, args=(hamaker, r0), epsabs=0, epsrel=1e-12)
    assert -traction_potential(r, hamaker, r0) == pytest.approx(expected, rel=1e-9, abs=1e-14)


@pytest.mark.parametrize("r", DISTANCES)
def test_traction_star_identity(r):
    """r0 T* = r T − V, the antiderivative of r T' that enters M_c (§5)."""
    r0 = 0.4
    expected = r * traction(r, 0.1, r0) - traction_potential(r, 0.1, r0)
    assert r0 * traction_star(r, 0.1, r0) == pytest.approx(expected, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("order", range(8))
@pytest.mark.parametrize("r", [0.22, 0.3, 1.0, 7.0])
def test_traction_derivative_against_mpmath(r, order):
    mp.mp.dps = 30
    a, r0 = mp.mpf("0.1"), mp.mpf("0.4")

    def t(s):
        return a / (2 * mp.pi * r0**3) * ((r0 / s) ** 9 / 45 - (r0 / s) ** 3 / 3)

    expected = float(mp.diff(t, mp.mpf(r), order))
    assert traction_derivative(r, order) == pytest.approx(expected, rel=1e-11)


def test_first_derivative_is_minus_body_force():
    r = np.linspace(0.2, 5.0, 50)
    np.testing.assert_allclose(traction_derivative(r, 1), -body_force(r), rtol=1e-13)


def test_negative_order_rejected():
    with pytest.raises(ValueError):
        traction_derivative(1.0, -1)


@pytest.mark.parametrize("law", [body_force, traction, traction_star, traction_potential])
def test_laws_broadcast_and_scale(law):
    """Linear in A_H; under r → λr, r0 → λr0 each law scales by a power of λ only."""
    r = np.array([[0.25, 0.5], [1.0, 2.0]])
    np.testing.assert_allclose(law(r, 0.3, 0.4), 3.0 * law(r, 0.1, 0.4), rtol=1e-14)
    lam = 1.7
    ratio = law(lam * r, 0.1, lam * 0.4) / law(r, 0.1, 0.4)
    assert ratio.shape == r.shape
    np.testing.assert_allclose(ratio, ratio.flat[0], rtol=1e-12)
    assert math.log(ratio.flat[0], lam) == pytest.approx(round(math.log(ratio.flat[0], lam)))
