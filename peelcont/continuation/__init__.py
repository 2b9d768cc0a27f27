"""Pseudo-arclength continuation of conservative equilibrium problems (SPEC §8).

Generic: the engine knows residuals, banded tangents, energies and reactions, never
beams. Typical use::

    from peelcont.continuation import ContinuationOptions, continuation

    branch = continuation(problem, ContinuationOptions(max_lambda_step=0.25))
    branch.snap_off, branch.peeling_work, branch.peeling_work_energy
    branch.save("out", "gecko")

Modules, one concept each:

``problem``           the protocol a model implements (and its optional hooks)
``options``           :class:`ContinuationOptions`, frozen and validated
``arclength``         the scaled arc-length metric
``pseudo_arclength``  the algorithm: predictor, bordered Newton corrector, tangents
``step_control``      step-length adaptation and caps
``events``            test functions of special points
``special_points``    :class:`SpecialPoint` and location by root finding
``work``              Hermite work integral, peeling work, energy identity
``state``, ``counters``, ``checkpoint``   the run's state and its persistence
``stepper``           :class:`Stepper` (``step()``, status) and :func:`continuation`
``branch``, ``plot``  the :class:`Branch` result, its files and its figure
"""

from peelcont.continuation.branch import Branch
from peelcont.continuation.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from peelcont.continuation.counters import Counters
from peelcont.continuation.events import Event
from peelcont.continuation.options import (BORDERED_SOLVERS, SPECIAL_KINDS, STOP_CONDITIONS,
                                           ContinuationOptions, OptionsError)
from peelcont.continuation.point import Point
from peelcont.continuation.problem import Problem, validate_problem
from peelcont.continuation.special_points import SpecialPoint
from peelcont.continuation.stepper import Progress, Stepper, continuation

__all__ = [
    "BORDERED_SOLVERS", "Branch", "CheckpointError", "ContinuationOptions", "Counters",
    "Event", "OptionsError", "Point", "Problem", "Progress", "SPECIAL_KINDS",
    "STOP_CONDITIONS", "SpecialPoint", "Stepper", "continuation", "load_checkpoint",
    "save_checkpoint", "validate_problem",
]
