"""Step-length control: how long the next arc-length step may be, and why.

Three measurements of an accepted step drive the next one:

* Newton iterations ``k`` against ``target_iterations`` k*: the factor k*/k. Few
  iterations mean the predictor landed well inside Newton's quadratic basin; many mean it
  barely did. (Seydel, *Practical Bifurcation and Stability Analysis*, §4.6.)
* Predictor quality: the distance d between the predicted and the converged point. Along
  a branch of curvature κ, d ≈ κh²/2, so d/h ≈ κh/2 and the factor √(ρ*/(d/h)) aims d/h
  at ρ* = jump_factor/4 (a quarter of the branch-jump guard, so the guard itself is rarely
  hit).
* The turn of the tangent φ ≈ κh: the factor φ*/φ with φ* = max_angle/2.

The smallest factor wins, clipped to [1/2, max_growth]: a step never grows by more than
``max_growth`` (a sudden long step is how branch jumps start) and never collapses by
more than half on an *accepted* step. Rejected steps are cut by :data:`REJECT_FACTOR`
(:func:`judge` says by how much for each guard). An accepted step's next step is also
bounded by the resolution of the reaction (:func:`step_after`).
Finally the step is capped by ``max_step`` and, for dense output, so that the predicted
|Δλ| = h |t_λ| stays at 0.97 · ``max_lambda_step``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Step cut after a rejected step (no convergence, guard violated, inadmissible state).
REJECT_FACTOR = 0.5

#: The predictor aims at this fraction of ``max_lambda_step``, so that the corrected
#: |Δλ|, which differs from the predicted one by O(h² κ), rarely exceeds the cap.
LAMBDA_CAP_MARGIN = 0.97

MIN_FACTOR = 0.5


def capped_step(h: float, tl: float, options) -> float:
    """``h`` limited by ``max_step`` and by the Δλ cap along a tangent with dλ/ds = tl."""
    h = min(h, options.max_step)
    cap = options.max_lambda_step
    if math.isfinite(cap) and abs(tl) > 0:
        h = min(h, LAMBDA_CAP_MARGIN * cap / abs(tl))
    return h


def next_step(h: float, iterations: int, distance: float, angle: float, options) -> float:
    """The step after an accepted step of length ``h``.

    Parameters
    ----------
    h : float
        The accepted step.
    iterations : int
        Newton corrections it needed.
    distance : float
        Scaled distance between predictor and converged point.
    angle : float
        Angle [rad] between the previous and the new unit tangent.
    """
    f_it = options.target_iterations / max(iterations, 1)
    rho = distance / h if h > 0 else 0.0
    rho_target = 0.25 * options.jump_factor
    f_pred = math.sqrt(rho_target / rho) if rho > 0 else math.inf
    phi_target = 0.5 * options.max_angle
    f_ang = phi_target / angle if angle > 0 else math.inf
    f = min(f_it, f_pred, f_ang, options.max_growth)
    f = max(f, MIN_FACTOR)
    return h * f


# --- measurements of a solved step and the rules they drive -------------------------------

#: The reaction's resolution is not asked finer than this many times its rounding error
#: at the step's two ends (:attr:`StepMeasure.reaction_noise`): the trapezoid error of a
#: reaction that carries rounding is that rounding, whatever the step.
NOISE_FACTOR = 2.0

#: A step that needs refining (a special point it could not locate) is cut by
#: :data:`REJECT_FACTOR` only while the cut step stays this many times ``min_step``.
REFINE_MARGIN = 16.0


@dataclass(frozen=True)
class StepMeasure:
    """What the guards and the step control measure of a solved step a → b.

    Attributes
    ----------
    distance : float
        Scaled distance between the tangent predictor and the converged point.
    cosine : float
        ⟨t_a, t_b⟩_W.
    angle : float
        Angle between the two unit tangents [rad].
    backward : float
        d_b / h_b of the *backward* predictor from b along −t_b to a (h_b = ⟨t_b, x_b −
        x_a⟩_W, d_b the distance of a from that line; inf if a is not behind b). The
        forward guard says b lies near a's tangent line; this one says a lies near b's.
        On a resolved smooth arc both ratios are ≈ κh/2. A step that jumped across a
        pair of folds onto a parallel part of the branch can pass the forward test and
        the tangent-turn test (the tangents at both ends are nearly parallel) but not
        this one.
    dlam : float
        |λ_b − λ_a|.
    reaction_error : float
        :func:`reaction_resolution`.
    reaction_noise : float
        The rounding error of the reaction at both ends (the problem's
        ``reaction_noise``, 0 where it states none), relative like ``reaction_error``:
        the resolution asked of the step is never finer than :data:`NOISE_FACTOR` times
        this.
    """

    distance: float
    cosine: float
    angle: float
    backward: float
    dlam: float
    reaction_error: float
    reaction_noise: float = 0.0

    def reaction_allowance(self, tolerance: float) -> float:
        """The reaction error a step may have: ``tolerance``, widened by the rounding."""
        return tolerance + NOISE_FACTOR * self.reaction_noise


def measure(metric, a, b, h: float, reaction_scale: float, noise: float = 0.0) -> StepMeasure:
    """:class:`StepMeasure` of the step a → b of length h from a's tangent predictor
    x_a + h t_a, every W-sum from one pass over the state
    (:meth:`ArcLengthMetric.step_sums`); ``noise`` the reaction's absolute rounding
    error at a and b together."""
    cosine, distance, hb, miss = metric.step_sums(a, b, h)
    backward = miss / hb if hb > 0 else math.inf
    scale = max(abs(a.reaction), abs(b.reaction), reaction_scale)
    # filled into the instance dict (once per step; the frozen dataclass's __init__ sets
    # each field through object.__setattr__)
    m = object.__new__(StepMeasure)
    m.__dict__.update(distance=distance, cosine=cosine,
                      angle=math.acos(min(1.0, max(-1.0, cosine))), backward=backward,
                      dlam=abs(b.lam - a.lam),
                      reaction_error=reaction_resolution(metric, a, b, h, reaction_scale,
                                                         cosine),
                      reaction_noise=noise / scale if scale > 0 else 0.0)
    return m


@dataclass(frozen=True)
class Rejection:
    """Why a solved step is rejected, the step to retry with, and whether the solved end
    lies on the branch (a retry inside it starts from its interpolant)."""

    reason: str
    step: float
    on_branch: bool = False


def judge(m: StepMeasure, h: float, options) -> Rejection | None:
    """The guards of a solved step: None if it passes, else the :class:`Rejection`.

    The branch-jump guards (distance from the predictor, backward ratio), the turn of the
    tangent, the resolution of the reaction (cut by the O(h³) error estimate) and the Δλ
    cap (cut to land just inside it), in this order.
    """
    if m.distance > options.jump_factor * h or not m.backward <= options.jump_factor:
        return Rejection(f"branch-jump guard: converged point {m.distance:.3g} from the "
                         f"predictor (step {h:.3g}), backward ratio {m.backward:.3g}",
                         h * REJECT_FACTOR)
    if m.angle > options.max_angle:
        return Rejection(f"tangent turned by {m.angle:.3g} rad in one step", h * REJECT_FACTOR)
    tol = m.reaction_allowance(options.reaction_tolerance)
    if m.reaction_error > tol:
        return Rejection(f"reaction unresolved: relative error {m.reaction_error:.3g} in one "
                         f"step", h * max(REJECT_FACTOR, 0.9 * (tol / m.reaction_error) ** (1 / 3)),
                         on_branch=True)
    cap = options.max_lambda_step
    if m.dlam > cap * (1.0 + 1e-12):
        return Rejection(f"|dlambda| = {m.dlam:.6g} above max_lambda_step",
                         h * min(REJECT_FACTOR * 1.9, LAMBDA_CAP_MARGIN * cap / m.dlam),
                         on_branch=True)
    return None


def cut(h: float) -> float:
    """The retry after a step that failed (no convergence, outside the domain) or holds a
    special point to resolve better."""
    return h * REJECT_FACTOR


def can_refine(h: float, options) -> bool:
    """Whether a step holding an unlocated special point may still be cut to resolve it."""
    return h * REJECT_FACTOR >= REFINE_MARGIN * options.min_step


def step_after(h: float, iterations: int, m: StepMeasure, options) -> float:
    """The step after an accepted step h: :func:`next_step`, and no longer than the
    O(h³) estimate of the reaction's resolution allows for half the tolerance."""
    out = next_step(h, iterations, m.distance, m.angle, options)
    if m.reaction_error > 0:
        out = min(out, h * max(0.5, (0.5 * m.reaction_allowance(options.reaction_tolerance)
                                     / m.reaction_error) ** (1 / 3)))
    return out


def reaction_resolution(metric, a, b, h: float, scale: float = 0.0, c=None) -> float:
    """Relative trapezoid error of ∫ P' dσ over the step a → b of pseudo-arclength h (see
    ``ContinuationOptions.reaction_tolerance``), relative to the larger of |P| at the ends
    and ``scale`` (the largest |P| so far, so that a reaction crossing zero is not asked
    for relative accuracy); 0 when the slopes are unknown (a problem without a reaction).
    ``c`` is ⟨t_a, t_b⟩_W if the caller has it."""
    if h <= 0 or not (math.isfinite(a.reaction_rate) and math.isfinite(b.reaction_rate)):
        return 0.0
    c = metric.inner(a.tq, a.tl, b.tq, b.tl) if c is None else c
    c = c if c > 0 else 1.0
    err = abs(b.reaction - a.reaction - 0.5 * h * (a.reaction_rate + b.reaction_rate / c))
    scale = max(abs(a.reaction), abs(b.reaction), scale)
    return err / scale if scale > 0 else 0.0
