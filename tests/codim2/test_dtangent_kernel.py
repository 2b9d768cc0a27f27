"""The generated derivative of the tangent along a vector against central differences of
the generated tangent, for every beam × adhesion combination, at the initial state and at
a state of a branch (like tests/kernels check the tangent against the residual)."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.codim2.dtangent import tangent_derivative
from peelcont.linalg import banded_matvec
from peelcont.model import PeelingProblem
from peelcont.scene import load_scene


def full_tangent_times(problem, u, v):
    n = problem.mesh.n_dofs
    R, band = np.empty(n), np.empty((6, n))
    ok, _ = problem.assemble_full(u, R, band)
    assert ok
    return banded_matvec(band, v)


@pytest.mark.parametrize("shear", [True, False])
@pytest.mark.parametrize("rotation,upper", [(True, True), (True, False), (False, True),
                                            (False, False)])
def test_dtangent_matches_central_differences(shear, rotation, upper):
    check_dtangent({"beam.shear": shear, "adhesion.section_rotation": rotation,
                    "adhesion.upper_face": upper})


@pytest.mark.parametrize("cos_factor,moment", [(True, False), (False, True)])
@pytest.mark.parametrize("upper", [True, False])
@pytest.mark.parametrize("shear", [True, pytest.param(False, marks=pytest.mark.slow)])
def test_dtangent_of_the_separate_switches_matches_central_differences(cos_factor, moment,
                                                                        upper, shear):
    """The 1/cos θ factor alone and the adhesion moment alone (adhesion.cos_factor,
    adhesion.moment): the other four adhesion kernels of the fold system."""
    check_dtangent({"beam.shear": shear, "adhesion.cos_factor": cos_factor,
                    "adhesion.moment": moment, "adhesion.upper_face": upper})


def check_dtangent(overrides):
    scene = load_scene("gecko", {**overrides, "mesh.elements": 60})
    p = PeelingProblem(scene)
    q0, _ = p.initial_state()
    rng = np.random.default_rng(7)
    lam = 3.0
    # a lifted, rotated state: the end raised, sections tilted
    X = p.mesh.X
    u = p.full_displacement(q0, 0.0)
    u[1::3] += lam * (X / X[-1]) ** 2
    u[2::3] += 2 * lam * X / X[-1] ** 2 + 0.05 * rng.standard_normal(X.size)
    q = u[p.free_dofs]
    v = rng.standard_normal(p.size)
    g, ok = tangent_derivative(p, q, lam, v)
    assert ok
    vf = np.zeros(p.mesh.n_dofs)
    vf[p.free_dofs] = v
    base = p.full_displacement(q, lam)
    def central(eps):
        return (full_tangent_times(p, base + eps * vf, vf)
                - full_tangent_times(p, base - eps * vf, vf)) / (2 * eps)

    # Richardson extrapolation of the central difference: O(eps⁴) truncation
    eps = 1e-3
    fd = (4 * central(eps / 2) - central(eps)) / 3
    scale = np.abs(fd).max()
    assert scale > 0
    err = np.abs(g - fd).max() / scale
    assert err < 1e-6, err
