"""Generated beam element kernels (S1–S2) against mpmath, finite differences, rigid motions."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from peelcont._generated import beam as gen
from tests.kernels.reference import beam_reference, relerr

E0, NU, KS = 2.0, 0.2, 5 / 6


def stiffness(E, h=10.0, shear=True):
    EA, EI = E * h, E * h**3 / 12
    GA = KS * E / (2 * (1 + NU)) * h
    return (EA, GA, EI) if shear else (EA, EI)


def kernels(shear):
    tag = "reissner" if shear else "rigid"
    return tuple(getattr(gen, f"beam_{tag}_{part}")
                 for part in ("energy", "residual", "tangent", "energy_residual_tangent"))


def evaluate(shear, le, stiff, q):
    """Energy, residual and tangent, with the fused kernel the assembly calls checked
    against the separate ones."""
    energy, residual, tangent, fused = kernels(shear)
    r, k = np.empty(6), np.empty(36)
    residual(le, *stiff, *q, r)
    tangent(le, *stiff, *q, k)
    e2, r2, k2 = np.empty(1), np.empty(6), np.empty(36)
    fused(le, *stiff, *q, e2, r2, k2)
    e = energy(le, *stiff, *q)
    assert relerr(r2, r, 1e-300) <= 1e-14 and relerr(k2, k) <= 1e-14
    assert relerr(e2[0], e, 1e-300) <= 1e-14
    return e, r, k.reshape(6, 6)


def random_state(rng, le):
    q = rng.normal(scale=0.3 * le, size=6)
    q[[2, 5]] = rng.uniform(-math.pi, math.pi, size=2)
    q[5] = q[2] + rng.normal(scale=0.3)
    return q


@pytest.mark.parametrize("shear", [True, False])
@pytest.mark.parametrize("E", [E0 / 30, E0, 1e3 * E0, 1e6 * E0])
def test_kernels_match_mpmath(shear, E):
    rng = np.random.default_rng(3)
    ref = beam_reference(shear)
    for _ in range(40):
        le = rng.uniform(0.05, 5.0)
        stiff = stiffness(E, h=rng.uniform(0.5, 20), shear=shear)
        q = random_state(rng, le)
        e, r, k = evaluate(shear, le, stiff, q)
        e_ref, r_ref, k_ref = ref(le, *stiff, *q)
        assert np.isfinite(e) and np.all(np.isfinite(r)) and np.all(np.isfinite(k))
        assert relerr(e, e_ref, 1e-300) <= 1e-12
        assert relerr(r, r_ref, 1e-300) <= 1e-12
        assert relerr(k, k_ref, 1e-300) <= 1e-12


def central_difference(f, q, step):
    cols = []
    for i in range(6):
        qp, qm = q.copy(), q.copy()
        qp[i] += step
        qm[i] -= step
        cols.append((f(qp) - f(qm)) / (2 * step))
    return np.array(cols).T


state = st.tuples(
    st.floats(0.1, 3.0),                                   # element length
    st.floats(-2.0, 6.0),                                  # log10(E / E0) ∈ [−1.5, 6]
    st.lists(st.floats(-0.5, 0.5), min_size=4, max_size=4),  # displacements / le
    st.floats(-math.pi, math.pi), st.floats(-0.5, 0.5),    # θ1, θ2 − θ1
)


@pytest.mark.parametrize("shear", [True, False])
@settings(max_examples=150, deadline=None)
@given(x=state)
def test_tangent_and_residual_against_finite_differences(shear, x):
    le, logE, d, t1, dt = x
    E = E0 * 10 ** max(logE, math.log10(1 / 30))
    stiff = stiffness(E, shear=shear)
    q = np.array([d[0] * le, d[1] * le, t1, le * d[2], le * d[3], t1 + dt])
    energy, residual, tangent, _ = kernels(shear)

    def res(qq):
        out = np.empty(6)
        residual(le, *stiff, *qq, out)
        return out

    _, r, k = evaluate(shear, le, stiff, q)
    step = 1e-6 * le
    k_fd = central_difference(res, q, step)
    assert relerr(k_fd, k) <= 1e-6
    r_fd = central_difference(lambda qq: np.array([energy(le, *stiff, *qq)]), q, step)[0]
    # the residual may vanish (an unstrained state): compare against the force scale
    assert relerr(r_fd, r, floor=1e-8 * np.abs(k).max() * le) <= 1e-6
    assert relerr(k, k.T) <= 1e-14


@pytest.mark.parametrize("shear", [True, False])
@pytest.mark.parametrize("alpha", [0.0, 0.3, -1.1, math.pi / 2, 2.5, -math.pi, 3.0])
def test_rigid_motion_costs_nothing(shear, alpha):
    """Translation plus rotation by any angle: zero energy and residual (exact geometry),
    and a tangent with exactly three zero eigenvalues (two translations, one rotation)."""
    le, y0 = 0.7, 5.25
    stiff = stiffness(E0, shear=shear)
    X = np.array([3.0, 3.0 + le])
    c, s = math.cos(alpha), math.sin(alpha)
    shift = np.array([0.37, -1.9])
    q = []
    for Xi in X:
        x, y = c * Xi - s * y0 + shift[0], s * Xi + c * y0 + shift[1]
        q += [x - Xi, y - y0, alpha]
    e, r, k = evaluate(shear, le, stiff, np.array(q))
    scale = np.abs(k).max()
    assert abs(e) <= 1e-14 * scale * le**2
    assert np.abs(r).max() <= 1e-13 * scale * le
    eig = np.linalg.eigvalsh(k)
    assert np.sum(np.abs(eig) <= 1e-10 * scale) == 3
    assert np.all(eig[np.abs(eig) > 1e-10 * scale] > 0)


@pytest.mark.parametrize("E", [E0 / 30, 1e6 * E0])
def test_extreme_stiffness_is_finite_and_scales(E):
    """Energy, residual and tangent are linear in E at a fixed deformed state."""
    rng = np.random.default_rng(5)
    q = random_state(rng, 0.7)
    e1, r1, k1 = evaluate(True, 0.7, stiffness(E0), q)
    e2, r2, k2 = evaluate(True, 0.7, stiffness(E), q)
    g = E / E0
    assert relerr(e2, g * e1) <= 1e-13 and relerr(r2, g * r1) <= 1e-13 and relerr(k2, g * k1) <= 1e-13


def test_shear_rigid_element_suppresses_shear():
    """A pure shear state (Γ2 ≠ 0, Γ1 = κ = 0) costs SHEAR_PENALTY·EA in place of GA_s."""
    from symbolic.beam import SHEAR_PENALTY
    le, gam = 0.7, 1e-3
    q = np.array([0, 0, 0, 0, gam * le, 0.0])  # u_y' = γ, θ = 0 → Γ1 = 0, Γ2 = γ
    EA, GA, EI = stiffness(E0)
    e_flex = gen.beam_reissner_energy(le, EA, GA, EI, *q)
    e_rigid = gen.beam_rigid_energy(le, EA, EI, *q)
    assert relerr(e_flex, le / 2 * GA * gam**2) <= 1e-12
    assert relerr(e_rigid, le / 2 * SHEAR_PENALTY * EA * gam**2) <= 1e-12


@pytest.mark.parametrize("shear", [True, False])
@pytest.mark.parametrize("E", [E0 / 30, E0, 1e6 * E0])
def test_block_kernel_matches_mpmath_at_every_column(shear, E):
    """``beam_<tag>_block`` (the vectorized kernel the assembly calls, cos θ_m and sin θ_m
    given) gives each column's energy, residual and lower tangent as the 50-digit
    reference does; columns past m are left alone."""
    from symbolic.beam import BLOCK_OUT

    tag = "reissner" if shear else "rigid"
    block = getattr(gen, f"beam_{tag}_block")
    ref = beam_reference(shear)
    rng = np.random.default_rng(5)
    le = 0.667
    stiff = stiffness(E, shear=shear)
    m = 25
    wb = np.full((36, m + 2), np.nan)
    states = [random_state(rng, le) for _ in range(m)]
    for j, q in enumerate(states):
        wb[:6, j] = q
        tm = 0.5 * q[2] + 0.5 * q[5]
        wb[6, j], wb[7, j] = math.cos(tm), math.sin(tm)
    block(wb, m, le, *stiff)
    assert np.all(np.isnan(wb[BLOCK_OUT:, m:]))
    low = [(a, b) for a in range(6) for b in range(a + 1)]
    for j, q in enumerate(states):
        e_ref, r_ref, k_ref = ref(le, *stiff, *q)
        k_ref = np.asarray(k_ref, dtype=float).reshape(6, 6)
        assert relerr(wb[BLOCK_OUT, j], e_ref, 1e-300) <= 1e-12
        assert relerr(wb[BLOCK_OUT + 1:BLOCK_OUT + 7, j], r_ref, 1e-300) <= 1e-12
        assert relerr(wb[BLOCK_OUT + 7:, j], np.array([k_ref[a, b] for a, b in low]),
                      1e-300) <= 1e-12
