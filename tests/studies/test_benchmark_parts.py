"""The two self-contained parts of the benchmark of issue 6: the peer and the floor.

The peer must be the production model written differently, so it is checked against
:class:`~peelcont.model.PeelingProblem` at equal end lifts on a coarse mesh. The floor's
operation counts are checked on a kernel counted by hand, on an instrumented LDLᵀ, and
for exact linearity in the mesh; its rates only for being finite. No timing assertions.
"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pytest

from peelcont._generated import lennard_jones as gen_lj
from studies import benchmark_floor as floor
from studies import benchmark_peer as peer

#: Coarse mesh and end lifts of the agreement test (a few seconds in all).
ELEMENTS = 40
U_CHECK = (0.25, 1.0, 2.5, 5.0)


@pytest.fixture(scope="module")
def comparison():
    return peer.compare_with_production(ELEMENTS, U_CHECK)


def test_peer_agrees_with_production(comparison):
    assert comparison["agree"]
    assert comparison["max_rel_diff"] <= peer.AGREEMENT_RTOL
    assert comparison["max_state_diff"] <= 1e-8  # nm
    assert np.all(comparison["P_production"] > 0)
    assert np.all(comparison["positive_definite"])


def test_peer_run_and_horizontal_reaction():
    res = peer.run_peer(ELEMENTS, peer.DU, 2.0)
    assert res.status == "finished"
    assert res.points == 9
    np.testing.assert_allclose(res.u, 0.25 * np.arange(9))
    assert np.all(res.newton_iterations >= 1)
    assert res.wall_time > 0 and res.setup_time > 0
    # u_x(L) = 0 only removes the rigid slide of the frictionless strip: its reaction
    # vanishes by equilibrium (docs/theory.md §3)
    model = peer.PeerModel(ELEMENTS)
    R, _ = model.assemble(res.displacements)
    assert abs(R[model.prescribed[0]]) <= 1e-8 * abs(res.P[-1])
    assert abs(R[model.driven] - res.P[-1]) <= 1e-12


def test_peer_rejects_bad_options():
    with pytest.raises(ValueError):
        peer.run_peer(ELEMENTS, du=0.0)
    with pytest.raises(ValueError):
        peer.run_peer(ELEMENTS, predictor="tangent")
    with pytest.raises(ValueError):
        peer.compare_with_production(ELEMENTS, (0.3,))


def test_counter_on_a_hand_counted_kernel():
    # T(r) of (S4) as generated: 1/r (one division); x0 = r0³ (2 mul); 1/x0 (one
    # division); 0.5·A, ·(1/x0), ·bracket (3); ⅟45·r0⁹ (8 + 1), ·(1/r)⁹ (8 + 1);
    # −⅓·x0·(1/r)³ (1 + 1 + 2); the difference (1 add); /π (one division). Distinct:
    # r0⁹ and (1/r)⁹ reuse r0², r0³ and (1/r)², (1/r)³ (2 + 2 mul fewer).
    ops = floor.kernel_operations(gen_lj.lj_energy_density)
    assert ops["written"] == Counter(mul=27, div=3, add=1)
    assert ops["distinct"] == Counter(mul=23, div=3, add=1)


def test_adhesion_branches_are_counted_separately():
    from peelcont._generated import adhesion as gen_adh

    closed = floor.kernel_operations(gen_adh.adhesion_full)
    series = floor.kernel_operations(gen_adh.adhesion_full, take_if=True)
    for ops in (closed, series):
        assert floor.flops(ops["distinct"]) <= floor.flops(ops["written"])
        assert ops["written"]["compare"] == 1  # the switch is evaluated either way
    assert floor.flops(series["written"]) != floor.flops(closed["written"])


def _ldlt_counted(K, kd):
    """Banded LDLᵀ on a dense copy, counting its operations (reference for the formula)."""
    A = K.copy()
    n = A.shape[0]
    ops = Counter()
    for j in range(n):
        m = min(kd, n - 1 - j)
        w = A[j + 1:j + 1 + m, j].copy()
        lvec = w / A[j, j]
        ops["div"] += m
        for p in range(m):
            for r in range(p, m):
                A[j + 1 + r, j + 1 + p] -= lvec[r] * w[p]
                ops["mul"] += 1
                ops["add"] += 1
        A[j + 1:j + 1 + m, j] = lvec
    L = np.tril(A, -1) + np.eye(n)
    return L, np.diag(A).copy(), ops


@pytest.mark.parametrize("n", [3, 6, 17])
def test_ldlt_operation_count(n):
    kd = floor.KD
    rng = np.random.default_rng(n)
    B = np.zeros((n, n))
    for d in range(min(kd, n - 1) + 1):
        B += np.diag(rng.uniform(-1, 1, n - d), -d)
    K = B @ B.T + n * np.eye(n)
    K[np.abs(np.subtract.outer(np.arange(n), np.arange(n))) > kd] = 0.0
    L, d, ops = _ldlt_counted(K, kd)
    np.testing.assert_allclose(L @ np.diag(d) @ L.T, K, atol=1e-12 * n)
    assert floor.ldlt_operations(n, kd) == ops


def test_flops_positive_and_linear_in_elements():
    small, large = floor.newton_iteration_flops(100), floor.newton_iteration_flops(1000)
    for part in ("beam", "adhesion", "assembly", "factorization", "solves", "total"):
        assert small[part] > 0
        assert large[part] / small[part] == pytest.approx(10.0, rel=0.01)
    assert small["total"] == (small["assembly"] + small["factorization"] + small["solves"])
    assert small["points"] == 75 * floor.GAUSS_POINTS
    assert small["n"] == 3 * 101 - 2


def test_mix_loop_reproduces_the_iteration_mix():
    mix = floor.iteration_mix()
    assert sum(mix.values()) == pytest.approx(1.0 + mix["trig"])
    _, per_element, done = floor._mix_source(mix, floor.MIX_FLOPS, floor.MIX_CHAINS)
    assert per_element == floor.flops(done)
    for kind in ("mul", "div"):
        assert done[kind] / per_element == pytest.approx(mix[kind], rel=0.05)
    assert done["trig"] >= 1


def test_measured_rates_are_finite_and_positive():
    rates = floor.measured_flop_rate(repeats=2, peak_sweeps=200, mix_sweeps=20)
    for key in ("peak", "realistic"):
        assert math.isfinite(rates[key]) and rates[key] > 0
    seconds = floor.newton_iteration_flops()["total"] / rates["realistic"]
    assert math.isfinite(seconds) and seconds > 0
