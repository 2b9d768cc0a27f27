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
more than half on an *accepted* step. Rejected steps are cut by :data:`REJECT_FACTOR`.
Finally the step is capped by ``max_step`` and, for dense output, so that the predicted
|Δλ| = h |t_λ| stays at 0.97 · ``max_lambda_step``.
"""

from __future__ import annotations

import math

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
