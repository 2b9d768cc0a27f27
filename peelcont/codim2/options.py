"""Options of the fold-curve continuation (a frozen, validated dataclass)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class FoldCurveOptions:
    """How a fold curve is followed.

    Parameters
    ----------
    step : float
        First arc-length step, in the curve's norm (docs/folds.md: the parameter's
        coordinate, ln p with ``log``, plus the fold's u relative to its start value).
    min_step, max_step : float
        Bounds of the step; below ``min_step`` the curve ends as "failed".
    max_points : int
        Accepted points at most.
    newton_tolerance : float
        Newton stops when ‖R‖∞ <= tolerance · force_scale (or the problem's floor) and
        the last update is below tolerance in the curve's norm.
    max_iterations : int
        Newton iterations per corrector.
    max_angle : float
        Largest angle [degrees] between successive tangents: a step that turns more is
        cut (the cusp is a sharp turn of the curve in (p, u)).
    cusp_tolerance : float
        The cusp is located when the tangent's parameter component, relative to the
        tangent's norm, is below this.
    fd_step : float
        Relative step of the central difference in p where the residual's derivative in
        p is not known in closed form (docs/folds.md).
    n_eigenvalues : int
        Lowest eigenvalues of K reported at every point.
    """

    step: float = 0.1
    min_step: float = 1e-7
    max_step: float = 0.4
    max_points: int = 400
    newton_tolerance: float = 1e-10
    max_iterations: int = 12
    max_angle: float = 20.0
    cusp_tolerance: float = 1e-9
    fd_step: float = 1e-6
    n_eigenvalues: int = 2

    def __post_init__(self):
        for name in ("step", "min_step", "max_step", "newton_tolerance", "max_angle",
                     "cusp_tolerance", "fd_step"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"FoldCurveOptions.{name} must be a positive finite "
                                 f"number, got {v!r}")
        if not self.min_step <= self.step <= self.max_step:
            raise ValueError("FoldCurveOptions needs min_step <= step <= max_step")
        for name in ("max_points", "max_iterations", "n_eigenvalues"):
            v = getattr(self, name)
            if not (isinstance(v, int) and v >= 1):
                raise ValueError(f"FoldCurveOptions.{name} must be an integer >= 1, got {v!r}")
        if self.max_angle >= 90:
            raise ValueError("FoldCurveOptions.max_angle must be below 90 degrees")
