"""Branch switching at a simple branch point, on the exact pitchfork and transcritical
problems: the bifurcating branch found from the null vectors must be the closed-form
secondary branch (every point to 1e-8), both halves of it."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.codim2.branch_switch import branch_directions, switch_branch
from peelcont.continuation import ContinuationOptions, Stepper
from tests.problems.pitchfork import Pitchfork
from tests.problems.transcritical import Transcritical

OPTIONS = dict(stop="lambda_max", locate=("fold", "branch-point"), tolerance=1e-12)


def trace(problem, lam_max, lam_min=-10.0):
    opts = ContinuationOptions(lambda_max=lam_max, lambda_min=lam_min, max_steps=400,
                               **OPTIONS)
    st = Stepper(problem, opts)
    while st.status == "running":
        st.step()
    return st.result(), opts


def branch_point(branch):
    (bp,) = [sp for sp in branch.special_points if sp.kind == "branch-point"]
    assert bp.status == "located"
    i = bp.index
    tangent = np.append(branch.state(i + 1) - branch.state(i),
                        branch.lam[i + 1] - branch.lam[i])
    return bp, tangent


@pytest.mark.parametrize("c", [1.0, 3.0])
def test_pitchfork_switches_onto_the_secondary_branch(c):
    problem = Pitchfork(c)
    branch, opts = trace(problem, 2 * (1 + c) / c)
    bp, tangent = branch_point(branch)
    assert bp.lam == pytest.approx((1 + c) / c, abs=1e-9)
    dirs = branch_directions(problem, bp.state, bp.lam, tangent)
    # the secondary branch leaves the branch point along q1 at constant λ
    assert abs(abs(dirs.new[0]) - 1.0) < 1e-6 and abs(dirs.new[2]) < 1e-6
    _, halves = switch_branch(problem, bp.state, bp.lam, tangent, options=opts)
    signs = set()
    for b in halves:
        assert len(b) > 10
        q1, q2, lam = b.states[:, 0], b.states[:, 1], b.lam
        # closed form: q2 = (cλ − ½)/(c + ½), q1² = q2 − 1
        assert np.max(np.abs(q2 - (c * lam - 0.5) / (c + 0.5))) < 1e-8
        assert np.max(np.abs(q1**2 - (q2 - 1.0))) < 1e-8
        assert np.all(lam >= bp.lam - 1e-12)  # away from the branch point, up in λ
        signs.add(np.sign(q1[-1]))
    assert signs == {1.0, -1.0}


def test_transcritical_switches_onto_the_crossing_branch():
    problem = Transcritical()
    branch, opts = trace(problem, 1.0, lam_min=-2.0)
    assert np.max(np.abs(branch.states)) < 1e-12  # the traced branch is the trivial one
    bp, tangent = branch_point(branch)
    assert abs(bp.lam) < 1e-9
    dirs = branch_directions(problem, bp.state, bp.lam, tangent)
    # the crossing branch q1 = q2 = λ: direction (1, 1, 1)/√3
    assert np.allclose(np.abs(dirs.new), np.ones(3) / np.sqrt(3), atol=1e-6)
    _, halves = switch_branch(problem, bp.state, bp.lam, tangent, options=opts)
    ends = []
    for b in halves:
        assert len(b) >= 5
        lam = b.lam[b.state_indices]
        assert np.max(np.abs(b.states[:, 0] - lam)) < 1e-8
        assert np.max(np.abs(b.states[:, 1] - lam)) < 1e-8
        ends.append(b.lam[-1])
    # both directions: one half up to λ_max, the other down to λ_min
    assert max(ends) == pytest.approx(1.0) and min(ends) == pytest.approx(-2.0)
