"""The energy identity's warning (peelcont/model/identity.py) and the reaction's rounding
floor it compares with (PeelingProblem.reaction_rounding, docs/theory.md §8)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from peelcont.model.identity import identity_message, rounding_floor
from peelcont.model.mesh import UY
from peelcont.model.problem import PeelingProblem
from peelcont.scene import load_scene


def _translated(E, elements, lift=100.0):
    """The problem and the initial state lifted rigidly by ``lift`` nm: no strain, so
    the exact reaction is the (vanishing) adhesion far above the substrate, and what the
    assembly returns is the rounding of the internal force at the pulled end."""
    problem = PeelingProblem(load_scene("gecko", [f"material.E={E}",
                                                  f"mesh.elements={elements}"]))
    q0, _ = problem.initial_state()
    u = problem.full_displacement(q0, 0.0).reshape(-1, 3)
    u[:, UY] += lift
    return problem, u.reshape(-1)[problem.free_dofs]


@pytest.mark.parametrize("E,elements", [(2e4, 300), (2e6, 300), (2e6, 1000), (2e8, 300)])
def test_reaction_rounding_is_what_rounding_the_state_does_to_the_reaction(E, elements):
    """Perturbing every unknown by up to one rounding unit (ε |q|) moves the reaction by
    a fixed fraction of ε EA u / ℓ, at every stiffness and mesh: the estimate is the
    rounding's size, independent of any tolerance."""
    lift = 100.0
    problem, q = _translated(E, elements, lift)
    rng = np.random.default_rng(0)
    eps = np.finfo(float).eps
    moved = [problem.linearize(q * (1 + eps * rng.uniform(-1, 1, q.size)), lift).reaction
             for _ in range(20)]
    ratio = np.std(moved) / problem.reaction_rounding(lift)
    assert 0.1 < ratio < 1.0
    assert problem.reaction_rounding(lift) == pytest.approx(
        eps * lift * E * 10.0 / (200.0 / elements), rel=1e-12)


class _Branch(SimpleNamespace):
    def __len__(self):
        return len(self.lam)


def _branch(rel, tolerance=1e-8):
    return _Branch(work_relative_difference=rel, peeling_work=4.4, peeling_work_energy=4.4,
                   options={"tolerance": tolerance}, lam=np.array([0.0, 195.0]),
                   reaction=np.array([0.0, 5.4]))


def _problem(rounding):
    return SimpleNamespace(control=SimpleNamespace(name="displacement"),
                           reaction_rounding=lambda u: rounding * u / 195.0)


def test_an_identity_within_its_tolerance_is_not_warned_about():
    assert identity_message(_branch(5e-9)) is None
    assert identity_message(_branch(math.nan)) is None


def test_the_warning_names_its_size_and_cause():
    # the work integral's resolution: no rounding to speak of
    msg = identity_message(_branch(8e-8), problem=_problem(1e-12))
    assert "8.00e-08" in msg and "lower continuation.reaction_tolerance" in msg
    # the reaction's rounding (here 1e-6 N/m of a 5.4 N/m peak) explains 1.5e-7
    msg = identity_message(_branch(1.5e-7), problem=_problem(1e-6))
    assert "rounding error is about 1.9e-07 of the peak force" in msg
    assert "reaction_tolerance" not in msg
    assert rounding_floor(_branch(1.5e-7), _problem(1e-6)) == pytest.approx(1e-6 / 5.4)
    # a Newton tolerance looser than the default comes first
    msg = identity_message(_branch(8e-8, tolerance=1e-4), problem=_problem(1e-12))
    assert "tighten continuation.tolerance (0.0001" in msg


@pytest.mark.parametrize("lam", [0.0, 3.7, -12.5, 195.0])
def test_the_engine_s_noise_hook_is_the_rounding_at_the_end_displacement(lam):
    """reaction_noise (asked at every step) is reaction_rounding at the point's λ under
    displacement control, bit for bit."""
    problem = PeelingProblem(load_scene("gecko", []))
    assert problem.control.name == "displacement"
    point = SimpleNamespace(lam=lam)
    assert problem.reaction_noise(point) == problem.reaction_rounding(lam)
