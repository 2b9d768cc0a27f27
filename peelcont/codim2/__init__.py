"""Two-parameter continuation: fold curves and their cusps (docs/folds.md).

A located fold of a branch (the snap-off point) is continued in a second parameter, any
numeric scene key, by following the minimally augmented fold system
(:mod:`~peelcont.codim2.fold_system`) with a pseudo-arclength stepper
(:mod:`~peelcont.codim2.curve`); the cusp, where the parameter turns along the fold
curve and the fold pair is born, is located on the way (:mod:`~peelcont.codim2.cusp`).
"""

from peelcont.codim2.curve import FoldCurve, FoldPoint, continue_fold
from peelcont.codim2.cusp import Cusp
from peelcont.codim2.options import FoldCurveOptions
from peelcont.codim2.parameter import SceneParameter

__all__ = ["Cusp", "FoldCurve", "FoldCurveOptions", "FoldPoint", "SceneParameter",
           "continue_fold"]
