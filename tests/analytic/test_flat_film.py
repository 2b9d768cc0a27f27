"""Flat film (docs/theory.md §6): gaps, works of adhesion and maximum tension, from their
definitions."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

from peelcont.analytic import (
    body_force,
    equilibrium_gap,
    equilibrium_gap_finite_h,
    limit_work,
    max_tension,
    max_tension_gap,
    traction,
    traction_potential,
    work_of_adhesion,
    work_of_adhesion_finite_h,
)

PARAMS = [(0.1, 0.4), (0.05, 0.3), (1.0, 0.5)]


@pytest.mark.parametrize("hamaker, r0", PARAMS)
def test_equilibrium_gap_is_zero_of_traction(hamaker, r0):
    r_eq = equilibrium_gap(r0)
    scale = hamaker / (2 * math.pi * r0**3)
    assert abs(traction(r_eq, hamaker, r0)) < 1e-14 * scale
    assert traction(0.99 * r_eq, hamaker, r0) > 0 > traction(1.01 * r_eq, hamaker, r0)


@pytest.mark.parametrize("hamaker, r0", PARAMS)
def test_work_of_adhesion_is_energy_at_gap(hamaker, r0):
    """w∞ = −(−V(r_eq)) = ∫_{r_eq}^∞ (−T) dr, the thick-film (S6) at θ = 0."""
    expected, _ = quad(lambda r: -traction(r, hamaker, r0), equilibrium_gap(r0), np.inf,
                       epsabs=0, epsrel=1e-12)
    assert work_of_adhesion(hamaker, r0) == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("hamaker, r0", PARAMS)
def test_max_tension_is_minimum_of_traction(hamaker, r0):
    res = minimize_scalar(lambda r: traction(r, hamaker, r0), bounds=(0.5 * r0, 2 * r0),
                          method="bounded", options={"xatol": 1e-12})
    assert max_tension(hamaker, r0) == pytest.approx(res.fun, rel=1e-12)
    assert max_tension_gap(r0) == pytest.approx(res.x, rel=1e-6)
    assert body_force(max_tension_gap(r0), hamaker, r0) == pytest.approx(0.0, abs=1e-13)


@pytest.mark.parametrize("h", [0.2, 1.0, 3.0, 10.0, 100.0])
def test_finite_h_gap_balances_both_faces(h):
    r1 = equilibrium_gap_finite_h(h)
    assert traction(r1) - traction(r1 + h) == pytest.approx(0.0, abs=1e-14)
    assert equilibrium_gap() < r1 < max_tension_gap()


@pytest.mark.parametrize("h", [3.0, 10.0, 30.0, 100.0])
def test_finite_h_gap_asymptote(h):
    """The upper face's pull T(r_eq + h) ≈ −(A_H/6π)(r_eq + h)⁻³ opens the gap by
    δ ≈ T(r_eq + h) / T'(r_eq) = T(r_eq + h) / (−B(r_eq)): "differs slightly"."""
    r_eq = equilibrium_gap()
    expected = traction(r_eq + h) / -body_force(r_eq)
    assert equilibrium_gap_finite_h(h) - r_eq == pytest.approx(expected, rel=1e-3)
    assert (equilibrium_gap_finite_h(h) - r_eq) / r_eq < 1e-3


@pytest.mark.parametrize("h", [3.0, 10.0, 100.0])
def test_finite_h_work_asymptote(h):
    """The gap is stationary, so to first order w(h) = w∞ − V(r_eq + h)."""
    expected = work_of_adhesion() - traction_potential(equilibrium_gap() + h)
    assert work_of_adhesion_finite_h(h) == pytest.approx(expected, rel=1e-6)


def test_finite_h_work_below_thick_and_increasing():
    hs = [0.2, 0.5, 1.0, 3.0, 10.0, 100.0]
    works = [work_of_adhesion_finite_h(h) for h in hs]
    assert np.all(np.diff(works) > 0)
    assert works[-1] < work_of_adhesion()
    assert works[-1] == pytest.approx(work_of_adhesion(), rel=1e-5)


def test_finite_h_gap_rejects_bad_height():
    with pytest.raises(ValueError):
        equilibrium_gap_finite_h(0.0)


@pytest.mark.parametrize("adhesive_length", [1.0, 150.0, 1000.0])
def test_limit_work(adhesive_length):
    assert limit_work(adhesive_length) == pytest.approx(work_of_adhesion() * adhesive_length,
                                                        rel=1e-15)
