"""The peeling problem: initial equilibrium, scaling identity, kernel selection."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from peelcont.model import newton_at
from tests.kernels.reference import T
from tests.model.helpers import deformed_state, problem

REPO = Path(__file__).resolve().parents[2]


def finite_h_gap(h=10.0, A=0.1, r0=0.4):
    """Root of T(r1) − T(r1 + h) = 0 near r_eq (SPEC §6), written out independently."""
    r_eq = 15 ** (-1 / 6) * r0
    return brentq(lambda r: T(r, A, r0) - T(r + h, A, r0), 0.9 * r_eq, 1.1 * r_eq, xtol=1e-15)


@pytest.mark.parametrize("control", ["displacement", "rotation", "force"])
def test_initial_gap_is_the_finite_height_equilibrium_gap(control):
    p = problem(control, elements=60)
    init = p.initial
    root = finite_h_gap()
    assert abs(init.gap - root) <= 1e-9
    assert abs(init.gap_left - root) <= 1e-9
    assert root != pytest.approx(p.r_eq, abs=1e-8)  # the finite-h gap differs from r_eq
    assert init.residual_norm <= 1e-12


def test_initial_gap_for_another_height_and_hamaker():
    p = problem(elements=60, geometry={"height": 2.0}, adhesion={"hamaker": 0.3})
    assert abs(p.initial.gap - finite_h_gap(h=2.0, A=0.3)) <= 1e-9


def test_thick_film_settles_at_r_eq():
    p = problem(elements=60, adhesion={"upper_face": False})
    assert abs(p.initial.gap - 15 ** (-1 / 6) * 0.4) <= 1e-9


@pytest.mark.parametrize("gamma", [10.0, 0.1])
def test_scaling_identity_on_a_deformed_state(gamma):
    """P(γE, A_H) = γ P(E, A_H/γ) at equal u (SPEC §8): exact at every state."""
    a = problem(elements=40, material={"E": 2.0 * gamma})
    b = problem(elements=40, adhesion={"hamaker": 0.1 / gamma})
    q, lam = deformed_state(a, np.random.default_rng(21))
    assert math.isclose(a.reaction(q, lam), gamma * b.reaction(q, lam), rel_tol=1e-12)
    assert np.allclose(a.residual(q, lam), gamma * b.residual(q, lam), rtol=1e-12, atol=0)


def test_scaling_identity_at_equilibrium():
    gamma = 3.0
    a = problem(elements=60, material={"E": 2.0 * gamma})
    b = problem(elements=60, adhesion={"hamaker": 0.1 / gamma})
    qa, qb = a.initial_state()[0], b.initial_state()[0]
    for u in (0.1, 0.2, 0.4):
        qa, ok_a, _ = newton_at(a, u, qa)
        qb, ok_b, _ = newton_at(b, u, qb)
        assert ok_a and ok_b
        assert math.isclose(a.reaction(qa, u), gamma * b.reaction(qb, u), rel_tol=1e-9)


def test_force_control_reaction_is_displacement_along_the_load():
    p = problem("force", elements=24, loading={"angle": 30.0})
    q, lam = deformed_state(p, np.random.default_rng(22))
    u = p.full_displacement(q, lam)
    a = math.radians(30.0)
    expect = u[p.mesh.dof(-1, 0)] * math.cos(a) + u[p.mesh.dof(-1, 1)] * math.sin(a)
    assert math.isclose(p.reaction(q, lam), expect, rel_tol=1e-14)


def test_norm_weights_scale_rotations_by_the_height():
    p = problem(elements=10)
    w = p.norm_weights()
    full = np.ones(p.mesh.n_dofs)
    full[2::3] = 10.0
    assert np.array_equal(w, full[p.free_dofs])


def test_detached_strip_is_terminal_and_adhered_is_not():
    p = problem(elements=40)
    q, lam = p.initial_state()
    assert p.terminal(q, lam) is None
    u = p.full_displacement(q, lam).reshape(-1, 3)
    u[:, 1] += 1000.0
    lifted = u.ravel()
    assert p.terminal(lifted[p.free_dofs], lifted[p.control.driven]) == "detached"


@pytest.mark.parametrize("control", ["displacement", "rotation", "force"])
def test_point_values_and_terminal_point_are_the_separate_calls(control):
    """The engine's one-call hooks give what energies(), reaction(), reaction_rate()
    and terminal() give for the same state."""
    from types import SimpleNamespace

    p = problem(control, elements=24)
    rng = np.random.default_rng(29)
    q, lam = deformed_state(p, rng)
    dq, dlam = rng.standard_normal(p.size), 0.3
    p.linearize(q, lam)
    energies, reaction, rate = p.point_values(q, lam, dq, dlam)
    assert energies == p.energies(q, lam)
    assert reaction == p.reaction(q, lam)
    assert rate == p.reaction_rate(q, lam, dq, dlam)
    q0, lam0 = p.initial_state()
    u = p.full_displacement(q0, lam0).reshape(-1, 3)
    u[:, 1] += 1000.0
    lifted = u.ravel()
    lam1 = lifted[p.control.driven] if p.control.driven >= 0 else lam0
    for qq, ll in ((q0, lam0), (q, lam), (lifted[p.free_dofs], lam1)):
        point = SimpleNamespace(q=qq, lam=ll, energies=p.energies(qq, ll),
                                reaction=p.reaction(qq, ll))
        assert p.terminal_point(point) == p.terminal(qq, ll)
    assert p.terminal_point(SimpleNamespace(
        energies=p.energies(lifted[p.free_dofs], lam1),
        reaction=p.reaction(lifted[p.free_dofs], lam1))) == "detached"


@pytest.mark.parametrize("flags,variant,unused", [
    ("adhesion.section_rotation=false", "assemble_reissner_adhesion_flat", "adhesion_full"),
    ("beam.shear=false", "assemble_rigid_adhesion_full",
     "beam_reissner_block"),
])
def test_a_run_compiles_only_the_kernels_it_uses(flags, variant, unused):
    code = (
        "from peelcont.scene import load_scene\n"
        "from peelcont.model import PeelingProblem\n"
        "from peelcont._generated import adhesion, assembly, beam\n"
        f"p = PeelingProblem(load_scene('gecko', ['mesh.elements=10', '{flags}']))\n"
        "p.initial_state()\n"
        "loops = {n: len(getattr(assembly, n).signatures) for n in assembly.__all__}\n"
        "kern = next(getattr(m, n) for m in (adhesion, beam) for n in [UNUSED] if hasattr(m, n))\n"
        "print(loops[VARIANT], sum(loops.values()) - loops[VARIANT] - loops[VARIANT.replace('assemble', 'energies')], len(kern.signatures))\n"
    ).replace("UNUSED", repr(unused)).replace("VARIANT", repr(variant))
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    used, other_loops, unused_kernel = map(int, out.stdout.split())
    assert used == 1 and other_loops == 0 and unused_kernel == 0


@pytest.mark.parametrize("control", ["displacement", "rotation", "force"])
def test_reaction_rate_is_the_directional_derivative(control):
    p = problem(control, elements=24)
    rng = np.random.default_rng(23)
    q, lam = deformed_state(p, rng)
    dq, dlam = rng.standard_normal(p.size), 0.7
    t = 1e-6
    fd = (p.reaction(q + t * dq, lam + t * dlam) - p.reaction(q - t * dq, lam - t * dlam)) / (2 * t)
    assert math.isclose(p.reaction_rate(q, lam, dq, dlam), fd, rel_tol=1e-6)


def test_force_scale_follows_adhesion_and_the_stiffness_round_off_floor():
    soft = problem(elements=300)
    le = 200 / 300
    t_min = math.sqrt(5) * 0.1 / (9 * math.pi * 0.4**3)  # SPEC §6: 0.123570 GPa
    assert math.isclose(soft.force_scale(), le * t_min, rel_tol=1e-12)
    stiff = problem(elements=300, material={"E": 2e6})
    EI = 2e6 * 1000 / 12
    floor = 8 * np.finfo(float).eps * EI / le**2 / stiff.scene.continuation.tolerance
    assert math.isclose(stiff.force_scale(), floor, rel_tol=1e-12)
