"""Partial work of adhesion (S9): check values of docs/theory.md §6 and known behaviour, and
the exact identity w_T + w_M = W(α_d) − W(0) that follows from F, M_c being −∇W."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from peelcont.analytic import (
    equilibrium_gap,
    equilibrium_gap_finite_h,
    partial_work,
    traction,
    traction_potential,
    traction_star,
    work_of_adhesion,
)

from .theory_values import PARTIAL_WORK_CHECK, assert_matches_theory

W_INF = work_of_adhesion()


@pytest.mark.parametrize("gap_choice", ["thick film (S9 as written)", "finite h"])
def test_theory_check_values(gap_choice):
    """docs/theory.md §6: h = 10, R0 = 50, α_d = π/2 → w_T/w∞ = 0.9136, w_M/w∞ = 0.0856
    (with either gap: they differ by ~1e-7, below the check's four decimals)."""
    h, R0 = PARTIAL_WORK_CHECK["h"], PARTIAL_WORK_CHECK["R0"]
    gap = None if gap_choice.startswith("thick") else equilibrium_gap_finite_h(h)
    w = partial_work(h, R0, math.pi / 2, gap=gap)
    assert_matches_theory(w.w_T / W_INF, PARTIAL_WORK_CHECK["w_T"], approximate=True)
    assert_matches_theory(w.w_M / W_INF, PARTIAL_WORK_CHECK["w_M"], approximate=True)


def _energy(r_m, alpha, h):
    """(S6) in closed form; only used where cos α is not small."""
    c = math.cos(alpha)
    return (traction_potential(r_m + h * c / 2) - traction_potential(r_m - h * c / 2)) / c


@pytest.mark.parametrize("h, R0, alpha_d", [(10, 50, 1.2), (1, 5, 0.8), (3, 500, 0.3),
                                             (0.5, 20, 1.5)])
def test_sum_is_energy_difference(h, R0, alpha_d):
    gap = equilibrium_gap()
    w = partial_work(h, R0, alpha_d)
    start = _energy(gap + h / 2, 0.0, h)
    end = _energy(gap + R0 * (1 - math.cos(alpha_d)) + h / 2, alpha_d, h)
    assert w.w_T + w.w_M == pytest.approx(end - start, rel=1e-9)


@pytest.mark.parametrize("h, R0", [(10, 50), (2, 10)])
def test_against_direct_quadrature_of_s9(h, R0):
    """(S9) integrated as written (no series), up to 1.2 rad where it is well conditioned."""
    r_eq, alpha_d = equilibrium_gap(), 1.2

    def loads(alpha):
        c = math.cos(alpha)
        r_m = r_eq + R0 * (1 - c) + h / 2
        r1, r2 = r_m - h * c / 2, r_m + h * c / 2
        t_c = traction(r1) - traction(r2)
        m_c = (r_m * t_c - 0.4 * (traction_star(r1) - traction_star(r2))) * math.tan(alpha) / c
        return t_c / c, m_c

    points = [math.acos(1 - d / (R0 + h / 2)) for d in (0.01, 0.1, 1.0, 10.0) if d < R0]
    opts = dict(epsabs=0, epsrel=1e-12, limit=200, points=points)
    w_T = quad(lambda a: -loads(a)[0] * R0 * math.sin(a), 0, alpha_d, **opts)[0]
    w_M = quad(lambda a: -loads(a)[1], 0, alpha_d, **opts)[0]
    w = partial_work(h, R0, alpha_d)
    assert w.w_T == pytest.approx(w_T, rel=1e-8)
    assert w.w_M == pytest.approx(w_M, rel=1e-8)


@pytest.mark.parametrize("R0", [5.0, 50.0, 500.0])
@pytest.mark.parametrize("h", [3.0, 5.0, 10.0, 30.0])
def test_total_tends_to_work_of_adhesion(h, R0):
    """docs/theory.md §6: w_T + w_M → w∞ for h ≳ 3 nm (here within 2 %)."""
    w = partial_work(h, R0)
    assert (w.w_T + w.w_M) / W_INF == pytest.approx(1.0, abs=0.02)


def test_thin_film_total_falls_below():
    """docs/theory.md §6: below h ≈ 1 nm the total falls well below w∞."""
    w = partial_work(0.5, 50.0)
    assert (w.w_T + w.w_M) / W_INF < 0.9


@pytest.mark.parametrize("h, R0, above", [(10, 50, True), (2, 10, True), (1, 5, True),
                                          (2.5, 50, False), (10, 200, False)])
def test_moment_share_grows_with_h_over_R0(h, R0, above):
    """docs/theory.md §6: w_M exceeds 5 % of the total when h/R0 > 0.1 (here checked at
    h/R0 = 0.2 and 0.05; the crossing itself is near h/R0 ≈ 0.12)."""
    w = partial_work(h, R0)
    assert (w.w_M / (w.w_T + w.w_M) > 0.05) is above


def test_saturation_in_peeling_angle():
    """docs/theory.md §6: saturation needs α_d ≳ 20°; the works only grow with α_d."""
    degrees = [2, 5, 10, 20, 30, 45, 60, 90]
    works = np.array([partial_work(10.0, 50.0, math.radians(d)) for d in degrees])
    full = works[-1]
    assert np.all(np.diff(works, axis=0) >= 0)
    assert np.all(np.abs(works[degrees.index(20)] / full - 1) < 0.01)
    assert works[degrees.index(10)].sum() / full.sum() < 0.95


def test_finite_and_continuous_at_the_ends():
    """Nothing at α_d → 0; at α_d → π/2 the 0/0 forms of (S9) stay finite and continuous."""
    for alpha_d in (0.0, 1e-6):
        assert np.all(np.abs(partial_work(10.0, 50.0, alpha_d)) < 1e-12)
    end = np.array(partial_work(10.0, 50.0, math.pi / 2))
    near = np.array(partial_work(10.0, 50.0, math.pi / 2 - 1e-9))
    assert np.all(np.isfinite(end)) and np.all(end > 0)
    np.testing.assert_allclose(near, end, rtol=1e-9)


def test_rejects_bad_arguments():
    with pytest.raises(ValueError):
        partial_work(10.0, 50.0, 2.0)
    with pytest.raises(ValueError):
        partial_work(-1.0, 50.0)
