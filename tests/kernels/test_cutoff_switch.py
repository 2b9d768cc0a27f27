"""The cutoff's switching function (symbolic/adhesion.py ``switch``) and the switched
line energy S·W: value, force and tangent continuous, derivatives against finite
differences, and the assembled tangent across the switch band."""

from __future__ import annotations

import math

import numpy as np
import pytest

from peelcont._generated import adhesion as gen

ON, OFF = 2.5, 5.0


def smoothstep_down(x, a=ON, b=OFF):
    """1 − (35t⁴ − 84t⁵ + 70t⁶ − 20t⁷), written out independently."""
    t = min(max((x - a) / (b - a), 0.0), 1.0)
    return 1.0 - (35 * t**4 - 84 * t**5 + 70 * t**6 - 20 * t**7)


@pytest.mark.parametrize("x", [2.6, 3.0, 3.75, 4.4, 4.99])
def test_switch_is_the_septic_smoothstep_with_its_derivatives(x):
    S, S1, S2 = gen.adhesion_switch(x, ON, OFF)
    assert S == pytest.approx(smoothstep_down(x), abs=1e-14)
    d = 1e-5
    assert S1 == pytest.approx((smoothstep_down(x + d) - smoothstep_down(x - d)) / (2 * d),
                               rel=1e-7, abs=1e-9)
    s1p, s1m = gen.adhesion_switch(x + d, ON, OFF)[1], gen.adhesion_switch(x - d, ON, OFF)[1]
    assert S2 == pytest.approx((s1p - s1m) / (2 * d), rel=1e-7, abs=1e-9)


def test_switch_value_and_two_derivatives_meet_one_and_zero_at_the_ends():
    assert gen.adhesion_switch(ON, ON, OFF) == pytest.approx((1.0, 0.0, 0.0), abs=1e-15)
    assert gen.adhesion_switch(OFF, ON, OFF) == pytest.approx((0.0, 0.0, 0.0), abs=1e-13)


@pytest.mark.parametrize("end", [ON, OFF])
def test_switch_third_derivative_vanishes_at_the_ends(end):
    """S'' at a distance d inside either end of the band is O(d²) (S''' vanishes there
    too), not O(d) as for a C² switch: the reaction along a branch keeps a continuous
    second derivative where a quadrature point crosses an end (docs/cutoff.md)."""
    width = OFF - ON
    for d in (1e-3, 1e-4):
        x = end + d if end == ON else end - d
        s2 = gen.adhesion_switch(x, ON, OFF)[2]
        # septic: |S''| = 420 (d/width)² / width² to leading order
        assert abs(s2) * width**2 == pytest.approx(420 * (d / width) ** 2, rel=0.02)


def _switched(stem, rM, th, h=10.0):
    W = np.array(getattr(gen, stem)(rM, th, 0.1, 0.4, h))
    sg = rM - 0.5 * h
    if sg >= OFF:
        return np.zeros(6)
    if sg <= ON:
        return W
    S, S1, S2 = gen.adhesion_switch(sg, ON, OFF)
    w, wr, wt, wrr, wrt, wtt = W
    return np.array([S * w, S1 * w + S * wr, S * wt, S2 * w + 2 * S1 * wr + S * wrr,
                     S1 * wt + S * wrt, S * wtt])


@pytest.mark.parametrize("stem", ["adhesion_full", "adhesion_thick", "adhesion_flat",
                                  "adhesion_flat_thick"])
@pytest.mark.parametrize("sg", [ON, OFF])
def test_switched_energy_force_and_tangent_are_continuous_at_the_band_ends(stem, sg):
    th = 0.4
    rM = sg + 5.0
    lo, hi = _switched(stem, rM - 1e-9, th), _switched(stem, rM + 1e-9, th)
    scale = np.abs(_switched(stem, ON + 5.0 - 0.5, th)).max()
    assert np.abs(hi - lo).max() <= 1e-7 * scale


@pytest.mark.parametrize("stem", ["adhesion_full", "adhesion_thick", "adhesion_flat"])
@pytest.mark.parametrize("sg, th", [(3.0, 0.3), (4.2, 1.2), (4.8, -0.7)])
def test_switched_derivatives_against_finite_differences(stem, sg, th):
    rM = sg + 5.0
    v = _switched(stem, rM, th)
    d = 1e-6
    dr = (_switched(stem, rM + d, th) - _switched(stem, rM - d, th)) / (2 * d)
    dt = (_switched(stem, rM, th + d) - _switched(stem, rM, th - d)) / (2 * d)
    scale = np.abs(v).max()
    assert np.allclose([v[1], v[2]], [dr[0], dt[0]], atol=1e-6 * scale)
    assert np.allclose([v[3], v[4], v[5]], [dr[1], dr[2], dt[2]], atol=1e-6 * scale)
    assert v[4] == pytest.approx(dt[1], abs=1e-6 * scale)


def test_assembled_tangent_across_the_band_against_finite_differences():
    """A state whose quadrature points sit before, inside and beyond the band of a 2 nm
    cutoff: the assembled R is the gradient of the energies and K the Jacobian of R."""
    from tests.model.helpers import problem

    p = problem("displacement", elements=24, adhesion={"cutoff": 2.0})
    s = np.minimum(p.mesh.X / p.scene.geometry.adhesive_length, 1.0)
    uy = 0.02 + 3.0 * s**2  # lower faces from the equilibrium gap to 3 nm up
    th = 0.3 * s
    u = np.column_stack([0.0 * s, uy, th]).ravel()
    q = u[p.free_dofs]
    lin = p.linearize(q, 0.0)
    assert lin.admissible
    sg = p.y0 + uy - 0.5 * p.h
    assert np.any((sg > 1.0) & (sg < 2.0)) and np.any(sg >= 2.0)
    R = lin.residual
    K = np.zeros((q.size, q.size))
    for d in range(6):
        for j in range(q.size - d):
            K[j + d, j] = K[j, j + d] = lin.tangent[d, j]
    h = 1e-6
    worst_r, worst_k = 0.0, 0.0
    for j in range(q.size):
        e = np.zeros(q.size)
        e[j] = h
        Ep = p.energies(q + e, 0.0)["total"]
        Em = p.energies(q - e, 0.0)["total"]
        worst_r = max(worst_r, abs((Ep - Em) / (2 * h) - R[j]))
        col = (p.residual(q + e, 0.0) - p.residual(q - e, 0.0)) / (2 * h)
        worst_k = max(worst_k, np.abs(col - K[:, j]).max())
    assert worst_r <= 1e-6 * np.abs(R).max()
    assert worst_k <= 1e-6 * np.abs(K).max()
