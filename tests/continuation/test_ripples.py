"""Ripples: detections a problem classifies as ripples of its discretization are counted,
not located (peelcont/continuation/events.py, docs/protocol.md), and
``locate_ripples`` locates them again.

The problem: one unknown x tied to λ, Π = ½ g(λ) (x − λ)² + F(λ), so that on the
path x = λ the reaction is P = F'(λ) = λ e^(1−λ) + a sin(2πλ/ℓ) (one smooth peak at
λ = 1 and, where the decay is slower than the ripple, an extremum every ℓ/2) and the
only eigenvalue is K = g(λ) = 1 + c cos(2πλ/ℓ), with a minimum at λ = ℓ/2 + kℓ.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from peelcont.continuation import ContinuationOptions, continuation
from peelcont.continuation.events import Detection, extremum_detection, minimum_detection
from peelcont.continuation.state import History
from tests.problems.base import DenseProblem

ELL, A, C = 0.5, 0.002, 0.3
K = 2 * math.pi / ELL


class Rippled(DenseProblem):
    size = 1
    bandwidth = 0

    def __init__(self, rule=True):
        super().__init__()
        self.q0 = np.array([0.0])
        self.rule = rule
        self.asked = []

    @staticmethod
    def g(lam):
        return 1 + C * math.cos(K * lam), -C * K * math.sin(K * lam), -C * K * K * math.cos(K * lam)

    @staticmethod
    def p(lam):
        return (lam * math.exp(1 - lam) + A * math.sin(K * lam),
                (1 - lam) * math.exp(1 - lam) + A * K * math.cos(K * lam))

    def energy(self, q, lam):
        g = self.g(lam)[0]
        big_f = -(lam + 1) * math.exp(1 - lam) - A / K * math.cos(K * lam)
        return 0.5 * g * (q[0] - lam) ** 2 + big_f

    def gradient(self, q, lam):
        return np.array([self.g(lam)[0] * (q[0] - lam)])

    def hessian(self, q, lam):
        return np.array([[self.g(lam)[0]]])

    def dR_dlam(self, q, lam):
        g, dg, _ = self.g(lam)
        return np.array([dg * (q[0] - lam) - g])

    def reaction(self, q, lam):
        g, dg, _ = self.g(lam)
        d = q[0] - lam
        return 0.5 * dg * d * d - g * d + self.p(lam)[0]

    def reaction_gradient(self, q, lam):
        g, dg, ddg = self.g(lam)
        d = q[0] - lam
        return (np.array([dg * d - g]),
                0.5 * ddg * d * d - 2 * dg * d + g + self.p(lam)[1])

    def ripple(self, detection):
        """The test's rule: a turn whose previous one is at most 1.5 ℓ before it."""
        self.asked.append(detection)
        return self.rule and abs(detection.lam - detection.previous_lam) <= 1.5 * ELL


OPTIONS = dict(max_lambda_step=0.02, lambda_max=10.0, n_eigenvalues=1,
               near_singular_ratio=None, stop="lambda_max")


def _run(locate_ripples):
    problem = Rippled()
    branch = continuation(problem, ContinuationOptions(locate_ripples=locate_ripples,
                                                       **OPTIONS))
    assert branch.status == "finished", branch.message
    return problem, branch


def _kinds(branch, kind):
    return [sp for sp in branch.special_points if sp.kind == kind]


def test_ripples_are_counted_not_located_and_the_option_locates_them():
    p_all, every = _run(True)
    p_new, counted = _run(False)
    # the same accepted points: locating changes nothing of the stepping
    np.testing.assert_array_equal(every.lam, counted.lam)
    maxima = _kinds(every, "reaction-max")
    minima = _kinds(every, "reaction-min")
    lows = _kinds(every, "near-singular")
    # the closed form: the peak at λ = 1 and ripple extrema (≈ 2 per ℓ) further on,
    # an eigenvalue minimum at every λ = ℓ/2 + kℓ (20 below λ = 10)
    assert maxima[0].lam == pytest.approx(1.0, abs=0.05)
    assert len(maxima) + len(minima) >= 10
    assert [sp.lam for sp in lows] == pytest.approx([ELL / 2 + k * ELL for k in range(20)],
                                                   abs=1e-6)
    # with the rule: the peak and the first of each ripple train located, the rest counted
    c = counted.counters
    assert [sp.lam for sp in _kinds(counted, "near-singular")] == [lows[0].lam]
    assert c.ripple_minima == len(lows) - 1
    located = _kinds(counted, "reaction-max") + _kinds(counted, "reaction-min")
    assert len(located) == 2 and located[0].lam == maxima[0].lam
    assert located[0].reaction == maxima[0].reaction
    assert c.ripple_extrema == len(maxima) + len(minima) - 2
    assert c.location_solves < every.counters.location_solves / 3
    assert every.counters.ripple_extrema == every.counters.ripple_minima == 0
    # the rule is not consulted when every ripple is to be located
    assert p_all.asked == [] and len(p_new.asked) == c.ripple_extrema + c.ripple_minima + 3


