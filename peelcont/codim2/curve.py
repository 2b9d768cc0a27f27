"""Fold-curve continuation: a located fold followed in a second scene parameter.

The fold system (:mod:`~peelcont.codim2.fold_system`) has n + 1 equations in n + 2
unknowns X = (q, u, s); its solution set is a curve, followed by pseudo-arclength
continuation in the weighted norm

    ‖dX‖² = Σ (w_i dq_i)² / n + (du / U)² + ds²,

U the fold's u at the start and w the problem's norm weights over U (rotations × h), so
that u's relative change and the parameter's coordinate (ln p with ``log``) weigh alike.
Every Newton iteration is one bordered solve of width 2 with the banded LDLᵀ of K
(:func:`peelcont.linalg.solve_bordered`, which stays accurate where K is singular, i.e.
on the whole curve). After each accepted point the border c is reset to the point's null
vector, so the bordered matrix stays well conditioned along the curve.

Why a stepper of its own rather than the engine of peelcont.continuation: the engine
asks a problem for a *symmetric banded* tangent; the fold system's Jacobian has a dense
row (σ_q) and two dense columns (R_u, R_s) next to K. The algorithm is the same
(tangent predictor, Newton corrector on the arclength hyperplane, step control by the
Newton count and the turning angle); what differs is the bordered solve of width 2.

Points at requested parameter values (the sampled Table 1 branches) are located by
Newton at fixed s from the interpolated neighbours; the cusp by :mod:`.cusp`.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from peelcont.codim2.fold_system import FoldSystem
from peelcont.codim2.options import FoldCurveOptions
from peelcont.codim2.parameter import SceneParameter
from peelcont.linalg import lowest_eigenvalues, solve_bordered
from peelcont.model.problem import DETACHED_FRACTION

log = logging.getLogger(__name__)


@dataclass(eq=False)
class FoldPoint:
    """One located fold on the curve.

    Attributes
    ----------
    parameter : float
        The scene key's value p.
    u : float
        The fold's controlled displacement [nm].
    force : float
        The reaction P there [N/m].
    state : (n,) ndarray
        q at the fold.
    sigma : float
        The fold test function (≈ 0).
    residual_norm : float
        ‖R‖∞ at the point [N/m].
    eigenvalues : (k,) ndarray
        Lowest eigenvalues of K (the first ≈ 0).
    energy : float
        Π at the fold [nJ/m].
    initial_energy : float
        Π at the initial equilibrium of the same parameter value [nJ/m].
    dp_direction : float
        Sign and size of the tangent's parameter component (relative to its norm).
    located_at : str
        "step", "value" (a requested parameter value), "end" (an end of the range),
        "cusp" or "start".
    sheet : int
        Cusps passed from the start to this point: 0 on the starting fold (the
        snap-off fold), 1 on the fold it merges with at the first cusp, ...
    """

    parameter: float
    u: float
    force: float
    state: np.ndarray
    sigma: float
    residual_norm: float
    eigenvalues: np.ndarray
    energy: float
    initial_energy: float
    dp_direction: float
    located_at: str = "step"
    s: float = math.nan
    tangent: tuple = field(default=(), repr=False)
    null_vector: np.ndarray | None = field(default=None, repr=False)
    initial_state: np.ndarray | None = field(default=None, repr=False)
    sheet: int = 0

    @property
    def peeling_work(self) -> float:
        """Π(fold) − Π(initial equilibrium) [nJ/m], the energy identity (docs/theory.md §8)."""
        return self.energy - self.initial_energy

    def summary(self, key: str) -> dict:
        return {key: self.parameter, "u": self.u, "force": self.force,
                "peeling_work": self.peeling_work, "sigma": self.sigma,
                "residual_norm": self.residual_norm,
                "eigenvalues": [float(x) for x in self.eigenvalues],
                "located_at": self.located_at, "sheet": self.sheet}


@dataclass(eq=False)
class FoldCurve:
    """The result: points in order along the curve, cusps, status and costs."""

    key: str
    points: list
    cusps: list
    status: str
    message: str
    linearizations: int = 0
    evaluations: int = 0
    wall_time: float = 0.0

    @property
    def success(self) -> bool:
        return self.status == "finished"

    def arrays(self):
        """(p, u, force, peeling_work) as arrays, along the curve."""
        pts = self.points
        return (np.array([p.parameter for p in pts]), np.array([p.u for p in pts]),
                np.array([p.force for p in pts]), np.array([p.peeling_work for p in pts]))

    def at_values(self):
        """The points located at requested parameter values."""
        return [p for p in self.points if p.located_at == "value"]

    def summary(self) -> dict:
        return {"key": self.key, "status": self.status, "message": self.message,
                "points": [p.summary(self.key) for p in self.points],
                "cusps": [c.summary(self.key) for c in self.cusps],
                "linearizations": self.linearizations, "evaluations": self.evaluations,
                "wall_time": self.wall_time}


class FoldCurveStepper:
    """Follow the fold curve of ``param`` from the fold (q, u) at the scene's value.

    ``step()`` accepts one point (or ends the curve); ``status`` is "running",
    "finished" or "failed".
    """

    def __init__(self, param: SceneParameter, q, u, bounds, options=None, values=(),
                 direction: int = 1):
        self.param = param
        self.options = options or FoldCurveOptions()
        self.lo, self.hi = (param.to_coordinate(b) for b in bounds)
        self.values = sorted(param.to_coordinate(v) for v in values)
        prob = param.problem_at(param.value)
        self.U = abs(float(u)) or 1.0
        self.wq2 = (prob.norm_weights() / self.U) ** 2 / prob.size
        self.system = FoldSystem(param, self._null_vector(prob, q, u),
                                 self.options.fd_step)
        self.points, self.cusps = [], []
        self.status, self.message = "running", ""
        self.ds = self.options.step
        self._q0 = None
        self._t0 = time.perf_counter()
        s0 = param.to_coordinate(param.value)
        start = self._solve_fixed(np.asarray(q, float), float(u), s0)
        if start is None:
            self.status, self.message = "failed", "the start is not a located fold"
            return
        first_t = (np.zeros(prob.size), 0.0, float(direction))
        pt = self._point(start, s0, "start", (first_t, float(start[1])))
        if pt is None:
            self.status, self.message = "failed", "no tangent at the start"
            return
        self.points.append(pt)

    # --- pieces ---------------------------------------------------------------------------

    @staticmethod
    def _null_vector(prob, q, u):
        from peelcont.linalg.eigen import lowest_eigenpairs

        lin = prob.linearize(q, u)
        _, vec = lowest_eigenpairs(lin.tangent, 1)
        return vec[0]

    def _metric(self, u):
        """(wq², wu²) of the norm at a point of the curve with fold displacement u: the
        state and u relative to u there (see the module docstring)."""
        rel = (self.U / max(abs(u), 1e-3 * self.U)) ** 2
        return self.wq2 * rel, rel / self.U**2

    def _norm(self, u, dq, du, ds):
        wq2, wu2 = self._metric(u)
        return math.sqrt(float(wq2 @ (dq * dq)) + wu2 * du * du + ds * ds)

    def _row(self, u, t):
        """The arclength row ⟨t, ·⟩ of the norm at u: (n-vector, u entry, s entry)."""
        wq2, wu2 = self._metric(u)
        tq, tu, ts = t
        return wq2 * tq, wu2 * tu, ts

    def _tangent(self, ev, ref, u_ref, u_new):
        """Unit tangent (dq, du, ds) of the curve at ``ev``, oriented along ``ref``."""
        cq, cu, cs = self._row(u_ref, ref)
        B = np.column_stack([ev.R_u, ev.R_s])
        C = np.column_stack([ev.sigma_q, cq])
        E = np.array([[ev.sigma_u, ev.sigma_s], [cu, cs]])
        sol = solve_bordered(ev.fact, B, C, E, np.zeros(ev.R_u.size), np.array([0.0, 1.0]))
        if not sol.finite:
            return None
        dq, du, ds = sol.x, float(sol.y[0]), float(sol.y[1])
        nrm = self._norm(u_new, dq, du, ds)
        return dq / nrm, du / nrm, ds / nrm

    def _converged(self, ev, update):
        prob = ev.problem
        tol_r = max(self.options.newton_tolerance * prob.force_scale(), prob.residual_floor())
        return ev.residual_norm <= tol_r and update <= self.options.newton_tolerance

    def _solve_fixed(self, q, u, s):
        """Newton on (q, u) at fixed s; returns (q, u, evaluation) or None."""
        for _ in range(self.options.max_iterations + 4):
            ev = self.system.evaluate(q, u, s)
            if ev is None:
                return None
            sol = solve_bordered(ev.fact, ev.R_u, ev.sigma_q, ev.sigma_u, -ev.residual,
                                 -ev.sigma)
            if not sol.finite:
                return None
            dq, du = sol.x, float(sol.y[0])
            upd = self._norm(u, dq, du, 0.0)
            if self._converged(ev, upd):
                return q, u, ev
            q, u = q + dq, u + du
        return None

    def _correct(self, qp, up, sp, t, u_ref):
        """Newton on the arclength hyperplane through (qp, up, sp) normal to t (in the
        norm at ``u_ref``)."""
        cq, cu, cs = self._row(u_ref, t)
        q, u, s = qp.copy(), up, sp
        for _ in range(self.options.max_iterations):
            ev = self.system.evaluate(q, u, s)
            if ev is None:
                return None
            arc = float(cq @ (q - qp)) + cu * (u - up) + cs * (s - sp)
            B = np.column_stack([ev.R_u, ev.R_s])
            C = np.column_stack([ev.sigma_q, cq])
            E = np.array([[ev.sigma_u, ev.sigma_s], [cu, cs]])
            sol = solve_bordered(ev.fact, B, C, E, -ev.residual, np.array([-ev.sigma, -arc]))
            if not sol.finite:
                return None
            dq, du, ds = sol.x, float(sol.y[0]), float(sol.y[1])
            upd = self._norm(u_ref, dq, du, ds)
            if self._converged(ev, upd):
                return q, u, s, ev
            q, u, s = q + dq, u + du, s + ds
        return None

    def _initial_energy(self, prob):
        """Π at the initial equilibrium of this parameter value (Newton from the last)."""
        from peelcont.model.equilibrium import newton_at

        if self._q0 is None:
            q0, _ = prob.initial_state()
        else:
            q0, ok, _ = newton_at(prob, 0.0, self._q0)
            if not ok:
                q0, _ = prob.initial_state()
        self._q0 = q0
        lin = prob.linearize(q0, 0.0)
        self.system.linearizations += 1
        self._adhesion0 = float(lin.energies["adhesion"])
        return float(lin.energies["total"]), q0

    def _point(self, solved, s, where, ref):
        """The FoldPoint of a solved state; ``ref`` = (reference tangent, the u of its norm)."""
        q, u, ev = solved
        t = self._tangent(ev, ref[0], ref[1], float(u))
        if t is None:
            return None
        lin = ev.lin
        eig = lowest_eigenvalues(lin.tangent, self.options.n_eigenvalues)
        e0, q0 = self._initial_energy(ev.problem)
        return FoldPoint(self.param.from_coordinate(s), float(u), float(lin.reaction),
                         q.copy(), ev.sigma, ev.residual_norm, eig,
                         float(lin.energies["total"]), e0, float(t[2]), where, s, t,
                         ev.v, q0)

    # --- stepping -------------------------------------------------------------------------

    def step(self):
        """Accept one point of the curve, or end it."""
        if self.status != "running":
            return self.status
        opts = self.options
        last = self.points[-1]
        if len(self.points) >= opts.max_points:
            return self._end("finished", "max_points reached")
        tq, tu, ts = last.tangent
        while True:
            h = self.ds
            got = self._correct(last.state + h * tq, last.u + h * tu, last.s + h * ts,
                                last.tangent, last.u)
            pt = None
            if got is not None:
                q, u, s, ev = got
                pt = self._point((q, u, ev), s, "step", (last.tangent, last.u))
            if pt is not None:
                cq, cu, cs = self._row(last.u, last.tangent)
                nt = self._norm(last.u, *pt.tangent)
                cosang = (float(cq @ pt.tangent[0]) + cu * pt.tangent[1]
                          + cs * pt.tangent[2]) / nt
                if cosang >= math.cos(math.radians(opts.max_angle)):
                    break
            self.ds = h / 2
            if self.ds < opts.min_step:
                why = ("the fold system has no admissible solution ahead (the curve leaves "
                       "the domain)" if got is None else "the curve turns too sharply")
                return self._end("failed", f"step below min_step: {why}")
        self.system.set_border(pt.null_vector)
        if last.dp_direction * pt.dp_direction < 0:
            from peelcont.codim2.cusp import locate_cusp

            cusp = locate_cusp(self, last, pt)
            if cusp is not None:
                cusp.found_after = len(self.points) - 1
                cusp.point.sheet = len(self.cusps)
                self.cusps.append(cusp)
        extra = []
        for v in self.values + [b for b in (self.lo, self.hi) if b not in self.values]:
            if (last.s - v) * (pt.s - v) < 0:
                # a requested value or the end of the range crossed by this step: the
                # fold there, by Newton at fixed s from the interpolated neighbours
                a = (v - last.s) / (pt.s - last.s)
                solved = self._solve_fixed((1 - a) * last.state + a * pt.state,
                                           (1 - a) * last.u + a * pt.u, v)
                vp = None if solved is None else self._point(
                    solved, v, "value" if v in self.values else "end",
                    (last.tangent, last.u))
                if vp is not None:
                    extra.append(vp)
        extra.sort(key=lambda p: abs(p.s - last.s))
        for p in extra + [pt]:
            p.sheet = len(self.cusps) - (1 if self.cusps and self._before_cusp(p, last) else 0)
        inside = self.lo <= pt.s <= self.hi
        self.points.extend(extra + ([pt] if inside else []))
        self.ds = min(opts.max_step, 1.5 * h if h == self.ds else h)
        if not inside:
            return self._end("finished", "reached the end of the parameter range")
        if abs(ev.lin.energies["adhesion"]) <= DETACHED_FRACTION * abs(self._adhesion0):
            return self._end("finished", "the strip detaches at the fold")
        return self.status

    def _before_cusp(self, p, last):
        """Whether ``p`` (on the step from ``last`` in which the last cusp was found)
        lies before that cusp: its tangent's parameter component has last's sign."""
        return (self.cusps[-1].found_after == len(self.points) - 1
                and p.dp_direction * last.dp_direction > 0)

    def _end(self, status, message):
        self.status, self.message = status, message
        log.info("fold curve %s: %s (%d points)", status, message, len(self.points))
        return status

    def run(self) -> FoldCurve:
        while self.status == "running":
            self.step()
        return self.result()

    def result(self) -> FoldCurve:
        # points beyond the range are dropped except the bracketing last one
        return FoldCurve(self.param.key, self.points, self.cusps, self.status, self.message,
                         self.system.linearizations, self.system.evaluations,
                         time.perf_counter() - self._t0)


def continue_fold(scene, key: str, lo: float, hi: float, *, log_scale: bool = False,
                  values=(), options=None, start=None, both_directions: bool = True):
    """Follow the first snap-off fold of ``scene``'s branch in ``key`` over [lo, hi].

    Parameters
    ----------
    scene : Scene, str or None
        The scene (its value of ``key`` must lie in [lo, hi]).
    key : str
        A numeric scene key.
    lo, hi : float
        The range of the parameter.
    log_scale : bool
        Step in ln p.
    values : sequence of float
        Parameter values at which a fold is located exactly (e.g. sampled branches).
    options : FoldCurveOptions, optional
    start : (q, u), optional
        A located fold to start from; default: the snap-off point of the scene's branch
        (traced to it with ``stop = "snap-off"``).
    both_directions : bool
        Follow the curve from the start towards hi and towards lo, and join them.

    Returns
    -------
    FoldCurve
    """
    from peelcont.scene import load_scene

    scene = load_scene(scene)
    param = SceneParameter(scene, key, log_scale)
    if not lo <= param.value <= hi:
        raise ValueError(f"the scene's {key} = {param.value} is outside [{lo}, {hi}]")
    t0 = time.perf_counter()
    lin0 = 0
    if start is None:
        from peelcont.api import trace_scene

        traced = trace_scene(scene, options={"stop": "snap-off", "n_eigenvalues": 0},
                             plot=False)
        so = traced.branch.snap_off
        if so is None:
            return FoldCurve(key, [], [], "failed", "the scene's branch has no snap-off fold")
        start = (so.state, so.lam)
        lin0 = int(traced.branch.counters.linearizations)
    parts = []
    for direction in ((1, -1) if both_directions else (1,)):
        st = FoldCurveStepper(param, start[0], start[1], (lo, hi), options, values,
                              direction)
        parts.append(st.run())
    up = parts[0]
    points, cusps = list(up.points), list(up.cusps)
    status, message = up.status, up.message
    lins, evs = up.linearizations, up.evaluations
    if len(parts) > 1:
        down = parts[1]
        points = list(reversed(down.points[1:])) + points
        cusps = list(down.cusps) + cusps
        lins += down.linearizations
        evs += down.evaluations
        if down.status != "finished":
            status, message = down.status, f"towards lo: {down.message}"
    return FoldCurve(key, points, cusps, status, message, lins + lin0, evs,
                     time.perf_counter() - t0)
