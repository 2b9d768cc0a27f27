"""The problem protocol: what the continuation engine needs from a physics model.

The engine traces the solution set of R(q, λ) = 0 for a conservative system with total
potential Π(q, λ), R = ∂Π/∂q (SPEC §8). It needs the residual, the symmetric tangent
K_qq in banded storage, ∂R/∂λ, the stored energy and the reaction conjugate to λ, and
nothing else: no mesh, no beams. :class:`Problem` lists the required members;
:func:`reaction_rate`, :func:`terminal_reason` and :func:`force_scale` give the defaults
of the optional hooks.

Required members
----------------
``size``, ``bandwidth``, ``control_kind``, ``initial_state()``, ``residual(q, λ)``,
``linearize(q, λ)``, ``dR_dlam(q, λ)``, ``energies(q, λ)``, ``reaction(q, λ)``,
``norm_weights()``, ``admissible(q, λ)`` — see :class:`Problem`.

Optional hooks (looked up with ``getattr``; a problem may omit them)
----------------------------------------------------------------------
``terminal(q, λ) -> str | None``
    A reason string when the problem declares the branch complete (e.g. "detached").
    Default: never.
``terminal_point(point) -> str | None``
    The same decision for a solved :class:`~peelcont.continuation.point.Point`, from
    the energies and reaction stored in it (no re-evaluation of its state). Default:
    ``terminal(point.q, point.lam)``.
``point_values(q, λ, dq, dλ) -> (energies, reaction, reaction_rate)``
    ``energies(q, λ)``, ``reaction(q, λ)`` and ``reaction_rate(q, λ, dq, dλ)`` of one
    solved state in one call. Default: the three calls.
``reaction_rate(q, λ, dq, dλ) -> float``
    The directional derivative of the reaction along (dq, dλ). It is the test function
    of reaction extrema and the slope used by the Hermite work integral. Default: a
    central difference of :meth:`Problem.reaction` along the direction (about 1e-10
    relative accuracy, two extra reaction evaluations per point). For a kinematic
    control P = ∂Π/∂λ, so the exact rate is ``dR_dlam(q, λ) · dq + ∂²Π/∂λ² dλ``, which a
    model can usually return at no cost.
``linearize_all(q, λ) -> (admissible, R, ab, ∂R/∂λ, max|R|)``
    Everything one Newton iteration needs from one call (``max|R|`` nan if R is not
    finite); the arrays may be the problem's own, which the engine does not modify.
    Default: ``admissible``, then ``linearize`` and ``dR_dlam``.
``force_scale() -> float``
    A typical magnitude of the residual entries (a nodal force of the problem), so that
    ``ContinuationOptions.tolerance`` is relative: Newton stops when
    ``‖R‖∞ <= tolerance · force_scale``. Default: 1.0 (a problem in O(1) units, SPEC §2).
"""

from __future__ import annotations

import math
from typing import Protocol, runtime_checkable

import numpy as np

#: The two kinds of control parameter and the work each does (S-numbers in SPEC §8).
CONTROL_KINDS = ("kinematic", "load")


@runtime_checkable
class Problem(Protocol):
    """A conservative equilibrium problem R(q, λ) = ∂Π/∂q = 0 with a banded tangent.

    Attributes
    ----------
    size : int
        Number of unknowns n = len(q).
    bandwidth : int
        Half-bandwidth kd of K_qq (5 for the beam with node-wise ordering).
    control_kind : str
        ``"kinematic"``: λ is a prescribed displacement or rotation, the reaction is the
        force conjugate to it, and the work done on the system is ∫ reaction dλ.
        ``"load"``: λ is the magnitude of a dead load, the reaction is the displacement
        along the load, and the work is ∫ λ d(reaction). Either way the work equals the
        change of ``energies(...)["total"]`` along an equilibrium path.
    """

    size: int
    bandwidth: int
    control_kind: str

    def initial_state(self) -> tuple[np.ndarray, float]:
        """An equilibrium (q0, λ0) to start from, already solved by the problem."""

    def residual(self, q: np.ndarray, lam: float) -> np.ndarray:
        """R(q, λ) = ∂Π/∂q, shape (n,)."""

    def linearize(self, q: np.ndarray, lam: float) -> tuple[np.ndarray, np.ndarray]:
        """(R, ab): the residual and K_qq = ∂R/∂q in LAPACK lower symmetric banded storage,
        ``ab.shape == (kd + 1, n)``, ``ab[i - j, j] = K[i, j]`` for ``i >= j``. The engine
        does not modify either array but keeps no reference past the next call."""

    def dR_dlam(self, q: np.ndarray, lam: float) -> np.ndarray:
        """∂R/∂λ, shape (n,)."""

    def energies(self, q: np.ndarray, lam: float) -> dict:
        """Stored-energy parts; must contain ``"total"``, the energy whose change equals the
        work of the control (for a kinematic control Π_int + Π_c)."""

    def reaction(self, q: np.ndarray, lam: float) -> float:
        """The quantity conjugate to λ (see ``control_kind``)."""

    def norm_weights(self) -> np.ndarray:
        """Per-unknown scales of the arc-length norm, shape (n,): 1 for lengths, a length
        for rotations, so that every component of the step is measured in one unit."""

    def admissible(self, q: np.ndarray, lam: float) -> bool:
        """False outside the problem's domain (e.g. penetration of the substrate). The
        engine never evaluates the residual at an inadmissible state: it cuts the step."""


