"""The problem protocol: what the continuation engine needs from a model, in one record.

The engine traces the solution set of R(q, λ) = 0 (for a conservative system
R = ∂Π/∂q, docs/theory.md §8). Everything it asks of a state comes from **one call**,
``problem.linearize(q, λ)``, which returns a :class:`Linearization`: whether the state is
admissible, the residual, the tangent K = ∂R/∂q in banded storage, ∂R/∂λ, and, only if
the problem has them, its energies, its reaction (the quantity conjugate to λ) with the
reaction's gradient, and named per-point values. Besides that the engine reads a static
description (``size``, ``bandwidth``, ``control_kind``, ``norm_weights()``,
``force_scale()``, ``residual_floor()``), the start ``initial_state()``, the problem's
own special points ``events()`` and its post-processing ``result(branch)``. Nothing is
looked up by name and nothing is optional at the engine's side:
:class:`ContinuationProblem` gives every member but ``size``, ``bandwidth``,
``initial_state`` and ``linearize`` a documented default. A user
subclasses it (or implements all of :class:`Problem`); ``docs/protocol.md`` shows a
complete example (``examples/bratu.py``).

What the optional parts of the record switch on
-----------------------------------------------
``energies`` (with ``"total"``)
    The energy identity: the work of the control along the branch equals the change of
    ``energies["total"]`` (a model's post-processing compares them). Without it nothing
    about energy is reported.
``reaction``
    The reaction curve, the work of the control (``Branch.work``) and reaction extrema.
    Without it (nan) these are simply not reported.
``reaction_gradient``, ``reaction_dlam``
    The reaction's rate along a direction (dq, dλ) is
    ``reaction_gradient · dq + reaction_dlam · dλ``: the test function of reaction
    extrema and the slope of the Hermite work integral, at no extra cost. Without the
    gradient the engine takes a central difference of the reaction along the unit
    tangent (two more ``linearize`` calls per accepted point, about 1e-10 relative).
    For a kinematic control P = ∂Π/∂λ, so ``reaction_gradient = dR_dlam`` and
    ``reaction_dlam = ∂²Π/∂λ²``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

#: The two kinds of control parameter and the work each does (S-numbers in theory §8).
CONTROL_KINDS = ("kinematic", "load")


@dataclass(frozen=True, init=False)
class Linearization:
    """Everything the engine needs from one state (q, λ), from one evaluation.

    Attributes
    ----------
    admissible : bool
        False outside the problem's domain (penetration, a kernel that is not finite).
        The engine never uses the other fields of an inadmissible record: it cuts the
        step. The arrays may then be None.
    residual : (n,) ndarray
        R(q, λ).
    tangent : (kd + 1, n) ndarray
        K = ∂R/∂q, symmetric, in LAPACK lower banded storage: ``tangent[i - j, j] =
        K[i, j]`` for ``0 <= i - j <= kd``.
    dR_dlam : (n,) ndarray
        ∂R/∂λ.
    residual_norm : float, optional
        max |R_i| if the problem has it at hand (nan if an entry is not finite); the
        engine computes it when None.
    energies : mapping of str to float, optional
        Stored-energy parts; ``"total"`` is the energy whose change equals the work of
        the control. None: the problem has no energy.
    reaction : float
        The quantity conjugate to λ (see ``control_kind``); nan: none.
    reaction_gradient : (n,) ndarray, optional
        ∂reaction/∂q (see the module docstring); None: a finite difference is used.
    reaction_dlam : float
        ∂reaction/∂λ.
    values : mapping of str to float, optional
        Named per-point values of the problem (reported with the point, and as the
        branch's ``values``).

    Notes
    -----
    The record is immutable and the engine keeps it while it needs the state (a step's
    end, a point being located): the problem must hand out arrays it does not change
    afterwards (new arrays per call, or arrays it never writes again).

    Transitional: ``R, ab = problem.linearize(q, lam)`` of the former protocol still
    unpacks (residual, tangent); new code reads the fields.
    """

    admissible: bool
    residual: np.ndarray | None = None
    tangent: np.ndarray | None = None
    dR_dlam: np.ndarray | None = None
    residual_norm: float | None = None
    energies: Mapping | None = None
    reaction: float = math.nan
    reaction_gradient: np.ndarray | None = None
    reaction_dlam: float = 0.0
    values: Mapping | None = None

    def __init__(self, admissible, residual=None, tangent=None, dR_dlam=None,
                 residual_norm=None, energies=None, reaction=math.nan,
                 reaction_gradient=None, reaction_dlam=0.0, values=None):
        # One record per Newton iteration: stored into the instance dict directly,
        # cheaper than the frozen dataclass's own __init__ (one object.__setattr__ per
        # field); the record stays frozen (assignment raises FrozenInstanceError).
        d = self.__dict__
        d["admissible"] = admissible
        d["residual"] = residual
        d["tangent"] = tangent
        d["dR_dlam"] = dR_dlam
        d["residual_norm"] = residual_norm
        d["energies"] = energies
        d["reaction"] = reaction
        d["reaction_gradient"] = reaction_gradient
        d["reaction_dlam"] = reaction_dlam
        d["values"] = values

    def __iter__(self):
        return iter((self.residual, self.tangent))

    def reaction_rate(self, dq, dlam: float) -> float:
        """The reaction's rate along (dq, dλ) from its gradient (nan without one)."""
        if self.reaction_gradient is None or not math.isfinite(self.reaction):
            return math.nan
        return float(self.reaction_gradient.dot(dq) + self.reaction_dlam * dlam)


@runtime_checkable
class Problem(Protocol):
    """The protocol: a parametrized equilibrium problem R(q, λ) = 0 with a banded tangent.

    Attributes
    ----------
    size : int
        Number of unknowns n = len(q).
    bandwidth : int
        Half-bandwidth kd of K (0 for a diagonal, n − 1 for a dense tangent).
    control_kind : str
        ``"kinematic"``: λ is a prescribed displacement, the reaction is the force
        conjugate to it, the work done on the system is ∫ reaction dλ. ``"load"``: λ is
        the magnitude of a dead load, the reaction is the displacement along it, the
        work is ∫ λ d(reaction).
    """

    size: int
    bandwidth: int
    control_kind: str

    def initial_state(self) -> tuple[np.ndarray, float]:
        """An equilibrium (q0, λ0) to start from (polished by Newton at fixed λ0 if its
        residual is above the tolerance)."""

    def linearize(self, q: np.ndarray, lam: float) -> Linearization:
        """The :class:`Linearization` at (q, λ)."""

    def norm_weights(self) -> np.ndarray | None:
        """Per-unknown scales of the arc-length norm, shape (n,); None: taken from the
        initial state (:mod:`~peelcont.continuation.scales`)."""

    def force_scale(self) -> float | None:
        """Typical magnitude of a residual entry: Newton stops when
        ``‖R‖∞ <= max(tolerance · force_scale, residual_floor)``; None: taken from the
        initial state (:mod:`~peelcont.continuation.scales`)."""

    def residual_floor(self) -> float:
        """The absolute round-off level of the residual entries, below which no
        tolerance is asked to go (0: none)."""

    def events(self) -> list:
        """The problem's own :class:`~peelcont.continuation.events.Event` s (special
        points and stop conditions it defines)."""

    def result(self, branch):
        """The problem's post-processing of a traced branch (returns a Branch)."""


class ContinuationProblem:
    """Base class of a problem: defaults for everything but the physics.

    A subclass sets ``size`` and ``bandwidth`` (and ``control_kind`` where the default
    does not fit) and implements :meth:`initial_state` and :meth:`linearize`.
    """

    control_kind: str = "kinematic"

    def initial_state(self):
        raise NotImplementedError("a problem implements initial_state() -> (q0, lam0)")

    def linearize(self, q, lam) -> Linearization:
        raise NotImplementedError("a problem implements linearize(q, lam) -> Linearization")

    def norm_weights(self):
        """Default: None, i.e. the engine takes the scale of the unknowns and of λ from
        the initial state and its tangent (:mod:`~peelcont.continuation.scales`), so
        that the unknowns' and the load's units do not matter. Return an (n,) array of
        weights to state them yourself (then arc lengths are in your units)."""
        return None

    def force_scale(self):
        """Default: None, i.e. the engine takes the residual's scale from ∂R/∂λ at the
        initial state times the λ scale (:mod:`~peelcont.continuation.scales`)."""
        return None

    def residual_floor(self) -> float:
        """Default: 0.0 (the tolerance alone decides)."""
        return 0.0

    def events(self) -> list:
        """Default: none."""
        return []

    def reaction_noise(self, point) -> float:
        """The absolute rounding error of the reaction at a solved point, below which
        the step control does not ask to resolve it. Optional (looked up only if
        present); default: 0."""
        return 0.0

    def ripple(self, detection) -> bool:
        """Whether a detected reaction extremum or near-singular minimum
        (:class:`~peelcont.continuation.events.Detection`) is a ripple of the problem's
        discretization, to be counted and not located. Optional (looked up only if
        present); default: False, every one is located."""
        return False

    def ripple_span(self) -> float:
        """The largest λ-distance between a turn and the next that :meth:`ripple` can
        call a ripple of it. Within it a detected reaction extremum is held until the
        next turn shows whether the two are a pair of ripples (neither located) or not
        (it is located). Optional (looked up only if present, and only with
        :meth:`ripple`); default: 0, every extremum is judged at once."""
        return 0.0

    def result(self, branch):
        """Default: the branch as the engine traced it."""
        return branch


_MEMBERS = ("size", "bandwidth", "control_kind", "initial_state", "linearize",
            "norm_weights", "force_scale", "residual_floor", "events", "result")


def validate_problem(problem) -> None:
    """Raise TypeError/ValueError early if ``problem`` does not meet the protocol."""
    missing = [name for name in _MEMBERS if not hasattr(problem, name)]
    if missing:
        raise TypeError(f"problem lacks {', '.join(missing)} of the continuation protocol "
                        f"(subclass peelcont.continuation.ContinuationProblem for defaults)")
    if problem.control_kind not in CONTROL_KINDS:
        raise ValueError(f"control_kind must be one of {CONTROL_KINDS}, "
                         f"got {problem.control_kind!r}")
    if int(problem.size) < 1 or int(problem.bandwidth) < 0:
        raise ValueError("problem.size must be >= 1 and problem.bandwidth >= 0")
    s = problem.force_scale()
    if s is not None and not (float(s) > 0 and math.isfinite(float(s))):
        raise ValueError(f"problem.force_scale() must be positive and finite (or None: "
                         f"from the initial state), got {s}")
    f = float(problem.residual_floor())
    if not (f >= 0 and math.isfinite(f)):
        raise ValueError(f"problem.residual_floor() must be >= 0 and finite, got {f}")


#: Relative step of the central difference in :func:`reaction_rate` (≈ eps^(1/3), the
#: step that balances truncation and rounding error of a central difference).
FD_STEP = 6e-6


def reaction_rate(problem, lin: Linearization, q, lam, dq, dlam, length: float = 1.0,
                  lam_scale: float = 1.0) -> float:
    """The reaction's rate along (dq, dλ) at the state of ``lin``.

    From the record's gradient when it has one; otherwise a central difference of the
    reaction with step ``FD_STEP · max(1, ‖(q/Q, λ/Λ)‖∞) / ‖(dq/Q, dλ/Λ)‖∞`` (one-sided
    where a perturbed state is not admissible), Q = ``length`` and Λ = ``lam_scale``
    the run's scales (1 where the problem states its own, scales.py); nan without a
    reaction.
    """
    if not math.isfinite(lin.reaction):
        return math.nan
    if lin.reaction_gradient is not None:
        return lin.reaction_rate(dq, dlam)
    dnorm = max(float(np.max(np.abs(dq))) / length if dq.size else 0.0,
                abs(dlam) / lam_scale)
    if dnorm == 0.0:
        return 0.0
    xnorm = max(1.0, float(np.max(np.abs(q))) / length if q.size else 0.0,
                abs(lam) / lam_scale)
    eps = FD_STEP * xnorm / dnorm
    plus = problem.linearize(q + eps * dq, lam + eps * dlam)
    minus = problem.linearize(q - eps * dq, lam - eps * dlam)
    if plus.admissible and minus.admissible:
        return (plus.reaction - minus.reaction) / (2 * eps)
    if plus.admissible:
        return (plus.reaction - lin.reaction) / eps
    if minus.admissible:
        return (lin.reaction - minus.reaction) / eps
    return math.nan
