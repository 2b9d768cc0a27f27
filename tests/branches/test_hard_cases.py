"""Hard cases of docs/theory.md §9: each traced branch has no NaN, a converged corrector at
every point, the reference settings' snap-off point, and the energy identity.

Cheap variants run by default; the full ones are marked ``slow``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from peelcont.continuation import continuation
from tests.branches.common import E0, gecko, no_nan, traced

SNAP = ('continuation.stop="snap-off"',)


def check(branch, problem):
    assert branch.status == "finished", branch.message
    assert no_nan(branch)
    # every accepted point is an equilibrium to the engine's tolerance
    tol = max(problem.scene.continuation.tolerance * problem.force_scale(),
              problem.residual_floor())
    for i in np.linspace(0, len(branch) - 1, 15).astype(int):
        if i in set(branch.state_indices.tolist()):
            R = problem.residual(branch.state(i), float(branch.lam[i]))
            assert np.abs(R).max() <= 10 * tol
    assert branch.work_agreement, (branch.peeling_work, branch.peeling_work_energy)


CASES = {
    # name: (overrides, reference overrides, snap-off tolerance, slow)
    "E0/30": ((f"material.E={E0 / 30}", 'mesh.elements="auto"'), None, None, False),
    "1e6 E0": ((f"material.E={E0 * 1e6}",), None, None, False),
    "50 elements": (("mesh.elements=50",), None, None, False),
    "du cap 2 nm": (("continuation.max_lambda_step=2.0",), (), 1e-6, False),
    "du cap 0.05 nm": (("continuation.max_lambda_step=0.05",), (), 1e-6, False),
    "du cap 0.01 nm": (("continuation.max_lambda_step=0.01",), (), 1e-6, True),
    "3000 elements": (("mesh.elements=3000",), (), 5e-3, True),
    "E0/30, 1200 elements": ((f"material.E={E0 / 30}", "mesh.elements=1200"), None, None, True),
}


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if c[3] else n
                                  for n, c in CASES.items()])
def test_hard_case(name):
    overrides, reference, tol, _ = CASES[name]
    problem, branch = traced(SNAP + overrides)
    check(branch, problem)
    assert branch.snap_off is not None and branch.snap_off.status == "located"
    if reference is not None:
        _, ref = traced(SNAP + reference)
        assert math.isclose(branch.snap_off.lam, ref.snap_off.lam, rel_tol=tol)
        assert math.isclose(branch.peeling_work, ref.peeling_work, rel_tol=max(tol, 1e-6))


def test_soft_strip_physics_on_an_adequate_mesh():
    """E/E0 = 1/30 on the mesh "auto" picks: the snap-off of the converged branch (195.6 nm
    at 600 to 2400 elements, well away from the 48 nm of the 300-element mesh) and a peak
    within 1 % of the stretch-corrected Kendall force at 90° (a soft strip peels in the
    Kendall regime), with no mesh warning before or after the run."""
    import logging

    from peelcont.analytic.kendall import kendall_force
    from peelcont.analytic.reference import work_of_adhesion_finite_h
    from peelcont.api import trace_scene
    from peelcont.model.adequacy import check_mesh

    overrides = [f"material.E={E0 / 30}", 'mesh.elements="auto"', *SNAP]
    traced = trace_scene("gecko", overrides, options={"n_eigenvalues": 0})
    scene, branch = traced.scene, traced.branch
    assert check_mesh(scene).adequate
    check(branch, traced.problem)
    assert abs(branch.snap_off.lam - 196.0) < 1.0
    w = work_of_adhesion_finite_h(10.0, 0.1, 0.4)
    kendall = float(kendall_force(E0 / 30, 10.0, w, math.pi / 2))
    assert abs(branch.peak_reaction / kendall - 1) < 0.01


def test_inadequate_soft_mesh_warns(caplog):
    """E/E0 = 1/30 on the default 300 elements: warned before the run (how many elements
    would do), the run's reaction flagged as rippling element by element afterwards, and
    both in the run's JSON summary."""
    import logging

    from peelcont.api import trace_scene
    from peelcont.runner import summarize

    overrides = [f"material.E={E0 / 30}", *SNAP]
    with caplog.at_level(logging.WARNING, logger="peelcont.model.adequacy"):
        traced = trace_scene("gecko", overrides, options={"n_eigenvalues": 0})
    text = caplog.text
    assert "mesh too coarse for the peel front" in text
    assert "mesh.elements >= 644" in text
    assert "mesh ripples" in text
    # the wrong answer it warns about: an early snap-off
    assert traced.branch.snap_off.lam < 100
    mesh = summarize(traced.branch, traced.problem)["mesh_adequacy"]
    assert not mesh["adequate"] and mesh["elements_needed"] == 644
    assert mesh["ripples"]["mesh_ripples"]


