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
    """Root of T(r1) − T(r1 + h) = 0 near r_eq (theory §6), written out independently."""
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
    """P(γE, A_H) = γ P(E, A_H/γ) at equal u (docs/theory.md §8): exact at every state."""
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


def _solved(p, q, lam):
    """What the engine's stop conditions read of a solved point."""
    from types import SimpleNamespace

    lin = p.linearize(q, lam)
    return SimpleNamespace(q=q, lam=lam, energies=dict(lin.energies), reaction=lin.reaction)


def _detached(p):
    return next(e for e in p.events() if e.kind == "detached")


def test_detached_strip_is_terminal_and_adhered_is_not():
    p = problem(elements=40)
    q, lam = p.initial_state()
    detached = _detached(p)
    assert detached.locate == "point" and detached.terminal
    assert detached(_solved(p, q, lam)) < 0
    u = p.full_displacement(q, lam).reshape(-1, 3)
    u[:, 1] += 1000.0
    lifted = u.ravel()
    assert detached(_solved(p, lifted[p.free_dofs], lifted[p.control.driven])) > 0


@pytest.mark.parametrize("control", ["displacement", "rotation", "force"])
def test_the_linearization_record_is_the_separate_calls(control):
    """The one record of a state gives what residual(), dR_dlam(), energies(),
    reaction() and the reaction's rate give for it, and the detached condition reads the
    energies and reaction stored in a solved point."""
    p = problem(control, elements=24)
    rng = np.random.default_rng(29)
    q, lam = deformed_state(p, rng)
    dq, dlam = rng.standard_normal(p.size), 0.3
    lin = p.linearize(q, lam)
    assert lin.admissible and lin.residual_norm == np.abs(lin.residual).max()
    assert dict(lin.energies) == p.energies(q, lam)
    assert lin.reaction == p.reaction(q, lam)
    assert np.array_equal(lin.residual, p.residual(q, lam))
    assert np.array_equal(lin.dR_dlam, p.dR_dlam(q, lam))
    rate = float(lin.dR_dlam @ dq + lin.reaction_dlam * dlam) if p.control.driven >= 0 \
        else float(p.control.load[p.free_dofs] @ dq)
    assert lin.reaction_rate(dq, dlam) == rate
    q0, lam0 = p.initial_state()
    u = p.full_displacement(q0, lam0).reshape(-1, 3)
    u[:, 1] += 1000.0
    lifted = u.ravel()
    lam1 = lifted[p.control.driven] if p.control.driven >= 0 else lam0
    detached = _detached(p)
    assert detached(_solved(p, q0, lam0)) < 0
    assert detached(_solved(p, lifted[p.free_dofs], lam1)) > 0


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
    assert math.isclose(p.linearize(q, lam).reaction_rate(dq, dlam), fd, rel_tol=1e-6)


def test_force_scale_follows_adhesion_and_the_stiffness_round_off_floor():
    """The force scale is the adhesive force on one element; the residual floor, the
    round-off of a stiff strip's internal forces, takes over in Newton's test where it
    is larger than tolerance · force scale."""
    from peelcont.continuation import ContinuationOptions
    from peelcont.continuation.pseudo_arclength import PseudoArclength

    soft = problem(elements=300)
    le = 200 / 300
    t_min = math.sqrt(5) * 0.1 / (9 * math.pi * 0.4**3)  # docs/theory.md §6: 0.123570 GPa
    assert math.isclose(soft.force_scale(), le * t_min, rel_tol=1e-12)
    tol = soft.scene.continuation.tolerance
    opts = ContinuationOptions(tolerance=tol)
    assert PseudoArclength(soft, opts).residual_tolerance == tol * soft.force_scale()
    stiff = problem(elements=300, material={"E": 2e6})
    EI = 2e6 * 1000 / 12
    floor = 8 * np.finfo(float).eps * EI / le**2
    assert math.isclose(stiff.residual_floor(), floor, rel_tol=1e-12)
    assert math.isclose(stiff.force_scale(), le * t_min, rel_tol=1e-12)
    assert floor > tol * stiff.force_scale()
    assert PseudoArclength(stiff, opts).residual_tolerance == stiff.residual_floor()


def test_the_engine_adds_the_models_events_once():
    """The peeling model's events come from problem.events(); a caller still passing
    problem.terminal_events() (the same objects) does not get them twice."""
    from peelcont.continuation import ContinuationOptions, Stepper

    p = problem(elements=10)
    own = p.events()
    assert [(e.kind, e.locate, e.terminal) for e in own] == [
        ("detached", "point", True), ("standing_on_end", "root", True)]
    kinds = lambda st: [e.kind for e in st.events]  # noqa: E731
    plain = Stepper(p, ContinuationOptions(max_steps=1))
    again = Stepper(p, ContinuationOptions(max_steps=1), events=p.terminal_events())
    assert kinds(plain) == kinds(again)
    assert kinds(plain).count("standing_on_end") == 1 and "detached" in kinds(plain)
    lam_max = Stepper(p, ContinuationOptions(max_steps=1, stop="lambda_max"))
    assert "detached" not in kinds(lam_max) and "standing_on_end" in kinds(lam_max)
