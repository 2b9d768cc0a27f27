"""Common machinery of the exact test problems: dense derivatives → banded protocol."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from peelcont.linalg import dense_to_banded


@dataclass(frozen=True)
class Expected:
    """An exact special point: its kind, λ and reaction (and eigenvalue if relevant)."""

    kind: str
    lam: float
    reaction: float
    eigenvalue: float = float("nan")


class DenseProblem:
    """A problem written with dense gradient and Hessian (n is tiny), exposed through
    the engine's banded protocol. Subclasses define ``energy``, ``gradient``,
    ``hessian``, ``dR_dlam``, ``reaction`` and the exact answers.

    It also counts its residual evaluations and asserts admissibility on every one of
    them: the engine must never evaluate outside the domain.
    """

    control_kind = "kinematic"
    bandwidth = 1
    lam0 = 0.0

    def __init__(self):
        self.evaluations = 0

    # protocol -------------------------------------------------------------------------
    def initial_state(self):
        return self.q0.copy(), float(self.lam0)

    def _check(self, q, lam):
        self.evaluations += 1
        if not self.admissible(q, lam):
            raise AssertionError(f"evaluated outside the domain at q={q}, lam={lam}")

    def residual(self, q, lam):
        self._check(q, lam)
        return self.gradient(np.asarray(q, float), float(lam))

    def linearize(self, q, lam):
        self._check(q, lam)
        q = np.asarray(q, float)
        return (self.gradient(q, float(lam)),
                dense_to_banded(self.hessian(q, float(lam)), self.bandwidth))

    def energies(self, q, lam):
        return {"total": float(self.energy(np.asarray(q, float), float(lam)))}

    def norm_weights(self):
        return np.ones(self.size)

    def admissible(self, q, lam):
        return bool(np.all(np.isfinite(q)) and np.isfinite(lam))
