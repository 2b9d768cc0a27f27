"""The engine against exact solutions, over every algorithm variant (STYLE 12).

For each small problem of ``tests/problems`` and each variant (deflated or plain
bordered elimination, forced banded LU, deliberately large steps, dense output):

* the run finishes at its λ bound (or the problem's terminal condition);
* every accepted state is on the exact solution curve;
* every expected special point is found, located, at its exact λ and reaction, and no
  unexpected ones are reported;
* the snap-off point (first loss of stability) is the exact one — with large steps too,
  i.e. no step jumped across a snap onto another branch;
* the stability flags agree with the exact inertia pattern, and nothing is NaN.
"""

import math

import numpy as np
import pytest

from peelcont.continuation import continuation
from tests.continuation.options_exact import exact_options
from tests.problems.catalog import WITH_EVENTS

VARIANTS = {
    "deflated": {},
    "elimination": {"bordered_solver": "elimination"},
    "lu": {"factorization": "lu"},
    # deliberately large steps: no resolution guard on the reaction either
    "large-steps": {"max_step": 5.0, "initial_step": 1.0, "reaction_tolerance": 1.0},
    "dense-output": {"max_lambda_step": 0.05},
}

#: Located special points must match the exact ones to these absolute errors (the
#: location tolerance is 1e-10 in arc length).
TOL = {"lam": 1e-9, "reaction": 1e-9}
#: Near-singular minima are located by minimization to ``minimum_tolerance`` times the
#: two steps around them (ContinuationOptions), each at most ``max_step``: the position
#: is known to that arc length δs, λ and the reaction P = k(λ − q) to |dλ/ds| δs ≤ δs
#: and |dP/ds| δs ≤ √2 k δs (unit tangent, unit weights; k = 1 here), while the
#: eigenvalue, flat at the minimum, is exact to ~½ μ'' δs² (1e-10 is far above that).
EIGENVALUE_TOL_MIN = 1e-10


def tol_min(b) -> dict:
    ds = b.options["minimum_tolerance"] * 2 * b.options["max_step"]
    return {"lam": ds, "reaction": math.sqrt(2) * ds}


def run(problem, **changes):
    base = {"lambda_max": problem.lambda_max, "max_step": 0.2, "n_eigenvalues": 1}
    opts = exact_options(**{**base, **changes})
    return continuation(problem, opts)


@pytest.fixture(scope="module")
def branches():
    cache = {}

    def get(name, variant):
        key = (name, variant)
        if key not in cache:
            p = WITH_EVENTS[name]()
            cache[key] = (p, run(p, **VARIANTS[variant]))
        return cache[key]
    return get


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name", sorted(WITH_EVENTS))
def test_branch_is_complete_and_exact(branches, name, variant):
    p, b = branches(name, variant)
    assert b.status == "finished", b.message
    assert b.stop_reason in ("lambda_max", "detached")
    for key in ("lam", "reaction", "arc_length", "work", "tangent_lambda", "reaction_rate"):
        assert np.all(np.isfinite(getattr(b, key))), key
    assert np.all(np.isfinite(b.energies["total"]))
    assert np.all(np.isfinite(b.states))
    assert len(b.state_indices) == len(b)  # state_stride = 1
    err = max(p.path_error(b.state(i), b.lam[i]) for i in b.state_indices)
    assert err < 1e-9
    assert np.all(np.diff(b.arc_length) > 0)
    if "max_lambda_step" in VARIANTS[variant]:
        assert np.abs(np.diff(b.lam)).max() <= 0.05 * (1 + 1e-12)


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name", sorted(WITH_EVENTS))
def test_special_points_are_the_exact_ones(branches, name, variant):
    p, b = branches(name, variant)
    found = [sp for sp in b.special_points if sp.kind != "snap-off"]
    assert [sp.kind for sp in found] == [e.kind for e in p.expected]
    for sp, ex in zip(found, p.expected):
        assert sp.status == "located", (sp.kind, sp.detail)
        tol = tol_min(b) if sp.kind == "near-singular" else TOL
        assert abs(sp.lam - ex.lam) <= tol["lam"], (sp.kind, sp.lam, ex.lam)
        assert abs(sp.reaction - ex.reaction) <= tol["reaction"], (sp.kind, sp.reaction)
        assert sp.precision <= 10 * b.options["location_tolerance"] or sp.kind == "near-singular"
        if sp.kind == "near-singular":
            assert abs(sp.eigenvalue - ex.eigenvalue) <= EIGENVALUE_TOL_MIN
            assert sp.inertia == 0
        assert math.isfinite(sp.work)


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name", sorted(WITH_EVENTS))
def test_snap_off_point_and_stability(branches, name, variant):
    p, b = branches(name, variant)
    ex = p.snap_off
    so = b.snap_off
    if ex is None:
        assert so is None
        assert np.all(b.stable)
        return
    assert so is not None and so.status == "located"
    assert abs(so.lam - ex.lam) <= TOL["lam"]
    assert abs(so.reaction - ex.reaction) <= TOL["reaction"]
    assert so.coincides_with in ("fold", "branch-point")
    # stable exactly up to the snap-off point, unstable right after it
    i = so.index
    assert np.all(b.stable[: i + 1]) and not b.stable[i + 1]
    # the stability pattern flips at every fold or branch point, nowhere else
    flips = np.flatnonzero(np.diff(b.stable.astype(int)))
    singular = [sp.index for sp in b.special_points if sp.kind in ("fold", "branch-point")]
    assert flips.tolist() == singular


@pytest.mark.parametrize("name", sorted(WITH_EVENTS))
def test_large_steps_do_not_jump_branches(branches, name):
    p, fine = branches(name, "dense-output")
    _, coarse = branches(name, "large-steps")
    if fine.snap_off is None:
        assert coarse.snap_off is None
    else:
        assert coarse.snap_off.lam == pytest.approx(fine.snap_off.lam, abs=1e-9)
        # the energy identity is exact at the located state whatever the steps were
        assert coarse.peeling_work_energy == pytest.approx(fine.peeling_work_energy,
                                                           rel=1e-9, abs=1e-12)
    assert [sp.kind for sp in coarse.special_points] == [sp.kind for sp in fine.special_points]
    assert len(coarse) < len(fine)


WITH_MINIMA = sorted(n for n in WITH_EVENTS
                     if any(e.kind == "near-singular" for e in WITH_EVENTS[n]().expected))


@pytest.mark.parametrize("name", WITH_MINIMA)
def test_near_singular_minima_cost_few_solves_and_tightening_changes_nothing(branches, name):
    """A minimum of the lowest eigenvalue is flat: located to ``minimum_tolerance`` of its
    bracket, the eigenvalue is already exact to the test tolerance, so a far tighter
    location gives the same value; each costs a handful of solves per minimum, the
    tighter one hardly more (past the eigenvalue's resolution only the closing steps
    remain)."""
    p, b = branches(name, "deflated")
    minima = [sp for sp in b.special_points if sp.kind == "near-singular"]
    assert minima
    tight = run(WITH_EVENTS[name](), minimum_tolerance=1e-9)
    tight_minima = [sp for sp in tight.special_points if sp.kind == "near-singular"]
    assert len(tight_minima) == len(minima)
    for sp, st in zip(minima, tight_minima):
        assert abs(sp.eigenvalue - st.eigenvalue) <= EIGENVALUE_TOL_MIN
        assert sp.iterations <= 20
    solves = sum(sp.iterations for sp in minima)
    assert solves <= 10 * len(minima)
    assert sum(sp.iterations for sp in tight_minima) <= solves + 2 * len(minima)