def validate_problem(problem) -> None:
    """Raise TypeError/ValueError early if ``problem`` does not meet the protocol."""
    missing = [name for name in ("size", "bandwidth", "control_kind", "initial_state",
                                 "residual", "linearize", "dR_dlam", "energies",
                                 "reaction", "norm_weights", "admissible")
               if not hasattr(problem, name)]
    if missing:
        raise TypeError(f"problem lacks {', '.join(missing)} of the continuation protocol")
    if problem.control_kind not in CONTROL_KINDS:
        raise ValueError(f"control_kind must be one of {CONTROL_KINDS}, "
                         f"got {problem.control_kind!r}")
    if int(problem.size) < 1 or int(problem.bandwidth) < 0:
        raise ValueError("problem.size must be >= 1 and problem.bandwidth >= 0")


def terminal_reason(problem, q, lam, point=None):
    """``problem.terminal(q, λ)`` if the problem defines it, else None; with the solved
    ``point`` of (q, λ), ``problem.terminal_point(point)`` if defined."""
    if point is not None:
        fn = getattr(problem, "terminal_point", None)
        if fn is not None:
            return fn(point)
    fn = getattr(problem, "terminal", None)
    return None if fn is None else fn(q, lam)


def point_values(problem, q, lam, dq, dlam):
    """(energies dict, reaction, reaction rate along (dq, dλ)) of a solved state:
    ``problem.point_values`` if defined, else :meth:`Problem.energies`,
    :meth:`Problem.reaction` and :func:`reaction_rate`."""
    fn = getattr(problem, "point_values", None)
    if fn is not None:
        energies, reaction, rate = fn(q, lam, dq, dlam)
        return dict(energies), float(reaction), float(rate)
    energies = {k: float(v) for k, v in problem.energies(q, lam).items()}
    return (energies, float(problem.reaction(q, lam)),
            float(reaction_rate(problem, q, lam, dq, dlam)))


def force_scale(problem) -> float:
    """``problem.force_scale()`` if defined and positive, else 1.0."""
    fn = getattr(problem, "force_scale", None)
    if fn is None:
        return 1.0
    s = float(fn())
    if not (s > 0 and math.isfinite(s)):
        raise ValueError(f"problem.force_scale() must be positive and finite, got {s}")
    return s


#: Relative step of the central difference in :func:`reaction_rate` (≈ eps^(1/3), the
#: step that balances truncation and rounding error of a central difference).
FD_STEP = 6e-6


def reaction_rate(problem, q, lam, dq, dlam) -> float:
    """Directional derivative of the reaction along (dq, dλ).

    Uses ``problem.reaction_rate`` when present; otherwise a central difference with
    step ``FD_STEP · max(1, ‖(q, λ)‖∞) / ‖(dq, dλ)‖∞``, one-sided if a perturbed state is
    not admissible.
    """
    fn = getattr(problem, "reaction_rate", None)
    if fn is not None:
        return float(fn(q, lam, dq, dlam))
    dnorm = max(float(np.max(np.abs(dq))) if dq.size else 0.0, abs(dlam))
    if dnorm == 0.0:
        return 0.0
    xnorm = max(1.0, float(np.max(np.abs(q))) if q.size else 0.0, abs(lam))
    eps = FD_STEP * xnorm / dnorm
    qp, lp = q + eps * dq, lam + eps * dlam
    qm, lm = q - eps * dq, lam - eps * dlam
    ok_p = problem.admissible(qp, lp)
    ok_m = problem.admissible(qm, lm)
    if ok_p and ok_m:
        return (problem.reaction(qp, lp) - problem.reaction(qm, lm)) / (2 * eps)
    p0 = problem.reaction(q, lam)
    if ok_p:
        return (problem.reaction(qp, lp) - p0) / eps
    if ok_m:
        return (p0 - problem.reaction(qm, lm)) / eps
    return math.nan
