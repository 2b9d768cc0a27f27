"""Fold curves against ordinary branches: a fold continued in a scene parameter must
land on the snap-off point that an ordinary branch at that parameter value locates
(an independent computation: the engine's own fold location on a traced branch)."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.api import trace_scene
from peelcont.codim2 import FoldCurveOptions, continue_fold
from peelcont.scene import load_scene

COARSE = {"mesh.elements": 100}


def snap_off(scene):
    traced = trace_scene(scene, options={"stop": "snap-off"}, plot=False)
    branch = traced.branch
    assert branch.snap_off is not None and branch.snap_off.status == "located"
    return branch.snap_off.lam, branch.peeling_work_energy


def rel(a, b):
    return abs(a - b) / abs(b)


def check_point(point, scene):
    u, W = snap_off(scene)
    assert rel(point.u, u) < 1e-6
    assert rel(point.peeling_work, W) < 1e-6
    # a located fold: residual at the Newton tolerance, one eigenvalue ≈ 0, the next not
    assert abs(point.eigenvalues[0]) < 1e-9 * abs(point.eigenvalues[1])


@pytest.mark.parametrize("key,value,target,log", [
    ("material.E", 2.0, 20.0, True),          # the exact (linear-stiffness) derivative
    ("adhesion.hamaker", 0.1, 0.13, False),   # central differences of the rebuilt problem
])
def test_fold_curve_hits_branch_snap_off(key, value, target, log):
    scene = load_scene("gecko", COARSE)
    curve = continue_fold(scene, key, value, target, log_scale=log, values=[target],
                          both_directions=False)
    assert curve.status == "finished", curve.message
    (point,) = [p for p in curve.points if p.located_at == "value"]
    assert point.parameter == pytest.approx(target, rel=1e-14)
    check_point(point, load_scene(scene, {key: target}))
    # every point of the curve is a located fold
    for p in curve.points:
        assert abs(p.sigma) < 1e-9 * abs(p.eigenvalues[1])
    # the curve is monotone in the parameter (no cusp in this range)
    ps = np.array([p.parameter for p in curve.points])
    assert np.all(np.diff(ps) > 0) and not curve.cusps


def test_options_are_validated():
    with pytest.raises(ValueError, match="max_angle"):
        FoldCurveOptions(max_angle=95)
    with pytest.raises(ValueError, match="min_step <= step"):
        FoldCurveOptions(step=1.0, max_step=0.5)


def test_non_numeric_key_is_refused():
    with pytest.raises(ValueError, match="not a numeric scene key"):
        continue_fold("gecko", "beam.shear", 0, 1)
