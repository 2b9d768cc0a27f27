"""States to check at, and what each one exercises.

Besides the initial equilibrium and states of a branch, the verifier builds *stress
states*: nodal displacements chosen to reach the parts of the kernels an ordinary
branch rarely visits (docs/theory.md §5):

``vertical``, ``vertical-mirror``
    Sections turned through ±90° (80° … 100°, densest near 90°), so that the full
    kernel's thickness-series branch (where ``h |cos θ| < 2·SERIES_SWITCH·r_M``)
    replaces the closed form at some quadrature points and the switch lies between
    others; the axial stretch is 0.5 and 2. The thick-film kernels (``upper_face`` off)
    have no finite energy at a vertical section, so for them the sections stop at 88°.
``compressed``
    The bottom face at 0.6 r0 … 0.8 r0, over half of the adhesive part below the
    equilibrium gap r_eq = 0.637 r0 (repulsion), with small rotations.
``large-rotation``, ``large-rotation-mirror``
    Sections turned by ±100° … ±179° (the strip upside down), stretch 2 and 0.5.

Every stress state keeps the bottom face at least 0.6 r0 from the substrate at the
nodes and holds the prescribed DOFs of the control at zero (a stretch is applied about
the node whose u_x is held, a rigid slide that costs no energy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: The full kernel's switch to the thickness series, ``h|cos θ| < 2·SERIES_SWITCH·r_M``
#: (mirrors symbolic/adhesion.py's SERIES_SWITCH; a test holds them equal).
SERIES_SWITCH = 0.05
#: Smallest gap of the bottom face in a stress state, in units of r0.
MIN_GAP = 0.6
#: Force λ of a load-controlled stress state [N/m]; any value serves: R is linear in λ.
LOAD_LAMBDA = 0.1


@dataclass(frozen=True)
class State:
    """One state to check.

    Attributes
    ----------
    name : str
    kind : str
        ``"initial"``, ``"branch"`` or ``"stress"``.
    q : ndarray
        Free DOFs.
    lam : float
    index : int
        Point index on the branch (−1 otherwise).
    """

    name: str
    kind: str
    q: np.ndarray
    lam: float
    index: int = -1


@dataclass(frozen=True)
class Exercised:
    """What a state exercises, from its nodal displacements and quadrature points.

    Attributes
    ----------
    min_gap_r0 : float
        Smallest gap of the bottom face at a quadrature point, in units of r0.
    below_equilibrium : int
        Evaluated quadrature points with a gap below r_eq.
    max_rotation_deg : float
        Largest |θ| at a node.
    stretch : (float, float)
        Smallest and largest axial stretch |x'| of an element.
    series_points : int
        Evaluated quadrature points on the thickness-series branch (0 unless the
        kernel is the full one).
    skipped_points : int
        Quadrature points beyond the cutoff.
    cutoff_margin : float
        Smallest distance of a quadrature point's ``r_M − h/2`` from the cutoff [nm]
        (inf without one). The cutoff's switch is C³ (symbolic/adhesion.py), so R and K
        are continuous there; the margin says how close a point is to being skipped.
    """

    min_gap_r0: float
    below_equilibrium: int
    max_rotation_deg: float
    stretch: tuple
    series_points: int
    skipped_points: int
    cutoff_margin: float = math.inf

    def describe(self) -> str:
        s = (f"gap>={self.min_gap_r0:.2f}r0 |θ|<={self.max_rotation_deg:.0f}° "
             f"stretch {self.stretch[0]:.2f}-{self.stretch[1]:.2f}")
        if self.series_points:
            s += f" series:{self.series_points}"
        if math.isfinite(self.cutoff_margin):
            s += f" cut:{self.skipped_points} (closest {self.cutoff_margin:.1e} nm off)"
        return s


def dof_scales(view) -> np.ndarray:
    """Natural size of each DOF: ``a_u = min(r0, ℓ)`` for displacements (the
    Lennard-Jones law varies on r0, the beam on ℓ) and ``a_θ = 1`` rad for rotations
    (the trigonometric functions vary on a radian; where the gap is sensitive to θ, near
    vertical sections, the smaller steps resolve it)."""
    a_u = min(view.r0, view.element_length)
    a_th = 1.0
    a = np.full(view.n_dofs, a_u)
    a[2::3] = a_th
    return a


def exercised(view, u) -> Exercised:
    """:class:`Exercised` of nodal displacements ``u``."""
    u = np.asarray(u, dtype=float).reshape(-1, 3)
    ne = view.gauss_xi.shape[0]
    xi = view.gauss_xi
    uy1, uy2 = u[:ne, 1][:, None], u[1:ne + 1, 1][:, None]
    th1, th2 = u[:ne, 2][:, None], u[1:ne + 1, 2][:, None]
    r_m = view.y0 + (1 - xi) * uy1 + xi * uy2
    th = (1 - xi) * th1 + xi * th2
    c = np.abs(np.cos(th)) if view.section_rotation else np.ones_like(th)
    gap = (r_m - 0.5 * view.height * c).ravel()
    # the cutoff skips sections with r_M − h/2 >= d_c (symbolic/adhesion.py's switch)
    evaluated = (r_m - 0.5 * view.height).ravel() < view.cutoff
    series = 0
    if view.section_rotation and view.upper_face:
        series = int(np.count_nonzero(
            evaluated & ((c * view.height).ravel() < 2 * SERIES_SWITCH * r_m.ravel())))
    dx = np.diff(view.X) + np.diff(u[:, 0])
    dy = np.diff(u[:, 1])
    stretch = np.hypot(dx, dy) / view.element_length
    return Exercised(
        min_gap_r0=float(gap.min() / view.r0) if gap.size else math.inf,
        below_equilibrium=int(np.count_nonzero(evaluated & (gap < view.r_eq))),
        max_rotation_deg=float(np.degrees(np.abs(u[:, 2]).max())),
        stretch=(float(stretch.min()), float(stretch.max())),
        series_points=series, skipped_points=int(np.count_nonzero(~evaluated)),
        cutoff_margin=(float(np.abs((r_m - 0.5 * view.height).ravel() - view.cutoff).min())
                       if math.isfinite(view.cutoff) and gap.size else math.inf))


def _state(view, theta, gap, stretch):
    """Nodal displacements with rotations ``theta`` [rad], bottom-face gaps ``gap``
    [nm] and a uniform axial stretch, the control's prescribed DOFs at zero."""
    h = view.height
    c = np.abs(np.cos(theta)) if view.section_rotation else np.ones_like(theta)
    u = np.zeros((view.X.size, 3))
    u[:, 0] = (stretch - 1.0) * view.X
    u[:, 1] = gap + 0.5 * h * c - view.y0
    u[:, 2] = theta
    u = u.ravel()
    for dof in view.fixed:
        if dof % 3 == 0:  # a held u_x: slide the strip rigidly so it is zero
            u[0::3] -= u[dof]
        u[dof] = 0.0
    return u


