"""The scales a run is measured in: taken from the problem, so that units do not matter.

Every step size and tolerance of :class:`~peelcont.continuation.options.
ContinuationOptions` is a number *relative to a scale*:

* arc lengths (``initial_step``, ``min_step``, ``max_step``, ``location_tolerance``, the
  increment test of ``tolerance``, the branch-jump guard) are measured in the metric
  ds² = Σ (w_i dq_i)² + (w_λ dλ)²;
* ``max_lambda_step`` is a multiple of the λ scale Λ;
* the residual test is ``tolerance`` times the force scale F;
* the reaction is resolved relative to the largest |reaction| so far, but never
  relative to less than :data:`REACTION_FLOOR` times the reaction scale F·Q/Λ (a
  reaction crossing or sitting at zero is resolved absolutely there).

Where the scales come from (docs/protocol.md, "Units"):

**From the problem's own statement.** ``problem.norm_weights()`` returning an array
gives the weights w_i (w_λ = ``lambda_weight``, Q = Λ = 1: the problem's units are the
scales, as for the peeling model, whose arc lengths are nm); ``problem.force_scale()``
returning a number gives F.

**From the problem itself** where a hook returns None (the defaults of
:class:`~peelcont.continuation.problem.ContinuationProblem`): from the initial state
(q0, λ0) and the initial rate dq/dλ = −K⁻¹ ∂R/∂λ there,

    Q = max(rms(q0), |λ0| rms(dq/dλ)),   Λ = max(|λ0|, rms(q0) / rms(dq/dλ)),

(each candidate skipped where it is zero or not finite; Q = Λ = 1 if neither gives a
scale: a start at q0 = 0, λ0 = 0 has no size of its own), w_i = 1/Q, w_λ =
``lambda_weight``/Λ, and F = ‖∂R/∂λ‖∞ Λ (or ‖K‖max Q where ∂R/∂λ = 0). Rescaling the
unknowns by s and λ by r (and the residual accordingly) multiplies Q by s, Λ by r and
leaves every dimensionless quantity of the run unchanged: the same steps, the same
branch, the same located points (tests/problems/test_hard_cases.py).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

logger = logging.getLogger(__name__)

#: The reaction is resolved relative to at least this fraction of its scale F·Q/Λ.
REACTION_FLOOR = 1e-8


@dataclass(frozen=True)
class Scales:
    """The scales of a run.

    Attributes
    ----------
    weights : (n,) ndarray
        w_i of the arc-length metric.
    lambda_weight : float
        w_λ.
    length : float
        Q (1 where the problem states its weights).
    lam : float
        Λ (1 where the problem states its weights).
    force : float
        F, the residual's scale.
    source : str
        "problem" (both stated by the problem), "initial state" (both taken from it),
        "mixed", or "unit" (the initial state is not usable: the start then fails).
    """

    weights: np.ndarray
    lambda_weight: float
    length: float
    lam: float
    force: float
    source: str

    @property
    def reaction_floor(self) -> float:
        """The absolute resolution floor of the reaction: ``REACTION_FLOOR · F Q / Λ``."""
        return REACTION_FLOOR * self.force * self.length / self.lam


def _rms(x) -> float:
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x * x))) if x.size else 0.0


def _usable(v: float) -> bool:
    return math.isfinite(v) and v > 0.0


def _initial_linearization(problem, n: int, counters):
    """(q0, λ0, its Linearization), or None where the start gives none (not admissible,
    the wrong shape, or the problem cannot linearize there)."""
    try:
        q0, lam0 = problem.initial_state()
        q0 = np.asarray(q0, dtype=float).reshape(-1)
        lam0 = float(lam0)
        lin = problem.linearize(q0, lam0)
        if counters is not None:
            counters.linearizations += 1
    except (NotImplementedError, ValueError, TypeError, ArithmeticError,
            np.linalg.LinAlgError) as exc:
        logger.debug("no scales from the initial state: %s", exc)
        return None
    return (q0, lam0, lin) if lin.admissible and q0.shape == (n,) else None


def problem_scales(problem, options, counters=None) -> Scales:
    """The :class:`Scales` of ``problem`` (see the module docstring). Where the problem
    states neither hook's value it costs one linearization and one banded solve at the
    initial state (counted in ``counters`` if given)."""
    n = int(problem.size)
    weights = problem.norm_weights()
    force = problem.force_scale()
    if weights is not None and force is not None:
        return Scales(np.asarray(weights, dtype=float).reshape(-1),
                      float(options.lambda_weight), 1.0, 1.0, float(force), "problem")
    start = _initial_linearization(problem, n, counters)
    if start is None:
        # the start itself fails (and says why) when the run begins; until then unit
        # scales stand in for the missing ones
        return Scales(np.ones(n) if weights is None else np.asarray(weights, dtype=float),
                      float(options.lambda_weight), 1.0, 1.0,
                      1.0 if force is None else float(force), "unit")
    q0, lam0, lin = start
    rate = _rate(lin, n, counters)
    q_rms, r_rms = _rms(q0), _rms(rate) if rate is not None else math.nan
    length = lam = math.nan
    if weights is None:
        cands_q = [q_rms] + ([abs(lam0) * r_rms] if _usable(r_rms) else [])
        cands_l = [abs(lam0)] + ([q_rms / r_rms] if _usable(r_rms) else [])
        cands_q = [c for c in cands_q if _usable(c)]
        cands_l = [c for c in cands_l if _usable(c)]
        if cands_q and cands_l:
            length, lam = max(cands_q), max(cands_l)
        else:
            logger.info("the initial state gives no scale (q0 = 0, lambda0 = 0): unknowns "
                        "and lambda measured in their own units")
            length, lam = 1.0, 1.0
        weights = np.full(n, 1.0 / length)
        lambda_weight = float(options.lambda_weight) / lam
    else:
        weights = np.asarray(weights, dtype=float).reshape(-1)
        lambda_weight = float(options.lambda_weight)
        length, lam = 1.0, 1.0
    if force is None:
        f_lam = float(np.max(np.abs(lin.dR_dlam))) * lam if n else 0.0
        f_k = float(np.max(np.abs(lin.tangent))) * length
        force = f_lam if _usable(f_lam) else (f_k if _usable(f_k) else 1.0)
    source = ("initial state" if problem.norm_weights() is None and
              problem.force_scale() is None else "mixed")
    logger.debug("scales from the problem: Q = %.3g, Lambda = %.3g, F = %.3g", length, lam,
                 force)
    return Scales(weights, lambda_weight, float(length), float(lam), float(force), source)


def _rate(lin, n, counters):
    """dq/dλ = −K⁻¹ ∂R/∂λ at the initial state, or None where K is singular there."""
    from peelcont.linalg import factor_symmetric_banded

    try:
        fact = factor_symmetric_banded(lin.tangent)
        if counters is not None:
            counters.factorizations += 1
        x = fact.solve(-np.asarray(lin.dR_dlam, dtype=float))
    except (ValueError, ArithmeticError, np.linalg.LinAlgError, FloatingPointError):
        return None
    x = np.asarray(x, dtype=float).reshape(-1)
    return x if x.shape == (n,) and np.all(np.isfinite(x)) else None
