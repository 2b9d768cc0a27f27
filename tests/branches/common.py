"""Gecko-strip branches shared by the branch tests (each traced once per session)."""

from __future__ import annotations

import functools

import numpy as np

from peelcont.continuation import continuation
from peelcont.model import PeelingProblem, newton_at
from peelcont.runner import options_from_scene
from peelcont.scene import load_scene

E0 = 2.0


def gecko(*overrides, eigenvalues=0, **changes):
    """(problem, options) of the gecko scene with ``--set`` style overrides."""
    scene = load_scene("gecko", list(overrides))
    options = options_from_scene(scene).with_changes(n_eigenvalues=eigenvalues, **changes)
    return PeelingProblem(scene), options


@functools.lru_cache(maxsize=None)
def traced(overrides: tuple = (), eigenvalues: int = 0, **changes):
    problem, options = gecko(*overrides, eigenvalues=eigenvalues, **changes)
    problem.initial_state()
    return problem, continuation(problem, options, events=problem.terminal_events())


def march(problem, u_values):
    """The straightforward displacement-controlled solve: Newton at each u of a dense
    grid, started from the secant extrapolation of the last two solutions.
    Returns {u: (q, P)}."""
    us, qs = [0.0], [problem.initial_state()[0]]
    out = {}
    for u in u_values:
        guess = qs[-1]
        if len(qs) > 1:
            guess = qs[-1] + (qs[-1] - qs[-2]) * (u - us[-1]) / (us[-1] - us[-2])
        q, ok, _ = newton_at(problem, u, guess, max_iterations=50)
        if not ok:
            raise RuntimeError(f"displacement-controlled Newton failed at u = {u}")
        us.append(u)
        qs.append(q)
        out[u] = (q, problem.reaction(q, u))
    return out


def no_nan(branch):
    arrays = [branch.lam, branch.reaction, branch.arc_length, branch.states,
              *branch.energies.values()]
    return all(np.all(np.isfinite(a)) for a in arrays)
