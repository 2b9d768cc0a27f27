"""The shear-rigid beam's branch (docs/theory.md §4) against the shear-flexible one and
the analytic limits of §6.

Expected difference (docs/theory.md §4): the free overhang L − L_c carries the bending at
the peak force, and as a cantilever under an end force it is more compliant with shear
by (h/(L − L_c))² E/(4κG). That bounds the relative difference of the two beams' peak
forces from above, and sets its order: the shear-rigid strip is the stiffer one, so its
peak is higher, by more than a tenth of the bound.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.branches.common import E0, no_nan, traced

KENDALL_90 = 30.641e-3   # N/m, docs/theory.md §6
P_INF_FREE = 5.529       # N/m, docs/theory.md §6 (S8b)
SNAP = ('continuation.stop="snap-off"',)
RIGID = SNAP + ("beam.shear=false",)


def cantilever_shear_bound(scene) -> float:
    """(h/(L − L_c))² E/(4κG): the overhang's relative shear compliance (theory §4)."""
    g, m = scene.geometry, scene.material
    shear_modulus = m.E / (2.0 * (1.0 + m.nu))
    overhang = g.length - g.adhesive_length
    return (g.height / overhang) ** 2 * m.E / (4.0 * m.shear_factor * shear_modulus)


def test_shear_rigid_peak_exceeds_the_flexible_one_by_the_overhang_shear_compliance():
    problem, rigid = traced(RIGID)
    _, flexible = traced(SNAP)
    assert rigid.status == flexible.status == "finished" and no_nan(rigid)
    bound = cantilever_shear_bound(problem.scene)
    difference = rigid.peak_reaction / flexible.peak_reaction - 1.0
    assert 0.1 * bound < difference < bound, (difference, bound)
    # the snap-off moves by the same order, the same way
    assert 0.1 * bound < rigid.snap_off.lam / flexible.snap_off.lam - 1.0 < bound


def test_shear_rigid_branch_keeps_the_energy_identity():
    _, rigid = traced(RIGID)
    assert rigid.work_agreement
    assert math.isclose(rigid.peeling_work, rigid.peeling_work_energy, rel_tol=1e-6)
    so = rigid.snap_off
    assert so.status == "located" and so.coincides_with == "fold"


def test_shear_rigid_needs_no_more_newton_iterations_per_point():
    """The penalty's round-off stays below the Newton tolerance: a point of the
    shear-rigid branch costs the flexible one's corrections (theory §4)."""
    _, rigid = traced(RIGID)
    _, flexible = traced(SNAP)
    per_point = [np.mean(b.newton_iterations) for b in (rigid, flexible)]
    assert per_point[0] <= 1.05 * per_point[1], per_point


def test_soft_shear_rigid_strip_reaches_the_kendall_force():
    """E = E0/10: Kendall's 90° force does not depend on the beam's shear (§6)."""
    _, branch = traced(RIGID + (f"material.E={E0 / 10}",))
    assert branch.status == "finished" and no_nan(branch)
    assert abs(branch.peak_reaction / KENDALL_90 - 1) <= 0.03


@pytest.mark.slow
def test_stiff_shear_rigid_strip_reaches_the_free_rigid_limit():
    """E = 1e6 E0: peak within 3 % of P∞,free (S8b), a limit without elasticity."""
    _, branch = traced(RIGID + (f"material.E={E0 * 1e6}",))
    assert no_nan(branch)
    assert abs(branch.peak_reaction / P_INF_FREE - 1) <= 0.03


def test_the_shear_rigid_plateau_ripple_pair_is_counted_not_located():
    """On 300 elements the shear-rigid reaction, nearly flat before the snap-off, turns
    twice inside one element length (a minimum, then a maximum a few 1e-7 higher): the
    peel front crossing an element. It is the mesh's: 600 elements have no turn there.
    The pair is counted (both turns), not located; the peak and the fold are."""
    from peelcont.model.adequacy import RIPPLE_CYCLE

    problem, rigid = traced(RIGID)
    kinds = [sp.kind for sp in rigid.special_points]
    assert kinds == ["reaction-max", "fold", "snap-off"]
    assert rigid.counters.ripple_extrema == 2
    _, every = traced(RIGID, locate_ripples=True)
    pair = [sp for sp in every.special_points if sp.kind.startswith("reaction-")][1:]
    assert [sp.kind for sp in pair] == ["reaction-min", "reaction-max"]
    assert pair[1].lam - pair[0].lam <= RIPPLE_CYCLE * problem.mesh.element_length
    assert 0 < pair[1].reaction - pair[0].reaction < 1e-5 * pair[0].reaction
    _, fine = traced(RIGID + ("mesh.elements=600",), locate_ripples=True)
    assert [sp.kind for sp in fine.special_points] == ["reaction-max", "fold", "snap-off"]
