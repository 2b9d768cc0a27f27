"""The stepper: the state machine of a continuation run, and the thin driver around it.

:class:`Stepper` owns a :class:`~peelcont.continuation.state.ContinuationState` and
advances it by one accepted point per :meth:`Stepper.step`:

1. cap the proposed step (``max_step``, Δλ cap) and run the corrector
   (:class:`~peelcont.continuation.pseudo_arclength.PseudoArclength`);
2. reject and retry shorter when Newton fails, an iterate leaves the problem's domain,
   the converged point is far from its predictor or the tangent turned too much (the
   branch-jump guards), or |Δλ| exceeds the cap; fail when the step would fall below
   ``min_step`` or the retries run out;
3. on acceptance, detect sign changes of the test functions over the step and locate
   the special points on the re-solved branch (:mod:`~peelcont.continuation.
   special_points`), a λ bound first (the branch then ends exactly there);
4. commit the point, its work increment and the special points; adapt the next step
   (:mod:`~peelcont.continuation.step_control`); check the stop conditions; write a
   checkpoint if one is due.

``status`` is "running" until the run is "finished" (a stop condition), "failed" (with
a message saying why) or "interrupted" (Ctrl-C in the driver). :func:`continuation` loops
``step()`` and returns the :class:`~peelcont.continuation.branch.Branch`; iterating a
stepper yields the accepted points.
"""

from __future__ import annotations

import bisect
import dataclasses
import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from peelcont.continuation.branch import Branch
from peelcont.continuation.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from peelcont.continuation.counters import Counters
from peelcont.continuation.events import (BranchPointEvent, Event, FoldEvent, LambdaBoundEvent,
                                          ReactionExtremumEvent, SnapOffEvent, UserEvent)
from peelcont.continuation.options import ContinuationOptions
from peelcont.continuation.problem import terminal_reason, validate_problem
from peelcont.continuation.pseudo_arclength import PseudoArclength, extrapolated_eigenvectors
from peelcont.continuation.special_points import (LocationContext, locate_minimum,
                                                  locate_root)
from peelcont.continuation.state import RECENT, ContinuationState
from peelcont.continuation.step_control import REJECT_FACTOR, capped_step, next_step
from peelcont.continuation.work import peeling_work, segment_work

logger = logging.getLogger(__name__)

STATUSES = ("running", "finished", "failed", "interrupted")

#: A step whose special point could not be located is retried shorter this many times
#: before the point is accepted as only "bracketed".
MAX_REFINEMENTS = 4


@dataclass(frozen=True)
class Progress:
    """What a progress callback receives after each accepted step (display only)."""

    index: int
    lam: float
    reaction: float
    arc_length: float
    stable: bool
    inertia: int
    step: float
    newton_iterations: int
    special_points: tuple
    status: str


