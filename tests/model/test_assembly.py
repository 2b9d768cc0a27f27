"""Assembled residual and tangent of the whole strip (docs/theory.md S2, S7, §8)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from peelcont.model import assembly
from tests.model.helpers import deformed_state, dense, problem

CONTROLS = ["displacement", "rotation", "force"]
EFFECTS = [dict(), dict(adhesion={"section_rotation": False}),
           dict(adhesion={"upper_face": False}), dict(beam={"shear": False})]


def relerr(a, b):
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(b))


@pytest.mark.parametrize("effects", EFFECTS, ids=["full", "flat", "thick", "shear-rigid"])
@pytest.mark.parametrize("control", CONTROLS)
def test_tangent_equals_finite_differences_of_residual(control, effects):
    p = problem(control, elements=24, **effects)
    rng = np.random.default_rng(11)
    for _ in range(3):
        q, lam = deformed_state(p, rng)
        assert p.admissible(q, lam)
        lin = p.linearize(q, lam)
        R, ab = lin.residual, lin.tangent
        K = dense(ab)
        step = 1e-7
        K_fd = np.empty_like(K)
        for j in range(p.size):
            e = np.zeros(p.size)
            e[j] = step
            K_fd[:, j] = (p.residual(q + e, lam) - p.residual(q - e, lam)) / (2 * step)
        assert relerr(K_fd, K) <= 1e-6
        # ∂R/∂λ against a central difference in λ
        d_fd = (p.residual(q, lam + step) - p.residual(q, lam - step)) / (2 * step)
        assert relerr(d_fd, p.dR_dlam(q, lam)) <= 1e-6


@pytest.mark.parametrize("control", CONTROLS)
def test_residual_equals_finite_differences_of_energy(control):
    p = problem(control, elements=24)
    rng = np.random.default_rng(12)
    key = "potential" if control == "force" else "total"
    for _ in range(3):
        q, lam = deformed_state(p, rng)
        R = p.residual(q, lam)
        step = 1e-6
        g = np.empty(p.size)
        for j in range(p.size):
            e = np.zeros(p.size)
            e[j] = step
            g[j] = (p.energies(q + e, lam)[key] - p.energies(q - e, lam)[key]) / (2 * step)
        assert relerr(g, R) <= 1e-6


@pytest.mark.parametrize("effects", EFFECTS, ids=["full", "flat", "thick", "shear-rigid"])
def test_assembly_energies_are_the_energy_kernels(effects):
    """The energies the assembly accumulates alongside R and K (used by energies() at a
    linearized state) equal the separate energy kernels' to rounding."""
    p = problem("displacement", elements=24, **effects)
    rng = np.random.default_rng(17)
    for _ in range(3):
        q, lam = deformed_state(p, rng)
        u = p.full_displacement(q, lam)
        R, band, energy = np.empty(p.mesh.n_dofs), np.empty((6, p.mesh.n_dofs)), np.empty(2)
        ok, _ = p.assemble_full(u, R, band, energy=energy)
        pi_int, pi_c, ok_e = p.energies_full(u)
        assert ok and ok_e
        assert energy[0] == pytest.approx(pi_int, rel=1e-13)
        assert energy[1] == pytest.approx(pi_c, rel=1e-13)
        # energies() at the state last linearized takes them; elsewhere it assembles
        # the state it is asked about
        p.linearize(q, lam)
        e = p.energies(q, lam)
        assert e["internal"] == pytest.approx(pi_int, rel=1e-13)
        assert e["adhesion"] == pytest.approx(pi_c, rel=1e-13)
        q2 = q + 1e-3 * rng.standard_normal(q.size)
        ref = p.energies_full(p.full_displacement(q2, lam))
        e2 = p.energies(q2, lam)
        assert e2["adhesion"] == pytest.approx(ref[1], rel=1e-13)
        assert e2["total"] == pytest.approx(ref[0] + ref[1], rel=1e-13)
        assert e2["adhesion"] != e["adhesion"]
    # an inadmissible state (penetration) still has energies, from the energy kernels
    q3 = q.copy()
    q3[1::3] -= 50.0
    assert not p.admissible(q3, lam)
    ref = p.energies_full(p.full_displacement(q3, lam))
    assert p.energies(q3, lam)["internal"] == ref[0]


@pytest.mark.parametrize("control", ["displacement", "rotation"])
def test_reaction_is_energy_derivative_in_lambda(control):
    """P = ∂Π/∂u_y(L) (and M = ∂Π/∂θ(L)) at fixed free DOFs."""
    p = problem(control, elements=24)
    q, lam = deformed_state(p, np.random.default_rng(13))
    step = 1e-6
    d = (p.energies(q, lam + step)["total"] - p.energies(q, lam - step)["total"]) / (2 * step)
    assert abs(d - p.reaction(q, lam)) <= 1e-6 * abs(d)


