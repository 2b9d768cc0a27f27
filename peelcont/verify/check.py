"""``verify_scene``: finite-difference checks of a scene's gradient and tangents.

At each state (the initial equilibrium, states of a traced or saved branch, the stress
states of :mod:`peelcont.verify.states`) four checks, each entry by entry:

* ``gradient``: the full residual R = ∂Π/∂u against central differences of the
  energy Π = Π_int + Π_c, over every nodal DOF (prescribed ones included);
* ``tangent``: every column of the banded full tangent against central differences
  of R, every row (entries outside the band must be zero);
* ``dR/dλ``: the engine's ∂R/∂λ against central differences in λ of the free
  residual R(q, λ);
* ``restriction``: the engine's free R and K against the full ones restricted.

The first two are done for the whole strip (``total``) and for the adhesion alone
(``adhesion``, the beam's stiffnesses set to zero), so that in a stiff strip, where
the beam dominates every column, an error of the adhesion is still measured on the
adhesion's own scale. The error measure, step choice and tolerance are those of
:mod:`peelcont.verify.finite_difference`.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np

from peelcont.verify.adapter import BranchInputError, ModelAdapter
from peelcont.verify.finite_difference import EntryError, column_check, full_checks
from peelcont.verify.options import VerifyOptions
from peelcont.verify.report import Check, StateReport, VerifyReport
from peelcont.verify.restriction import RESTRICTION_TOLERANCE, restriction_error
from peelcont.verify.states import State, dof_scales, exercised, state_from_u, stress_states

log = logging.getLogger(__name__)

PARTS = ("total", "adhesion")


def branch_stem(directory, scene_name: str) -> str:
    """The stem of the branch files in ``directory`` written by ``peelcont run``: the
    scene's name if its ``.npz`` is there, else the folder's only ``.npz``."""
    d = Path(directory)
    if not d.is_dir():
        raise BranchInputError(f"--branch {directory}: not a folder (expected the output "
                               "folder of `peelcont run`)")
    if (d / f"{scene_name}.npz").is_file():
        return scene_name
    found = sorted(p.stem for p in d.glob("*.npz"))
    if len(found) == 1:
        return found[0]
    what = "no .npz branch file" if not found else f"several branches ({', '.join(found)})"
    raise BranchInputError(f"--branch {directory}: {what}; expected {scene_name}.npz as "
                           "written by `peelcont run`")


def pick_points(n: int, points: int) -> list:
    """``points`` indices into ``n`` kept states, evenly spaced, ending at the last one
    and skipping the first (the initial state is checked anyway)."""
    if n <= 1 or points <= 0:
        return []
    idx = np.rint(np.linspace(0, n - 1, points + 1)[1:]).astype(int)
    return sorted(set(int(i) for i in idx if i > 0))


def verify_scene(scene, *, points=None, branch=None, options=None, on_start=None,
                 on_state=None):
    """Check a scene's gradient and tangents by finite differences.

    Parameters
    ----------
    scene : peelcont.scene.Scene or str
        A scene, or a built-in name or file for :func:`peelcont.scene.load_scene`.
    points : int, optional
        Branch states to check (overrides ``options.points``).
    branch : path, optional
        Output folder of ``peelcont run`` whose saved branch supplies the states;
        None: trace the branch (to snap-off) with the scene's settings.
    options : VerifyOptions, optional
    on_start : callable, optional
        Called with a one-line description of the run once the inputs are read (a bad
        ``branch`` raises before it).
    on_state : callable, optional
        Called with each :class:`StateReport` as soon as it is done.

    Returns
    -------
    VerifyReport

    Raises
    ------
    BranchInputError
        ``branch`` is not a folder with a branch of this scene.
    """
    import dataclasses

    from peelcont.scene import Scene, load_scene

    if not isinstance(scene, Scene):
        scene = load_scene(scene)
    options = options or VerifyOptions()
    if points is not None:
        options = dataclasses.replace(options, points=points)
    adapter = ModelAdapter(scene)
    view = adapter.view
    stem = branch_stem(branch, scene.name) if branch is not None else None

    source, short = "none", False
    if stem is not None:
        lam, qs, _ = adapter.load_branch(branch, stem)
        source = f"saved: {os.fspath(branch)}"
    if on_start is not None:
        on_start(f"verify {scene.name}: {view.n_dofs} DOFs ({view.free_dofs.size} free); "
                 f"central differences at η = {', '.join(f'{e:g}' for e in options.steps)} "
                 f"(times each DOF's size), tolerance {options.tolerance:g}; errors of the "
                 "total/adhesion part")
    states = []
    q0, lam0 = adapter.initial_state()
    states.append(State("initial", "initial", q0, lam0))
    if stem is None and options.points > 0:
        lam, qs, status, complete = adapter.trace_branch()
        source, short = f"traced: {status}", not complete
    if stem is not None or options.points > 0:
        for i in pick_points(len(lam), options.points):
            states.append(State(f"branch-{i}", "branch", qs[i], float(lam[i]), i))
    if options.stress:
        states += [state_from_u(view, name, u) for name, u in stress_states(view)]

    reports = []
    for st in states:
        rep = check_state(adapter, st, options)
        log.info("%s", rep.line())
        if on_state is not None:
            on_state(rep)
        reports.append(rep)
    return VerifyReport(scene.name, view.n_dofs, int(view.free_dofs.size), options.steps,
                        options.tolerance, source, reports, options.points, short)


def check_state(adapter, state, options) -> StateReport:
    """All checks at one state."""
    view = adapter.view
    tol = options.tolerance
    u0 = adapter.full_displacement(state.q, state.lam)
    ex = exercised(view, u0)
    base = {}
    for part in PARTS:
        ok, _, R, band, _ = adapter.assemble(u0, part)
        if not ok or not (np.all(np.isfinite(R)) and np.all(np.isfinite(band))):
            return StateReport(state.name, state.kind, state.lam, ex, [], admissible=False)
        base[part] = (R.copy(), band.copy())
    a = dof_scales(view)

    def evaluate(u):
        out = {}
        for part in PARTS:
            ok, _, R, _, _ = adapter.assemble(u, part)
            out[part] = R.copy() if ok else None
        return out

    def energy(u):
        pi_int, pi_c, ok = adapter.energies(u)
        if not (ok and np.isfinite(pi_int) and np.isfinite(pi_c)):
            return {part: None for part in PARTS}
        return {"total": pi_int + pi_c, "adhesion": pi_c}

    checks = []
    parts = full_checks(evaluate, energy, u0, base, a, options.steps, tol)
    for part in PARTS:
        pc = parts[part]
        checks.append(Check("gradient", part, pc.gradient, tol))
        w = pc.tangent
        outside = w.row >= 0 and w.column >= 0 and abs(w.row - w.column) > view.bandwidth
        checks.append(Check("tangent", part, pc.tangent, tol, outside_band=outside))

    # ∂R/∂λ of the engine's free system, against its residual differenced in λ
    free = view.free_dofs
    if view.driven >= 0:
        x_scale = float(a[view.driven])
    else:  # a load: λ a force, sized like the forces a natural displacement causes
        x_scale = parts["total"].gradient_scale / float(a[0])

    def residual(lam):
        if not adapter.admissible(state.q, lam):
            return None
        r = adapter.residual(state.q, lam)
        return r if np.all(np.isfinite(r)) else None

    dr = adapter.dR_dlam(state.q, state.lam)
    worst = column_check(residual, state.lam, dr, a[free], x_scale, options.steps)
    if worst.row >= 0:
        worst = EntryError(worst.error, int(free[worst.row]), -1, worst.step)
    checks.append(Check("dR/dλ", "free", worst, tol))

    # the engine's free system against the full one restricted
    R_full, band_full = base["total"]
    load_term = state.lam * dr if view.driven < 0 else 0.0
    worst = restriction_error(free, R_full, band_full, adapter.residual(state.q, state.lam),
                              adapter.free_tangent(state.q, state.lam), load_term, a,
                              parts["total"].gradient_scale)
    checks.append(Check("restriction", "free", worst, RESTRICTION_TOLERANCE))
    return StateReport(state.name, state.kind, state.lam, ex, checks)
