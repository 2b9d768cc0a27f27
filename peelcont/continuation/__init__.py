"""Pseudo-arclength continuation of conservative equilibrium problems (docs/theory.md §8).

Generic: the engine knows residuals, banded tangents and, where a problem has them,
energies and reactions, never beams. A problem implements the protocol of
:mod:`~peelcont.continuation.problem` (``docs/protocol.md``; ``examples/bratu.py``).
Typical use::

    from peelcont.continuation import ContinuationOptions, continuation

    branch = continuation(problem, ContinuationOptions(max_lambda_step=0.25))
    branch.special("fold"), branch.lam, branch.reaction
    branch.save("out", "gecko")

(for the peeling model, ``problem.result`` makes it a :class:`peelcont.model.PeelingBranch`
with ``snap_off``, ``peeling_work``, ...).

Modules, one concept each:

``problem``           the protocol a model implements: :class:`Linearization`, the base
                      class :class:`ContinuationProblem`
``options``           :class:`ContinuationOptions`, frozen and validated
``arclength``         the scaled arc-length metric
``pseudo_arclength``  the algorithm: predictor, bordered Newton corrector, tangents
``step_control``      every step-size rule: adaptation, caps, the guards' cuts
``events``            every special point and stop condition as an :class:`Event`
``special_points``    :class:`SpecialPoint` and location by root finding
``work``              Hermite work integral of the control
``state``, ``counters``, ``checkpoint``   the run's state and its persistence
``stepper``           :class:`Stepper` (``step()``, status) and :func:`continuation`
``branch``, ``plot``  the :class:`Branch` result, its files and its figure
``fields``            the per-point fields, named once (CSV, JSON, plot, summary)
"""

from peelcont.continuation.branch import Branch
from peelcont.continuation.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from peelcont.continuation.counters import Counters
from peelcont.continuation.events import (Event, NearSingularEvent, StabilityLossEvent,
                                          StopCondition)
from peelcont.continuation.options import (BORDERED_SOLVERS, LOCATE_KINDS, STOP_CONDITIONS,
                                           ContinuationOptions, OptionsError)
from peelcont.continuation.point import Point
from peelcont.continuation.problem import (ContinuationProblem, Linearization, Problem,
                                           validate_problem)
from peelcont.continuation.special_points import SpecialPoint
from peelcont.continuation.stepper import Progress, Stepper, continuation

__all__ = [
    "BORDERED_SOLVERS", "Branch", "CheckpointError", "ContinuationOptions",
    "ContinuationProblem", "Counters", "Event", "Linearization", "NearSingularEvent",
    "OptionsError", "Point", "Problem", "Progress", "LOCATE_KINDS", "STOP_CONDITIONS",
    "SpecialPoint", "StabilityLossEvent", "StopCondition", "Stepper", "continuation",
    "load_checkpoint", "save_checkpoint", "validate_problem",
]
