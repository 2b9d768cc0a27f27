"""The first guess of a reaction extremum inside a step: exact for a cubic reaction."""

import numpy as np
import pytest

from peelcont.continuation.arclength import ArcLengthMetric
from peelcont.continuation.events import ReactionExtremumEvent
from peelcont.continuation.point import Point


def _point(P, dP, step, tq=(1.0, 0.0)):
    return Point(q=np.zeros(2), lam=0.0, tq=np.array(tq), tl=0.0, reaction=P,
                 reaction_rate=dP, energies={"total": 0.0}, inertia=0, det_sign=1,
                 step=step)


@pytest.mark.parametrize("root", [0.13, 0.5, 0.91])
def test_estimate_is_exact_for_a_cubic_reaction(root):
    h = 0.8
    # P(σ) = (σ − r h)² (k − σ) has dP/dσ = 0 at σ = r h (a minimum when k > r h)
    k = 3.0
    P = lambda s: (s - root * h) ** 2 * (k - s)  # noqa: E731
    dP = lambda s: 2 * (s - root * h) * (k - s) - (s - root * h) ** 2  # noqa: E731
    a, b = _point(P(0.0), dP(0.0), 0.0), _point(P(h), dP(h), h)
    metric = ArcLengthMetric(np.ones(2), 1.0)
    assert ReactionExtremumEvent().estimate(a, b, metric) == pytest.approx(root * h,
                                                                           rel=1e-12)


def test_no_estimate_without_a_single_root_inside():
    metric = ArcLengthMetric(np.ones(2), 1.0)
    a, b = _point(0.0, 1.0, 0.0), _point(1.0, 1.0, 1.0)  # dP > 0 at both ends, linear P
    assert ReactionExtremumEvent().estimate(a, b, metric) is None
    back = _point(1.0, -1.0, 1.0, tq=(-1.0, 0.0))  # tangents turned back: no σ-slope
    assert ReactionExtremumEvent().estimate(a, back, metric) is None
