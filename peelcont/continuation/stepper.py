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
                                          NearSingularEvent, ReactionExtremumEvent,
                                          StabilityLossEvent, UserEvent, extremum_detection,
                                          minimum_detection)
from peelcont.continuation.options import ContinuationOptions
from peelcont.continuation.problem import validate_problem
from peelcont.continuation.pseudo_arclength import PseudoArclength, extrapolated_eigenvectors
from peelcont.continuation.pairs import Examination, examine
from peelcont.continuation.special_points import (LocationContext, LocationFailed, _bracketed,
                                                  locate_pair)
from peelcont.continuation.state import RECENT, ContinuationState, HeldExtremum
from peelcont.continuation.step_control import (can_refine, capped_step, cut, judge, measure,
                                                reaction_resolution, step_after)
from peelcont.continuation.work import segment_work

logger = logging.getLogger(__name__)

STATUSES = ("running", "finished", "failed", "interrupted")

#: A step whose special point could not be located is retried shorter this many times
#: before the point is accepted as only "bracketed".
MAX_REFINEMENTS = 4
#: How a bracketed fold of a possible (unresolved) fold pair's detail begins.
AMBIGUOUS_PAIR = "possible fold pair"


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
        The ``stop_reason`` of the event that ended the branch ("snap-off" for the first
        loss of stability under ``stop = "snap-off"``, "lambda_max", "lambda_min", a
        problem's or user's terminal event's kind), "max_steps", or "" while running /
        on failure.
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
        self._given_events = list(events)
        self._noise_memo = (None, 0.0)  # (point, its reaction noise): see _reaction_noise
        self._noise_hook = getattr(problem, "reaction_noise", None)
        # how far a detected reaction extremum may be held (HeldExtremum): only where the
        # problem's ripple rule judges extrema and says how far apart a pair can be
        span = getattr(problem, "ripple_span", None)
        self._hold_span = (float(span()) if span is not None and not
                           self.options.locate_ripples and getattr(problem, "ripple", None)
                           is not None else 0.0)
        #: whether the run writes checkpoints (:meth:`_checkpoint`)
        self._checkpointing = bool(self.options.checkpoint_path) and \
            self.options.checkpoint_every > 0
        self._build_events()
        self.state = _state if _state is not None else self._start()

    # --- construction -------------------------------------------------------------------

    def _build_events(self):
        """All events of the run, by role: built-in ones from ``options.locate``, the
        problem's own (``problem.events()``), the user's, and the λ bounds."""
        opts = self.options
        locate = opts.locate
        builtin = [cls() for kind, cls in (("fold", FoldEvent),
                                           ("branch-point", BranchPointEvent),
                                           ("reaction-extremum", ReactionExtremumEvent))
                   if kind in locate]
        problem_events = list(self.problem.events())
        seen = {id(e) for e in problem_events}
        own = [e if isinstance(e, Event) else UserEvent(e) for e in problem_events]
        user = [e if isinstance(e, Event) else UserEvent(e) for e in self._given_events
                if id(e) not in seen]
        bounds = [LambdaBoundEvent(b, d) for b, d in ((opts.lambda_max, +1),
                                                      (opts.lambda_min, -1))
                  if math.isfinite(b)]
        late = []
        if "snap-off" in locate:
            late.append(StabilityLossEvent("snap-off", terminal=opts.stop == "snap-off",
                                           tolerance=opts.location_tolerance))
        if "near-singular" in locate and opts.n_eigenvalues > 0:
            late.append(NearSingularEvent(opts.near_singular_ratio))
        events = builtin + user + own + bounds + late
        if opts.stop == "lambda_max":  # only the λ bounds end the branch
            events = [e for e in events if e.locate != "point"]
        self.events = events
        self._ends = [e for e in events if e.locate == "root" and e.terminal and e.ends_at_root]
        self._roots = [e for e in events if e.locate == "root" and e not in self._ends]
        # the λ bounds among the ends as one window: a step with both ends strictly inside
        # it crosses none of them, and only the other ends are asked (_special_points)
        lambda_ends = [e for e in self._ends if isinstance(e, LambdaBoundEvent)]
        self._lambda_window = (max((e.bound for e in lambda_ends if e.direction < 0),
                                   default=-math.inf),
                               min((e.bound for e in lambda_ends if e.direction > 0),
                                   default=math.inf))
        self._inner_ends = [e for e in self._ends if e not in lambda_ends]
        self._minima_events = [e for e in events if e.locate == "minimum"]
        self._conditions = [e for e in events if e.locate == "point"]
        self._fold_event = next((e for e in builtin if isinstance(e, FoldEvent)), None)
        self._branch_event = next((e for e in builtin if isinstance(e, BranchPointEvent)),
                                  None)
        self._stability_loss = next((e for e in late if isinstance(e, StabilityLossEvent)
                                     and e in events), None)
        #: events a hidden pair fired in the step being accepted (see _hidden_pair)
        self._pending_spent = []
        #: (held extremum, its special point, the counts of locating it) where the
        #: branch finished with it held (see _stop)
        self._held_located = None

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
        # the work of the control from the start: none without a reaction
        st.history.append(p0, 0.0 if math.isfinite(p0.reaction) else math.nan,
                          keep_state=True)
        st.initial_stable = p0.stable
        st.spent = [e.kind for e in self.events if e.once and not e.armed(p0)]
        if p0.stable and p0.eigenvalues.size:
            st.mu_max = float(p0.eigenvalues[0])
        if math.isfinite(p0.reaction):
            # the reaction is resolved relative to its largest value so far, never
            # relative to less than the floor from the force scale (scales.py): a reaction
            # at zero is not asked for relative accuracy
            st.reaction_scale = max(abs(float(p0.reaction)),
                                    self.algorithm.scales.reaction_floor)
        if not p0.stable:
            logger.info("the initial state is unstable (inertia %d)", p0.inertia)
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
        stepper = cls(problem, options, events=events, _state=state)
        if state.status == "finished":
            # a finished branch reports its held extremum as the run that saved it did
            stepper._locate_final_held()
        return stepper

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
        """The run's counters so far (each accepted step replaces them: read them again
        after stepping on)."""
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
        st = self.state  # (its fields, not the properties: this runs at every point)
        if st.status != "running":
            raise RuntimeError(f"step() on a stepper with status {st.status!r}")
        t0 = time.perf_counter()
        try:
            self._step_impl()
        finally:
            st.wall_time += time.perf_counter() - t0
        return st.recent[-1] if st.recent else None

    def _fail(self, local: Counters, message: str):
        st = self.state
        st.counters.add(local)
        st.status, st.message = "failed", message
        logger.warning("continuation failed after %d points: %s", st.n_points, message)
        self._checkpoint(force=True)

    def _step_impl(self):
        """Try steps from the current point, shorter after each rejection, until one is
        accepted (:meth:`_accept`) or the step falls below ``min_step`` or the retries run
        out (:meth:`_fail`)."""
        st, opts = self.state, self.options
        cur = st.current
        local = Counters.zero()
        trial = _Trial(h=st.next_step)
        for attempt in range(opts.max_retries + 1):
            if attempt:
                logger.debug("step rejected at lambda = %.10g: %s", cur.lam, trial.reason)
            h = capped_step(trial.h, cur.tl, self.algorithm.step_options)
            if h < opts.min_step:
                self._fail(local, f"step {h:.3g} below min_step = {opts.min_step:g} at "
                                  f"lambda = {cur.lam:.10g} ({_why_short(trial, h)})")
                return
            solved = self._try_step(cur, h, trial, local)
            if solved is not None:
                self._accept(cur, solved, local)
                return
            local.rejected_steps += 1
        self._fail(local, f"no acceptable step after {opts.max_retries} retries at "
                          f"lambda = {cur.lam:.10g}: {trial.reason}")

    def _try_step(self, cur, h: float, trial: "_Trial", local: Counters):
        """Solve the step of length h from ``cur`` and pass it through the guards and the
        location of its special points: the :class:`_Solved` step, or None with
        ``trial`` set to the reason and the step of the retry."""
        st, algo = self.state, self.algorithm
        # eigenpairs only once the step has passed the guards; a retry inside a step that
        # converged on the branch (rejected for resolution only) starts from the
        # interpolant of that step
        inside = trial.inside
        start = algo.interpolate(cur, inside, h) if inside is not None and h < inside.step \
            else None
        prev = st.recent[-2] if len(st.recent) >= 2 else None
        point, res = algo.solve_step(cur, h, h, local, n_eigenvalues=0, previous=prev,
                                     history=st.recent, start=start)
        if point is None:
            return trial.reject(res.reason, cut(h))
        m = measure(algo.metric, cur, point, h, st.reaction_scale,  # from cur's tangent
                    self._reaction_noise(cur, point))
        rejection = judge(m, h, self.algorithm.step_options)
        if rejection is not None:
            return trial.reject(rejection.reason, rejection.step,
                                point if rejection.on_branch else inside)
        if self.options.n_eigenvalues > 0:
            point = self._with_eigenpairs(point, res, h, local)
        ctx = LocationContext(algo, local, self.options)
        pair = self._fold_pair(cur, point, ctx, m.cosine)
        if pair is not None and pair.verdict == "pair":
            # two folds inside the step: retry up to the state between them, so that
            # each fold gets a step with a sign change of its own (pairs.py)
            local.fold_pairs += 1
            return trial.reject(f"fold pair inside the step: dlambda/ds changes sign at "
                                f"sigma = {pair.sigma:.6g} of {h:.6g}", pair.sigma, point)
        if (pair is not None and pair.verdict == "ambiguous" and self._may_refine(h, trial)
                and not self._ambiguity_persists()):
            trial.refinements += 1
            return trial.reject("refining: the interpolated dlambda/ds dips below zero "
                                "inside the step", cut(h), inside)
        found = self._special_points(cur, point, ctx)
        unresolved = [sp for sp in found.specials if not sp.located] if found.specials else ()
        if unresolved and self._may_refine(h, trial):
            # a special point that cannot be located in this step (two crossings, a jump
            # of the test function: an unresolved fold) → resolve it better
            trial.refinements += 1
            return trial.reject(f"refining: {unresolved[0].kind} {unresolved[0].detail}",
                                cut(h), inside)
        if pair is not None and pair.verdict == "ambiguous":
            persists = self._ambiguity_persists()
            why = (f"{AMBIGUOUS_PAIR}: the interpolated dlambda/ds dips below zero inside "
                   f"the step of {h:.3g} after {trial.refinements} refinements"
                   f"{' (as in the step before)' if persists else ''}, and the "
                   f"{pair.samples} branch states solved there keep its sign")
            logger.log(logging.DEBUG if persists else logging.WARNING,
                       "%s (lambda %.10g to %.10g)", why, cur.lam, point.lam)
            found.specials.append(_bracketed("fold", cur, point, why))
        return _Solved(point, h, m, found, ctx)

    def _may_refine(self, h: float, trial: "_Trial") -> bool:
        """Whether the step h may still be cut to resolve what it holds better."""
        return can_refine(h, self.options) and trial.refinements < MAX_REFINEMENTS

    def _ambiguity_persists(self) -> bool:
        """Whether the step that ended at the current point was accepted as a possible
        fold pair after its refinements (a bracketed fold, :data:`AMBIGUOUS_PAIR`). The
        next step is then not refined for the same doubt again: where the doubt comes
        from the tangents (dλ/ds at the ends inconsistent with the λ they reach, as on
        the stiffest strips, whose dλ/ds is at the rounding level of the tangent solve)
        refining cannot resolve it, and refining every step would shrink the steps to
        nothing before the branch gets anywhere."""
        sps = self.state.special_points
        last = sps[-1] if sps else None
        return (last is not None and last.kind == "fold" and last.status == "bracketed"
                and last.index == self.state.n_points - 2
                and last.detail.startswith(AMBIGUOUS_PAIR))

    def _fold_pair(self, cur, point, ctx, cosine):
        """:func:`~peelcont.continuation.pairs.examine` of the step (None when folds are
        not located or a re-solve inside the step failed: then ambiguous); ``cosine`` =
        ⟨t_cur, t_point⟩_W."""
        if self._fold_event is None:
            return None
        try:
            return examine(cur, point, ctx, cosine)
        except LocationFailed as exc:
            logger.debug("re-solving inside a suspected fold pair failed: %s", exc)
            return Examination("ambiguous")

    def _with_eigenpairs(self, point, res, h: float, local: Counters):
        """``point`` with its lowest eigenpairs (the caller asks only where the run has
        eigenvalues), warm-started from the extrapolated eigenvectors of the last
        points."""
        n = self.options.n_eigenvalues
        # from the corrector's factorization kept in ``res``: asked only once a step has
        # passed its guards, so a rejected step costs no eigensolve
        cur = self.state.recent[-1]
        point.eigenvalues, point.eigenvectors = self.algorithm.eigenpairs(
            res.ab, res.fact, n, extrapolated_eigenvectors(self.state.recent, h), local,
            second_guess=cur.eigenvectors if cur.eigenvectors.size else None)
        return point

    def _special_points(self, cur, new, ctx) -> "_Found":
        """Detect and locate the special points of the step cur → new: first the terminal
        roots (the earliest ends the branch inside the step), then the other root events
        on the (possibly shortened) step."""
        specials, end, end_event = [], new, None
        lo, hi = self._lambda_window
        ends = []
        for ev in (self._inner_ends if lo < cur.lam < hi and lo < new.lam < hi
                   else self._ends):
            if ev.crossed(cur, new):
                ends.append((ev, ev.find(cur, new, ctx, ())))
        if ends:
            end_event, sp = min(ends, key=lambda e: e[1].sigma)
            if sp.sigma > 0:
                end = sp.point
            if end_event.record:
                specials.append(sp)
        fired, ripples = [], 0
        st = self.state
        held, earlier = st.held, []
        if held is not None and (end_event is not None
                                 or abs(end.lam - held.detection.lam) > self._hold_span):
            earlier.append(self._locate_held(held, ctx))
            held = None
        for ev in self._roots:
            if ev.once and ev.kind in st.spent:
                continue
            if ev.crossed(cur, end):
                if isinstance(ev, ReactionExtremumEvent):
                    kind = ev.classify(cur, end)[0]
                    turn = extremum_detection(kind, cur, end, st.history)
                    ripple = self._ripple(turn)
                    if held is not None:
                        if ripple and self._pair_of_ripples(held.detection, turn):
                            ripples += 2
                            held = None
                            continue
                        earlier.append(self._locate_held(held, ctx))
                        held = None
                    if ripple:
                        ripples += 1
                        continue
                    if self._hold_span > 0 and end_event is None and not (
                            ev.terminal or ev.once):
                        held = HeldExtremum(st.n_points - 1, cur, end, turn)
                        continue
                specials.append(ev.find(cur, end, ctx, specials))
                fired.append(ev)
        return _Found(specials, end, end_event, fired, ripples, held, earlier)

    def _pair_of_ripples(self, first, second) -> bool:
        """Whether the held turn ``first`` and the next turn ``second`` (a ripple of
        ``first`` by the problem's rule) are a pair of ripples: ``first`` is the turn
        ``second`` was judged by, and is a ripple of ``second`` by the same rule (a
        maximum that may be the peak is never one)."""
        return first.lam == second.previous_lam and self._ripple(dataclasses.replace(
            first, previous_lam=second.lam, previous_value=second.value))

    def _locate_held(self, held: HeldExtremum, ctx):
        """The special point of a held reaction extremum, located on its step as it
        would have been when detected, with its index and work."""
        event = next(e for e in self._roots if isinstance(e, ReactionExtremumEvent))
        sp = event.find(held.a, held.b, ctx, [])
        sp.index = held.index
        sp.work = self.state.history.work[held.index] + segment_work(
            held.a, sp.point, sp.sigma, self.algorithm.metric, self.problem.control_kind)
        return sp

    def _reaction_noise(self, a, b) -> float:
        """The problem's rounding error of the reaction at the step's ends a and b
        together (``problem.reaction_noise``, optional; 0 without it). A step's end is
        the next step's start: the last end's is kept."""
        noise = self._noise_hook
        if noise is None:
            return 0.0
        memo = self._noise_memo
        at_a = memo[1] if memo[0] is a else float(noise(a))
        at_b = float(noise(b))
        self._noise_memo = (b, at_b)
        return at_a + at_b

    def _ripple(self, detection) -> bool:
        """Whether the problem's ripple rule (``problem.ripple``, none by default)
        classifies ``detection`` as a ripple of its discretization, to be counted and
        not located (``options.locate_ripples`` locates every one)."""
        rule = getattr(self.problem, "ripple", None)
        return rule is not None and not self.options.locate_ripples and bool(rule(detection))

    def _minima(self, cur, end, ctx) -> list:
        """Minimum events (near-singular points) around ``cur``: over the step before it
        and the step to ``end``."""
        st = self.state
        if len(st.recent) < 2:
            return []
        p0 = st.recent[-2]
        index = len(st.history) - 1  # of cur (st.n_points − 1)
        out = []
        for ev in self._minima_events:
            if ev.detected(p0, cur, end, st.mu_max):
                if self._ripple(minimum_detection(p0, cur, end, st.history)):
                    ctx.counters.ripple_minima += 1
                    continue
                sp = ev.find_minimum(p0, cur, end, ctx)
                found = [sp]
                if sp.evidence is not None:
                    found = self._hidden_pair(p0, cur, end, sp, ctx)
                elif not sp.located:
                    # ambiguous: the minimizer stopped before its bound (minimum_tolerance
                    # of the two steps), and a minimum near zero could hide a pair there
                    logger.warning("near-singular minimum at lambda = %.10g only bracketed "
                                   "(lowest eigenvalue %.3g, bracket %.3g in arc length: "
                                   "%s); a pair of folds inside the bracket is not ruled "
                                   "out", sp.lam, sp.eigenvalue, sp.precision, sp.detail)
                for p in found:
                    base = p0 if p.index < 0 else cur
                    p.work = st.history.work[index + p.index] + segment_work(
                        base, p.point, p.sigma, self.algorithm.metric,
                        self.problem.control_kind)
                    p.index = index + p.index
                    out.append(p)
        return out

    def _hidden_pair(self, p0, cur, end, sp, ctx) -> list:
        """The two roots of μ_0 (two folds or two branch points) in the step around a
        near-singular search whose interior state ``sp.evidence`` is not stable: both
        located with :func:`locate_pair`, and the first marked the snap-off point if
        the branch loses its stability there for the first time."""
        s, p = sp.evidence
        base, stop, sigma, rel = (p0, cur, cur.step + s, -1) if s < 0 else (cur, end, s, 0)
        pair = locate_pair((self._fold_event, self._branch_event), base, stop, sigma, p, ctx)
        logger.info("a pair of %s hidden inside the step at lambda = %.10g (inertia %d "
                    "inside, %d and %d at the ends)", pair[0].kind if pair else "roots",
                    base.lam, p.inertia, base.inertia, stop.inertia)
        if not pair:
            logger.warning("an interior state of the step at lambda = %.10g has inertia "
                           "%d, its ends %d and %d: reported as a bracketed point",
                           base.lam, p.inertia, base.inertia, stop.inertia)
            sp.status, sp.detail = "bracketed", "an interior state is not stable"
            pair = [sp]
        for q in pair:
            q.index = rel
            if not q.located:
                logger.warning("%s of a hidden pair only bracketed near lambda = %.10g: %s",
                               q.kind, q.lam, q.detail)
        loss = self._stability_loss
        if (loss is not None and base.inertia == 0 and p.inertia > 0 and pair
                and loss.kind not in self.state.spent):
            first = pair[0]
            snap = dataclasses.replace(first, kind=loss.kind, coincides_with=first.kind,
                                       order=first.arc_length, state=first.state.copy(),
                                       energies=dict(first.energies), detail="")
            pair = pair + [snap]
            self._pending_spent.append(loss)
        return pair

    def _accept(self, cur, solved: "_Solved", local: Counters):
        """Record the special points of an accepted step with their work, commit the point
        (:meth:`_commit`), then check the stop conditions."""
        st, algo = self.state, self.algorithm
        found, m = solved.found, solved.measure
        end = found.end
        kind = self.problem.control_kind
        w_cur = st.history.work[-1]
        index = st.n_points - 1  # of cur
        for sp in found.specials:
            sp.index = index
            sp.work = w_cur + segment_work(cur, sp.point, sp.sigma, algo.metric, kind)
        self._pending_spent = []
        local.ripple_extrema += found.ripples
        specials = (found.specials + self._minima(cur, end, solved.context)
                    if self._minima_events else found.specials)
        if found.earlier:
            specials = found.earlier + specials
        found.fired.extend(self._pending_spent)
        for sp in specials:
            sp.point = None  # done with it: a branch may have hundreds of special points
        if end is not solved.point:
            m = dataclasses.replace(m, reaction_error=reaction_resolution(
                algo.metric, cur, end, end.step, st.reaction_scale))
        c_end = m.cosine if end is solved.point else None  # ⟨t_cur, t_end⟩_W, if known
        work_end = w_cur + segment_work(cur, end, end.step, algo.metric, kind, c_end)
        local.steps += 1
        self._commit(end, work_end, specials, step_after(solved.h, end.newton_iterations, m,
                                                         algo.step_options),
                     found.fired, local, keep_state=found.end_event is not None,
                     held=found.held)
        self._stop(found, end)

    def _commit(self, end, work_end, specials, next_h, fired, local, keep_state, held):
        """Commit an accepted point. A Ctrl-C (KeyboardInterrupt) arriving inside the
        commit is undone before it propagates, so the state is never half-committed
        (cheaper than swapping the SIGINT handler at every point)."""
        st, opts = self.state, self.options
        n_before = len(st.history)  # (the new point's index)
        keep = keep_state or (n_before % opts.state_stride == 0)
        # (the counters and lists are replaced, never changed in place: the saved ones
        # are the state before the commit)
        saved = (st.special_points, st.recent, st.mu_max, st.next_step, st.reaction_scale,
                 st.counters, st.spent, st.held)
        try:
            st.history.append(end, work_end, keep_state=keep)
            if specials:
                st.special_points = _merged(st.special_points, specials)
            st.recent = (st.recent + [end])[-RECENT:]
            if end.eigenvalues.size and end.inertia == 0:  # (end.stable)
                st.mu_max = max(st.mu_max, float(end.eigenvalues[0]))
            st.next_step = next_h
            st.held = held
            if math.isfinite(end.reaction):
                st.reaction_scale = max(st.reaction_scale, abs(float(end.reaction)))
            st.counters = st.counters.plus(local)
            if fired:
                st.spent = st.spent + [ev.kind for ev in fired if ev.once]
        except KeyboardInterrupt:
            st.history.truncate(n_before)
            (st.special_points, st.recent, st.mu_max, st.next_step, st.reaction_scale,
             st.counters, st.spent, st.held) = saved
            raise

    def _stop(self, found: "_Found", end):
        """The stop conditions after a commit, first match wins: a terminal root that
        ended the step, a stop condition of the end point, a terminal event found in the
        step, ``max_steps``. A reaction extremum still held when the branch ends is
        located for the result (:meth:`_special_points_so_far`); the state keeps it
        held, so that a run resumed past ``max_steps`` goes on as one that never
        stopped."""
        st = self.state
        event = found.end_event
        if event is None:
            for ev in self._conditions:
                if ev(end) > 0:
                    event = ev
                    break
        if event is None and found.fired:
            event = next((ev for ev in found.fired if ev.terminal), None)
        if event is not None:
            done, message = event.stop_reason, event.message()
        elif st.counters.steps >= self.options.max_steps:
            done, message = "max_steps", "the maximum number of steps is reached"
        else:
            if self._checkpointing:
                self._checkpoint()
            return
        self._locate_final_held()
        st.status, st.stop_reason, st.message = "finished", done, message
        st.history.keep_state(st.n_points - 1, end.q)
        logger.info("continuation finished (%s) after %d points", done, st.n_points)
        self._checkpoint(force=True)

    def _locate_final_held(self):
        """Locate the reaction extremum still held where the branch ends, for the result
        only (the state keeps it held; its re-solves are counted with it)."""
        st = self.state
        if st.held is None:
            return
        spent = Counters.zero()
        ctx = LocationContext(self.algorithm, spent, self.options)
        sp = self._locate_held(st.held, ctx)
        sp.point = None
        self._held_located = (st.held, sp, spent)

    def _checkpoint(self, force: bool = False):
        opts = self.options
        if not self._checkpointing:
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

    def result(self):
        """The branch so far (a snapshot if still running), as the problem's
        post-processing ``problem.result`` makes it (a :class:`Branch` or a subclass)."""
        st = self.state
        h = st.history
        idx, states = h.take_states(int(self.problem.size))
        specials, counters = self._special_points_so_far()
        arrays = {name: np.array(getattr(h, name)) for name in h.SCALARS}
        arrays.update({name: np.array(getattr(h, name), dtype=np.int64) for name in h.INTS})
        branch = Branch(**arrays, energies={k: np.array(v) for k, v in h.energies.items()},
                        values={k: np.array(v) for k, v in h.values.items()},
                        lowest_eigenvalues=h.eigenvalue_matrix(),
                        special_points=specials, state_indices=idx,
                        states=states, status=st.status, message=st.message,
                        stop_reason=st.stop_reason,
                        counters=counters, wall_time=st.wall_time,
                        control_kind=self.problem.control_kind, options=self.options.to_dict())
        return self.problem.result(branch)

    def _special_points_so_far(self):
        """The special points of the branch so far and the run's counters, with a
        reaction extremum still held: located where the branch finished with it
        (:meth:`_stop`, its re-solves counted), else (a run that failed or was
        interrupted, or a snapshot of a running one) bracketed on its step."""
        st = self.state
        held = st.held
        counters = Counters(**st.counters.to_dict())
        if held is None:
            return list(st.special_points), counters
        located = self._held_located
        if located is not None and located[0] is held:
            sp = located[1]
            counters = counters.plus(located[2])
        else:
            sp = _bracketed(held.detection.kind, held.a, held.b,
                            "held: the branch ended before the next turn showed whether "
                            "it is a ripple")
            sp.index, sp.point = held.index, None
            sp.work = st.history.work[held.index + 1]
        return _merged(st.special_points, [sp]), counters


def _why_short(trial, h: float) -> str:
    """Why the step fell below ``min_step``: the last rejection, or, on the first try,
    what made the step that short."""
    if trial.reason:
        return f"last rejection: {trial.reason}"
    if h < trial.h:
        return (f"max_lambda_step caps the step along the tangent to {h:.3g} (the step "
                f"control proposed {trial.h:.3g})")
    return "the step control shrank it after the last accepted step"


@dataclass
class _Trial:
    """The retries of one step: the step to try, why the last try was rejected, the last
    solved end that lay on the branch, and the refinements spent."""

    h: float
    reason: str = ""
    inside: object = None
    refinements: int = 0

    def reject(self, reason: str, h: float, inside=None):
        self.reason, self.h, self.inside = reason, h, inside
        return None


@dataclass
class _Found:
    """The special points of a step, its end (shortened by a terminal root), the
    terminal root's event that ended it (or None), the root events that fired, the
    reaction extrema counted as ripples, the reaction extremum held after the step
    (:class:`~peelcont.continuation.state.HeldExtremum`, or None) and the held ones the
    step located (with their own indices)."""

    specials: list
    end: object
    end_event: object
    fired: list
    ripples: int
    held: object
    earlier: list


@dataclass
class _Solved:
    """An accepted step: the solved end, its length, measures and special points, and
    the location context of the step (its re-solves from ``cur``)."""

    point: object
    h: float
    measure: object
    found: _Found
    context: object


def _merged(points: list, new: list) -> list:
    """``sorted(points + new, key=sort_key)`` for ``points`` already sorted: a new list
    (the commit must leave the old one intact to undo it), with the new points inserted
    by bisection. Re-sorting the whole list at every accepted point cost O(n) key calls
    per point, O(n²) along a branch with hundreds of special points (E0/10: 0.86 million
    key calls). Inserting to the right of equal keys, in the order of ``new``, gives the
    stable sort's order."""
    if not new:
        return points
    out = list(points)
    for sp in new:
        bisect.insort_right(out, sp, key=_sort_key)
    return out


def _sort_key(sp):
    return sp.sort_key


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
        while stepper.state.status == "running":
            stepper.step()
            if progress is not None:
                progress(stepper.progress())
    except KeyboardInterrupt:
        if stepper is None:
            raise
        stepper.interrupt()
        logger.info("continuation interrupted after %d points", stepper.n_points)
    return stepper.result()
