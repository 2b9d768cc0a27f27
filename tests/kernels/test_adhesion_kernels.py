"""Generated adhesion kernels (S6) against mpmath, finite differences and theory §5."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from peelcont._generated import adhesion as gen
from symbolic.adhesion import COMBINATIONS, SERIES_SWITCH
from tests.kernels.reference import T, T_star, V, adhesion_reference, relerr

STEMS = list(COMBINATIONS)
ROTATED = ["adhesion_full", "adhesion_thick"]
GROUPS = {"energy": slice(0, 1), "gradient": slice(1, 3), "hessian": slice(3, 6)}
S_SWITCH = float(SERIES_SWITCH)


def call_all(stem, *args):
    return np.array(getattr(gen, stem)(*args), dtype=float)


def random_states(rng, n, stem, gap_min=0.7):
    """(rM, th, A, r0, h) with the lower face gap in [gap_min r0, 50 nm].

    Below about 0.7 r0 the repulsive and attractive parts of W cancel to a few digits
    (W itself is ill-conditioned there, whatever evaluates it); those states are tested
    at 1e-10 in :func:`test_strong_repulsion_matches_mpmath`."""
    out = []
    while len(out) < n:
        A, r0, h = rng.uniform(0.02, 1.0), rng.uniform(0.2, 0.8), rng.uniform(0.5, 20.0)
        th = rng.uniform(-math.pi, math.pi)
        if stem == "adhesion_thick":
            th = rng.uniform(-1.2, 1.2)  # thick film: sections far from vertical
        c = math.cos(th) if stem in ROTATED else 1.0
        gap = r0 * math.exp(rng.uniform(math.log(gap_min), math.log(50 / r0)))
        rM = gap + 0.5 * h * abs(c)
        s = 0.5 * h * abs(c) / rM
        if stem == "adhesion_full" and 0.5 * S_SWITCH < s < 4 * S_SWITCH:
            continue  # "away from the series switch"
        out.append((rM, th, A, r0, h))
    return out


WORST = {}


@pytest.mark.parametrize("stem", STEMS)
def test_kernel_matches_mpmath(stem):
    rng = np.random.default_rng(1)
    ref = adhesion_reference(stem, "closed")
    ser = adhesion_reference(stem, "series") if stem == "adhesion_full" else None
    worst = 0.0
    for args in random_states(rng, 300, stem):
        rM, th, A, r0, h = args
        use_series = ser is not None and abs(math.cos(th)) * h < 2 * S_SWITCH * rM
        expect = (ser if use_series else ref)(*args)
        got = call_all(stem, *args)
        assert np.all(np.isfinite(got))
        for part, sl in GROUPS.items():
            err = relerr(got[sl], expect[sl], floor=1e-300)
            worst = max(worst, err)
            assert err <= 1e-12, (stem, part, args, err)
        # The split kernels agree with the fused one (CSE may order the arithmetic
        # differently, so to rounding, not bit for bit).
        assert relerr(getattr(gen, f"{stem}_energy")(*args), got[0]) <= 1e-13
        assert relerr(getattr(gen, f"{stem}_gradient")(*args), got[1:3], 1e-300) <= 1e-13
        assert relerr(getattr(gen, f"{stem}_hessian")(*args), got[3:6], 1e-300) <= 1e-13
    WORST[stem] = worst


@pytest.mark.parametrize("stem", STEMS)
def test_strong_repulsion_matches_mpmath(stem):
    rng = np.random.default_rng(4)
    ref = adhesion_reference(stem, "closed")
    ser = adhesion_reference(stem, "series") if stem == "adhesion_full" else None
    for args in random_states(rng, 100, stem, gap_min=0.5):
        rM, th, A, r0, h = args
        use_series = ser is not None and abs(math.cos(th)) * h < 2 * S_SWITCH * rM
        expect = (ser if use_series else ref)(*args)
        got = call_all(stem, *args)
        for sl in GROUPS.values():
            assert relerr(got[sl], expect[sl], floor=1e-300) <= 1e-10


def test_series_branch_matches_exact_function():
    """Near vertical, the series kernel equals the closed form evaluated at 50 digits."""
    ref = adhesion_reference("adhesion_full", "closed")
    rng = np.random.default_rng(2)
    for _ in range(200):
        A, r0, h = rng.uniform(0.02, 1.0), rng.uniform(0.2, 0.8), rng.uniform(0.5, 20.0)
        rM = rng.uniform(1.0, 60.0) * r0
        cmax = 2 * S_SWITCH * rM / h
        c = rng.uniform(-1, 1) * min(cmax, 1.0) * 0.999
        th = math.acos(c) * (1 if rng.random() < 0.5 else -1)
        got = call_all("adhesion_full", rM, th, A, r0, h)
        expect = ref(rM, th, A, r0, h)
        for sl in GROUPS.values():
            assert relerr(got[sl], expect[sl], floor=1e-300) <= 1e-11


def finite_difference(f, x, i, step):
    xp, xm = list(x), list(x)
    xp[i] += step
    xm[i] -= step
    return (np.asarray(f(*xp)) - np.asarray(f(*xm))) / (2 * step)


physical = st.tuples(
    st.floats(0.5, 50.0),            # lower-face gap / r0
    st.floats(-math.pi, math.pi),    # θ
    st.floats(0.02, 1.0),            # Hamaker
    st.floats(0.2, 0.8),             # r0
    st.floats(0.5, 20.0),            # h
)


@pytest.mark.parametrize("stem", STEMS)
@settings(max_examples=120, deadline=None)
@given(x=physical)
def test_gradient_and_hessian_against_finite_differences(stem, x):
    g, th, hamaker, r0, h = x
    if stem == "adhesion_thick":
        th = max(min(th, 1.2), -1.2)
    c = math.cos(th) if stem in ROTATED else 1.0
    rM = g * r0 + 0.5 * h * abs(c)
    state = [rM, th, hamaker, r0, h]
    out = call_all(stem, *state)
    energy = lambda *a: getattr(gen, f"{stem}_energy")(*a)  # noqa: E731
    gradient = lambda *a: getattr(gen, f"{stem}_gradient")(*a)  # noqa: E731
    gap = g * r0
    # a rotation dθ moves the lower face by up to (h/2) dθ: keep that below 1e-6 gap too
    steps = (1e-6 * gap, 1e-6 * min(1.0, gap / (0.5 * h)))
    # Near the equilibrium gap the line force vanishes by cancellation of the repulsive
    # and attractive terms; measure errors against the attractive term's size there.
    force_scale = hamaker / (2 * math.pi * r0**3) * (r0 / gap) ** 3 * (1 + rM)
    fd_grad = np.array([finite_difference(energy, state, i, steps[i]) for i in (0, 1)])
    assert relerr(fd_grad, out[1:3], floor=1e-3 * force_scale) <= 1e-6
    hess = np.array([[out[3], out[4]], [out[4], out[5]]])
    fd_hess = np.array([finite_difference(gradient, state, i, steps[i]) for i in (0, 1)]).T
    assert relerr(fd_hess, hess, floor=1e-3 * force_scale / gap * (1 + rM)) <= 1e-6
    # Mixed partials agree from both sides: the 2x2 Hessian is symmetric.
    assert relerr(fd_hess[0, 1], fd_hess[1, 0], floor=abs(hess).max()) <= 1e-6


@pytest.mark.parametrize("th", [0.0, 0.3, -0.7, 1.2, 1.5, 2.5, -2.9])
@pytest.mark.parametrize("rM", [5.3, 6.5, 12.0, 40.0])
def test_line_force_and_moment_identities(rM, th):
    """−∂W/∂r_M = (T(r1) − T(r2))/cos θ and −∂W/∂θ = M_c (docs/theory.md §5)."""
    h = 10.0
    c = math.cos(th)
    if rM - 0.5 * h * abs(c) < 0.25:
        pytest.skip("penetrating state")
    r1, r2 = rM - 0.5 * h * c, rM + 0.5 * h * c
    out = call_all("adhesion_full", rM, th, 0.1, 0.4, h)
    tc, tcs = T(r1) - T(r2), T_star(r1) - T_star(r2)
    assert relerr(-out[1], tc / c) <= 1e-10
    mc = (rM * tc - 0.4 * tcs) * math.tan(th) / c
    assert relerr(-out[2], mc, floor=1e-12 * abs(tc)) <= 1e-9


@pytest.mark.parametrize("th", [0.0, 0.4, -1.0])
def test_thick_film_force_and_moment(th):
    rM, h, c = 6.0, 10.0, math.cos(th)
    r1 = rM - 0.5 * h * c
    out = call_all("adhesion_thick", rM, th, 0.1, 0.4, h)
    assert relerr(-out[1], T(r1) / c) <= 1e-10
    assert relerr(-out[2], (rM * T(r1) - 0.4 * T_star(r1)) * math.tan(th) / c,
                  floor=1e-12 * abs(T(r1))) <= 1e-9


@pytest.mark.parametrize("stem", ["adhesion_flat", "adhesion_flat_thick"])
def test_unrotated_section_has_no_moment(stem):
    for th in (0.0, 0.5, math.pi / 2, 2.5):
        out = call_all(stem, 6.0, th, 0.1, 0.4, 10.0)
        assert out[2] == 0.0 and out[4] == 0.0 and out[5] == 0.0
        assert out[0] == call_all(stem, 6.0, 0.0, 0.1, 0.4, 10.0)[0]


def gauss_thickness_integral(rM, th, h, n=400, upper=True):
    x, w = np.polynomial.legendre.leggauss(n)
    if upper:
        xi = 0.5 * h * x
        return 0.5 * h * float(np.sum(w * T(rM + xi * math.cos(th))))
    # thick film: ξ from −h/2 to ∞, mapped by ξ = −h/2 + t/(1−t)·h
    t = 0.5 * (x + 1)
    xi = -0.5 * h + h * t / (1 - t)
    jac = h / (1 - t) ** 2
    return 0.5 * float(np.sum(w * jac * T(rM + xi * math.cos(th))))


@pytest.mark.parametrize("th", [0.0, 0.2, -0.9, 1.4, 2.5, math.pi / 2])
@pytest.mark.parametrize("gap", [0.3, 0.6, 2.0])
def test_closed_form_equals_thickness_quadrature(gap, th):
    """(S6) equals ∫ T(r_M + ξ cos θ) dξ by 400-point Gauss–Legendre quadrature."""
    h = 10.0
    rM = gap + 0.5 * h * abs(math.cos(th))
    w = gen.adhesion_full_energy(rM, th, 0.1, 0.4, h)
    assert relerr(w, gauss_thickness_integral(rM, th, h)) <= 1e-9
    rM_flat = gap + 0.5 * h
    w_flat = gen.adhesion_flat_energy(rM_flat, th, 0.1, 0.4, h)
    assert relerr(w_flat, gauss_thickness_integral(rM_flat, 0.0, h)) <= 1e-9
    if abs(th) < 1.3:
        rM = gap + 0.5 * h * math.cos(th)
        wt = gen.adhesion_thick_energy(rM, th, 0.1, 0.4, h)
        assert relerr(wt, gauss_thickness_integral(rM, th, h, upper=False)) <= 1e-8


def test_flat_section_at_equilibrium_gap_is_minus_work_of_adhesion():
    """θ = 0, r1 = r_eq: W = −w∞ exactly for the thick film, and −w∞ + V(r_eq + h) with
    the upper face (docs/theory.md §5, §6)."""
    A, r0, h = 0.1, 0.4, 10.0
    r_eq = 15 ** (-1 / 6) * r0
    w_inf = 15 ** (1 / 3) * A / (16 * math.pi * r0**2)
    rM = r_eq + h / 2
    assert relerr(-gen.adhesion_thick_energy(rM, 0.0, A, r0, h), w_inf) <= 1e-13
    assert relerr(-gen.adhesion_flat_thick_energy(rM, 0.0, A, r0, h), w_inf) <= 1e-13
    upper = V(r_eq + h)
    assert 0 < upper / w_inf < 2e-3  # the upper face is a small correction
    for stem in ("adhesion_full", "adhesion_flat"):
        w = getattr(gen, f"{stem}_energy")(rM, 0.0, A, r0, h)
        assert relerr(w, -w_inf + upper) <= 1e-12
    # at the equilibrium gap the thick-film line force vanishes
    assert abs(gen.adhesion_thick_gradient(rM, 0.0, A, r0, h)[0]) < 1e-12


HARD_THETA = [math.pi / 2, -math.pi / 2, math.pi / 2 + 1e-9, math.pi / 2 - 1e-9,
              -math.pi / 2 + 1e-9, -math.pi / 2 - 1e-9, 2.5, 0.0]


@pytest.mark.parametrize("th", HARD_THETA)
@pytest.mark.parametrize("stem", ["adhesion_full", "adhesion_flat", "adhesion_flat_thick"])
def test_hard_angles_are_finite_and_exact(stem, th):
    ref = adhesion_reference(stem, "closed")
    for rM in (5.254709, 0.5 * 0.4 + 5.0 * abs(math.cos(th)), 200.0):
        if stem != "adhesion_full":
            rM = max(rM, 5.2)
        got = call_all(stem, rM, th, 0.1, 0.4, 10.0)
        assert np.all(np.isfinite(got)), (stem, th, rM, got)
        expect = ref(rM, th, 0.1, 0.4, 10.0)
        for sl in GROUPS.values():
            assert relerr(got[sl], expect[sl], floor=1e-300) <= 1e-10


def test_strong_repulsion_and_far_field():
    """r1 = 0.5 r0 (strong repulsion) and r_M = 200 nm (all terms tiny) stay finite."""
    h, r0 = 10.0, 0.4
    for stem in STEMS:
        for th in (0.0, 0.4):
            c = math.cos(th) if stem in ROTATED else 1.0
            got = call_all(stem, 0.5 * r0 + 0.5 * h * c, th, 0.1, r0, h)
            # repulsion: the line force −∂W/∂r_M pushes the section up
            assert np.all(np.isfinite(got)) and got[1] < 0
            far = call_all(stem, 200.0, th, 0.1, r0, h)
            assert np.all(np.isfinite(far)) and abs(far[0]) < 1e-7


@pytest.mark.parametrize("rM", [5.254709, 0.7, 25.0])
def test_continuous_across_series_switch(rM):
    """Value, gradient and Hessian jump by ≤ 1e-9 (relative) across the switch."""
    h = 10.0
    c_switch = 2 * S_SWITCH * rM / h
    th_switch = math.acos(c_switch)
    for sign in (1, -1):
        below = call_all("adhesion_full", rM, sign * th_switch * (1 + 1e-13), 0.1, 0.4, h)
        above = call_all("adhesion_full", rM, sign * th_switch * (1 - 1e-13), 0.1, 0.4, h)
        for sl in GROUPS.values():
            assert relerr(below[sl], above[sl], floor=1e-300) <= 1e-9


@pytest.mark.parametrize("stem", STEMS)
def test_block_kernel_is_the_closed_form_at_every_column(stem):
    """``<stem>_block`` (the vectorized closed form, cos θ and sin θ given) matches the
    50-digit closed form at each of its columns, for states that use the closed form
    (common A, r0, h per call, as in an assembly)."""
    from symbolic.adhesion import BLOCK_OUT, BLOCK_ROWS

    rng = np.random.default_rng(7)
    ref = adhesion_reference(stem, "closed")
    for _ in range(3):
        states = random_states(rng, 60, stem)
        A, r0, h = states[0][2:]
        cols = []
        for rM, th, *_ in states:
            c = math.cos(th) if stem in ROTATED else 1.0
            rM = rM - 0.5 * states[0][4] * abs(c) + 0.5 * h * abs(c)  # this call's h
            if stem == "adhesion_full" and abs(c) * h < 2 * S_SWITCH * rM:
                continue  # series branch: the caller's
            cols.append((rM, th))
        m = len(cols)
        wk = np.full((10, m + 3), np.nan)  # (columns past m stay untouched)
        for j, (rM, th) in enumerate(cols):
            wk[BLOCK_ROWS["rM"], j], wk[BLOCK_ROWS["th"], j] = rM, th
            wk[BLOCK_ROWS["c"], j], wk[BLOCK_ROWS["s"], j] = math.cos(th), math.sin(th)
        getattr(gen, f"{stem}_block")(wk, m, A, r0, h)
        assert np.all(np.isnan(wk[BLOCK_OUT:, m:]))
        for j, (rM, th) in enumerate(cols):
            got = wk[BLOCK_OUT:, j]
            expect = ref(rM, th, A, r0, h)
            for sl in GROUPS.values():
                assert relerr(got[sl], expect[sl], floor=1e-300) <= 1e-12, (stem, rM, th)
            assert relerr(got, call_all(stem, rM, th, A, r0, h), floor=1e-300) <= 1e-13
