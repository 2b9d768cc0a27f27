"""The energy identity of a traced branch as a check a user sees (docs/theory.md §8).

The peeling work is computed twice: the Hermite integral of the control's work along the
branch and the energy identity W = Π(snap-off) − Π(0). On a correctly converged branch
they agree to about the Newton tolerance; a larger difference means the corrector's
tolerance did not follow the scene (issue 16: E/E0 = 1e6 on 1200 and 3000 elements,
1.3e-6 and 1.5e-6) and the results should not be trusted to more digits than that.
:func:`check_identity` logs a warning with the difference's size (the CLI prints it on
stderr); ``peelcont run --strict`` makes it an error.
"""

from __future__ import annotations

import logging
import math

log = logging.getLogger(__name__)

#: Relative difference of the two peeling works above which a run is warned about.
IDENTITY_TOLERANCE = 1e-8


def identity_message(branch, tolerance: float = IDENTITY_TOLERANCE) -> str | None:
    """The warning's text if the branch's two peeling works differ by more than
    ``tolerance`` (relative), else None (also when the branch has no peeling work)."""
    rel = getattr(branch, "work_relative_difference", math.nan)
    if not math.isfinite(rel) or rel <= tolerance:
        return None
    return (f"energy identity off by {rel:.2e} relative (> {tolerance:g}): the peeling work "
            f"is {branch.peeling_work:.10g} nJ/m by the work integral and "
            f"{branch.peeling_work_energy:.10g} nJ/m by the energy difference; tighten "
            f"continuation.tolerance")


def check_identity(branch, tolerance: float = IDENTITY_TOLERANCE) -> str | None:
    """:func:`identity_message`, logged as a warning; returns it."""
    msg = identity_message(branch, tolerance)
    if msg is not None:
        log.warning("%s", msg)
    return msg
