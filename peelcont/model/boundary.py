"""Boundary conditions and the control parameter λ of each ``loading.control`` (theory §3).

=============  =================================  ==============  ====================
control        prescribed                         λ               reaction
=============  =================================  ==============  ====================
displacement   u_x(L) = 0, u_y(L) = λ             end lift [nm]   P = ∂Π/∂u_y(L) [N/m]
rotation       u_x(0) = 0, θ(L) = λ               end angle [rad] M = ∂Π/∂θ(L) [nN]
force          u_x(0) = 0; dead load λ (cos α,    force [N/m]     δ = u(L)·(cos α,
               sin α) at X = L                                    sin α) [nm]
=============  =================================  ==============  ====================

u_x(L) = 0 (or u_x(0) = 0) only removes the rigid horizontal slide of the frictionless
strip; its reaction vanishes by equilibrium.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from peelcont.model.mesh import TH, UX, UY, Mesh


@dataclass(frozen=True)
class Control:
    """Which DOFs are fixed, which one λ prescribes, and the dead-load direction.

    Attributes
    ----------
    name : str
        ``"displacement"``, ``"rotation"`` or ``"force"``.
    kind : str
        ``"kinematic"`` (λ prescribes DOF ``driven``) or ``"load"`` (λ scales ``load``).
    fixed : tuple of int
        Global DOFs held at zero.
    driven : int
        Global DOF set to λ (−1 for a load control).
    load : (n_dofs,) ndarray or None
        Unit dead-load vector for a load control.
    lambda_unit, reaction_name, reaction_unit : str
        For reports and plots.
    """

    name: str
    kind: str
    fixed: tuple
    driven: int
    load: np.ndarray | None
    lambda_name: str
    lambda_unit: str
    reaction_name: str
    reaction_unit: str

    @property
    def prescribed(self) -> tuple:
        return self.fixed + ((self.driven,) if self.driven >= 0 else ())


def make_control(name: str, mesh: Mesh, angle_deg: float = 90.0) -> Control:
    right, left = mesh.n_nodes - 1, 0
    if name == "displacement":
        return Control(name, "kinematic", (mesh.dof(right, UX),), mesh.dof(right, UY), None,
                       "u", "nm", "P", "N/m")
    if name == "rotation":
        return Control(name, "kinematic", (mesh.dof(left, UX),), mesh.dof(right, TH), None,
                       "θ_L", "rad", "M", "nN")
    if name == "force":
        a = math.radians(angle_deg)
        f = np.zeros(mesh.n_dofs)
        f[mesh.dof(right, UX)] = math.cos(a)
        f[mesh.dof(right, UY)] = math.sin(a)
        return Control(name, "load", (mesh.dof(left, UX),), -1, f,
                       "F", "N/m", "δ", "nm")
    raise ValueError(f"unknown control {name!r}")
