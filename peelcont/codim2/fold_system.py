r"""The minimally augmented fold system of a peeling problem (docs/folds.md).

Unknowns (q, u, s): the state, the controlled displacement u = λ, and the second
parameter's coordinate s (:class:`~peelcont.codim2.parameter.SceneParameter`).
Equations

.. math::

    R(q, u; p(s)) = 0, \qquad \sigma(q, u; p(s)) = 0,

where σ is the last component of the bordered solve

.. math::

    \begin{bmatrix} K & c \\ c^T & 0 \end{bmatrix}
    \begin{bmatrix} v \\ \sigma \end{bmatrix} = \begin{bmatrix} 0 \\ 1 \end{bmatrix},

with c a fixed approximate null vector of K = ∂R/∂q. The bordered matrix is nonsingular
at a simple fold, σ = 0 exactly where K is singular, and v is then its null vector.
Because K is symmetric the left and right solutions coincide, so dσ = −vᵀ dK v:

* ``σ_q = −g_free``, ``σ_u = −g_driven`` with g = Π'''[v, v] from the generated kernel
  (:mod:`~peelcont.codim2.dtangent`);
* ``σ_p = −vᵀ (∂K/∂p) v`` and ``R_p``: for E exactly (the beam's stiffness is linear
  in E: ``R_E = (R_int − R_adh)/E``, ``σ_E = (σ + vᵀ K_adh v)/E`` with the adhesion's
  share from one assembly without stiffness), otherwise a central difference of the
  problem rebuilt at p(s ± δ).

One evaluation costs one linearization, one banded LDLᵀ, one bordered solve and one
pass of the Π''' kernel, plus one assembly (E) or two linearizations (other keys).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from peelcont.codim2.dtangent import tangent_derivative
from peelcont.linalg import banded_matvec, factor_symmetric_banded, solve_bordered


@dataclass(eq=False)
class FoldEvaluation:
    """The fold system and its Jacobian at (q, u, s)."""

    problem: object
    lin: object
    fact: object
    sigma: float
    v: np.ndarray
    R_u: np.ndarray
    R_s: np.ndarray
    sigma_q: np.ndarray
    sigma_u: float
    sigma_s: float

    @property
    def residual(self) -> np.ndarray:
        return self.lin.residual

    @property
    def residual_norm(self) -> float:
        return float(np.max(np.abs(self.lin.residual)))


class FoldSystem:
    """Evaluate the fold system of ``param`` (a SceneParameter) with border ``c``."""

    def __init__(self, param, c, fd_step: float = 1e-6):
        if param.scene.adhesion.cutoff is not None:
            raise ValueError("fold curves need adhesion.cutoff absent: the third-derivative "
                             "kernel (symbolic/fold.py) does not represent a cutoff")
        self.param = param
        self.c = np.asarray(c, dtype=float)
        self.fd_step = float(fd_step)
        self.evaluations = 0
        self.linearizations = 0

    def set_border(self, v) -> None:
        """Take the (normalized) null vector of the last point as the new border."""
        self.c = np.asarray(v, dtype=float) / np.linalg.norm(v)

    def evaluate(self, q, u, s) -> FoldEvaluation | None:
        """The system at (q, u, s), or None where the state is not admissible or the
        factorization or a kernel is not finite."""
        p = self.param.from_coordinate(s)
        prob = self.param.problem_at(p)
        lin = prob.linearize(q, u)
        self.evaluations += 1
        self.linearizations += 1
        if not lin.admissible or prob.control.driven < 0:
            return None
        try:
            fact = factor_symmetric_banded(lin.tangent)
        except FloatingPointError:
            return None
        sol = solve_bordered(fact, self.c, self.c, 0.0, np.zeros(prob.size), 1.0)
        if not sol.finite:
            return None
        v, sigma = sol.x, float(sol.y[0])
        g, ok = tangent_derivative(prob, q, u, v)
        if not ok:
            return None
        dps = self.param.dp_ds(s)
        if self.param.linear_stiffness:
            R_p, sig_p = self._linear_stiffness_derivative(prob, lin, q, u, v, sigma, p)
        else:
            R_p, sig_p = self._central_difference(q, u, v, s)
            dps = 1.0
            if R_p is None:
                return None
        return FoldEvaluation(prob, lin, fact, sigma, v, lin.dR_dlam, R_p * dps,
                              -g[prob.free_dofs], float(-g[prob.control.driven]),
                              float(sig_p * dps))

    def _linear_stiffness_derivative(self, prob, lin, q, u, v, sigma, p):
        """(R_p, σ_p) for a key that scales the beam's stiffness (see the module)."""
        n = prob.mesh.n_dofs
        ufull = prob.full_displacement(q, u)
        Ra, band_a = np.empty(n), np.empty((prob.bandwidth + 1, n))
        prob.assemble_full(ufull, Ra, band_a, stiffness=(0.0, 0.0, 0.0), energy=np.empty(2))
        r_int = lin.residual
        if prob.control.load is not None:
            r_int = r_int + u * prob.control.load[prob.free_dofs]
        R_p = (r_int - Ra[prob.free_dofs]) / p
        vf = np.zeros(n)
        vf[prob.free_dofs] = v
        sig_p = (sigma + float(vf @ banded_matvec(band_a, vf))) / p
        return R_p, sig_p

    def _central_difference(self, q, u, v, s):
        """(R_s, σ_s) by central differences of the problem rebuilt at s ± δ."""
        d = self.fd_step * (1.0 if self.param.log else max(1.0, abs(s)))
        out = []
        for si in (s + d, s - d):
            prob = self.param.problem_at(self.param.from_coordinate(si))
            lin = prob.linearize(q, u)
            self.linearizations += 1
            if not lin.admissible:
                return None, math.nan
            out.append((lin.residual, float(v @ banded_matvec(lin.tangent, v))))
        (Rp, kp), (Rm, km) = out
        return (Rp - Rm) / (2 * d), -(kp - km) / (2 * d)
