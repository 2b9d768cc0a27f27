"""Pure-bending peel (docs/theory.md §6): the moment and radius against EI and the
energy balance."""

import pytest

from peelcont.analytic import pure_bending_moment, pure_bending_radius, work_of_adhesion

CASES = [(2.0, 10.0, work_of_adhesion()), (0.2, 3.0, 0.01), (2e3, 50.0, 0.3)]


@pytest.mark.parametrize("E, h, w", CASES)
def test_moment_balances_work_of_adhesion(E, h, w):
    """M²/(2 EI) = w with EI = E h³/12: the front's energy release equals w."""
    EI = E * h**3 / 12
    M = pure_bending_moment(E, h, w)
    assert M * M / (2 * EI) == pytest.approx(w, rel=1e-14)


@pytest.mark.parametrize("E, h, w", CASES)
def test_radius_is_stiffness_over_moment(E, h, w):
    EI = E * h**3 / 12
    assert pure_bending_radius(E, h, w) == pytest.approx(EI / pure_bending_moment(E, h, w),
                                                         rel=1e-14)
