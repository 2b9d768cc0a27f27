r"""Branch switching at a simple branch point: the bifurcating direction and the other branch.

At a simple branch point z* = (q*, λ*) of R(q, λ) = 0 the Jacobian J = [K, R_λ] has a
two-dimensional null space, spanned by e₁ = (φ, 0) (φ the null vector of the symmetric
K) and e₂ = (ψ, 1) with K ψ = −R_λ, ψ ⊥ φ (R_λ ⊥ φ there: that is what makes it a
branch point and not a fold). Every branch through z* has its tangent t = α e₁ + β e₂
on a root of the algebraic bifurcation equation (the projection of the second-order
expansion of R onto φ)

    φ · D²R(z*)[t, t] = A α² + 2 B α β + C β² = 0,

a homogeneous quadratic with two real roots at a simple (transversal) branch point: the
traced branch's tangent and the bifurcating one. D²R[x, x] is the derivative of J along
x applied to x, taken by a central difference of J·x (O(ε²), only Jacobian
evaluations; any problem of the protocol, no third-derivative kernel needed); the
bilinear B by polarization. The new branch is then entered at z* ± h t₂ (a corrected
point on the hyperplane normal to t₂) and continued by the engine in both directions
away from z*.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from peelcont.linalg import banded_matvec, factor_symmetric_banded, solve_bordered

#: Relative step of the central difference of J·x.
FD_STEP = 1e-5


@dataclass(frozen=True)
class BranchDirections:
    """The two branch directions at a branch point, in (q, λ), unit Euclidean norm.

    ``known`` is the root nearer the traced branch's tangent, ``new`` the other;
    ``coefficients`` (A, B, C) of the bifurcation equation in the basis (e₁, e₂).
    """

    known: np.ndarray
    new: np.ndarray
    coefficients: tuple
    null_vector: np.ndarray


def _jx(problem, z, x):
    n = problem.size
    lin = problem.linearize(z[:n], z[n])
    if not lin.admissible:
        raise ValueError("the state is not admissible")
    return banded_matvec(lin.tangent, x[:n]) + lin.dR_dlam * x[n]


def second_derivative(problem, z, x, eps=None):
    """D²R(z)[x, x] by a central difference of J·x along x."""
    scale = max(1.0, float(np.max(np.abs(z))))
    eps = FD_STEP * scale / max(float(np.max(np.abs(x))), 1e-300) if eps is None else eps
    return (_jx(problem, z + eps * x, x) - _jx(problem, z - eps * x, x)) / (2 * eps)


def branch_directions(problem, q, lam, known_tangent) -> BranchDirections:
    """The two tangents at the simple branch point (q, λ) (module docstring).

    ``known_tangent`` is (dq, dλ) of the traced branch there (a secant of the branch's
    points next to it is enough: it only tells which root is the traced branch).
    """
    n = problem.size
    lin = problem.linearize(q, lam)
    fact = factor_symmetric_banded(lin.tangent)
    phi = fact.null_vector()
    phi = phi / np.linalg.norm(phi)
    # ψ: K ψ = −R_λ with ψ ⊥ φ, from the bordered system [[K, φ], [φᵀ, 0]]
    sol = solve_bordered(fact, phi, phi, 0.0, -lin.dR_dlam, 0.0)
    psi = sol.x
    z = np.append(np.asarray(q, float), float(lam))
    e1, e2 = np.append(phi, 0.0), np.append(psi, 1.0)

    def form(x):
        return float(phi @ second_derivative(problem, z, x))

    A, C = form(e1), form(e2)
    B = 0.5 * (form(e1 + e2) - A - C)
    # A cos²θ + 2B cosθ sinθ + C sin²θ = a cos 2θ + b sin 2θ + c0
    a, b, c0 = 0.5 * (A - C), B, 0.5 * (A + C)
    r = math.hypot(a, b)
    if r == 0 or abs(c0) > r:
        raise ValueError("not a simple branch point: the bifurcation equation has no "
                         "two real roots")
    base = math.atan2(b, a)
    d = math.acos(-c0 / r)
    roots = [0.5 * (base + d), 0.5 * (base - d)]
    dirs = [math.cos(t) * e1 + math.sin(t) * e2 for t in roots]
    dirs = [v / np.linalg.norm(v) for v in dirs]
    kt = np.asarray(known_tangent, float)
    kt = kt / np.linalg.norm(kt)
    order = sorted(range(2), key=lambda i: -abs(float(dirs[i] @ kt)))
    return BranchDirections(dirs[order[0]], dirs[order[1]], (A, B, C), phi)


def correct_on(problem, z_pred, t, tol=1e-13, max_iterations=30):
    """Newton from ``z_pred`` on R = 0 and t·(z − z_pred) = 0; returns (q, λ)."""
    n = problem.size
    z = z_pred.copy()
    for _ in range(max_iterations):
        lin = problem.linearize(z[:n], z[n])
        if not lin.admissible:
            raise ValueError("the predicted point is not admissible")
        g = float(t @ (z - z_pred))
        fact = factor_symmetric_banded(lin.tangent)
        sol = solve_bordered(fact, lin.dR_dlam, t[:n], float(t[n]), -lin.residual, -g)
        dz = np.append(sol.x, sol.y[0])
        z = z + dz
        if np.max(np.abs(dz)) <= tol * max(1.0, float(np.max(np.abs(z)))):
            return z[:n], float(z[n])
    raise RuntimeError("the corrector on the new branch did not converge")


class StartedAt:
    """A problem that starts from a given state (every other member delegated).

    With ``scales`` (the :class:`~peelcont.continuation.scales.Scales` of the traced
    branch's run) the new branch is measured in the same metric as the branch it
    leaves: scales taken from a start next to a branch point would be degenerate
    there (dλ/ds vanishes along a pitchfork's new branch)."""

    def __init__(self, problem, q, lam, scales=None):
        self._problem, self._q, self._lam = problem, np.asarray(q, float), float(lam)
        self._scales = scales

    def initial_state(self):
        return self._q.copy(), self._lam

    def norm_weights(self):
        if self._scales is None:
            return self._problem.norm_weights()
        return self._scales.weights

    def force_scale(self):
        if self._scales is None:
            return self._problem.force_scale()
        return self._scales.force

    def __getattr__(self, name):
        return getattr(self._problem, name)


def switch_branch(problem, q, lam, known_tangent, *, distance=1e-3, options=None,
                  events=()):
    """Both halves of the bifurcating branch at the simple branch point (q, λ).

    Each half starts at the point of the new branch at ``distance`` (Euclidean, in
    (q, λ)) from the branch point along ±t₂ and is continued by the engine away from
    it (``options`` as for the engine; its ``initial_direction`` is set from the side).

    Returns
    -------
    (BranchDirections, [Branch, Branch])
    """
    from dataclasses import replace as dc_replace

    from peelcont.continuation import ContinuationOptions, Stepper

    from peelcont.continuation.scales import problem_scales

    dirs = branch_directions(problem, q, lam, known_tangent)
    z0 = np.append(np.asarray(q, float), float(lam))
    opts = options or ContinuationOptions()
    scales = problem_scales(problem, opts)
    # the halves state the traced run's weights: λ is then measured as it was there
    opts = dc_replace(opts, lambda_weight=scales.lambda_weight,
                      max_lambda_step=opts.max_lambda_step * scales.lam)
    branches = []
    for sign in (1.0, -1.0):
        t = sign * dirs.new
        qs, ls = correct_on(problem, z0 + distance * t, t)
        # away from the branch point: the side's λ relative to λ*, or (a vertical
        # tangent) the sign of the tangent's λ component
        side = ls - float(lam)
        direction = 1 if (side if abs(side) > 1e-14 * max(1.0, abs(lam)) else t[-1]) >= 0 else -1
        stepper = Stepper(StartedAt(problem, qs, ls, scales),
                          dc_replace(opts, initial_direction=direction), events=events)
        while stepper.status == "running":
            stepper.step()
        branches.append(stepper.result())
    return dirs, branches
