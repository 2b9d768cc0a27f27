"""The mesh-adequacy rule (peelcont/model/adequacy.py): lengths from the scene, the
element count of "auto", the warning and the scene key."""

from __future__ import annotations

import logging
import math

import pytest

from peelcont.analytic.reference import work_of_adhesion_finite_h
from peelcont.model import adequacy
from peelcont.scene import load_scene
from peelcont.errors import SceneError


def test_work_of_adhesion_is_the_analytic_finite_thickness_one():
    # independent closed form of peelcont.analytic (docs/theory.md §6)
    w = adequacy.work_of_adhesion(0.1, 0.4, 10.0)
    assert math.isclose(w, work_of_adhesion_finite_h(10.0, 0.1, 0.4), rel_tol=1e-9)


def test_process_zone_scales_with_the_square_root_of_stiffness():
    a = adequacy.check_mesh(load_scene("gecko", ["material.E=2"]))
    b = adequacy.check_mesh(load_scene("gecko", ["material.E=200"]))
    assert math.isclose(b.process_zone / a.process_zone, 10.0, rel_tol=1e-12)
    assert math.isclose(b.bending_length / a.bending_length, 100 ** 0.25, rel_tol=1e-12)


def test_default_gecko_mesh_is_adequate_and_soft_one_is_not():
    assert adequacy.check_mesh(load_scene("gecko")).adequate
    soft = adequacy.check_mesh(load_scene("gecko", [f"material.E={2 / 30}"]))
    assert not soft.adequate
    # the needed count resolves the zone with the stated number of elements
    assert soft.process_zone / (200.0 / soft.elements_needed) >= adequacy.MIN_ELEMENTS_PER_ZONE
    assert soft.process_zone / (200.0 / (soft.elements_needed - 1)) < adequacy.MIN_ELEMENTS_PER_ZONE
    assert str(soft.elements_needed) in soft.message()


@pytest.mark.parametrize("E", [2 / 30, 0.2, 2.0, 200.0, 2e6])
def test_auto_meets_its_own_rule_and_puts_the_adhesive_end_on_a_node(E):
    scene = load_scene("gecko", [f"material.E={E}", 'mesh.elements="auto"'])
    n = scene.elements
    check = adequacy.check_mesh(scene)
    assert check.adequate and check.estimated_error <= scene.mesh.target_error * (1 + 1e-12)
    assert abs(150.0 * n / 200.0 - round(150.0 * n / 200.0)) < 1e-9


def test_tighter_target_needs_more_elements():
    coarse = load_scene("gecko", ['mesh.elements="auto"', "mesh.target_error=1e-2"])
    fine = load_scene("gecko", ['mesh.elements="auto"', "mesh.target_error=1e-4"])
    assert fine.elements > coarse.elements


def test_elements_key_accepts_auto_and_names_it_when_wrong():
    assert load_scene("gecko", ['mesh.elements="auto"']).mesh.auto
    with pytest.raises(SceneError, match='or "auto"'):
        load_scene("gecko", ['mesh.elements="many"'])
    with pytest.raises(SceneError, match="target_error"):
        load_scene("gecko", ["mesh.target_error=0"])


def test_warning_is_logged_only_for_an_inadequate_mesh(caplog):
    with caplog.at_level(logging.WARNING, logger="peelcont.model.adequacy"):
        adequacy.warn_if_inadequate(load_scene("gecko"))
        assert caplog.text == ""
        adequacy.warn_if_inadequate(load_scene("gecko", ["material.E=0.2", "mesh.elements=100"]))
    assert "mesh too coarse" in caplog.text and "372" in caplog.text


class _Branch:
    def __init__(self, lam, reaction):
        self.lam, self.reaction, self.snap_off = lam, reaction, None


def test_ripples_are_extrema_about_one_element_apart():
    import numpy as np

    lam = np.linspace(0.0, 20.0, 401)
    smooth = 1.0 - (lam - 15.0) ** 2 / 400.0
    le = 0.5
    rippled = smooth + 0.05 * np.sin(2 * np.pi * lam / le)
    r = adequacy.reaction_ripples(_Branch(lam, rippled), le)
    assert r.mesh_ripples and r.extrema >= 70
    assert math.isclose(r.median_spacing, le / 2, rel_tol=0.1)
    assert not adequacy.reaction_ripples(_Branch(lam, smooth), le).mesh_ripples
    # extrema ten elements apart are not the mesh's
    slow = smooth + 0.05 * np.sin(2 * np.pi * lam / (10 * le))
    assert not adequacy.reaction_ripples(_Branch(lam, slow), le).mesh_ripples


def test_a_branch_without_points_has_no_ripples():
    """A run that fails at its start (a fuzzed scene found it) reports no extrema."""
    import numpy as np

    r = adequacy.reaction_ripples(_Branch(np.empty(0), np.empty(0)), 0.5)
    assert r.extrema == 0 and not r.mesh_ripples


def test_ripples_report_their_largest_peak_to_peak_and_the_counted_ones():
    import numpy as np
    from types import SimpleNamespace

    lam = np.linspace(0.0, 20.0, 801)
    le = 0.5
    # ripples of growing amplitude: peak-to-peak 2 a(λ), largest at the end (λ = 20)
    rippled = 1.0 + 0.01 * (1 + lam / 20) * np.sin(2 * np.pi * lam / le)
    b = _Branch(lam, rippled)
    b.counters = SimpleNamespace(ripple_extrema=7, ripple_minima=3)
    r = adequacy.reaction_ripples(b, le)
    assert (r.counted_extrema, r.counted_minima) == (7, 3)
    # the last pair of extrema, a quarter period before λ = 20: 2 · 0.01 · (2 − 1/160)
    assert math.isclose(r.max_amplitude, 0.04, rel_tol=0.01)
    assert r.as_dict()["max_amplitude"] == r.max_amplitude
    smooth = adequacy.reaction_ripples(_Branch(lam, 1.0 - (lam - 15.0) ** 2 / 400.0), le)
    assert math.isnan(smooth.max_amplitude) and smooth.as_dict()["max_amplitude"] is None


