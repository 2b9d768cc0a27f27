"""Options of ``peelcont verify``, a frozen validated dataclass."""

from __future__ import annotations

import math
from dataclasses import dataclass

from peelcont.errors import PeelcontError
from peelcont.verify.finite_difference import DEFAULT_STEPS, DEFAULT_TOLERANCE


class VerifyOptionError(PeelcontError, ValueError):
    """An option of the verifier is out of range."""


@dataclass(frozen=True)
class VerifyOptions:
    """How to verify a scene's gradient and tangents.

    Parameters
    ----------
    points : int
        States of the branch to check, ``points >= 0``, evenly spaced by point index
        and ending at the branch's last point. Default 4.
    stress : bool
        Also check the stress states of :mod:`peelcont.verify.states`. Default true.
    steps : tuple of float
        Relative central-difference steps η, at least two, each in (0, 1), strictly
        decreasing. Default 1e-3 … 1e-8 (see :mod:`peelcont.verify.finite_difference`).
    tolerance : float
        Largest accepted normalised error, ``0 < tolerance < 1``. Default 1e-6.

    Raises
    ------
    VerifyOptionError
        A value is out of range (the message names it and what is allowed).
    """

    points: int = 4
    stress: bool = True
    steps: tuple = DEFAULT_STEPS
    tolerance: float = DEFAULT_TOLERANCE

    def __post_init__(self):
        if isinstance(self.points, bool) or not isinstance(self.points, int) or self.points < 0:
            raise VerifyOptionError(f"points = {self.points!r}: must be an integer >= 0")
        if not isinstance(self.stress, bool):
            raise VerifyOptionError(f"stress = {self.stress!r}: must be true or false")
        steps = tuple(self.steps)
        if (len(steps) < 2 or not all(isinstance(s, (int, float)) and not isinstance(s, bool)
                                      and 0 < s < 1 for s in steps)
                or any(b >= a for a, b in zip(steps, steps[1:]))):
            raise VerifyOptionError(f"steps = {self.steps!r}: must be at least two numbers "
                                    "in (0, 1), strictly decreasing")
        object.__setattr__(self, "steps", tuple(float(s) for s in steps))
        t = self.tolerance
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not (0 < t < 1) \
                or not math.isfinite(t):
            raise VerifyOptionError(f"tolerance = {t!r}: must be a number with 0 < tolerance < 1")
