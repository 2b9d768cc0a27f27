"""The protocol's example (examples/bratu.py): a user's system through its fold.

The fold of the discrete Bratu system is solved here directly, independently of the
engine: Newton on the extended system R(u, λ) = 0, K(u, λ) v = 0, vᵀv = 1 (dense, with
its exact Jacobian), started from the continuous problem's closed-form fold solution
u(x) = −2 ln(cosh((x − ½) θ/2) / cosh(θ/4)), θ = 4.798714561 (λ* = 3.513830719).
"""

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "bratu.py"


def discrete_fold(n=200):
    """(λ, u) of the fold of the finite-difference Bratu system on n interior nodes."""
    h = 1.0 / (n + 1)
    x = h * np.arange(1, n + 1)
    theta = 4.798714561
    u = -2.0 * np.log(np.cosh((x - 0.5) * theta / 2) / np.cosh(theta / 4))
    lam = 2.0 * (theta / math.cosh(theta / 4)) ** 2 / 4.0
    v = np.sin(math.pi * x)
    v /= np.linalg.norm(v)
    D = (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1)) / h**2
    for _ in range(50):
        e = np.exp(u)
        K = D - lam * np.diag(e)
        F = np.concatenate([D @ u - lam * e, K @ v, [v @ v - 1.0]])
        J = np.zeros((2 * n + 1, 2 * n + 1))
        J[:n, :n], J[:n, n] = K, -e
        J[n:2 * n, :n], J[n:2 * n, n], J[n:2 * n, n + 1:] = -lam * np.diag(e * v), -e * v, K
        J[2 * n, n + 1:] = 2 * v
        step = np.linalg.solve(J, -F)
        u, lam, v = u + step[:n], lam + step[n], v + step[n + 1:]
        if np.abs(step).max() < 1e-14 * max(1.0, np.abs(u).max()):
            break
    assert np.abs(F).max() < 1e-8
    return lam, u


def test_discrete_fold_is_near_the_continuous_one():
    lam, _ = discrete_fold()
    # O(h²) from λ* = 3.513830719 (h = 1/201)
    assert 0 < 3.513830719 - lam < 1e-4


def test_example_prints_the_fold_to_1e_8():
    env = dict(os.environ, PYTHONPATH=str(REPO))
    out = subprocess.run([sys.executable, str(EXAMPLE)], capture_output=True, text=True,
                         env=env, timeout=300, cwd=REPO)
    assert out.returncode == 0, out.stderr
    m = re.search(r"fold \(located\) at lambda = ([0-9.]+)", out.stdout)
    assert m, out.stdout
    lam, _ = discrete_fold()
    assert abs(float(m.group(1)) - lam) < 1e-8


def test_example_without_energy_or_reaction_reports_no_work_or_extrema():
    sys.path.insert(0, str(EXAMPLE.parent))
    try:
        import bratu
    finally:
        sys.path.remove(str(EXAMPLE.parent))
    from peelcont.continuation import Branch, continuation

    branch = continuation(bratu.Bratu(n=40), events=[bratu.upper_branch_reached])
    assert type(branch) is Branch and branch.success
    assert branch.stop_reason == "upper_branch_reached"
    assert branch.energies == {} and np.all(np.isnan(branch.reaction))
    assert np.all(np.isnan(branch.work)) and np.all(np.isnan(branch.reaction_rate))
    kinds = {sp.kind for sp in branch.special_points}
    assert "fold" in kinds and not kinds & {"reaction-max", "reaction-min"}
    # the fold is where the lower branch loses its stability
    assert branch.inertia[0] == 0 and branch.inertia[-1] == 1
    assert "snap-off" in kinds and branch.special("snap-off")[0].coincides_with == "fold"
