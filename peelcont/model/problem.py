"""The discretised peeling problem: the engine's problem protocol for one scene (theory §8).

:class:`PeelingProblem` is the only place that knows about beams. It owns the mesh,
the chosen kernels, the boundary conditions of the scene's control and preallocated
buffers; the continuation engine sees unknowns ``q`` (the free DOFs, node-wise ordered),
the control parameter λ, a banded tangent and scalar energies and reactions.
"""

from __future__ import annotations

import math

import numpy as np

from peelcont.continuation.events import StopCondition, UserEvent
from peelcont.continuation.problem import ContinuationProblem, Linearization
from peelcont.model import assembly
from peelcont.model.adequacy import RIPPLE_CYCLE, is_ripple
from peelcont.model.branch import PeelingBranch
from peelcont.model.boundary import make_control
from peelcont.model.kernels import assembly_variant
from peelcont.model.mesh import BANDWIDTH, TH, UX, UY, Mesh

#: A strip is detached when its adhesion energy has fallen below this fraction of the
#: initial one (and the reaction is small, see :meth:`PeelingProblem.terminal`).
DETACHED_FRACTION = 1e-4
_EPS = float(np.finfo(float).eps)


class PeelingProblem(ContinuationProblem):
    """Residual, tangent, energies and reaction of one scene (the continuation protocol,
    :mod:`peelcont.continuation.problem`).

    Parameters
    ----------
    scene : peelcont.scene.Scene
        The validated scene.

    Notes
    -----
    The reference axis is at ``y0 = r_eq + h/2`` (docs/theory.md §4) with the thick-film gap
    ``r_eq = 15^(−1/6) r0``. Energies are per unit width [nJ/m]; residual entries are
    forces [N/m] for displacement DOFs and moments [nN] for rotations.
    """

    bandwidth = BANDWIDTH

    def __init__(self, scene):
        self.scene = scene
        g, m, a = scene.geometry, scene.material, scene.adhesion
        self.mesh = Mesh.uniform(g.length, scene.elements, g.adhesive_length,
                                 a.gauss_points)
        self.control = make_control(scene.loading.control, self.mesh, scene.loading.angle)
        self.control_kind = self.control.kind
        self.r_eq = 15.0 ** (-1.0 / 6.0) * a.r0
        self.y0 = self.r_eq + 0.5 * g.height
        self.h = g.height
        self.stiffness = (scene.EA, scene.GA_s, scene.EI)
        self.adhesion_params = (a.hamaker, a.r0, g.height)
        self.rotated = bool(a.uses_moment)  # fibres at the rotated heights
        self.cutoff = math.inf if a.cutoff is None else float(a.cutoff)
        self._assemble_fn, self._energies_fn = assembly_variant(
            scene.beam.shear, a.section_rotation, a.upper_face,
            cos_factor=a.uses_cos_factor, moment=a.uses_moment)

        n = self.mesh.n_dofs
        presc = np.array(sorted(self.control.prescribed), dtype=np.int64)
        self.free_dofs = np.setdiff1d(np.arange(n, dtype=np.int64), presc)
        self.free_of = -np.ones(n, dtype=np.int64)
        self.free_of[self.free_dofs] = np.arange(self.free_dofs.size)
        self.size = int(self.free_dofs.size)
        self._load_free = (None if self.control.load is None
                           else self.control.load[self.free_dofs].copy())
        self._regular = assembly.regular_columns(self.free_dofs, self.free_of, BANDWIDTH)
        # preallocated buffers of the assembly
        self._u = np.empty(n)
        self._R = np.empty(n)
        self._band = np.empty((BANDWIDTH + 1, n))
        self._wb = np.empty((36, self.mesh.n_elements))  # the beam's, a column per element
        self._energy = np.empty(2)
        n_q = self.mesh.gauss_xi.size  # the adhesion's work arrays, a column per point
        self._wk = np.empty((10, n_q))
        self._which = np.empty(n_q, dtype=np.int64)
        self._series = np.empty(n_q, dtype=np.int64)
        self._events = None
        self._end_offset = None  # (L, where u_x(L) and u_x(0) come from): _standing_on_end
        self._initial = None
        self._pi_c0 = None

    # --- state mapping --------------------------------------------------------------

    def full_displacement(self, q, lam) -> np.ndarray:
        """All nodal DOFs (u_x, u_y, θ node by node) from the unknowns and λ."""
        u = np.empty(self.mesh.n_dofs)
        assembly.scatter_state(np.asarray(q, dtype=float), float(lam), self.free_dofs,
                               self.control.driven, u)
        return u

    def deformed_axis(self, q, lam):
        """Current axis (x, y) [nm] and section rotations θ [rad] at the nodes."""
        u = self.full_displacement(q, lam).reshape(-1, 3)
        return self.mesh.X + u[:, UX], self.y0 + u[:, UY], u[:, TH]

    def lower_face_gaps(self, q, lam) -> np.ndarray:
        """Gap r1 between the bottom face and the substrate at the nodes [nm]."""
        _, y, th = self.deformed_axis(q, lam)
        c = np.abs(np.cos(th)) if self.rotated else 1.0
        return y - 0.5 * self.h * c

    # --- assembly ---------------------------------------------------------------------

    def assemble_full(self, u, R, band, stiffness=None, energy=None):
        """Residual and banded tangent over all DOFs at nodal displacements ``u`` into
        ``R`` and ``band``, and (Π_int, Π_c) into ``energy`` (a 2-array) if given;
        returns ``(admissible, min_gap)``. ``stiffness`` overrides (EA, GA_s, EI), e.g.
        zeros to see the adhesion alone."""
        return self._assemble_fn(
            self.mesh.element_length, self.y0, u, *(stiffness or self.stiffness),
            self.mesh.gauss_xi, self.mesh.gauss_w, *self.adhesion_params, self.cutoff,
            R, band, self._energy if energy is None else energy, self._wb,
            self._wk, self._which, self._series)

    def energies_full(self, u):
        """(Π_int, Π_c, admissible) at nodal displacements ``u`` [nJ/m]."""
        return self._energies_fn(
            self.mesh.element_length, self.y0, u, *self.stiffness,
            self.mesh.gauss_xi, self.mesh.gauss_w, *self.adhesion_params, self.cutoff)

    def linearize(self, q, lam) -> Linearization:
        """The engine's :class:`~peelcont.continuation.problem.Linearization` at (q, λ),
        from one assembly: admissibility, R, K_qq in lower banded storage (6, n), ∂R/∂λ
        (the tangent's column of the driven DOF, or −(load direction)), the energies of
        the same pass, the reaction and its gradient.

        Reaction and its rate: under a kinematic control P = ∂Π/∂λ, so
        dP = K_{λq}·dq + K_{λλ} dλ (the driven DOF's tangent column and diagonal); under
        force control δ = f·u, so dδ = f·dq.
        """
        q = np.asarray(q, dtype=float)
        lam = float(lam)
        if q.shape != (self.size,):
            raise ValueError(f"q has shape {q.shape}, expected ({self.size},)")
        u = self._u
        finite = assembly.scatter_state(q, lam, self.free_dofs, self.control.driven, u)
        ok, _ = self.assemble_full(u, self._R, self._band)
        if not (ok and finite):
            return Linearization(admissible=False)
        nf = self.size
        R, ab, col = np.empty(nf), np.empty((BANDWIDTH + 1, nf)), np.empty(nf)
        rmax = assembly.extract_free(self._R, self._band, self.free_of, self.free_dofs,
                                     self._regular, self.control.driven, R, ab, col)
        driven = self.control.driven
        if self._load_free is not None:
            R -= lam * self._load_free
            col = -self._load_free
            rmax = float(np.max(np.abs(R))) if np.all(np.isfinite(R)) else math.nan
        pi_int, pi_c = float(self._energy[0]), float(self._energy[1])
        energies = {"internal": pi_int, "adhesion": pi_c, "total": pi_int + pi_c}
        if driven >= 0:
            return Linearization(True, R, ab, col, float(rmax), energies,
                                 float(self._R[driven]), col, float(self._band[0, driven]))
        reaction = float(u @ self.control.load)
        energies["load"] = -lam * reaction
        energies["potential"] = energies["total"] + energies["load"]
        return Linearization(True, R, ab, col, float(rmax), energies, reaction,
                             self._load_free, 0.0)

    # --- conveniences (one assembly each; the engine calls only linearize) -------------

    def full_residual(self, q, lam) -> np.ndarray:
        """∂(Π_int + Π_c)/∂u over all nodal DOFs, prescribed ones included [N/m, nN]."""
        self.linearize(q, lam)
        return self._R.copy()

    def residual(self, q, lam) -> np.ndarray:
        """R(q, λ) = ∂Π/∂q of the free DOFs (minus the dead load for force control)."""
        return self.linearize(q, lam).residual

    def dR_dlam(self, q, lam) -> np.ndarray:
        """∂R/∂λ: the tangent's column of the driven DOF, or −(load direction)."""
        return self.linearize(q, lam).dR_dlam

    def reaction(self, q, lam) -> float:
        """Conjugate of λ: P [N/m], M [nN] or δ [nm] (see :mod:`peelcont.model.boundary`)."""
        return self.linearize(q, lam).reaction

    def admissible(self, q, lam) -> bool:
        """False where a quadrature point penetrates (r1 ≤ 0) or a kernel is not finite."""
        return self.linearize(q, lam).admissible

    def energies(self, q, lam) -> dict:
        """Π_int (S2), Π_c (S7) and their sum "total" [nJ/m]; for force control also the
        potential of the dead load and the total potential. Also at an inadmissible
        state (from the energy kernels)."""
        lin = self.linearize(q, lam)
        if lin.admissible:
            return dict(lin.energies)
        pi_int, pi_c, _ = self.energies_full(self._u)
        out = {"internal": float(pi_int), "adhesion": float(pi_c),
               "total": float(pi_int + pi_c)}
        if self.control.load is not None:
            out["load"] = -float(lam) * float(self._u @ self.control.load)
            out["potential"] = out["total"] + out["load"]
        return out

    def force_scale(self) -> float:
        """Typical nodal force [N/m], so that the Newton tolerance is relative: the
        adhesive force on one element at the maximum tension, ``ℓ |T_min|`` (theory §6)."""
        a = self.scene.adhesion
        t_min = math.sqrt(5.0) * a.hamaker / (9.0 * math.pi * a.r0**3)
        return self.mesh.element_length * t_min

    def residual_floor(self) -> float:
        """The round-off floor of the internal forces of a stiff strip [N/m]: their
        entries carry an absolute error of about ``ε · max(EA, EI/ℓ²)`` (the strains are
        differences of O(1) numbers), which a tolerance must not ask to beat:
        ``8 ε max(EA, EI/ℓ²)``."""
        le = self.mesh.element_length
        return 8.0 * _EPS * max(self.stiffness[0], self.stiffness[2] / le**2)

    def reaction_rounding(self, displacement: float) -> float:
        """The rounding error of the reaction [N/m] of states displaced by about
        ``displacement`` [nm], whatever the Newton tolerance: the strain of the pulled
        end's element is a difference of nodal displacements, each known to ε·|u|, so
        its axial force carries about ``ε EA |u| / ℓ`` (docs/theory.md §8)."""
        le = self.mesh.element_length
        return _EPS * abs(float(displacement)) * float(self.stiffness[0]) / le

    def norm_weights(self) -> np.ndarray:
        """1 for displacements, ``rotation_length`` (default h) for rotations."""
        w = np.ones(self.mesh.n_dofs)
        w[TH::3] = self.scene.rotation_length
        return w[self.free_dofs]

    def ripple(self, detection) -> bool:
        """The peeling model's ripple rule (the engine's ``problem.ripple`` hook): a
        reaction extremum or near-singular minimum one element after the previous one,
        the peel front crossing the next element (:func:`peelcont.model.adequacy.
        is_ripple`); counted, not located, unless ``continuation.locate_ripples``."""
        return is_ripple(detection, self.mesh.element_length,
                         self._control_rounding(detection.lam))

    def ripple_span(self) -> float:
        """The engine's ``problem.ripple_span`` hook: the λ-distance within which
        :meth:`ripple` calls a turn a ripple of the one before (``RIPPLE_CYCLE`` element
        lengths, :func:`peelcont.model.adequacy.is_ripple`)."""
        return RIPPLE_CYCLE * self.mesh.element_length

    def reaction_noise(self, point) -> float:
        """The engine's ``problem.reaction_noise`` hook: :meth:`_control_rounding` at the
        point's λ (its arithmetic written out: the engine asks at every step)."""
        if self.control.name != "displacement":
            return 0.0
        return (_EPS * abs(float(point.lam)) * float(self.stiffness[0])
                / self.mesh.element_length)

    def _control_rounding(self, lam: float) -> float:
        """:meth:`reaction_rounding` at the end displacement λ under displacement
        control; 0 under the other controls, whose reactions are not a stiff internal
        force."""
        if self.control.name != "displacement":
            return 0.0
        return self.reaction_rounding(lam)

    # --- initial state and end of the branch --------------------------------------------

    def initial_state(self):
        """Equilibrium at λ = 0 (Newton from the reference configuration), cached."""
        if self._initial is None:
            from peelcont.model.equilibrium import solve_initial
            self._initial = solve_initial(self)
            self._pi_c0 = self.energies(self._initial.q, 0.0)["adhesion"]
        return self._initial.q.copy(), 0.0

    @property
    def initial(self):
        """The :class:`~peelcont.model.equilibrium.InitialEquilibrium` (settled gap etc.)."""
        self.initial_state()
        return self._initial

    def events(self):
        """The peeling model's own events (built once; the engine adds them itself):

        ``detached`` (a stop condition): the adhesion energy is below
        :data:`DETACHED_FRACTION` of its initial value and (kinematic control) the
        reaction is below that fraction of the work of adhesion's scale. Under force
        control a detached strip is a free body whose load has nothing left to pull
        against, so the adhesion energy alone decides.

        ``standing_on_end`` (a terminal root, under displacement control only): the
        horizontal offset x(L) − x(0) of the axis falling to half the strip height: the
        strip then stands (within 1.5° for the gecko strip) vertically on its free end,
        below the pulled end. There every section is near θ = π/2, the end face bears on
        the substrate — contact the beam model does not represent (adhesion acts on the
        bottom face over X ∈ [0, L_c] only) — and stiff strips meet the exactly vertical
        state, a symmetric bifurcation whose mirror branch only retraces states already
        passed; the corrector then stalls there (the vertical sections of theory §9).
        """
        if self._events is None:
            self._events = [StopCondition("detached", self._detached)]
            if self.control.name == "displacement":
                self._events.append(self._standing_on_end_event())
        return list(self._events)

    def terminal_events(self):
        """Transitional: the terminal roots among :meth:`events` (the same objects, which
        the engine does not add twice). Callers need not pass them any more."""
        return [e for e in self.events() if not isinstance(e, StopCondition)]

    def _standing_on_end_event(self):
        return UserEvent(self._standing_on_end, kind="standing_on_end", terminal=True,
                         direction=-1)

    def _standing_on_end(self, point) -> float:
        """x(L) − x(0) − h/2 of the axis (see :meth:`events`), from the two u_x of q (or
        λ, or 0 where prescribed) without scattering the whole state: the engine asks
        at both ends of every step."""
        if self._end_offset is None:
            length = float(self.mesh.X[-1])
            self._end_offset = (length, self._dof_source(self.mesh.dof(-1, UX)),
                                self._dof_source(UX))
        length, right, left = self._end_offset
        q, lam = point.q, point.lam  # each u_x from q, λ or a prescribed 0 (_dof_source)
        x_right = q[right] if right >= 0 else (lam if right == -1 else 0.0)
        x_left = q[left] if left >= 0 else (lam if left == -1 else 0.0)
        return float(length + x_right - x_left - 0.5 * self.h)

    def _dof_source(self, dof: int) -> int:
        """Where a nodal DOF's value comes from: its index in q (>= 0), λ (−1) or a
        prescribed zero (−2), as :func:`~peelcont.model.assembly.scatter_state` fills u."""
        if dof == self.control.driven:
            return -1
        return int(self.free_of[dof]) if self.free_of[dof] >= 0 else -2

    def _detached(self, point) -> bool:
        """The ``detached`` condition of a solved point, from its stored energies and
        reaction (see :meth:`events`)."""
        if self._initial is None:  # (initial_state() would copy q at every point)
            self.initial_state()
        scale = abs(self._pi_c0)
        pi_c = point.energies["adhesion"]
        if self.control.kind != "kinematic":
            return abs(pi_c) <= DETACHED_FRACTION * scale
        force_scale = scale / self.scene.geometry.adhesive_length
        lever = 1.0 if self.control.name == "displacement" else self.scene.geometry.length
        return bool(abs(pi_c) <= DETACHED_FRACTION * scale and
                    abs(point.reaction) <= 10 * DETACHED_FRACTION * force_scale * lever)

    def result(self, branch) -> PeelingBranch:
        """The peeling results of a traced branch (:class:`PeelingBranch`)."""
        return PeelingBranch.from_branch(branch, self)
