"""Common machinery of the exact test problems: dense derivatives → the public protocol.

Each problem subclasses :class:`DenseProblem`, which is a
:class:`peelcont.continuation.ContinuationProblem`: it writes its physics with a dense
gradient and Hessian (n is tiny) and this class turns them into the engine's one
:class:`~peelcont.continuation.Linearization` per state, exactly as a user's problem
would. Every exact problem is conservative with an energy and a reaction, so it opts
into the peeling model's post-processing (:class:`peelcont.model.PeelingBranch`): the
work up to the first loss of stability and the energy identity hold for any such
problem.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from peelcont.continuation import ContinuationProblem, Linearization
from peelcont.linalg import dense_to_banded
from peelcont.model import PeelingBranch


@dataclass(frozen=True)
class Expected:
    """An exact special point: its kind, λ and reaction (and eigenvalue if relevant)."""

    kind: str
    lam: float
    reaction: float
    eigenvalue: float = float("nan")


class DenseProblem(ContinuationProblem):
    """A problem written with dense gradient and Hessian (n is tiny), exposed through
    the engine's banded protocol. Subclasses define ``energy``, ``gradient``,
    ``hessian``, ``dR_dlam``, ``reaction`` (optionally ``reaction_gradient``, else the
    engine differentiates the reaction numerically), ``admissible`` and the exact
    answers; ``stop`` (a condition of a solved point) ends the branch where it holds.

    It counts its evaluations and never evaluates outside the domain: there
    :meth:`linearize` returns an inadmissible record and counts it in ``outside``.
    """

    control_kind = "kinematic"
    bandwidth = 1
    lam0 = 0.0

    def __init__(self):
        self.evaluations = 0
        self.outside = 0

    # protocol -------------------------------------------------------------------------
    def initial_state(self):
        return self.q0.copy(), float(self.lam0)

    def linearize(self, q, lam):
        q, lam = np.asarray(q, float), float(lam)
        if not self.admissible(q, lam):
            self.outside += 1
            return Linearization(admissible=False)
        self.evaluations += 1
        grad = self.reaction_gradient(q, lam)
        return Linearization(True, self.gradient(q, lam),
                             dense_to_banded(self.hessian(q, lam), self.bandwidth),
                             np.asarray(self.dR_dlam(q, lam), float),
                             energies={"total": float(self.energy(q, lam))},
                             reaction=float(self.reaction(q, lam)),
                             reaction_gradient=None if grad is None else grad[0],
                             reaction_dlam=0.0 if grad is None else float(grad[1]))

    def result(self, branch):
        return PeelingBranch.from_branch(branch, self)

    # dense helpers (tests of the fixtures use them) ------------------------------------
    def reaction_gradient(self, q, lam):
        """(∂reaction/∂q, ∂reaction/∂λ), or None (a finite difference is used)."""
        return None

    def residual(self, q, lam):
        return self.gradient(np.asarray(q, float), float(lam))

    def energies(self, q, lam):
        return {"total": float(self.energy(np.asarray(q, float), float(lam)))}

    def admissible(self, q, lam):
        return bool(np.all(np.isfinite(q)) and np.isfinite(lam))