def _detection(kind, lam, value, previous_lam, previous_value, neighbours=(),
               reaction_max=1.0):
    from peelcont.continuation.events import Detection

    return Detection(kind, lam, value, tuple(neighbours), previous_lam, previous_value,
                     reaction_max)


@pytest.mark.parametrize("kind,lam,value,prev_lam,prev_value,top,ripple", [
    # a minimum of the reaction half an element after a maximum 0.4 % higher: a ripple
    ("reaction-min", 10.33, 0.0304, 10.0, 0.0305, 0.0312, True),
    # the same two elements apart: not (a cycle is about one element)
    ("reaction-min", 11.1, 0.0304, 10.0, 0.0305, 0.0312, False),
    # a jump of 10 % of the reaction: not small
    ("reaction-min", 10.33, 0.0275, 10.0, 0.0305, 0.0312, False),
    # no previous turn: the first extremum is located
    ("reaction-max", 10.0, 0.0305, math.nan, math.nan, 0.0300, False),
    # a maximum below the top by more than its own ripple: a ripple
    ("reaction-max", 10.66, 0.0306, 10.33, 0.0304, 0.0312, True),
    # a maximum that may be the peak (within one ripple of the top, or above it): not
    ("reaction-max", 10.66, 0.0311, 10.33, 0.0309, 0.0312, False),
    ("reaction-max", 10.66, 0.0313, 10.33, 0.0311, 0.0312, False),
])
def test_ripple_rule_of_reaction_extrema(kind, lam, value, prev_lam, prev_value, top, ripple):
    d = _detection(kind, lam, value, prev_lam, prev_value, reaction_max=top)
    assert adequacy.is_ripple(d, 0.6667) is ripple


@pytest.mark.parametrize("value,neighbours,prev_lam,ripple", [
    (8.1e-6, (8.6e-6, 8.5e-6), 9.33, True),    # shallow, one element after the last
    (8.1e-6, (8.6e-6, 8.5e-6), 8.0, False),    # three elements after it
    (3.0e-6, (8.6e-6, 8.5e-6), 9.33, False),   # deep: may hide a pair of folds
    (-1e-9, (8.6e-6, 8.5e-6), 9.33, False),    # not positive
])
def test_ripple_rule_of_eigenvalue_minima(value, neighbours, prev_lam, ripple):
    d = _detection("near-singular", 10.0, value, prev_lam, 8.2e-6, neighbours)
    assert adequacy.is_ripple(d, 0.6667) is ripple


def test_soft_strip_counts_its_ripples_and_keeps_its_peak():
    """E/E0 = 0.1 on 300 elements to u = 50 nm (the peak at 47.25 nm and the ripples
    before and after it): with the default the extrema and minima the peel front makes
    element by element are counted, not located; the accepted points, the first maximum
    and the peak force are those of the run that locates every one."""
    from peelcont.api import trace_scene

    common = ["material.E=0.2", "continuation.lambda_max=50.0"]
    every = trace_scene("gecko", common + ["continuation.locate_ripples=true"]).branch
    counted = trace_scene("gecko", common).branch
    assert every.counters.ripple_extrema == every.counters.ripple_minima == 0
    c = counted.counters
    assert c.ripple_extrema >= 8 and c.ripple_minima >= 4
    assert c.location_solves < every.counters.location_solves / 2
    import numpy as np

    np.testing.assert_array_equal(every.lam, counted.lam)
    assert counted.peak_reaction == every.peak_reaction
    assert counted.peak_lambda == every.peak_lambda
    first = [b.special("reaction-max")[0] for b in (every, counted)]
    assert (first[0].lam, first[0].reaction) == (first[1].lam, first[1].reaction)
    n_every = len(every.special("reaction-max")) + len(every.special("reaction-min"))
    n_counted = len(counted.special("reaction-max")) + len(counted.special("reaction-min"))
    assert n_counted + c.ripple_extrema == n_every


@pytest.mark.parametrize("E_over_E0,n,measured", [
    (1e3, 100, 5.6e-5),   # elastic: K (ℓ / l_b)² with K = 0.013 there
    (1e4, 100, 2.2e-2),   # rigid from the cusp on (docs/mesh.md): 0.5 (ℓ / h)²
    (1e5, 200, 5.9e-3),
    (1e6, 100, 2.3e-2),
])
def test_the_estimated_error_follows_the_measured_one_across_the_cusp(E_over_E0, n,
                                                                      measured):
    """The rule's estimate of |ΔW/W| against the errors docs/mesh.md measured (against
    3000 elements): within a factor 3, and never below a third of it, on both sides of
    the cusp where the strip turns rigid; "auto" then meets 1e-3 there too (448
    elements from 1e4 E0 on; 36 at 1e3 E0, measured 3.6e-4)."""
    scene = load_scene("gecko", [f"material.E={2.0 * E_over_E0}", f"mesh.elements={n}"])
    est = adequacy.check_mesh(scene).estimated_error
    assert measured / 3 <= est <= 3 * measured
    auto = adequacy.elements_for(scene, 1e-3)
    assert auto >= 400 if E_over_E0 >= 1e4 else auto < 100