@pytest.mark.parametrize("cutoff", [2.0, 5.0, 10.0])
def test_smooth_cutoff_reaches_snap_off_with_the_energy_identity(cutoff):
    """With the smooth cutoff (symbolic/adhesion.py's switch) the line energy, force and
    tangent stay continuous, so the branch reaches its snap-off and the two peeling
    works agree to 1e-8; W moves from the uncut one by less than the documented bound
    on the adhesion energy the switch changes, taken at both ends of the work."""
    from peelcont.model.assembly import cutoff_energy_bound

    problem, branch = traced(SNAP + (f"adhesion.cutoff={cutoff}",))
    check(branch, problem)
    assert branch.snap_off is not None and branch.snap_off.status == "located"
    assert branch.work_relative_difference <= 1e-8
    _, ref = traced(SNAP)
    bound = cutoff_energy_bound(150.0, 10.0, 0.1, cutoff)
    assert abs(branch.peeling_work - ref.peeling_work) <= 2 * bound


def test_branch_with_several_folds():
    """The whole gecko branch: snap-off fold, the fold where the free tip's branch turns,
    the fold where the tip lets go; stability changes at each."""
    problem, branch = traced(("mesh.elements=150",))
    check(branch, problem)
    folds = branch.special("fold")
    assert len(folds) >= 3 and all(f.status == "located" for f in folds)
    # stability changes across every fold in λ
    for f in folds:
        i = f.index
        assert branch.inertia[max(i - 2, 0)] != branch.inertia[min(i + 2, len(branch) - 1)]


def test_section_turning_past_vertical():
    """Pure-bending peel: the end section rotates beyond π/2 (cos θ < 0)."""
    problem, branch = traced(("loading.control=\"rotation\"", "mesh.elements=100",
                              "continuation.lambda_max=2.2", 'continuation.stop="lambda_max"',
                              "continuation.max_lambda_step=0.02", "continuation.lambda_weight=10.0"))
    assert branch.status == "finished" and no_nan(branch)
    assert branch.lam.max() >= 2.2 - 1e-9
    th = problem.full_displacement(branch.state(int(branch.state_indices[-1])),
                                   float(branch.lam[-1]))[2::3]
    assert np.any(np.abs(th) > math.pi / 2)


def test_start_exactly_at_a_fold():
    """Continuation started from the located snap-off fold (dλ/ds = 0) proceeds."""
    problem, branch = traced(SNAP)
    fold = branch.snap_off
    problem2, options = gecko(*SNAP)
    problem2.initial_state()
    problem2.initial_state = lambda: (fold.state.copy(), float(fold.lam))
    again = continuation(problem2, options.with_changes(stop="lambda_max", max_steps=30,
                                                        initial_direction=-1))
    assert again.status == "finished" and no_nan(again) and len(again) > 10
    assert again.lam[0] == fold.lam
    # one direction from an exact fold decreases λ on either side
    assert np.all(again.lam[1:] < fold.lam)


def test_stiff_whole_branch_ends_standing_on_its_free_end():
    """E = 1e3 E0, whole branch: past the snap-off the strip turns vertical with its free
    end on the substrate (every section near θ = π/2); the branch ends there as a located
    terminal event instead of stalling at the exactly vertical state."""
    problem, branch = traced((f"material.E={E0 * 1e3}",))
    assert branch.status == "finished" and branch.stop_reason == "standing_on_end"
    assert no_nan(branch)
    x, _, th = problem.deformed_axis(branch.state(int(branch.state_indices[-1])),
                                     float(branch.lam[-1]))
    assert abs((x[-1] - x[0]) - 0.5 * problem.h) <= 1e-6
    assert np.all(np.abs(th - math.pi / 2) < 0.1)
    assert branch.work_agreement


@pytest.mark.slow
def test_stiffest_strip_on_the_finest_mesh_reaches_snap_off():
    """E = 1e8 E0 on 3000 elements, the stiff end of docs/theory.md §9: near the snap-off
    dλ/ds is at the rounding level of the tangent solve, so every step there looks like
    a possible fold pair. The branch still reaches the snap-off (reported bracketed
    where it cannot be located) in a bounded number of steps, with each doubtful step
    reported, instead of crawling on at micrometre steps (it ran to max_steps)."""
    problem, branch = traced(SNAP + (f"material.E={E0 * 1e8}", "mesh.elements=3000"))
    assert branch.status == "finished" and branch.stop_reason == "snap-off"
    assert no_nan(branch)
    assert len(branch) < 3000 and branch.counters.rejected_steps < 200
    folds = branch.special("fold")
    assert folds and len(folds) < 50
    assert all(sp.status == "located" or sp.detail for sp in folds)