def test_tangent_is_symmetric_and_banded():
    p = problem(elements=24)
    q, lam = deformed_state(p, np.random.default_rng(14))
    ab = p.linearize(q, lam).tangent
    assert ab.shape == (6, p.size)
    K = dense(ab)
    assert np.allclose(K, K.T)


def test_adhesion_has_no_horizontal_force():
    """With the beam switched off the residual has exactly zero u_x entries."""
    p = problem(elements=24)
    q, lam = deformed_state(p, np.random.default_rng(15))
    u = p.full_displacement(q, lam)
    R, band = np.empty(p.mesh.n_dofs), np.empty((6, p.mesh.n_dofs))
    ok, _ = p.assemble_full(u, R, band, stiffness=(0.0, 0.0, 0.0))
    assert ok
    assert np.all(R[0::3] == 0.0)
    assert np.abs(R[1::3]).max() > 1e-3  # the vertical line force is there


def test_rigid_horizontal_translation_costs_nothing():
    """Sliding the whole strip sideways changes neither Π_int nor Π_c."""
    p = problem("rotation", elements=24)
    q, lam = deformed_state(p, np.random.default_rng(16))
    u = p.full_displacement(q, lam)
    slid = u.copy()
    slid[0::3] += 3.7
    a = p.energies_full(u)
    b = p.energies_full(slid)
    assert abs(a[0] - b[0]) <= 1e-12 * abs(a[0]) and abs(a[1] - b[1]) <= 1e-12 * abs(a[1])


def test_no_horizontal_reaction_at_equilibrium():
    """At equilibrium the reaction of the u_x(L) = 0 support vanishes (theory §3)."""
    from peelcont.model import newton_at
    p = problem(elements=60)
    q0, _ = p.initial_state()
    for u in (0.0, 0.3):
        q, ok, _ = newton_at(p, u, q0)
        assert ok
        R = p.full_residual(q, u)
        ux_L = p.mesh.dof(-1, 0)
        assert abs(R[ux_L]) <= 1e-10 * max(abs(R[p.control.driven]), 1e-3)
        q0 = q


def test_elements_beyond_adhesive_length_carry_no_adhesion():
    p = problem(elements=40)
    n_adh = p.mesh.n_adhesive_elements
    assert n_adh == 30  # L_c = 150 of L = 200 falls on node 30
    q, lam = p.initial_state()
    base = p.energies(q, lam)["adhesion"]
    u = p.full_displacement(q, lam).reshape(-1, 3)
    u[n_adh + 1:, 1] -= 5.0  # push the free part deep "into" the substrate
    q2 = u.ravel()[p.free_dofs]
    assert p.energies(q2, lam)["adhesion"] == base
    assert p.admissible(q2, lam)


def test_partial_adhesive_element_is_integrated_over_its_adhesive_part():
    p = problem(elements=7)  # ℓ = 28.57 nm, L_c = 150 ends inside element 5
    frac = p.mesh.gauss_w.sum(axis=1) / p.mesh.element_length
    assert p.mesh.n_adhesive_elements == 6
    assert np.allclose(frac[:5], 1.0) and math.isclose(frac[5], 150 / (200 / 7) - 5)
    assert math.isclose(p.mesh.gauss_w.sum(), 150.0)


@pytest.mark.parametrize("cutoff", [1.0, 2.0, 4.0])
@pytest.mark.parametrize("upper_face", [True, False])
def test_cutoff_error_within_documented_bound(cutoff, upper_face):
    rng = np.random.default_rng(17)
    full = problem(elements=60, adhesion={"upper_face": upper_face})
    cut = problem(elements=60, adhesion={"upper_face": upper_face, "cutoff": cutoff})
    q, lam = deformed_state(full, rng, amplitude=3.0)
    th = full.full_displacement(q, lam)[2::3]
    d = abs(full.energies(q, lam)["adhesion"] - cut.energies(q, lam)["adhesion"])
    bound = assembly.cutoff_energy_bound(150.0, 10.0, 0.1, cutoff, upper_face,
                                         cos_min=float(np.abs(np.cos(th)).min()))
    assert d <= bound
    assert d > 0  # something was skipped: the test exercises the cutoff


