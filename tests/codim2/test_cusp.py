"""The cusp of the snap-off fold in E, checked from both sides with ordinary branches:
just below it the branch snaps (a located snap-off fold near the cusp's u), just above
it the strip stays stable through the cusp's u (the lowest eigenvalue of K_qq stays
positive and the inertia zero)."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.api import trace_scene
from peelcont.codim2 import continue_fold
from peelcont.scene import load_scene


def cusp_of(scene, lo, hi):
    curve = continue_fold(scene, "material.E", lo, hi, log_scale=True,
                          both_directions=False)
    assert curve.status == "finished", curve.message
    assert len(curve.cusps) == 1
    cusp = curve.cusps[0]
    assert cusp.status == "located"
    # the parameter is extremal at the cusp: every fold of the curve has E <= E_c
    assert max(p.parameter for p in curve.points) <= cusp.parameter * (1 + 1e-9)
    # the fold pair merges there: the folds before and after it have u on either side
    sheets = {p.sheet for p in curve.points}
    assert sheets == {0, 1}
    return cusp


def until_u(limit):
    def stop(stepper, point):
        return "past the cusp's u" if point.lam > limit else None
    return stop


def two_sided(scene, cusp, delta):
    Ec, uc = cusp.parameter, cusp.u
    below = trace_scene(scene, {"material.E": Ec * (1 - delta)},
                        options={"stop": "snap-off"}, plot=False).branch
    so = below.snap_off
    assert so is not None and so.status == "located"
    # the fold pair is born at the cusp with a width ~ sqrt(delta): the snap-off is near u_c
    assert abs(so.lam - uc) < 20 * np.sqrt(delta) * uc
    above = trace_scene(scene, {"material.E": Ec * (1 + delta)}, until=until_u(3 * uc),
                        plot=False).branch
    assert above.snap_off is None
    assert above.lam.max() > 3 * uc
    assert np.all(above.stable)
    assert np.nanmin(above.lowest_eigenvalues[:, 0]) > 0


def test_cusp_two_sided_coarse():
    scene = load_scene("gecko", {"mesh.elements": 100, "material.E": 4000.0})
    cusp = cusp_of(scene, 4000.0, 4e4)
    assert cusp.tolerance < 1e-8 * cusp.u
    two_sided(scene, cusp, 1e-2)


@pytest.mark.slow
def test_cusp_two_sided_default_mesh():
    scene = load_scene("gecko", {"material.E": 4000.0})
    cusp = cusp_of(scene, 4000.0, 4e4)
    assert cusp.tolerance < 1e-8 * cusp.u
    two_sided(scene, cusp, 1e-3)
