"""The spring loading device: true continuation with the spring in the problem against
the snap points read from a displacement branch (two independent computations), and its
limits k → ∞ (displacement control's fold) and k → 0 (the force maximum)."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.api import trace_scene
from peelcont.model.device import SpringProblem, spring_snap_off
from peelcont.scene import load_scene

COARSE = {"mesh.elements": 100}
#: the device displacement is w + P/k: a soft spring needs a long λ range and long steps
SPRING = {"loading.control": "spring", "continuation.lambda_max": 1e7,
          "continuation.max_lambda_step": 100.0}


@pytest.fixture(scope="module")
def displacement_branch():
    traced = trace_scene("gecko", COARSE, options={"stop": "snap-off"}, plot=False)
    return traced.branch, traced.problem


def spring_branch(k):
    return trace_scene("gecko", {**COARSE, **SPRING, "loading.stiffness": k},
                       options={"stop": "snap-off"}, plot=False).branch


def rel(a, b):
    return abs(a - b) / abs(b)


@pytest.mark.parametrize("k", [1e-2, 1e-3, 1e-4])
def test_continuation_and_post_processing_agree(displacement_branch, k):
    branch, problem = displacement_branch
    post = spring_snap_off(branch, problem, k)
    assert post is not None and post.slope == pytest.approx(-k, rel=1e-8)
    sb = spring_branch(k)
    so = sb.snap_off
    assert so is not None and so.status == "located"
    assert rel(so.lam, post.u) < 1e-6                       # the strip end's displacement
    assert rel(sb.snap_off_device_u, post.device_u) < 1e-6  # the device's
    assert rel(so.reaction, post.force) < 1e-6
    # the energy identity with the spring: Π + ½P²/k, the spring's energy at the start ≈ 0
    assert rel(sb.peeling_work_energy, post.peeling_work + 0.5 * post.force**2 / k) < 1e-6
    assert sb.work_agreement


def test_stiff_spring_is_displacement_control(displacement_branch):
    branch, _ = displacement_branch
    sb = spring_branch(10.0)
    assert rel(sb.snap_off.lam, branch.snap_off.lam) < 1e-6
    assert rel(sb.snap_off.reaction, branch.snap_off.reaction) < 1e-3


def test_soft_spring_snaps_at_the_force_maximum(displacement_branch):
    branch, problem = displacement_branch
    peak = branch.peak_reaction  # accepted points and the located maximum
    prev = None
    for k in (1e-4, 1e-5, 1e-6):
        post = spring_snap_off(branch, problem, k)
        gap = (peak - post.force) / peak
        assert gap >= -1e-9
        if prev is not None:
            assert gap < prev / 5   # approaches the maximum (quadratically in k)
        prev = gap
    assert prev < 1e-5


def test_spring_problem_tangent_is_banded_and_consistent():
    p = SpringProblem(load_scene("gecko", {**COARSE, "loading.control": "spring",
                                           "loading.stiffness": 1e-3}))
    Q, _ = p.initial_state()
    Q = Q.copy()
    Q[-1] = 0.3
    lin = p.linearize(Q, 2.0)
    rng = np.random.default_rng(0)
    d = rng.standard_normal(p.size) * 1e-3
    eps = 1e-4
    from peelcont.linalg import banded_matvec
    fd = (p.linearize(Q + eps * d, 2.0).residual - p.linearize(Q - eps * d, 2.0).residual) / (2 * eps)
    Kd = banded_matvec(lin.tangent, d)
    assert np.abs(fd - Kd).max() < 1e-8 * np.abs(Kd).max()
    fd_lam = (p.linearize(Q, 2.0 + eps).residual - p.linearize(Q, 2.0 - eps).residual) / (2 * eps)
    assert np.abs(fd_lam - lin.dR_dlam).max() < 1e-10
    assert lin.reaction == pytest.approx(1e-3 * (2.0 - 0.3))


def test_device_study_quick(tmp_path):
    from peelcont.studies import device
    from tests.studies.contract import assert_follows_contract

    result = device.run(quick=True)
    assert_follows_contract("device", result)
    key = result["key"]
    assert key["max_relative_difference"] < 1e-6
    # the per-width seta stiffness: k_s / b with b a spatula's width, 0.08 N/m / 200 nm
    assert key["seta_one_spatula_k"] == pytest.approx(0.08 / 200.0)
    u = result["table"]["u"]
    assert u[0] < u[-1] <= key["rigid"]["u"] * (1 + 1e-9)  # soft snaps early, rigid last
    assert sorted(p.suffix for p in device.write(result, tmp_path)) == [".csv", ".json", ".png"]
