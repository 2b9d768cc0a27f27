"""Rigid strip lifted flat (P∞,1) and hinged at its left corner (P∞,2, S8)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from peelcont.analytic import (
    equilibrium_gap,
    free_rotation_force,
    max_tension,
    rigid_fixed_rotation_force,
    rigid_free_rotation,
    section_adhesion,
    traction,
    traction_star,
)

from .theory_values import assert_matches_theory

GECKO = dict(length=200.0, height=10.0, adhesive_length=150.0)


def _s8_by_quad(alpha, length, height, adhesive_length, hamaker=0.1, r0=0.4):
    """(S8) written out from T and T* and integrated adaptively."""
    c, s, h = math.cos(alpha), math.sin(alpha), height
    r_eq = equilibrium_gap(r0)

    def f(x):
        r1 = r_eq + x * math.tan(alpha)
        r_m, r2 = r1 + h * c / 2, r1 + h * c
        t_c = traction(r1, hamaker, r0) - traction(r2, hamaker, r0)
        t_c_star = traction_star(r1, hamaker, r0) - traction_star(r2, hamaker, r0)
        m_c = (r_m * t_c - r0 * t_c_star) * math.tan(alpha) / c
        return (x - h * s / 2) * t_c + m_c

    x_end = adhesive_length * c
    points = [d / math.tan(alpha) for d in (0.01, 0.05, 0.2, 1.0, 5.0)
              if d / math.tan(alpha) < x_end]
    integral, _ = quad(f, 0.0, x_end, points=points or None, epsabs=0, epsrel=1e-13,
                       limit=400)
    return -integral / (length * c - h * s / 2)


@pytest.mark.parametrize("alpha", [1e-5, 1e-4, 5.12e-4, 1e-3, 0.1, 0.7])
def test_force_matches_s8_by_adaptive_quadrature(alpha):
    assert free_rotation_force(alpha, **GECKO) == pytest.approx(_s8_by_quad(alpha, **GECKO),
                                                                rel=1e-10)


@pytest.mark.parametrize("alpha", [1e-4, 5.12e-4, 1e-3, 1e-2])
def test_s8_is_small_angle_form_of_energy_derivative(alpha):
    """P = (dΠ_c/dα)/(du/dα) with Π_c of (S7) differs from (S8) by O(α²): (S8) drops
    dX = dx/cos α and the 1/cos α of the line force (module docstring)."""
    L, h, Lc = GECKO["length"], GECKO["height"], GECKO["adhesive_length"]
    c, s = math.cos(alpha), math.sin(alpha)
    r_eq = equilibrium_gap()

    def dpi_dX(X):
        _, force, moment = section_adhesion(r_eq + X * s + h * c / 2, alpha, h)
        return float(force) * (X * c - h * s / 2) + float(moment)

    points = [d / s for d in (0.01, 0.05, 0.2, 1.0, 5.0) if d / s < Lc]
    integral, _ = quad(dpi_dX, 0.0, Lc, points=points, epsabs=0, epsrel=1e-13, limit=400)
    exact = -integral / (L * c - h * s / 2)
    assert abs(free_rotation_force(alpha, **GECKO) / exact - 1) <= 1.01 * alpha**2


def test_maximum_is_stationary():
    best = rigid_free_rotation(**GECKO)
    for factor in (0.99, 0.999, 1.001, 1.01):
        assert free_rotation_force(best.angle * factor, **GECKO) < best.force
    assert_matches_theory(best.angle, "5.12e-4", approximate=True)


@pytest.mark.parametrize("gamma", [0.1, 10.0])
def test_scales_with_hamaker(gamma):
    """At fixed α every load in (S8) is linear in A_H and r_eq does not depend on it."""
    ref, scaled = rigid_free_rotation(**GECKO), rigid_free_rotation(**GECKO, hamaker=0.1 * gamma)
    assert scaled.force == pytest.approx(gamma * ref.force, rel=1e-10)
    assert scaled.angle == pytest.approx(ref.angle, rel=1e-6)


@pytest.mark.parametrize("adhesive_length", [10.0, 150.0, 500.0])
def test_fixed_rotation_force(adhesive_length):
    assert rigid_fixed_rotation_force(adhesive_length) == pytest.approx(
        -adhesive_length * max_tension(), rel=1e-15)


def test_fixed_rotation_bounds_free_rotation():
    forces = [free_rotation_force(a, **GECKO) for a in np.logspace(-6, -1, 30)]
    assert max(forces) < rigid_fixed_rotation_force(GECKO["adhesive_length"])


@pytest.mark.parametrize("alpha, geometry", [(0.0, GECKO), (math.pi / 2, GECKO),
                                             (0.5, dict(GECKO, length=2.0))])
def test_rejects_angles_without_lever(alpha, geometry):
    with pytest.raises(ValueError):
        free_rotation_force(alpha, **geometry)
