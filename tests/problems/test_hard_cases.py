"""The hard cases of issue 18, replayed with default options: located folds against
closed form, and a bound on the steps each takes (tests/problems/hard_cases.py).

Default options except the λ bounds (where the branch ends is the problem's data, in
its units) and the reaction resolution: the bounds on the steps measure how the step
control passes folds, and the default ``reaction_tolerance`` is set for the peeling
model's energy identity (docs/theory.md §8), which these problems do not ask for; it
would add points (the count grows as the tolerance's −1/3 power) that say nothing
about folds. The load-controlled problems have no Δλ cap test of their own: the
defaults' ``max_lambda_step`` is relative to the λ scale and applies as it is.
"""

import math

import numpy as np
import pytest

from peelcont.continuation import ContinuationOptions, continuation
from tests.problems.hard_cases import CloseFoldCubic, Scaled, SineLoad
from tests.problems.multi_fold import Embedded
from tests.problems.von_mises import VonMisesSpring

#: Located folds: x* to this (location 1e-10 in the scaled arc length, x's scale 1);
#: λ* to the Newton tolerance 1e-8 (a residual r of R = ... − λ shifts λ by r).
X_TOL, LAM_TOL = 1e-9, 1e-8

#: The reaction resolution the step bounds below are stated for (see the docstring).
REACTION_TOLERANCE = 3e-5


def _run(p, **changes):
    changes.setdefault("reaction_tolerance", REACTION_TOLERANCE)
    return continuation(p, ContinuationOptions(lambda_max=p.lambda_max,
                                               lambda_min=-math.inf, **changes))


def _folds(b):
    return [sp for sp in b.special_points if sp.kind == "fold"]


def _check(p, b, lam_of, max_points):
    folds = _folds(b)
    assert b.status == "finished" and b.stop_reason == "lambda_max", b.message
    assert [sp.status for sp in folds] == ["located"] * len(p.fold_x)
    for sp, x in zip(folds, p.fold_x):
        assert sp.state[0] == pytest.approx(x, abs=X_TOL)
        assert sp.lam == pytest.approx(lam_of(x), abs=LAM_TOL)
    assert len(b) <= max_points


MUS = (1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)


@pytest.mark.parametrize("mu", MUS)
def test_close_fold_cubic(mu):
    p = CloseFoldCubic(mu)
    b = _run(p)
    _check(p, b, lambda x: x ** 3 - mu * x, max_points=40)
    snap = b.special("snap-off")
    assert snap and snap[0].state[0] == pytest.approx(p.fold_x[0], abs=X_TOL)


@pytest.mark.parametrize("mu", MUS)
def test_close_fold_cubic_embedded_in_50_unknowns(mu):
    inner = CloseFoldCubic(mu)
    p = Embedded(inner, m=49)
    p.lam0 = inner.lam0
    p.fold_x = inner.fold_x
    b = _run(p)
    assert p.size == 50
    _check(p, b, lambda x: x ** 3 - mu * x, max_points=40)


@pytest.mark.parametrize("b", [1.0, 4.0])
@pytest.mark.parametrize("ab", [1.1, 1.01, 1.001, 1.0001])
def test_sine_load(ab, b):
    p = SineLoad(ab, b=b)
    assert len(p.fold_x) == 12
    br = _run(p)
    _check(p, br, p.lam_of, max_points=220)


def test_many_folds():
    """x + 2 sin x = λ over 20 periods: 40 folds, 40 stability changes."""
    p = SineLoad(2.0, x_end=40 * math.pi + 0.5)
    assert len(p.fold_x) == 40
    b = _run(p)
    _check(p, b, p.lam_of, max_points=700)
    assert len(b.special("branch-point")) == 0


def test_snap_back():
    """The von Mises truss through a soft spring: both folds of λ (snap-back) and both
    reaction extrema in closed form (tests/problems/von_mises.py)."""
    p = VonMisesSpring()
    b = _run(p)
    assert b.status == "finished", b.message
    got = [(sp.kind, sp.lam, sp.reaction) for sp in b.special_points
           if sp.kind in ("fold", "reaction-max", "reaction-min")]
    assert [g[0] for g in got] == [e.kind for e in p.expected]
    for (_, lam, reaction), e in zip(got, p.expected):
        assert lam == pytest.approx(e.lam, abs=1e-8)
        assert reaction == pytest.approx(e.reaction, abs=1e-8)
    assert b.snap_off.lam == pytest.approx(p.snap_off.lam, abs=1e-8)
    assert len(b) <= 150


SCALES = [(s, r) for s in (1e-6, 1.0, 1e6) for r in (1e-8, 1.0, 1e8)]
INNER = {"sine": lambda: SineLoad(1.5, x_end=4 * math.pi + 0.3),
         "cubic": lambda: CloseFoldCubic(1e-4)}


@pytest.fixture(scope="module")
def unscaled():
    return {name: _run(make()) for name, make in INNER.items()}


@pytest.mark.parametrize("s, r", SCALES)
@pytest.mark.parametrize("name", sorted(INNER))
def test_units_do_not_matter(unscaled, name, s, r):
    """Unknown ×s, load ×r, no scale hooks, default options: the same steps (within
    10 %) and the same folds to 1e-10 relative; and the folds are the closed-form ones
    in the new units."""
    ref = unscaled[name]
    inner = INNER[name]()
    p = Scaled(inner, s, r)
    b = _run(p)
    assert b.status == "finished" and b.stop_reason == "lambda_max", b.message
    assert abs(len(b) - len(ref)) <= 0.1 * len(ref)
    f, f0 = _folds(b), _folds(ref)
    assert len(f) == len(f0) == len(inner.fold_x)
    for a, c, x in zip(f, f0, inner.fold_x):
        assert a.status == "located"
        assert a.state[0] / s == pytest.approx(c.state[0], rel=1e-10)
        assert a.lam / r == pytest.approx(c.lam, rel=1e-10, abs=1e-10 * abs(inner.lam0))
        assert a.state[0] / s == pytest.approx(x, abs=X_TOL)


def test_explicit_scales_still_override():
    """A problem that states its weights and force scale is measured in them: the same
    problem in units ×1e6 with unit weights takes a different (much longer) branch in
    steps than with the scales from its start."""
    class Stated(Scaled):
        def norm_weights(self):
            return np.ones(1)

        def force_scale(self):
            return 1.0

    auto = _run(Scaled(SineLoad(1.5, x_end=4 * math.pi + 0.3), 1e3, 1.0))
    stated = _run(Stated(SineLoad(1.5, x_end=4 * math.pi + 0.3), 1e3, 1.0),
                  max_steps=2000)
    assert len(stated) > 2 * len(auto)
