"""The stress states reach what they are built for (docs/theory.md §5)."""

from __future__ import annotations

import inspect
import math

import numpy as np
import pytest

from peelcont._generated import adhesion as generated
from peelcont.verify.adapter import ModelAdapter
from peelcont.verify.states import SERIES_SWITCH, exercised, stress_states
from tests.verify.helpers import small_scene

COMBOS = [(sr, uf) for sr in (True, False) for uf in (True, False)]


def test_series_switch_mirrors_the_generator():
    from symbolic.adhesion import SERIES_SWITCH as generator_switch, series_condition
    assert SERIES_SWITCH == float(generator_switch)
    # and the generated full kernel switches on exactly that condition
    assert series_condition() in inspect.getsource(generated.adhesion_full)
    assert f"{2 * SERIES_SWITCH!r} * rM" in series_condition()


def _quadrature_points(view, u):
    """(r_M, θ, gap) at every quadrature point, straight from the element interpolation."""
    u = u.reshape(-1, 3)
    out = []
    for e in range(view.gauss_xi.shape[0]):
        for xi in view.gauss_xi[e]:
            r_m = view.y0 + (1 - xi) * u[e, 1] + xi * u[e + 1, 1]
            th = (1 - xi) * u[e, 2] + xi * u[e + 1, 2]
            c = abs(math.cos(th)) if view.section_rotation else 1.0
            out.append((r_m, th, r_m - 0.5 * view.height * c))
    return np.array(out)


@pytest.mark.parametrize("gauss", [1, 4, 16])
def test_vertical_states_use_the_thickness_series_and_the_closed_form(gauss):
    view = ModelAdapter(small_scene(f"adhesion.gauss_points={gauss}")).view
    for name, u in stress_states(view)[:2]:
        pts = _quadrature_points(view, u)
        on_series = view.height * np.abs(np.cos(pts[:, 1])) < 0.1 * pts[:, 0]
        assert on_series.any() and (~on_series).any(), name
        assert exercised(view, u).series_points == int(on_series.sum())
        assert np.degrees(np.abs(pts[:, 1])).max() > 90.0  # beyond vertical


CASES = [(combo, "displacement") for combo in COMBOS] + \
    [((True, True), "rotation"), ((True, True), "force")]


@pytest.mark.parametrize("combo,control", CASES,
                         ids=["full", "thick", "flat", "flat-thick", "rotation", "force"])
def test_stress_states_are_admissible_and_reach_their_ranges(combo, control):
    sr, uf = combo
    ad = ModelAdapter(small_scene(f"adhesion.section_rotation={str(sr).lower()}",
                                  f"adhesion.upper_face={str(uf).lower()}", control=control))
    view = ad.view
    states = dict(stress_states(view))
    assert set(states) == {"vertical", "vertical-mirror", "compressed", "large-rotation",
                           "large-rotation-mirror"}
    for name, u in states.items():
        ok, min_gap, *_ = ad.assemble(u, "total")
        assert ok, name
        pts = _quadrature_points(view, u)
        assert min_gap == pytest.approx(pts[:, 2].min(), rel=1e-12)
        assert min_gap >= 0.55 * view.r0, name
        for dof in view.fixed:  # the control's prescribed DOFs are held
            assert u[dof] == 0.0
    gaps = _quadrature_points(view, states["compressed"])[:, 2]
    assert gaps.min() < 0.62 * view.r0 and (gaps < view.r_eq).mean() > 0.5
    th = np.degrees(states["large-rotation"][2::3])
    assert th.max() == pytest.approx(179.0) and th.min() >= 100.0 - 1e-9
    assert np.degrees(states["large-rotation-mirror"][2::3]).min() == pytest.approx(-179.0)
    for name, s in (("vertical", 0.5), ("vertical-mirror", 2.0)):
        lo, hi = exercised(view, states[name]).stretch
        assert lo == pytest.approx(s, rel=1e-3) and hi < 1.1 * s  # |x'| ≥ s: the lift adds
    if sr and not uf:  # the thick film is not defined at a vertical section
        assert np.degrees(np.abs(states["vertical"][2::3])).max() < 89.0


def test_the_distance_to_a_cutoff_is_reported():
    """The state line says how close the nearest quadrature point is to being skipped by
    the cutoff, which skips sections with r_M − h/2 >= d_c (symbolic/adhesion.py)."""
    ad = ModelAdapter(small_scene("adhesion.cutoff=0.28"))
    u = dict(stress_states(ad.view))["compressed"]
    ex = exercised(ad.view, u)
    low = _quadrature_points(ad.view, u)[:, 0] - 0.5 * ad.view.height
    assert ex.cutoff_margin == pytest.approx(np.abs(low - 0.28).min(), rel=1e-12)
    assert ex.skipped_points == int((low >= 0.28).sum()) > 0
    assert "closest" in ex.describe()
    assert math.isinf(exercised(ModelAdapter(small_scene()).view, u).cutoff_margin)