class Stepper:
    """Pseudo-arclength continuation of ``problem``, one accepted point per ``step()``.

    Parameters
    ----------
    problem : Problem
        See :mod:`peelcont.continuation.problem`.
    options : ContinuationOptions, optional
    events : sequence of callables, optional
        Extra test functions ``f(point) -> float`` (attributes ``kind``, ``terminal``,
        ``direction`` optional) whose roots are located and recorded as special points.

    Attributes
    ----------
    status : str
        "running", "finished", "failed" or "interrupted".
    message : str
    stop_reason : str
        "snap-off", "lambda_max", "lambda_min", "max_steps", a terminal reason of the
        problem ("detached"), a terminal user event's kind, or "" while running / on
        failure.
    counters : Counters

    Examples
    --------
    >>> stepper = Stepper(problem, ContinuationOptions(max_lambda_step=0.25))  # doctest: +SKIP
    >>> for point in stepper:                                                  # doctest: +SKIP
    ...     print(point.lam, point.reaction, point.stable)
    >>> branch = stepper.result()                                              # doctest: +SKIP
    """

    def __init__(self, problem, options: ContinuationOptions | None = None, *, events=(),
                 _state: ContinuationState | None = None):
        validate_problem(problem)
        self.problem = problem
        self.options = options if options is not None else ContinuationOptions()
        self.algorithm = PseudoArclength(problem, self.options)
        self._user_events = [e if isinstance(e, Event) else UserEvent(e) for e in events]
        self._build_events()
        self.state = _state if _state is not None else self._start()

    # --- construction -------------------------------------------------------------------

    def _build_events(self):
        locate = self.options.locate
        self._events = []
        if "fold" in locate:
            self._events.append(FoldEvent())
        if "branch-point" in locate:
            self._events.append(BranchPointEvent())
        if "reaction-extremum" in locate:
            self._events.append(ReactionExtremumEvent())
        self._events += [e for e in self._user_events if not e.terminal]
        self._terminal_events = [e for e in self._user_events if e.terminal]
        if math.isfinite(self.options.lambda_max):
            self._terminal_events.append(LambdaBoundEvent(self.options.lambda_max, +1))
        if math.isfinite(self.options.lambda_min):
            self._terminal_events.append(LambdaBoundEvent(self.options.lambda_min, -1))
        self._snap_event = SnapOffEvent()

    def _start(self) -> ContinuationState:
        opts = self.options
        counters = Counters()
        t0 = time.perf_counter()
        try:
            p0 = self.algorithm.initial_point(counters, opts.n_eigenvalues)
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            logger.warning("continuation cannot start: %s", exc)
            return ContinuationState(recent=[], next_step=opts.initial_step, counters=counters,
                                     status="failed", message=f"initial state: {exc}",
                                     wall_time=time.perf_counter() - t0)
        st = ContinuationState(recent=[p0], next_step=opts.initial_step, counters=counters)
        st.history.append(p0, 0.0, keep_state=True)
        st.initial_stable = p0.stable
        st.snap_off_armed = p0.stable and "snap-off" in opts.locate
        if p0.stable and p0.eigenvalues.size:
            st.mu_max = float(p0.eigenvalues[0])
        st.reaction_scale = abs(float(p0.reaction))
        if not p0.stable:
            logger.info("the initial state is unstable (inertia %d): no snap-off point",
                        p0.inertia)
        if not opts.lambda_min <= p0.lam <= opts.lambda_max:
            st.status, st.stop_reason = "finished", "lambda bounds"
            st.message = f"the initial lambda = {p0.lam} is outside [lambda_min, lambda_max]"
        st.wall_time = time.perf_counter() - t0
        return st

    @classmethod
    def resume(cls, problem, path, options: ContinuationOptions | None = None, *, events=()):
        """A stepper restored from the checkpoint at ``path``.

        ``options`` default to the checkpoint's; if given, they may differ only in
        :attr:`ContinuationOptions.PATH_NEUTRAL` fields (stop conditions, checkpointing),
        so that the resumed path is the same. A run that had finished by ``max_steps`` or
        was interrupted runs on.
        """
        state, saved = load_checkpoint(path, problem)
        if options is None:
            options = saved
        else:
            a, b = saved.to_dict(), options.to_dict()
            changed = [k for k in a if a[k] != b[k] and k not in options.PATH_NEUTRAL]
            if changed:
                raise CheckpointError(f"options differ from the checkpoint's in "
                                      f"{', '.join(changed)}: the resumed branch would not be "
                                      f"the same")
        if state.status == "interrupted" or (state.status == "finished" and
                                             state.stop_reason == "max_steps" and
                                             state.counters.steps < options.max_steps):
            state.status, state.message, state.stop_reason = "running", "", ""
        return cls(problem, options, events=events, _state=state)

    # --- public state ---------------------------------------------------------------------

    @property
    def status(self) -> str:
        return self.state.status

    @property
    def message(self) -> str:
        return self.state.message

    @property
    def stop_reason(self) -> str:
        return self.state.stop_reason

    @property
    def counters(self) -> Counters:
        return self.state.counters

    @property
    def point(self):
        """The last accepted point (None if the run could not start)."""
        return self.state.recent[-1] if self.state.recent else None

    @property
    def n_points(self) -> int:
        return self.state.n_points

    def __iter__(self):
        while self.status == "running":
            yield self.step()

    def progress(self) -> Progress:
        p = self.point
        new = tuple(sp.kind for sp in self.state.special_points
                    if sp.index == self.n_points - 2)
        return Progress(index=self.n_points - 1, lam=p.lam, reaction=p.reaction,
                        arc_length=p.arc_length, stable=p.stable, inertia=p.inertia,
                        step=p.step, newton_iterations=p.newton_iterations,
                        special_points=new, status=self.status)

    # --- the state machine -----------------------------------------------------------------

    def step(self):
        """Advance by one accepted point (retrying shorter steps as needed).

        Returns the new point. On failure the status becomes "failed", the message says
        why, and the last accepted point is returned.

        Raises
        ------
        RuntimeError
            If the stepper is not running.
        """
        if self.status != "running":
            raise RuntimeError(f"step() on a stepper with status {self.status!r}")
        t0 = time.perf_counter()
        try:
            self._step_impl()
        finally:
            self.state.wall_time += time.perf_counter() - t0
        return self.point

    def _fail(self, local: Counters, message: str):
        st = self.state
        st.counters.add(local)
        st.status, st.message = "failed", message
        logger.warning("continuation failed after %d points: %s", st.n_points, message)
        self._checkpoint(force=True)

    def _step_impl(self):
        st, opts, algo = self.state, self.options, self.algorithm
        metric = algo.metric
        cur = st.current
        prev = st.recent[-2] if len(st.recent) >= 2 else None
        local = Counters()
        h = st.next_step
        reason = ""
        accepted = None
        refinements = 0
        inside = None  # the last converged, on-branch but rejected end of this step
        for attempt in range(opts.max_retries + 1):
            if attempt:
                logger.debug("step rejected at lambda = %.10g: %s", cur.lam, reason)
            h = capped_step(h, cur.tl, opts)
            if h < opts.min_step:
                self._fail(local, f"step {h:.3g} below min_step = {opts.min_step:g} at "
                                  f"lambda = {cur.lam:.10g} (last rejection: {reason})")
                return
            # eigenpairs only once the step has passed the guards below; a retry inside a
            # step that converged on the branch (rejected for resolution only) starts
            # from the interpolant of that step
            start = None if inside is None or not h < inside.step else \
                algo.interpolate(cur, inside, h)
            point, res = algo.solve_step(cur, h, h, local, n_eigenvalues=0, previous=prev,
                                         history=st.recent, start=start)
            if point is None:
                reason = res.reason
                local.rejected_steps += 1
                h *= REJECT_FACTOR
                continue
            qp, lp = algo.predict(cur, h)
            dist = metric.norm(point.q - qp, point.lam - lp)
            cosang = metric.inner(cur.tq, cur.tl, point.tq, point.tl)
            angle = math.acos(min(1.0, max(-1.0, cosang)))
            dlam = abs(point.lam - cur.lam)
            back = _backward_ratio(metric, cur, point)
            if dist > opts.jump_factor * h or not back <= opts.jump_factor:
                reason = (f"branch-jump guard: converged point {dist:.3g} from the predictor "
                          f"(step {h:.3g}), backward ratio {back:.3g}")
                local.rejected_steps += 1
                h *= REJECT_FACTOR
                continue
            if angle > opts.max_angle:
                reason = f"tangent turned by {angle:.3g} rad in one step"
                local.rejected_steps += 1
                h *= REJECT_FACTOR
                continue
            r_err = _reaction_resolution(metric, cur, point, h, st.reaction_scale, cosang)
            if r_err > opts.reaction_tolerance:
                reason = f"reaction unresolved: relative error {r_err:.3g} in one step"
                local.rejected_steps += 1
                inside = point
                h *= max(REJECT_FACTOR, 0.9 * (opts.reaction_tolerance / r_err) ** (1 / 3))
                continue
            if dlam > opts.max_lambda_step * (1.0 + 1e-12):
                reason = f"|dlambda| = {dlam:.6g} above max_lambda_step"
                local.rejected_steps += 1
                inside = point
                h *= min(REJECT_FACTOR * 1.9, 0.97 * opts.max_lambda_step / dlam)
                continue
            if opts.n_eigenvalues > 0:
                point = algo.add_eigenpairs(
                    point, res, opts.n_eigenvalues, extrapolated_eigenvectors(st.recent, h),
                    local, second_guess=cur.eigenvectors if cur.eigenvectors.size else None)
            found = self._special_points(cur, point, local)
            unresolved = [sp for sp in found[0] if not sp.located]
            if unresolved and refinements < MAX_REFINEMENTS and h * REJECT_FACTOR >= \
                    16 * opts.min_step:
                # a special point that cannot be located in this step (two crossings,
                # a jump of the test function: an unresolved fold) → resolve it better
                refinements += 1
                reason = f"refining: {unresolved[0].kind} {unresolved[0].detail}"
                local.rejected_steps += 1
                h *= REJECT_FACTOR
                continue
            accepted = point
            break
        if accepted is None:
            self._fail(local, f"no acceptable step after {opts.max_retries} retries at "
                              f"lambda = {cur.lam:.10g}: {reason}")
            return
        self._accept(cur, accepted, h, dist, angle, local, found, cosang)

    def _special_points(self, cur, new, local: Counters):
        """Detect and locate the special points of the step cur → new.

        Returns (specials, end, end_reason, snap): ``end`` is ``new`` or the located root
        of a terminal event (a λ bound) that ends the branch inside the step.
        """
        st, opts = self.state, self.options
        ctx = LocationContext(self.algorithm, local, opts)
        specials = []
        end_reason = ""
        # 1. terminal events (λ bounds, terminal user events): the earliest ends the branch
        ends = []
        for ev in self._terminal_events:
            if ev.crossed(cur, new):
                sp = locate_root(ev, cur, new, ctx)
                ends.append((sp.sigma, ev, sp))
        end = new
        if ends:
            sigma, ev, sp = min(ends, key=lambda e: e[0])
            if sp.sigma > 0:
                end = sp.point
            end_reason = ev.kind.replace("-", "_") if isinstance(ev, LambdaBoundEvent) \
                else ev.kind
            if ev.record:
                specials.append(sp)
        # 2. special points on the (possibly shortened) step
        for ev in self._events:
            if ev.crossed(cur, end):
                specials.append(locate_root(ev, cur, end, ctx))
        snap = None
        if st.snap_off_armed and self._snap_event.crossed(cur, end):
            snap = self._snap_off(cur, end, specials, ctx)
            specials.append(snap)
        return specials, end, end_reason, snap

    def _accept(self, cur, new, h, dist, angle, local: Counters, found, cosang=None):
        st, opts, algo = self.state, self.options, self.algorithm
        index = st.n_points - 1  # of cur
        specials, end, end_reason, snap = found
        ctx = LocationContext(algo, local, opts)
        kind = self.problem.control_kind
        w_cur = st.history.work[-1]
        for sp in specials:
            sp.index = index
            sp.work = w_cur + segment_work(cur, sp.point, sp.sigma, algo.metric, kind)
        # 3. near-singular point: a positive local minimum of μ_0 at cur
        if len(st.recent) >= 2 and "near-singular" in opts.locate and opts.n_eigenvalues > 0:
            sp = self._near_singular(st.recent[-2], cur, end, ctx)
            if sp is not None:
                base = st.recent[-2] if sp.index < 0 else cur
                sp.work = st.history.work[index + sp.index] + segment_work(
                    base, sp.point, sp.sigma, algo.metric, kind)
                sp.index = index + sp.index
                specials.append(sp)
        for sp in specials:
            sp.point = None  # done with it: a branch may have hundreds of special points
        # 4. commit (all or nothing with respect to Ctrl-C)
        c_end = cosang if end is new else None  # ⟨t_cur, t_end⟩_W, if already known
        work_end = w_cur + segment_work(cur, end, end.step, algo.metric, kind, c_end)
        i_new = st.n_points
        keep = (i_new % opts.state_stride == 0) or end_reason != ""
        next_h = next_step(h, end.newton_iterations, dist, angle, opts)
        r_err = _reaction_resolution(algo.metric, cur, end, end.step, st.reaction_scale,
                                     c_end)
        if r_err > 0:
            # the O(h³) error estimate: aim at half the tolerance next time
            next_h = min(next_h, h * max(0.5, (0.5 * opts.reaction_tolerance / r_err) ** (1 / 3)))
        local.steps += 1
        # Commit the point. A Ctrl-C (KeyboardInterrupt) arriving inside the commit is
        # undone before it propagates, so the state is never half-committed (cheaper
        # than swapping the SIGINT handler at every point).
        n_before = len(st.history)
        saved = (st.special_points, st.recent, st.mu_max, st.next_step, st.reaction_scale,
                 st.counters.copy(), st.snap_off_armed)
        try:
            st.history.append(end, work_end, keep_state=keep)
            st.special_points = _merged(st.special_points, specials)
            st.recent = (st.recent + [end])[-RECENT:]
            if end.stable and end.eigenvalues.size:
                st.mu_max = max(st.mu_max, float(end.eigenvalues[0]))
            st.next_step = next_h
            st.reaction_scale = max(st.reaction_scale, abs(float(end.reaction)))
            st.counters.add(local)
            if snap is not None:
                st.snap_off_armed = False
        except KeyboardInterrupt:
            st.history.truncate(n_before)
            (st.special_points, st.recent, st.mu_max, st.next_step, st.reaction_scale,
             st.counters, st.snap_off_armed) = saved
            raise
        # 5. stop conditions
        done = ""
        if end_reason:
            done = end_reason
        elif opts.stop != "lambda_max":
            t = terminal_reason(self.problem, end.q, end.lam, end)
            if t:
                done = str(t)
        if not done and opts.stop == "snap-off" and snap is not None:
            done = "snap-off"
        if not done and st.counters.steps >= opts.max_steps:
            done = "max_steps"
        if done:
            st.status, st.stop_reason = "finished", done
            st.message = _STOP_MESSAGES.get(done, f"the problem reports: {done}")
            st.history.keep_state(i_new, end.q)
            logger.info("continuation finished (%s) after %d points", done, st.n_points)
        self._checkpoint(force=bool(done))

    def _snap_off(self, cur, end, specials, ctx):
        """The first loss of stability in the step from cur to end.

        On a regular branch K_qq is singular only at folds and branch points (if K φ = 0
        then φᵀR_λ t_λ = 0: either t_λ = 0, a fold, or φᵀR_λ = 0 and [K R_λ] is rank
        deficient, a branch point). So when the inertia rises by one in a step that holds
        exactly one located fold or branch point, the snap-off point *is* that point and
        is recorded as such (same state, no extra solves). Otherwise it is located on its
        own as the root of the lowest eigenvalue of K_qq.
        """
        partners = [sp for sp in specials if sp.kind in ("fold", "branch-point")]
        if len(partners) == 1 and partners[0].located and end.inertia == cur.inertia + 1:
            sp = partners[0]
            return dataclasses.replace(sp, kind="snap-off", coincides_with=sp.kind,
                                       order=sp.arc_length, state=sp.state.copy(),
                                       energies=dict(sp.energies), detail="")
        snap = locate_root(self._snap_event, cur, end, ctx)
        tol = self.options.location_tolerance
        for sp in partners:
            if abs(sp.arc_length - snap.arc_length) <= 1e3 * tol + sp.precision + snap.precision:
                snap.coincides_with = sp.kind
                snap.order = sp.arc_length
                break
        return snap

    def _near_singular(self, p0, p1, p2, ctx):
        if not (p0.stable and p1.stable and p2.stable):
            return None
        if not (p0.eigenvalues.size and p1.eigenvalues.size and p2.eigenvalues.size):
            return None
        m0, m1, m2 = (float(p.eigenvalues[0]) for p in (p0, p1, p2))
        if not (m1 < m0 and m1 <= m2 and m1 > 0):
            return None
        ratio = self.options.near_singular_ratio
        if ratio is not None and m1 > ratio * max(self.state.mu_max, m0, m2):
            return None
        return locate_minimum(p0, p1, p2, ctx)

    def _checkpoint(self, force: bool = False):
        opts = self.options
        if not opts.checkpoint_path or opts.checkpoint_every <= 0:
            return
        if force or self.state.counters.steps % opts.checkpoint_every == 0:
            save_checkpoint(opts.checkpoint_path, self.state, opts, self.problem)

    def save_checkpoint(self, path=None):
        """Write the state now (to ``path`` or ``options.checkpoint_path``)."""
        path = path or self.options.checkpoint_path
        if not path:
            raise ValueError("no checkpoint path given")
        save_checkpoint(path, self.state, self.options, self.problem)

    def interrupt(self, message: str = "interrupted by the user"):
        """Mark the run interrupted (after Ctrl-C); the state is that of the last accepted
        point, and is checkpointed if checkpointing is on."""
        if self.status == "running":
            self.state.status, self.state.message = "interrupted", message
            self._checkpoint(force=True)

    # --- the result ------------------------------------------------------------------------

    def result(self) -> Branch:
        """The branch so far (a snapshot if still running)."""
        st = self.state
        h = st.history
        idx, states = h.take_states(int(self.problem.size))
        pw = peeling_work(h, st.special_points, self.problem.control_kind,
                          self.options.work_tolerance)
        return Branch(lam=np.array(h.lam), reaction=np.array(h.reaction),
                      arc_length=np.array(h.arc_length),
                      tangent_lambda=np.array(h.tangent_lambda),
                      reaction_rate=np.array(h.reaction_rate),
                      inertia=np.array(h.inertia, dtype=np.int64),
                      det_sign=np.array(h.det_sign, dtype=np.int64),
                      newton_iterations=np.array(h.newton_iterations, dtype=np.int64),
                      step=np.array(h.step), work=np.array(h.work),
                      energies={k: np.array(v) for k, v in h.energies.items()},
                      lowest_eigenvalues=h.eigenvalue_matrix(),
                      special_points=list(st.special_points), state_indices=idx,
                      states=states, status=st.status, message=st.message,
                      stop_reason=st.stop_reason, counters=Counters(**st.counters.to_dict()),
                      wall_time=st.wall_time, control_kind=self.problem.control_kind,
                      options=self.options.to_dict(), **pw)


