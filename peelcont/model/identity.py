"""The energy identity of a traced branch as a check a user sees (docs/theory.md §8).

The peeling work is computed twice: the Hermite integral of the control's work along the
branch and the energy identity W = Π(snap-off) − Π(0). Their difference is the work
integral's quadrature error, set by ``continuation.reaction_tolerance``, down to a floor
that the reaction's own rounding sets on very stiff strips (docs/theory.md §8, "What
limits the energy identity"); the Newton tolerance hardly enters. :func:`check_identity`
logs a warning with the difference's size and its likely cause (the CLI prints it on
stderr); ``peelcont run --strict`` makes it an error.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from peelcont.defaults import CONTINUATION_DEFAULTS

log = logging.getLogger(__name__)

#: Relative difference of the two peeling works above which a run is warned about.
IDENTITY_TOLERANCE = 1e-8

#: The difference is put down to the reaction's rounding when that rounding, relative to
#: the peak reaction, is at least this fraction of it (the measured differences are
#: 0.3 to 3 times the estimate, docs/theory.md §8).
ROUNDING_SHARE = 0.1


def rounding_floor(branch, problem) -> float:
    """The reaction's rounding error relative to its largest value on ``branch``
    (``problem.reaction_rounding`` at the largest |λ|, displacement control only), or
    nan where there is none to estimate."""
    rounding = getattr(problem, "reaction_rounding", None)
    control = getattr(getattr(problem, "control", None), "name", None)
    if rounding is None or control != "displacement" or len(branch) == 0:
        return math.nan
    peak = float(np.max(np.abs(branch.reaction)))
    return rounding(float(np.max(np.abs(branch.lam)))) / peak if peak > 0 else math.nan


def identity_message(branch, tolerance: float = IDENTITY_TOLERANCE,
                     problem=None) -> str | None:
    """The warning's text if the branch's two peeling works differ by more than
    ``tolerance`` (relative), else None (also when the branch has no peeling work).
    The text names the likely cause: a Newton tolerance looser than the default; else
    (with ``problem``) the reaction's rounding (:func:`rounding_floor`) where it is
    large enough to explain the difference; else the work integral's resolution."""
    rel = getattr(branch, "work_relative_difference", math.nan)
    if not math.isfinite(rel) or rel <= tolerance:
        return None
    floor = rounding_floor(branch, problem) if problem is not None else math.nan
    newton = float(getattr(branch, "options", {}).get("tolerance", math.nan))
    if newton > CONTINUATION_DEFAULTS["tolerance"]:
        cause = (f"tighten continuation.tolerance ({newton:g}, looser than the default "
                 f"{CONTINUATION_DEFAULTS['tolerance']:g})")
    elif floor >= ROUNDING_SHARE * rel:
        cause = (f"at this stiffness the reaction's rounding error is about {floor:.1e} "
                 f"of the peak force (eps EA u / element length), which no tolerance "
                 f"lowers (fewer elements do)")
    else:
        cause = ("lower continuation.reaction_tolerance (the resolution of the work "
                 "integral; docs/theory.md section 8)")
    return (f"energy identity off by {rel:.2e} relative (> {tolerance:g}): the peeling work "
            f"is {branch.peeling_work:.10g} nJ/m by the work integral and "
            f"{branch.peeling_work_energy:.10g} nJ/m by the energy difference; {cause}")


def check_identity(branch, tolerance: float = IDENTITY_TOLERANCE,
                   problem=None) -> str | None:
    """:func:`identity_message`, logged as a warning; returns it."""
    msg = identity_message(branch, tolerance, problem)
    if msg is not None:
        log.warning("%s", msg)
    return msg
