"""Generated LJ laws (S3–S5) against the formulas of docs/theory.md §5 and their defining
relations."""

import math

import numpy as np
import pytest

from peelcont._generated import lennard_jones as gen
from tests.kernels.reference import T, T_star, V, relerr


@pytest.mark.parametrize("r", [0.2, 0.254709, 0.4, 1.0, 7.5, 200.0])
def test_laws_match_theory(r):
    # T vanishes at r_eq by cancellation of its two terms: floor at their size
    assert relerr(gen.lj_energy_density(r, 0.1, 0.4), T(r), floor=0.1) <= 1e-14
    assert relerr(gen.lj_first_moment(r, 0.1, 0.4), T_star(r)) <= 1e-14
    assert relerr(gen.lj_potential(r, 0.1, 0.4), V(r)) <= 1e-14


@pytest.mark.parametrize("r", [0.2, 0.3, 0.6, 3.0])
def test_derivative_relations(r):
    """T = ∫_r^∞ B ds, i.e. T' = −B; and V' = T (central differences)."""
    d = 1e-6 * r
    dT = (gen.lj_energy_density(r + d, 0.1, 0.4) - gen.lj_energy_density(r - d, 0.1, 0.4)) / (2 * d)
    dV = (gen.lj_potential(r + d, 0.1, 0.4) - gen.lj_potential(r - d, 0.1, 0.4)) / (2 * d)
    assert relerr(dT, -gen.lj_body_force(r, 0.1, 0.4)) <= 1e-8
    assert relerr(dV, gen.lj_energy_density(r, 0.1, 0.4)) <= 1e-8


def test_equilibrium_distance_and_maximum_tension():
    """B vanishes at r = 5^(−1/6) r0, where T takes its minimum T_min = −√5 A/(9π r0³)
    (docs/theory.md §6: −0.123570 GPa)."""
    r_star = 5 ** (-1 / 6) * 0.4
    assert abs(gen.lj_body_force(r_star, 0.1, 0.4)) < 1e-13
    assert relerr(gen.lj_energy_density(r_star, 0.1, 0.4), -0.123570) <= 1e-5
    rs = np.linspace(0.5 * r_star, 4 * r_star, 2001)
    assert all(gen.lj_energy_density(x, 0.1, 0.4) >= -0.1235705 for x in rs)