def _merged(points: list, new: list) -> list:
    """``sorted(points + new, key=sort_key)`` for ``points`` already sorted: a new list
    (the commit must leave the old one intact to undo it), with the new points inserted
    by bisection. Re-sorting the whole list at every accepted point cost O(n) key calls
    per point, O(n²) along a branch with hundreds of special points (E0/10: 0.86 million
    calls, 0.17 s of a 6.5 s run; cProfile's per-call overhead had made it look like 0.7 s).
    Inserting to the right of equal keys, in the order of ``new``, gives the stable sort's
    order."""
    if not new:
        return points
    out = list(points)
    for sp in new:
        bisect.insort_right(out, sp, key=_sort_key)
    return out


def _sort_key(sp):
    return sp.sort_key


def _backward_ratio(metric, a, b) -> float:
    """d_b / h_b of the *backward* predictor from b along −t_b to a.

    The forward guard says b lies near a's tangent line; this one says a lies near b's
    (and behind it: h_b > 0). On a resolved smooth arc both ratios are ≈ κh/2. A step that
    jumped across a pair of folds onto a parallel part of the branch can pass the forward
    test and the tangent-turn test (the tangents at both ends are nearly parallel) but
    not this one. Returns inf if a is not behind b.
    """
    dq, dl = b.q - a.q, b.lam - a.lam
    hb = metric.inner(b.tq, b.tl, dq, dl)
    if not hb > 0:
        return math.inf
    rq, rl = dq - hb * b.tq, dl - hb * b.tl
    return metric.norm(rq, rl) / hb


