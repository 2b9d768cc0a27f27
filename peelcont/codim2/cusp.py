"""The cusp of a fold curve: where the parameter turns along it (docs/folds.md).

At a cusp the two folds of a branch (the snap-off fold and the fold where the branch
turns back) merge and vanish: along the fold curve in (p, u) the parameter p has an
extremum. Its test function is the tangent's parameter component t_s (relative to the
tangent's norm), which changes sign there. Between two accepted points with opposite
signs the root is located by the Illinois variant of regula falsi on the arclength
from the first point: each trial point is a corrected point of the curve (Newton on the
hyperplane normal to the first point's tangent) with its own tangent.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

MAX_ITERATIONS = 60


@dataclass(eq=False)
class Cusp:
    """A located cusp.

    Attributes
    ----------
    point : FoldPoint
        The fold at the cusp.
    tolerance : float
        Width of the final bracket in u [nm] (p is extremal there, so its own bracket
        is much narrower; see ``parameter_tolerance``).
    parameter_tolerance : float
        Width of the final bracket in p.
    test_value : float
        t_s at the reported point.
    iterations : int
    status : str
        "located" or "bracketed" (the root finder ran out of iterations).
    """

    point: object
    tolerance: float
    parameter_tolerance: float
    test_value: float
    iterations: int
    status: str
    found_after: int = -1

    @property
    def parameter(self) -> float:
        return self.point.parameter

    @property
    def u(self) -> float:
        return self.point.u

    def summary(self, key: str) -> dict:
        return {key: self.parameter, "u": self.u, "force": self.point.force,
                "peeling_work": self.point.peeling_work, "tolerance": self.tolerance,
                "parameter_tolerance": self.parameter_tolerance,
                "test_value": self.test_value, "status": self.status}


def locate_cusp(stepper, a, b):
    """The cusp between accepted points ``a`` and ``b`` of ``stepper``'s curve (their
    tangents' parameter components have opposite signs), or None if a trial point
    cannot be solved."""
    tq, tu, ts = a.tangent
    fg = a.u  # the norm of a's step

    def trial(alpha):
        got = stepper._correct(a.state + alpha * tq, a.u + alpha * tu, a.s + alpha * ts,
                               a.tangent, fg)
        if got is None:
            return None
        q, u, s, ev = got
        return stepper._point((q, u, ev), s, "cusp", (a.tangent, fg))

    cq, cu, cs = stepper._row(fg, a.tangent)
    span = float(cq @ (b.state - a.state)) + cu * (b.u - a.u) + cs * (b.s - a.s)
    lo, flo, plo = 0.0, a.dp_direction, a
    hi, fhi, phi = span, b.dp_direction, b
    tol = stepper.options.cusp_tolerance
    side = 0
    best, it = None, 0
    for it in range(1, MAX_ITERATIONS + 1):
        x = hi - fhi * (hi - lo) / (fhi - flo)
        if not (min(lo, hi) < x < max(lo, hi)):
            x = 0.5 * (lo + hi)
        pt = trial(x)
        if pt is None:
            return None
        f = pt.dp_direction
        best = pt
        if f == 0.0:
            plo = phi = pt
            break
        if (f > 0) == (flo > 0):
            lo, flo, plo = x, f, pt
            if side == -1:
                fhi /= 2
            side = -1
        else:
            hi, fhi, phi = x, f, pt
            if side == 1:
                flo /= 2
            side = 1
        if abs(hi - lo) <= tol:
            break
    status = "located" if abs(hi - lo) <= tol or best.dp_direction == 0.0 else "bracketed"
    return Cusp(best, abs(phi.u - plo.u), abs(phi.parameter - plo.parameter),
                best.dp_direction, it, status)
