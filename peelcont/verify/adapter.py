"""Every call the verifier makes into the model, the runner and the branch files.

The checks of :mod:`peelcont.verify` see the discretised strip only through
:class:`ModelAdapter`: the full-DOF assembly and energies, the map between the unknowns
(q, λ) and the nodal displacements, the free residual and ∂R/∂λ the engine uses, the
initial equilibrium, and a traced or saved branch. When the problem's interface changes,
this file is the one to adapt.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from peelcont.errors import PeelcontError

#: Steps at most of the branch ``verify`` traces for its states. The built-in scenes
#: reach their snap-off in a few thousand (the soft strip on its adequate mesh in about
#: 6500); a wrong tangent, the very thing verify looks for, can make the corrector crawl
#: towards the scene's ``max_steps``, a million states kept for the ten checked.
TRACE_MAX_STEPS = 20000


class BranchInputError(PeelcontError):
    """A saved branch cannot be read or does not belong to the scene."""


@dataclass(frozen=True)
class ModelView:
    """What the checks need to know about the discretisation (read once, then fixed).

    Attributes
    ----------
    X : (n_nodes,) ndarray
        Nodal material coordinates [nm].
    element_length : float
    gauss_xi, gauss_w : (n_adhesive, n_g) ndarray
        The adhesion's quadrature points (element-local ξ) and weights.
    y0, height, r0, r_eq : float
        Reference axis height, strip height h, Lennard-Jones r0, thick-film gap [nm].
    adhesive_length : float
    section_rotation, upper_face, shear : bool
        The scene's kernel switches.
    cutoff : float
        Skip distance of quadrature points (inf: none) [nm].
    free_dofs : (n_free,) ndarray of int
        Global index of each unknown q_k.
    fixed : tuple of int
        Global DOFs held at zero.
    driven : int
        Global DOF that λ prescribes (−1 for a load control).
    control_name, control_kind : str
    bandwidth : int
        Half-bandwidth of the tangent's lower banded storage.
    """

    X: np.ndarray
    element_length: float
    gauss_xi: np.ndarray
    gauss_w: np.ndarray
    y0: float
    height: float
    r0: float
    r_eq: float
    adhesive_length: float
    section_rotation: bool
    upper_face: bool
    shear: bool
    cutoff: float
    free_dofs: np.ndarray
    fixed: tuple
    driven: int
    control_name: str
    control_kind: str
    bandwidth: int

    @property
    def n_dofs(self) -> int:
        return 3 * self.X.size


class ModelAdapter:
    """The verifier's one door into :class:`peelcont.model.PeelingProblem`.

    Parameters
    ----------
    scene : peelcont.scene.Scene
    """

    def __init__(self, scene):
        from peelcont.model import PeelingProblem

        self.scene = scene
        self.problem = p = PeelingProblem(scene)
        n = p.mesh.n_dofs
        self.view = ModelView(
            X=p.mesh.X.copy(), element_length=float(p.mesh.element_length),
            gauss_xi=p.mesh.gauss_xi.copy(), gauss_w=p.mesh.gauss_w.copy(),
            y0=float(p.y0), height=float(p.h), r0=float(scene.adhesion.r0),
            r_eq=float(p.r_eq), adhesive_length=float(scene.geometry.adhesive_length),
            section_rotation=bool(scene.adhesion.uses_moment),  # the rotated heights
            upper_face=bool(scene.adhesion.upper_face), shear=bool(scene.beam.shear),
            cutoff=float(p.cutoff), free_dofs=p.free_dofs.copy(),
            fixed=tuple(int(i) for i in p.control.fixed), driven=int(p.control.driven),
            control_name=p.control.name, control_kind=p.control.kind,
            bandwidth=int(p.bandwidth))
        self._R = np.empty(n)
        self._band = np.empty((self.view.bandwidth + 1, n))
        self._energy = np.empty(2)
        self._zero = (0.0, 0.0, 0.0)

    # --- full-DOF model -------------------------------------------------------------

    def assemble(self, u, part: str):
        """(admissible, min_gap, R, band, energy) at nodal displacements ``u``.

        ``part`` is ``"total"`` (beam and adhesion: R = ∂(Π_int + Π_c)/∂u, energy
        Π_int + Π_c) or ``"adhesion"`` (the adhesion alone: R = ∂Π_c/∂u, energy Π_c).
        The arrays are this adapter's buffers, overwritten by the next call.
        """
        stiffness = self._zero if part == "adhesion" else None
        ok, min_gap = self.problem.assemble_full(u, self._R, self._band,
                                                 stiffness=stiffness, energy=self._energy)
        energy = (float(self._energy[1]) if part == "adhesion"
                  else float(self._energy[0] + self._energy[1]))
        return bool(ok), float(min_gap), self._R, self._band, energy

    def energies(self, u):
        """(Π_int, Π_c, admissible) from the energy kernels alone."""
        pi_int, pi_c, ok = self.problem.energies_full(u)
        return float(pi_int), float(pi_c), bool(ok)

    # --- the unknowns and the engine's free system ------------------------------------

    def full_displacement(self, q, lam) -> np.ndarray:
        return self.problem.full_displacement(q, lam)

    def residual(self, q, lam) -> np.ndarray:
        """R(q, λ) of the free DOFs, as the engine sees it (dead load included)."""
        return np.array(self.problem.residual(q, lam), dtype=float)

    def admissible(self, q, lam) -> bool:
        """False where a quadrature point penetrates or a kernel is not finite (the
        residual is then finite but not the derivative of anything)."""
        return bool(self.problem.admissible(q, lam))

    def dR_dlam(self, q, lam) -> np.ndarray:
        return np.array(self.problem.dR_dlam(q, lam), dtype=float)

    def free_tangent(self, q, lam) -> np.ndarray:
        """The engine's tangent K_qq in lower banded storage (bandwidth + 1, n_free)."""
        return np.array(self.problem.linearize(q, lam).tangent, dtype=float)

    def initial_state(self):
        """(q, λ) of the initial equilibrium."""
        q, lam = self.problem.initial_state()
        return np.array(q, dtype=float), float(lam)

    # --- branches -------------------------------------------------------------------

    def trace_branch(self):
        """Trace the scene's branch with today's runner, up to snap-off (or whatever ends
        the scene's run first, at most :data:`TRACE_MAX_STEPS` steps), without
        eigenvalues (they do not change the states).

        Returns ``(lam, states, status, complete)``: λ and q of every kept state, the
        run's status line, and whether the run ended where the scene's run would (it
        finished, and not by the step bound).
        """
        import dataclasses

        from peelcont.runner import run_scene

        c = self.scene.continuation
        scene = dataclasses.replace(
            self.scene, continuation=dataclasses.replace(
                c, stop="snap-off", eigenvalues=0, max_steps=min(c.max_steps,
                                                                 TRACE_MAX_STEPS)))
        branch, _, _ = run_scene(scene, None, plot=False)
        idx = np.asarray(branch.state_indices, dtype=int)
        complete = branch.status == "finished" and branch.stop_reason != "max_steps"
        return (np.asarray(branch.lam, dtype=float)[idx], np.asarray(branch.states, dtype=float),
                f"{branch.status} ({branch.stop_reason or branch.message})", complete)

    def load_branch(self, directory, stem: str):
        """(lam, states, status) of the branch ``stem`` saved by ``peelcont run`` in
        ``directory``."""
        path = Path(directory) / f"{stem}.npz"
        try:
            with np.load(path) as data:
                lam = np.asarray(data["lam"], dtype=float)
                idx = np.asarray(data["state_indices"], dtype=int)
                states = np.asarray(data["states"], dtype=float)
        except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as exc:
            raise BranchInputError(f"--branch {directory}: cannot read {path.name} "
                                   f"({exc})") from None
        n = self.view.free_dofs.size
        if states.ndim != 2 or states.shape[1] != n or idx.size != states.shape[0] or \
                (idx.size and (idx.min() < 0 or idx.max() >= lam.size)):
            width = states.shape[1] if states.ndim == 2 else "?"
            raise BranchInputError(
                f"--branch {directory}: {path.name} has states of {width} unknowns, the "
                f"scene has {n} (a different mesh or control); name the scene it was run "
                "with")
        return lam[idx], states, "saved"
