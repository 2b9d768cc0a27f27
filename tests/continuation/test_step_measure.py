"""The step measures from one pass over the state (ArcLengthMetric.step_sums) are the
W-inner products and norms of the temporaries they replace, written out here with
ArcLengthMetric.inner and norm."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from peelcont.continuation.arclength import ArcLengthMetric
from peelcont.continuation.step_control import measure


def _point(rng, n, lam):
    tq, tl = rng.normal(size=n), float(rng.normal())
    return SimpleNamespace(q=rng.normal(size=n), lam=lam, tq=tq, tl=tl, reaction=1.0,
                           reaction_rate=math.nan)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_step_sums_are_the_explicit_measures(seed):
    rng = np.random.default_rng(seed)
    n, h = 40, 0.3
    metric = ArcLengthMetric(rng.uniform(0.5, 2.0, n), 1.7)
    a = _point(rng, n, 0.2)
    b = SimpleNamespace(**vars(_point(rng, n, 0.5)))
    b.q = a.q + h * a.tq + 0.01 * rng.normal(size=n)  # near a's tangent line, ahead of a
    b.tq, b.tl = a.tq + 0.05 * rng.normal(size=n), a.tl
    m = measure(metric, a, b, h, 1.0)

    cosine = metric.inner(a.tq, a.tl, b.tq, b.tl)
    distance = metric.norm(b.q - (a.q + h * a.tq), b.lam - (a.lam + h * a.tl))
    dq, dl = b.q - a.q, b.lam - a.lam
    hb = metric.inner(b.tq, b.tl, dq, dl)
    assert hb > 0
    backward = metric.norm(dq - hb * b.tq, dl - hb * b.tl) / hb
    assert m.cosine == pytest.approx(cosine, rel=1e-13)
    assert m.distance == pytest.approx(distance, rel=1e-13)
    assert m.backward == pytest.approx(backward, rel=1e-12)
    assert m.angle == pytest.approx(math.acos(min(1.0, max(-1.0, cosine))), rel=1e-12)


def test_a_point_not_behind_the_end_has_an_infinite_backward_ratio():
    rng = np.random.default_rng(5)
    n = 10
    metric = ArcLengthMetric(np.ones(n), 1.0)
    a = _point(rng, n, 0.0)
    b = SimpleNamespace(**vars(_point(rng, n, 1.0)))
    b.tq, b.tl = -(b.q - a.q), -(b.lam - a.lam)  # b's tangent points back at a
    assert measure(metric, a, b, 0.1, 1.0).backward == math.inf