class _Point:
    def __init__(self, lam, reaction, mu=1.0):
        self.lam, self.reaction = lam, reaction
        self.eigenvalues = np.array([mu])


def _history(lams, reactions, mus=None):
    h = History()
    for i, (lam, r) in enumerate(zip(lams, reactions)):
        h.lam.append(lam)
        h.reaction.append(r)
        h.eigenvalues.append(np.array([1.0 if mus is None else mus[i]]))
    return h


def test_detection_of_an_extremum_names_the_previous_turn_and_the_top_before_the_step():
    # reaction: up to 3 at λ = 2, down to 1 at λ = 4, up again: the step 5 → 6 holds a max
    lams = [0, 1, 2, 3, 4, 5]
    react = [0.0, 2.0, 3.0, 2.0, 1.0, 1.5]
    d = extremum_detection("reaction-max", _Point(5, 1.5), _Point(6, 1.4),
                           _history(lams, react))
    assert isinstance(d, Detection)
    assert (d.kind, d.lam, d.value, d.neighbours) == ("reaction-max", 5.0, 1.5, (1.4,))
    assert (d.previous_lam, d.previous_value) == (4.0, 1.0)  # the minimum before
    assert d.reaction_max == 3.0  # the step's start (1.5) excluded
    # the more extreme end is the step's end when it is higher
    d = extremum_detection("reaction-max", _Point(5, 1.5), _Point(6, 1.6),
                           _history(lams, react))
    assert (d.lam, d.value) == (6.0, 1.6)


def test_detection_without_a_previous_turn_has_nan():
    d = extremum_detection("reaction-max", _Point(2, 2.0), _Point(3, 1.0),
                           _history([0, 1, 2], [0.0, 1.0, 2.0]))
    assert math.isnan(d.previous_lam) and math.isnan(d.previous_value)


def test_detection_of_a_minimum_finds_the_previous_discrete_minimum():
    lams = [0, 1, 2, 3, 4]
    mus = [5.0, 2.0, 4.0, 3.5, 3.0]
    d = minimum_detection(_Point(3, 0.0, 3.5), _Point(4, 0.0, 3.0), _Point(5, 0.0, 3.2),
                          _history(lams, [0.0] * 5, mus))
    assert (d.kind, d.value, d.neighbours) == ("near-singular", 3.0, (3.5, 3.2))
    assert (d.previous_lam, d.previous_value) == (1.0, 2.0)


class RippledSpan(Rippled):
    """:class:`Rippled` with a ``ripple_span`` (its rule's 1.5 ℓ): a detected extremum is
    held until the next turn shows whether the two are a pair of ripples."""

    def ripple_span(self):
        return 1.5 * ELL


def _held_run(**changes):
    problem = RippledSpan()
    branch = continuation(problem, ContinuationOptions(**{**OPTIONS, **changes}))
    return problem, branch


def test_the_first_turn_of_a_pair_of_ripples_is_held_and_counted_not_located():
    _, every = _run(True)
    _, judged = _run(False)  # each turn judged at once: the train's first is located
    problem, held = _held_run()
    assert held.status == "finished", held.message
    np.testing.assert_array_equal(every.lam, held.lam)  # the stepping is the same
    extrema = _kinds(every, "reaction-max") + _kinds(every, "reaction-min")
    located = _kinds(held, "reaction-max") + _kinds(held, "reaction-min")
    # only the peak is located (it is held, and passes its span with no turn near),
    # the same special point as when located at once
    peak = _kinds(every, "reaction-max")[0]
    assert len(located) == 1 and located[0].status == "located"
    assert (located[0].kind, located[0].lam, located[0].reaction) == (
        peak.kind, peak.lam, peak.reaction)
    assert located[0].index == peak.index and located[0].work == peak.work
    assert held.counters.ripple_extrema == len(extrema) - 1
    assert held.counters.location_solves < judged.counters.location_solves
    # each pair asks the rule once more, with the second turn as the first's previous
    assert len(problem.asked) > len(extrema)


