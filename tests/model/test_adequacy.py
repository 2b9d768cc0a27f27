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
