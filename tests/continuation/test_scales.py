"""The scales a run is measured in (peelcont/continuation/scales.py), by their formulas."""

import math

import numpy as np
import pytest

from peelcont.continuation import ContinuationOptions, Linearization
from peelcont.continuation.problem import reaction_rate
from peelcont.continuation.scales import REACTION_FLOOR, problem_scales
from tests.problems.hard_cases import CloseFoldCubic, Scaled


@pytest.mark.parametrize("s, r", [(1.0, 1.0), (1e-6, 1e8), (1e6, 1e-8)])
def test_scales_from_the_initial_state(s, r):
    """Cubic from x0 = −1: q0 = −s, λ0 = r(μ − 1), dq/dλ = (s/r)/(3 − μ), ∂R/∂λ = −1/(sr):
    Q = max(s, |λ0| s/(r(3 − μ))) = s, Λ = max(|λ0|, s / (s/(r(3 − μ)))) = r(3 − μ),
    F = Λ/(sr)."""
    mu = 1e-4
    sc = problem_scales(Scaled(CloseFoldCubic(mu), s, r), ContinuationOptions())
    assert sc.source == "initial state"
    assert sc.length == pytest.approx(s, rel=1e-14)
    assert sc.lam == pytest.approx(r * (3 - mu), rel=1e-14)
    assert sc.force == pytest.approx((3 - mu) / s, rel=1e-14)
    np.testing.assert_allclose(sc.weights, 1 / s, rtol=1e-14)
    assert sc.lambda_weight == pytest.approx(1 / (r * (3 - mu)), rel=1e-14)
    assert sc.reaction_floor == pytest.approx(REACTION_FLOOR * sc.force * s / sc.lam)


def test_stated_scales_are_used_as_they_are():
    class Stated(CloseFoldCubic):
        def norm_weights(self):
            return np.array([2.0])

        def force_scale(self):
            return 5.0

    sc = problem_scales(Stated(), ContinuationOptions(lambda_weight=3.0))
    assert sc.source == "problem" and sc.length == sc.lam == 1.0
    assert sc.weights.tolist() == [2.0] and sc.lambda_weight == 3.0 and sc.force == 5.0


def test_a_start_at_zero_has_no_scale_of_its_own():
    p = CloseFoldCubic(1e-4, x0=0.0)
    sc = problem_scales(p, ContinuationOptions())
    assert sc.length == 1.0 and sc.lam == 1.0


class _SineReaction:
    """A reaction sin(q/Q) + λ/Λ with no gradient: the engine differentiates it."""

    def __init__(self, Q, L):
        self.Q, self.L = Q, L

    def linearize(self, q, lam):
        return Linearization(True, reaction=math.sin(q[0] / self.Q) + lam / self.L)


@pytest.mark.parametrize("Q, L", [(1.0, 1.0), (1e-6, 1e-8), (1e6, 1e8)])
def test_the_reaction_s_finite_difference_is_relative_to_the_scales(Q, L):
    """Along the unit direction (dq, dλ) = (Q, Λ)/√2 at q = Q, λ = Λ the exact rate is
    (cos 1 + 1)/√2 whatever the units."""
    p = _SineReaction(Q, L)
    q, lam = np.array([Q]), L
    lin = p.linearize(q, lam)
    dq, dl = np.array([Q / math.sqrt(2)]), L / math.sqrt(2)
    rate = reaction_rate(p, lin, q, lam, dq, dl, Q, L)
    assert rate == pytest.approx((math.cos(1.0) + 1.0) / math.sqrt(2), rel=1e-9)
