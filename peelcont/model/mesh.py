"""Mesh of the strip and its degree-of-freedom map (docs/theory.md §4, §5).

Two-node elements of equal length ℓ = L / n on X ∈ [0, L]. Unknowns are ordered node by
node, ``(u_x, u_y, θ)`` of node 0, then node 1, …, so the tangent of the whole strip is
banded with half-bandwidth 5 (an element couples global DOFs 3e … 3e+5). Removing
prescribed DOFs keeps the ordering and so the bandwidth.

Adhesion (S7) acts on the bottom face over X ∈ [0, L_c]: element e carries the fraction
``f_e = clamp((L_c − X_e)/ℓ, 0, 1)`` of its length; elements with f_e = 0 (wholly
beyond L_c) have no quadrature points at all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DOFS_PER_NODE = 3
UX, UY, TH = 0, 1, 2
#: Half-bandwidth of the strip's tangent with node-wise ordering.
BANDWIDTH = 5


@dataclass(frozen=True)
class Mesh:
    """Uniform mesh with Gauss points on the adhesive part.

    Attributes
    ----------
    X : (n_nodes,) ndarray
        Nodal material coordinates [nm].
    element_length : float
        ℓ [nm].
    gauss_xi : (n_adhesive, n_g) ndarray
        Element-local coordinate ξ ∈ [0, 1] of each adhesion quadrature point.
    gauss_w : (n_adhesive, n_g) ndarray
        Its weight, including ℓ and the element's adhesive fraction [nm].
    """

    X: np.ndarray
    element_length: float
    gauss_xi: np.ndarray
    gauss_w: np.ndarray

    @classmethod
    def uniform(cls, length: float, elements: int, adhesive_length: float,
                gauss_points: int) -> "Mesh":
        X = np.linspace(0.0, length, elements + 1)
        le = length / elements
        x, w = np.polynomial.legendre.leggauss(gauss_points)
        x, w = 0.5 * (x + 1.0), 0.5 * w
        frac = np.clip((adhesive_length - X[:-1]) / le, 0.0, 1.0)
        # a fraction within rounding of zero is an element beyond L_c
        frac[frac < 1e-12] = 0.0
        n_adh = int(np.count_nonzero(frac))
        frac = frac[:n_adh]
        gauss_xi = frac[:, None] * x[None, :]
        gauss_w = (le * frac)[:, None] * w[None, :]
        return cls(X, le, np.ascontiguousarray(gauss_xi), np.ascontiguousarray(gauss_w))

    @property
    def n_nodes(self) -> int:
        return self.X.size

    @property
    def n_elements(self) -> int:
        return self.X.size - 1

    @property
    def n_dofs(self) -> int:
        return DOFS_PER_NODE * self.X.size

    @property
    def n_adhesive_elements(self) -> int:
        return self.gauss_xi.shape[0]

    def dof(self, node: int, component: int) -> int:
        """Global index of ``component`` (UX, UY, TH) at ``node`` (negative counts from the end)."""
        return DOFS_PER_NODE * (node % self.n_nodes) + component