def _first_train_turn(every):
    """The first reaction extremum after the peak (the first of the ripple train)."""
    return sorted(_kinds(every, "reaction-max")[1:] + _kinds(every, "reaction-min"),
                  key=lambda sp: sp.lam)[0]


@pytest.mark.parametrize("how", ["lambda_max", "max_steps"])
def test_an_extremum_held_when_the_branch_ends_is_located(how):
    _, every = _run(True)
    first = _first_train_turn(every)
    # end the branch one step after the step that holds it: before its pair comes
    end = every.lam[first.index + 2]
    changes = ({"lambda_max": float(end)} if how == "lambda_max"
               else {"max_steps": first.index + 2, "stop": "lambda_max"})
    _, branch = _held_run(**changes)
    assert branch.status == "finished", branch.message
    sps = [sp for sp in branch.special_points if sp.kind == first.kind]
    mine = [sp for sp in sps if abs(sp.lam - first.lam) < 1e-9]
    assert len(mine) == 1 and mine[0].status == "located"
    assert mine[0].reaction == first.reaction and mine[0].index == first.index


def test_a_finished_checkpoint_with_an_extremum_held_reports_it_located(tmp_path):
    from peelcont.continuation import Stepper

    _, every = _run(True)
    first = _first_train_turn(every)
    # max_steps ends the branch while it is held (an end event would locate it on the
    # step that ends the branch)
    path = tmp_path / "finished.npz"
    options = ContinuationOptions(**{**OPTIONS, "max_steps": first.index + 2,
                                     "checkpoint_every": 1000, "checkpoint_path": str(path)})
    stepper = Stepper(RippledSpan(), options)
    while stepper.state.status == "running":
        stepper.step()
    assert stepper.state.held is not None  # the state keeps it held
    ran = stepper.result()
    resumed = Stepper.resume(RippledSpan(), path)
    assert resumed.status == "finished" and resumed.stop_reason == ran.stop_reason
    back = resumed.result()
    mine = [sp for sp in back.special_points if sp.index == first.index]
    assert [sp.status for sp in mine] == ["located"]
    assert [(sp.kind, sp.lam, sp.reaction, sp.index, sp.work) for sp in back.special_points] \
        == [(sp.kind, sp.lam, sp.reaction, sp.index, sp.work) for sp in ran.special_points]
    assert back.counters.location_solves == ran.counters.location_solves


def test_a_checkpoint_with_an_extremum_held_resumes_as_the_run_that_never_stopped(tmp_path):
    from peelcont.continuation import Stepper

    _, straight = _held_run()
    options = ContinuationOptions(**OPTIONS)
    stepper = Stepper(RippledSpan(), options)
    while stepper.state.held is None or stepper.state.held.detection.kind == "reaction-max" and \
            stepper.state.held.detection.lam < 1.5:
        stepper.step()
    held = stepper.state.held
    # a snapshot shows it bracketed on its step
    snap = [sp for sp in stepper.result().special_points if sp.index == held.index]
    assert [sp.status for sp in snap] == ["bracketed"] and "held" in snap[0].detail
    path = tmp_path / "held.npz"
    stepper.save_checkpoint(path)
    resumed = Stepper.resume(RippledSpan(), path)
    assert resumed.state.held.detection == held.detection
    np.testing.assert_array_equal(resumed.state.held.b.q, held.b.q)
    while resumed.state.status == "running":
        resumed.step()
    branch = resumed.result()
    np.testing.assert_array_equal(branch.lam, straight.lam)
    assert [(sp.kind, sp.lam, sp.reaction) for sp in branch.special_points] == \
        [(sp.kind, sp.lam, sp.reaction) for sp in straight.special_points]
    assert branch.counters.ripple_extrema == straight.counters.ripple_extrema
    assert branch.counters.location_solves == straight.counters.location_solves
