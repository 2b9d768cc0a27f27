"""The gecko strip just below the cusp in E (issue 18): the snap-off fold and the fold
where the branch turns back merge at E ≈ 11330 (E/E0 ≈ 5665; at E = 11330 only a
near-singular minimum μ₀ = 2e-7 is left). At E = 11329 they lie 0.034 apart in arc
length, inside one step of the default settings (~0.2 there), and |Δλ| between them is
1.8e-7 nm: the end signs of dλ/ds of that step agree. Without fold-pair detection the
engine reported no fold there, and the snap-off at the fold of u ≈ 195 nm.

The reaction resolution is the one the pair was found with
(``continuation.reaction_tolerance = 3e-5``): the finer default resolves the reaction
there with steps short enough that each fold gets a step of its own, and the pair
detection would not be exercised.

The reference is an independent trace of the same scene with the plain sign test alone
(fold-pair detection off, no eigenvalues) and steps of a quarter of the folds'
separation, where each fold has a step of its own.
"""

from __future__ import annotations

import math

import pytest

import peelcont.continuation.stepper as stepper_module
from peelcont.continuation import continuation
from peelcont.continuation.pairs import Examination
from tests.branches.common import gecko

SCENE = ("material.E=11329", "continuation.reaction_tolerance=3e-5")


def _trace(*overrides, eigenvalues=0, **changes):
    problem, options = gecko(*SCENE, *overrides, eigenvalues=eigenvalues, **changes)
    problem.initial_state()
    return continuation(problem, options, events=problem.terminal_events())


@pytest.fixture(scope="module")
def branch():
    return _trace()


def test_both_close_folds_and_the_snap_off_are_found(branch):
    assert branch.status == "finished", branch.message
    folds = branch.special("fold")
    near = [f for f in folds if f.lam < 10]
    assert len(near) == 2 and all(f.status == "located" for f in near)
    assert near[0].detail.startswith("maximum") and near[1].detail.startswith("minimum")
    # closer than the step the default settings take there: one step held both
    assert near[1].arc_length - near[0].arc_length < 0.05
    assert branch.counters.fold_pairs >= 1
    snap = branch.snap_off
    assert snap is not None and snap.status == "located"
    assert snap.coincides_with == "fold" and snap.lam == near[0].lam


def test_the_snap_off_fold_agrees_with_a_trace_that_resolves_the_pair(branch, monkeypatch):
    folds = [f for f in branch.special("fold") if f.lam < 10]
    separation = folds[1].arc_length - folds[0].arc_length
    monkeypatch.setattr(stepper_module, "examine",
                        lambda a, b, ctx, cosine=None: Examination("none"))
    ref = _trace('continuation.stop="snap-off"', max_step=separation / 4)
    assert ref.counters.fold_pairs == 0
    assert ref.snap_off is not None and ref.snap_off.status == "located"
    assert math.isclose(branch.snap_off.lam, ref.snap_off.lam, rel_tol=1e-9)
    assert math.isclose(branch.snap_off.reaction, ref.snap_off.reaction, rel_tol=1e-6)
