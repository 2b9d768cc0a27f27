"""Two-parameter continuation: fold curves and their cusps (docs/folds.md).

A located fold of a branch (the snap-off point) is continued in a second parameter, any
numeric scene key, by following the minimally augmented fold system
(:mod:`~peelcont.codim2.fold_system`) with a pseudo-arclength stepper
(:mod:`~peelcont.codim2.curve`); the cusp, where the parameter turns along the fold
curve and the fold pair is born, is located on the way (:mod:`~peelcont.codim2.cusp`).
"""
