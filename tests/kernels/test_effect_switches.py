"""The separate switches of the 1/cos θ factor (``adhesion.cos_factor``) and of the
rotated fibre heights that carry the adhesion moment (``adhesion.moment``): their four
kernels against mpmath, against the S5 potential written out, against finite
differences, and chosen by the scene; ``peelcont verify`` at branch states."""

from __future__ import annotations

import math

import numpy as np
import pytest

from peelcont._generated import adhesion as gen
from peelcont.model.kernels import adhesion_stem
from peelcont.scene import load_scene
from symbolic.adhesion import COMBINATIONS, EFFECTS
from tests.kernels.reference import V, adhesion_reference, relerr

NEW = [s for s in EFFECTS if s not in COMBINATIONS]
STATES = [(6.0, 0.0), (6.2, 0.4), (7.5, -0.9), (12.0, 1.2), (40.0, 2.6)]


def written_out(stem, rM, th, h=10.0):
    """W of each new kernel from V (S5) directly."""
    c = math.cos(th)
    upper = not stem.endswith("_thick")
    if stem.startswith("adhesion_cos"):
        top = V(rM + h / 2) if upper else 0.0
        return (top - V(rM - h / 2)) / c
    top = V(rM + h / 2 * c) if upper else 0.0
    return top - V(rM - h / 2 * c)


def test_eight_combinations_and_the_old_four_unchanged():
    assert len(EFFECTS) == 8 and len(set(EFFECTS.values())) == 8
    for stem, (rot, upper) in COMBINATIONS.items():
        assert EFFECTS[stem] == (rot, rot, upper)
        assert adhesion_stem(rot, upper) == stem
    for stem, (cosf, mom, upper) in EFFECTS.items():
        assert adhesion_stem(True, upper, cos_factor=cosf, moment=mom) == stem
        assert adhesion_stem(False, upper, cos_factor=cosf, moment=mom) == stem


@pytest.mark.parametrize("stem", NEW)
@pytest.mark.parametrize("rM, th", STATES)
def test_new_kernels_match_mpmath_and_the_potential(stem, rM, th):
    if stem.startswith("adhesion_cos") and abs(math.cos(th)) < 0.5:
        th = 0.3  # the 1/cos θ factor without rotated heights has no vertical limit
    out = np.array(getattr(gen, stem)(rM, th, 0.1, 0.4, 10.0))
    ref = adhesion_reference(stem, "closed")(rM, th, 0.1, 0.4, 10.0)
    assert relerr(out, ref) <= 1e-12
    assert out[0] == pytest.approx(written_out(stem, rM, th), rel=1e-12)


@pytest.mark.parametrize("stem", NEW)
@pytest.mark.parametrize("rM, th", STATES[1:4])
def test_new_kernels_derivatives_against_finite_differences(stem, rM, th):
    f = lambda r, t: np.array(getattr(gen, stem)(r, t, 0.1, 0.4, 10.0))  # noqa: E731
    out = f(rM, th)
    d = 1e-6
    dr = (f(rM + d, th) - f(rM - d, th)) / (2 * d)
    dt = (f(rM, th + d) - f(rM, th - d)) / (2 * d)
    scale = np.abs(out[1:]).max()
    assert np.allclose([out[1], out[2]], [dr[0], dt[0]], atol=1e-7 * scale, rtol=1e-6)
    assert np.allclose([out[3], out[4], out[5]], [dr[1], dr[2], dt[2]],
                       atol=1e-7 * scale, rtol=1e-6)


def test_factor_alone_has_the_moment_of_the_factor_and_rotated_heights_alone_none_of_it():
    """With the fibres unrotated, W = W_flat / cos θ, so ∂W/∂θ = W tan θ; with only the
    heights rotated, W = cos θ · W_full."""
    rM, th = 7.0, 0.6
    flat = np.array(gen.adhesion_flat(rM, th, 0.1, 0.4, 10.0))
    cos = np.array(gen.adhesion_cos(rM, th, 0.1, 0.4, 10.0))
    full = np.array(gen.adhesion_full(rM, th, 0.1, 0.4, 10.0))
    mom = np.array(gen.adhesion_moment(rM, th, 0.1, 0.4, 10.0))
    assert cos[0] == pytest.approx(flat[0] / math.cos(th), rel=1e-13)
    assert cos[2] == pytest.approx(cos[0] * math.tan(th), rel=1e-12)
    assert mom[0] == pytest.approx(full[0] * math.cos(th), rel=1e-12)
    assert mom[2] == pytest.approx(full[2] * math.cos(th) - full[0] * math.sin(th), rel=1e-10)


@pytest.mark.parametrize("sets, stem", [
    ([], "adhesion_full"),
    (["adhesion.moment=false"], "adhesion_cos"),
    (["adhesion.cos_factor=false"], "adhesion_moment"),
    (["adhesion.section_rotation=false", "adhesion.moment=true"], "adhesion_moment"),
    (["adhesion.section_rotation=false", "adhesion.cos_factor=true",
      "adhesion.upper_face=false"], "adhesion_cos_thick"),
])
def test_scene_keys_choose_the_kernel(sets, stem):
    from peelcont.model import PeelingProblem

    scene = load_scene("gecko", ["mesh.elements=24", *sets])
    a = scene.adhesion
    assert adhesion_stem(a.section_rotation, a.upper_face, cos_factor=a.uses_cos_factor,
                         moment=a.uses_moment) == stem
    p = PeelingProblem(scene)
    assert p._assemble_fn.__name__ == f"assemble_reissner_{stem}"


@pytest.mark.parametrize("sets", [["adhesion.moment=false"], ["adhesion.cos_factor=false"],
                                  ["adhesion.moment=false", "adhesion.upper_face=false"]])
def test_verify_passes_at_branch_states(sets):
    from peelcont.verify import VerifyOptions, verify_scene
    from tests.verify.helpers import small_scene

    report = verify_scene(small_scene(*sets), options=VerifyOptions(points=3, stress=False))
    assert report.passed, report