def test_penetration_is_inadmissible():
    p = problem(elements=24)
    q, lam = p.initial_state()
    u = p.full_displacement(q, lam).reshape(-1, 3)
    u[3, 1] -= 0.3  # bottom face of node 3 below the substrate
    assert not p.admissible(u.ravel()[p.free_dofs], lam)
    assert not p.admissible(q * np.nan, lam)


@pytest.mark.parametrize("effects", EFFECTS[:3], ids=["full", "flat", "thick"])
@pytest.mark.parametrize("cutoff", [None, 30.0])
def test_adhesion_assembly_is_the_sum_over_quadrature_points(effects, cutoff):
    """The assembly's adhesion part (closed form evaluated in one vectorized pass, the
    thickness series where it holds) equals the plain sum of the pointwise kernel's
    W, ∇W, ∇²W over the quadrature points, with the points beyond the cutoff skipped;
    the state has sections standing near vertical far from the substrate, so that the
    full kernel uses both branches."""
    from peelcont._generated import adhesion as gen

    sections = dict(effects)
    if cutoff is not None:
        sections["adhesion"] = dict(sections.get("adhesion", {}), cutoff=cutoff)
    p = problem("displacement", elements=24, **sections)
    stem = {0: "adhesion_full", 1: "adhesion_flat", 2: "adhesion_thick"}[
        EFFECTS.index(effects)]
    rotated = stem != "adhesion_flat"
    s = np.minimum(p.mesh.X / p.scene.geometry.adhesive_length, 1.0)
    uy = 0.05 + 15.0 * s**2 + 60.0 * s**8  # 4 nm at the middle of L_c, 75 nm at its end
    th = (1.55 if stem != "adhesion_thick" else 1.0) * np.sin(np.pi * s) ** 2  # 89° there
    u = np.column_stack([0.0 * s, uy, th]).ravel()
    R, band, energy = np.empty(p.mesh.n_dofs), np.empty((6, p.mesh.n_dofs)), np.empty(2)
    ok, min_gap = p.assemble_full(u, R, band, stiffness=(0.0, 0.0, 0.0), energy=energy)
    assert ok
    R_ref, K_ref = np.zeros_like(R), np.zeros((R.size, R.size))
    pi_c, gaps, n_series, n_cut, n_switched = 0.0, [], 0, 0, 0
    A, r0, h = p.adhesion_params
    for e in range(p.mesh.gauss_xi.shape[0]):
        for g in range(p.mesh.gauss_xi.shape[1]):
            xi, w = p.mesh.gauss_xi[e, g], p.mesh.gauss_w[e, g]
            N = np.array([1.0 - xi, xi])
            dofs_r, dofs_t = [3 * e + 1, 3 * e + 4], [3 * e + 2, 3 * e + 5]
            rM = p.y0 + N @ u[dofs_r]
            t = N @ u[dofs_t]
            c = abs(math.cos(t)) if rotated else 1.0
            gaps.append(rM - 0.5 * h * c)
            d_c = math.inf if cutoff is None else cutoff
            if rM - 0.5 * h >= d_c:
                n_cut += 1
                continue
            n_series += stem == "adhesion_full" and c * h < 0.1 * rM
            W, Wr, Wt, Wrr, Wrt, Wtt = getattr(gen, stem)(rM, t, A, r0, h)
            if rM - 0.5 * h > 0.5 * d_c:  # the cutoff's switch S(r_M − h/2) times W
                n_switched += 1
                S, S1, S2 = gen.adhesion_switch(rM - 0.5 * h, 0.5 * d_c, d_c)
                W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                            S2 * W + 2 * S1 * Wr + S * Wrr,
                                            S1 * Wt + S * Wrt, S * Wtt)
            pi_c += w * W
            grad = {"r": Wr, "t": Wt}
            hess = {("r", "r"): Wrr, ("r", "t"): Wrt, ("t", "r"): Wrt, ("t", "t"): Wtt}
            idx = {"r": dofs_r, "t": dofs_t}
            for a in "rt":
                R_ref[idx[a]] += w * N * grad[a]
                for b in "rt":
                    K_ref[np.ix_(idx[a], idx[b])] += w * np.outer(N, N) * hess[a, b]
    if stem == "adhesion_full":
        assert n_series >= 4  # both branches are exercised
    if cutoff is not None:
        assert n_cut >= 8 and n_switched >= 4
    assert min_gap == min(gaps)
    assert energy[1] == pytest.approx(pi_c, rel=1e-13)
    assert np.allclose(R, R_ref, rtol=1e-13, atol=1e-13 * np.abs(R_ref).max())
    K = dense(band)
    assert np.allclose(K, K_ref, rtol=1e-13, atol=1e-13 * np.abs(K_ref).max())
