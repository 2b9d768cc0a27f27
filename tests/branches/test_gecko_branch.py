"""The gecko strip's branch (docs/theory.md §3, §8) against independent references.

References: a dense displacement-controlled Newton solve (same model, no continuation),
the energy identity, Kendall's 90° force (docs/theory.md §6, soft limit), the free rigid
strip's P∞,free (docs/theory.md S8b, stiff limit).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.branches.common import E0, march, no_nan, traced

KENDALL_90 = 30.641e-3   # N/m, docs/theory.md §6
P_INF_FREE = 5.529       # N/m, docs/theory.md §6 (S8b)
SNAP = ('continuation.stop="snap-off"',)


def test_stable_part_agrees_with_dense_displacement_control():
    """Points of the stable part equal the displacement-controlled solution at their u."""
    from peelcont.model import newton_at

    problem, branch = traced(SNAP)
    assert branch.status == "finished" and branch.snap_off is not None
    u_s = branch.snap_off.lam
    grid = np.arange(0.25, u_s - 0.5, 0.25)
    ref = march(problem, grid)
    stable = np.flatnonzero(branch.stable & (branch.lam < grid[-1]) & (branch.lam > 0.25))
    assert stable.size > 100
    for i in stable[:: max(stable.size // 12, 1)]:
        u = float(branch.lam[i])
        near = grid[np.argmin(np.abs(grid - u))]
        q_ref, ok, _ = newton_at(problem, u, ref[near][0])  # start off the dense solve
        assert ok
        assert np.abs(branch.state(i) - q_ref).max() <= 1e-7, u  # same equilibrium
        assert math.isclose(branch.reaction[i], problem.reaction(q_ref, u), rel_tol=1e-7)


def test_energy_identity_and_peeling_work():
    _, branch = traced(SNAP)
    assert branch.work_agreement
    assert math.isclose(branch.peeling_work, branch.peeling_work_energy, rel_tol=1e-6)
    # the work is at least the adhesion energy released, which cannot exceed w∞ L_c
    assert branch.peeling_work > 0
    assert no_nan(branch)


def test_snap_off_is_the_first_loss_of_stability_and_a_located_fold():
    _, branch = traced(SNAP)
    so = branch.snap_off
    assert so.status == "located" and so.coincides_with == "fold"
    first_unstable = int(np.argmax(~branch.stable))
    assert first_unstable > 0 and np.all(branch.stable[:first_unstable])
    s = branch.arc_length
    assert s[first_unstable - 1] <= so.arc_length <= s[first_unstable]
    # at a fold λ is maximal: both neighbours lie below it
    assert branch.lam[first_unstable - 1] <= so.lam and branch.lam[first_unstable] <= so.lam
    assert so.lam > branch.peak_lambda


def test_large_maximum_step_gives_the_same_snap_off():
    """Deliberately large steps must not jump branches across the snap."""
    _, ref = traced(SNAP)
    _, coarse = traced(SNAP + ("continuation.max_lambda_step=5.0", "continuation.max_step=20.0"))
    assert coarse.snap_off is not None
    assert math.isclose(coarse.snap_off.lam, ref.snap_off.lam, rel_tol=1e-6)
    assert math.isclose(coarse.peak_reaction, ref.peak_reaction, rel_tol=1e-6)


def test_soft_strip_reaches_the_kendall_force():
    """E = E0/10, 300 elements: maximum force within 3% of Kendall's 90° force."""
    _, branch = traced(SNAP + (f"material.E={E0 / 10}",))
    assert branch.status == "finished" and no_nan(branch)
    assert abs(branch.peak_reaction / KENDALL_90 - 1) <= 0.03


@pytest.mark.slow
def test_softest_strip_reaches_the_kendall_force_on_a_fine_mesh():
    _, branch = traced(SNAP + (f"material.E={E0 / 30}", "mesh.elements=1200"))
    assert branch.status == "finished" and no_nan(branch)
    assert abs(branch.peak_reaction / KENDALL_90 - 1) <= 0.03


def test_coarse_mesh_snaps_early_as_a_located_fold():
    """E = E0/30 with 300 elements: the process zone is unresolved and the strip snaps
    element by element; the engine reports that early snap as a located fold."""
    _, branch = traced(SNAP + (f"material.E={E0 / 30}",))
    assert branch.status == "finished" and no_nan(branch)
    so = branch.snap_off
    assert so is not None and so.status == "located" and so.coincides_with == "fold"


def test_stiff_strip_reaches_the_free_rigid_limit():
    """E = 1e6 E0: peak within 3% of P∞,free (S8b)."""
    _, branch = traced(SNAP + (f"material.E={E0 * 1e6}",))
    assert no_nan(branch)
    assert abs(branch.peak_reaction / P_INF_FREE - 1) <= 0.03


@pytest.mark.slow
def test_stiffest_strip_reaches_the_free_rigid_limit_within_one_percent():
    _, branch = traced(SNAP + (f"material.E={E0 * 1e8}",))
    assert no_nan(branch)
    assert abs(branch.peak_reaction / P_INF_FREE - 1) <= 0.01