def _reaction_resolution(metric, a, b, h: float, scale: float = 0.0, c=None) -> float:
    """Relative trapezoid error of ∫ P' dσ over the step a → b of pseudo-arclength h (see
    ``ContinuationOptions.reaction_tolerance``), relative to the larger of |P| at the ends
    and ``scale`` (the largest |P| so far, so that a reaction crossing zero is not asked
    for relative accuracy); 0 when the slopes are unknown. ``c`` is ⟨t_a, t_b⟩_W if the
    caller has it."""
    if h <= 0 or not (math.isfinite(a.reaction_rate) and math.isfinite(b.reaction_rate)):
        return 0.0
    c = metric.inner(a.tq, a.tl, b.tq, b.tl) if c is None else c
    c = c if c > 0 else 1.0
    err = abs(b.reaction - a.reaction - 0.5 * h * (a.reaction_rate + b.reaction_rate / c))
    scale = max(abs(a.reaction), abs(b.reaction), scale)
    return err / scale if scale > 0 else 0.0


_STOP_MESSAGES = {
    "snap-off": "the snap-off point (first loss of stability) is located",
    "lambda_max": "lambda reached lambda_max",
    "lambda_min": "lambda reached lambda_min",
    "max_steps": "the maximum number of steps is reached",
}


def continuation(problem, options: ContinuationOptions | None = None, *, progress=None,
                 events=(), resume=None) -> Branch:
    """Trace the equilibrium branch of ``problem`` from its initial state.

    Parameters
    ----------
    problem : Problem
    options : ContinuationOptions, optional
    progress : callable, optional
        Called with a :class:`Progress` after every accepted point (display only: the
        result does not depend on it).
    events : sequence of callables, optional
        Extra located test functions (see :class:`Stepper`).
    resume : str or Path, optional
        Continue from this checkpoint instead of starting afresh.

    Returns
    -------
    Branch
        Always; ``branch.status`` is "finished", "failed" or "interrupted" (Ctrl-C stops
        cleanly with the points accepted so far).
    """
    stepper = None
    try:
        stepper = (Stepper.resume(problem, resume, options, events=events) if resume
                   else Stepper(problem, options, events=events))
        while stepper.status == "running":
            stepper.step()
            if progress is not None:
                progress(stepper.progress())
    except KeyboardInterrupt:
        if stepper is None:
            raise
        stepper.interrupt()
        logger.info("continuation interrupted after %d points", stepper.n_points)
    return stepper.result()