def stress_states(view):
    """The named stress states: list of (name, nodal displacements u)."""
    X = view.X
    s = np.clip(X / view.adhesive_length, 0.0, 1.0)  # 0 … 1 over the adhesive part
    r0 = view.r0
    # gaps between 0.6 r0 and 2 r0, varying on their own pattern so that every gap
    # meets several rotations; beyond L_c the free arm rises further
    gap = r0 * (MIN_GAP + 0.7 * (1 - np.cos(3 * np.pi * s)))
    gap = gap + np.maximum(X - view.adhesive_length, 0.0) * 0.05
    t = 2 * s - 1  # −1 … 1
    thick = view.section_rotation and not view.upper_face
    if thick:
        vertical = np.radians(80.0 + 8.0 * s)
    else:
        vertical = np.radians(90.0 + 10.0 * t**3)  # 80° … 100°, densest at 90°
    compressed_gap = r0 * (MIN_GAP + 0.2 * s**3)  # 0.6 r0 … 0.8 r0, over half below r_eq
    compressed_gap = compressed_gap + np.maximum(X - view.adhesive_length, 0.0) * 0.05
    large = np.radians(100.0 + 79.0 * s)  # 100° … 179°
    return [
        ("vertical", _state(view, vertical, gap, 0.5)),
        ("vertical-mirror", _state(view, -vertical, gap, 2.0)),
        ("compressed", _state(view, np.radians(5.0) * np.sin(2 * np.pi * s),
                              compressed_gap, 1.0)),
        ("large-rotation", _state(view, large, gap, 2.0)),
        ("large-rotation-mirror", _state(view, -large, gap, 0.5)),
    ]


def state_from_u(view, name, u) -> State:
    """The :class:`State` (q, λ) of nodal displacements ``u``."""
    q = np.asarray(u, dtype=float)[view.free_dofs].copy()
    lam = float(u[view.driven]) if view.driven >= 0 else LOAD_LAMBDA
    return State(name, "stress", q, lam)
