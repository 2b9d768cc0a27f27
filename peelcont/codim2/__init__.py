"""Two-parameter continuation: fold curves and their cusps (docs/folds.md).

A located fold of a branch (the snap-off point) is continued in a second parameter, any
numeric scene key, by following the minimally augmented fold system
(:mod:`~peelcont.codim2.fold_system`) with a pseudo-arclength stepper
(:mod:`~peelcont.codim2.curve`); the cusp, where the parameter turns along the fold
curve and the fold pair is born, is located on the way (:mod:`~peelcont.codim2.cusp`).

The names below are imported on first use, so that the command line's parser (which
imports :mod:`peelcont.codim2.command`) does not load numba.
"""

from importlib import import_module

_NAMES = {"FoldCurve": "curve", "FoldPoint": "curve", "continue_fold": "curve",
          "Cusp": "cusp", "FoldCurveOptions": "options", "SceneParameter": "parameter"}

__all__ = sorted(_NAMES)


def __getattr__(name):
    if name in _NAMES:
        return getattr(import_module(f"peelcont.codim2.{_NAMES[name]}"), name)
    raise AttributeError(f"module 'peelcont.codim2' has no attribute {name!r}")
