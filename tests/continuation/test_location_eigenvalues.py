"""Root location computes eigenvalues only where they are reported.

MultiFold (tests/problems/multi_fold.py): K = k + α cos q, and the reaction P = α sin q
has its extrema at cos q = 0, where K = k exactly. Its folds and reaction extrema are
located by test functions that need no eigenvalue (dλ/ds, dP/ds), so the eigensolver
runs once per accepted or rejected step and once per reported special point — not at
every root-finder evaluation — and the reported eigenvalues are those of the state,
from the factorization of the evaluation that reported it.
"""

import math

import numpy as np
import pytest

from peelcont.continuation import continuation
from tests.continuation.options_exact import exact_options
from peelcont.continuation import special_points as spm
from peelcont.linalg.banded import banded_to_dense
from tests.problems.multi_fold import Embedded, MultiFold


def _run(problem, **kw):
    opts = exact_options(lambda_max=problem.lambda_max, max_step=0.2, **kw)
    return continuation(problem, opts)


def test_reaction_extrema_report_the_exact_eigenvalue():
    p = MultiFold(lambda_max=13.0)
    b = _run(p, n_eigenvalues=1)
    ext = [sp for sp in b.special_points if sp.kind.startswith("reaction-")]
    assert len(ext) >= 4
    for sp in ext:
        assert sp.status == "located"
        assert sp.eigenvalue == pytest.approx(p.k, abs=1e-9)  # cos q = 0 there
        assert sp.eigenvalue == pytest.approx(p.k + p.alpha * math.cos(sp.state[0]), abs=1e-13)
        assert sp.inertia == 0


def test_eigensolves_are_one_per_solved_step_and_reported_point():
    p = MultiFold(lambda_max=13.0)
    b = _run(p, n_eigenvalues=1)
    c = b.counters
    roots = [sp for sp in b.special_points if sp.kind != "snap-off"]  # snap-off: the fold's
    assert c.location_solves > 3 * len(roots)  # root finding took several evaluations
    # initial point, every corrector run of a step, one per located point, one for the
    # located lambda bound that ends the branch
    assert c.eigen_solves <= 1 + c.steps + c.rejected_steps + len(roots) + 1


def test_branch_end_at_a_located_bound_has_its_eigenvalues():
    p = MultiFold(lambda_max=6.0)
    b = _run(p, n_eigenvalues=1)
    # the bound is located to location_tolerance (1e-10) in arc length, and |dλ/ds| <= 1
    assert b.stop_reason == "lambda_max" and b.lam[-1] == pytest.approx(6.0, abs=1e-10)
    q_end = b.state(len(b) - 1)[0]
    assert b.lowest_eigenvalues[-1, 0] == pytest.approx(p.k + p.alpha * math.cos(q_end),
                                                        abs=1e-13)


@pytest.mark.parametrize("kept", [spm.RESULTS_KEPT, 0])
def test_reported_state_is_the_root_finders_state(monkeypatch, kept):
    """A located point is a state the root finder evaluated (without eigenvalues), and
    the eigenvalues reported with it are those of that very state: from the kept
    factorization, or (kept = 0: none kept) re-solved from the same start, bit for
    bit."""
    monkeypatch.setattr(spm, "RESULTS_KEPT", kept)
    seen = []
    orig = spm.LocationContext.solve

    def solve(self, base, sigma, h_ref, n_eigenvalues=0, end=None, reported=True):
        point = orig(self, base, sigma, h_ref, n_eigenvalues, end, reported)
        seen.append((reported, point.q.copy(), point.lam, point.eigenvalues.size))
        return point

    monkeypatch.setattr(spm.LocationContext, "solve", solve)
    problem = Embedded(MultiFold(lambda_max=8.0))
    b = _run(problem, n_eigenvalues=3)
    kinds = {sp.kind for sp in b.special_points}
    assert {"fold", "reaction-max", "reaction-min"} <= kinds
    assert not any(r for r, *_ in seen), "no solve was asked for eigenvalues up front"
    located = [sp for sp in b.special_points if sp.status == "located"
               and sp.kind != "snap-off"]
    assert len(located) >= 3
    for sp in located:
        twin = [s for s in seen if np.array_equal(s[1], sp.state)]
        assert twin, f"{sp.kind}: a reported state that the root finder never evaluated"
        assert twin[-1][3] == 0 and twin[-1][2] == sp.lam
        ab = problem.linearize(sp.state, sp.lam).tangent
        exact = np.linalg.eigvalsh(banded_to_dense(ab))[0]
        assert sp.eigenvalue == pytest.approx(exact, abs=1e-10 * max(1.0, abs(exact)))
    assert all(np.isfinite(sp.eigenvalue) for sp in b.special_points)
