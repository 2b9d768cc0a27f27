"""Kendall's peeling force (theory §6): energy balance, limits of theory §6 and Fig. 2."""

import math

import mpmath as mp
import numpy as np
import pytest

from peelcont.analytic import kendall_force, work_of_adhesion

W_INF = work_of_adhesion()
ANGLES = [0.0, 1e-8, 1e-3, 0.1, math.radians(30), math.pi / 2, 2.5, math.pi]
MODULI = [2.0 / 30, 2.0, 2e6]


@pytest.mark.parametrize("gamma", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("E", MODULI)
@pytest.mark.parametrize("alpha", ANGLES)
def test_energy_balance(alpha, E, gamma):
    """F solves Kendall's balance F²/(2 E h) + F (1 − cos α) = w (residual in 30 digits,
    so that 1 − cos α is exact even where it underflows in double precision)."""
    h, w = 10.0, gamma * W_INF
    F = kendall_force(E, h, w, alpha)
    mp.mp.dps = 30
    Fm = mp.mpf(F)
    residual = Fm * Fm / (2 * mp.mpf(E) * h) + Fm * (1 - mp.cos(mp.mpf(alpha))) - mp.mpf(w)
    assert abs(float(residual)) <= 1e-14 * w


@pytest.mark.parametrize("gamma", [0.5, 2.0])
def test_ratio_is_sqrt_gamma_at_zero_angle(gamma):
    """docs/theory.md §6: F/F_ref → √γ at α = 0, F_ref the force at w∞ and the
    same angle."""
    ratio = kendall_force(2.0, 10.0, gamma * W_INF, 0.0) / kendall_force(2.0, 10.0, W_INF, 0.0)
    assert ratio == pytest.approx(math.sqrt(gamma), rel=1e-14)


@pytest.mark.parametrize("gamma", [0.5, 2.0])
@pytest.mark.parametrize("alpha", [math.radians(30), math.pi / 2, math.pi])
def test_ratio_tends_to_gamma_when_inextensible(alpha, gamma):
    """docs/theory.md §6: F/F_ref → γ when w/(E h) ≪ 1 − cos α, here 1.5e-9."""
    E = 2e6
    ratio = kendall_force(E, 10.0, gamma * W_INF, alpha) / kendall_force(E, 10.0, W_INF, alpha)
    assert ratio == pytest.approx(gamma, rel=1e-7)
    assert kendall_force(E, 10.0, gamma * W_INF, alpha) == pytest.approx(
        gamma * W_INF / (1 - math.cos(alpha)), rel=1e-7)


def test_zero_angle_is_sqrt_2wEh():
    assert kendall_force(2.0, 10.0, W_INF, 0.0) == pytest.approx(
        math.sqrt(2 * W_INF * 2.0 * 10.0), rel=1e-15)


@pytest.mark.parametrize("alpha", [math.radians(30), math.radians(60), math.pi / 2, math.pi])
def test_matches_formula_as_written_where_well_conditioned(alpha):
    E, h = 2.0, 10.0
    a = 1 - math.cos(alpha)
    written = E * h * (math.sqrt(a * a + 2 * W_INF / (E * h)) - a)
    assert kendall_force(E, h, W_INF, alpha) == pytest.approx(written, rel=1e-10)


def test_broadcasts_and_decreases_with_angle():
    alpha = np.linspace(0.0, math.pi, 37)
    F = kendall_force(2.0, 10.0, np.array([[0.5], [1.0], [2.0]]) * W_INF, alpha)
    assert F.shape == (3, 37)
    assert np.all(np.diff(F, axis=1) < 0)
    assert np.all(np.diff(F, axis=0) > 0)
