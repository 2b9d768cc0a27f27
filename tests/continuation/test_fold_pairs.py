"""Fold pairs inside one step (peelcont/continuation/pairs.py): what is always seen.

The close-fold cubic x³ − μx − λ has its folds at x = ∓√(μ/3), δ = 2√(μ/3) apart, with
λ*(x) = x³ − μx: the reference values are closed form."""

import logging
import math
from types import SimpleNamespace

import numpy as np
import pytest

import peelcont.continuation.stepper as stepper_module
from peelcont.continuation import ContinuationOptions, continuation
from peelcont.continuation.arclength import ArcLengthMetric
from peelcont.continuation.pairs import Examination, dip
from tests.problems.hard_cases import CloseFoldCubic

METRIC = ArcLengthMetric(np.ones(1), 1.0)


def _exact_point(x, mu):
    """A point of the cubic's branch with its exact unit tangent."""
    slope = 3 * x * x - mu
    n = math.hypot(1.0, slope)
    return SimpleNamespace(q=np.array([x]), lam=x ** 3 - mu * x, tq=np.array([1 / n]),
                           tl=slope / n)


#: (largest step h, in the cubic's unit length; smallest separation δ/h always seen):
#: the statement of docs/protocol.md ("Fold pairs inside one step").
DETECTED = ((0.05, 0.005), (0.1, 0.02), (0.2, 0.1))


@pytest.mark.parametrize("h_max, ratio", DETECTED)
def test_the_interpolant_sees_every_pair_of_the_stated_separation(h_max, ratio):
    """Every step of length h <= h_max (down to 1e-6) that holds both folds, at least
    5 % of h from its ends, anywhere in the step, with δ >= ratio·h, is suspected."""
    seen = 0
    for h in np.geomspace(1e-6, h_max, 40):
        d = ratio * h
        mu = 3 * (d / 2) ** 2
        for off in np.linspace(-0.45, 0.45, 37):
            xa = -h / 2 - off * h
            xb = xa + h
            if not (xa < -d / 2 - 0.05 * h and xb > d / 2 + 0.05 * h):
                continue
            a, b = _exact_point(xa, mu), _exact_point(xb, mu)
            s = METRIC.inner(a.tq, a.tl, b.q - a.q, b.lam - a.lam)
            pair = dip(METRIC, a, 0.0, a, s, b)
            assert pair is not None, (h, off)
            lo, hi = pair
            assert 0.0 < lo < hi < s
            seen += 1
    assert seen > 500


def test_no_pair_is_suspected_on_a_monotone_branch():
    """x³ + x − λ (μ = −1) has no fold: no step is suspected."""
    for h in np.geomspace(1e-4, 0.5, 20):
        for xa in np.linspace(-1, 1, 21):
            a, b = _exact_point(xa, -1.0), _exact_point(xa + h, -1.0)
            s = METRIC.inner(a.tq, a.tl, b.q - a.q, b.lam - a.lam)
            assert dip(METRIC, a, 0.0, a, s, b) is None


def _run(p, **changes):
    opts = {"lambda_max": p.lambda_max, "lambda_min": -math.inf,
            "max_lambda_step": math.inf, **changes}
    return continuation(p, ContinuationOptions(**opts))


def _check_folds(p, b, x_tol=1e-9, lam_tol=1e-8):
    """Folds at x* to x_tol (their location, 1e-10 in arc length, where x is the
    meaningful coordinate), at λ* to the Newton tolerance: a residual r of
    R = x³ − μx − λ is a shift of λ by r, and states are converged to
    ``tolerance`` · force scale = 1e-8."""
    folds = [sp for sp in b.special_points if sp.kind == "fold"]
    assert [sp.status for sp in folds] == ["located", "located"], b.special_points
    for sp, x in zip(folds, p.fold_x):
        assert sp.reaction == pytest.approx(x, abs=x_tol)
        assert sp.lam == pytest.approx(x ** 3 - p.mu * x, abs=lam_tol)
    snap = [sp for sp in b.special_points if sp.kind == "snap-off"]
    assert len(snap) == 1 and snap[0].reaction == pytest.approx(p.fold_x[0], abs=x_tol)
    assert b.status == "finished" and b.stop_reason == "lambda_max"


@pytest.mark.parametrize("mu", [1e-4, 1e-6])
def test_the_interpolant_alone_finds_pairs_closer_than_a_step(mu):
    """No eigenvalues (so no near-singular search): the pair is found by the cubic
    Hermite interpolant of λ and the retry up to the state between the folds."""
    p = CloseFoldCubic(mu)
    b = _run(p, n_eigenvalues=0)
    _check_folds(p, b)
    assert b.counters.fold_pairs >= 1
    # the step that held the pair was longer than the pair's separation
    assert max(np.diff(b.arc_length)) > 2 * math.sqrt(mu / 3)


def test_the_eigenvalue_evidence_finds_a_pair_the_interpolant_misses():
    """μ = 1e-8 (δ = 1.2e-4 against steps of ~0.1): the interpolant's error exceeds the
    dip, but the near-singular search solves a state between the folds with one
    negative eigenvalue; both folds are then located on the committed step. (Steps as
    long as a coarse reaction resolution allows, 3e-5: with a finer one they are short
    enough for the interpolant to see the pair itself.)"""
    p = CloseFoldCubic(1e-8)
    b0 = _run(p, n_eigenvalues=0, reaction_tolerance=3e-5)  # the interpolant alone
    assert b0.counters.fold_pairs == 0
    b = _run(p, reaction_tolerance=3e-5)  # three eigenvalues
    _check_folds(p, b)


def _ambiguous_from_zero_on(monkeypatch, caplog, max_steps):
    """The branch of x³ + x − λ (no folds at all) with every step examined ambiguous from
    the one that crosses x = 0 on: (branch, lengths of the examined steps). Every
    bracketed fold comes from the stub."""
    calls = []

    def examine(a, b, ctx, cosine=None):
        if a.q[0] < 0 < b.q[0] or calls:
            calls.append(b.step)
            return Examination("ambiguous", sigma=0.5 * b.step, samples=3)
        return Examination("none")

    monkeypatch.setattr(stepper_module, "examine", examine)
    with caplog.at_level(logging.WARNING, logger="peelcont.continuation.stepper"):
        b = _run(CloseFoldCubic(-1.0), max_steps=max_steps)
    return b, calls


def test_an_ambiguous_dip_is_refined_then_reported_bracketed_with_a_warning(
        monkeypatch, caplog):
    """A step whose examination stays ambiguous is cut (up to the refinements), then
    accepted with a bracketed fold and a warning: never silently dropped."""
    b, calls = _ambiguous_from_zero_on(monkeypatch, caplog, max_steps=60)
    bracketed = [sp for sp in b.special_points if sp.kind == "fold"]
    assert bracketed and all(sp.status == "bracketed" for sp in bracketed)
    assert "possible fold pair" in bracketed[0].detail
    assert any("possible fold pair" in r.getMessage() for r in caplog.records)
    # refined first: the steps examined shrank by halves before the first report
    assert calls[1] == pytest.approx(0.5 * calls[0])


def test_an_ambiguity_that_persists_is_refined_once_then_reported_step_by_step(
        monkeypatch, caplog):
    """Where every step from some point on stays ambiguous (on the stiffest strips the
    tangents' dλ/ds is at the rounding level of the tangent solve and does not fit the
    λ the steps reach), only the first such step is refined: the following ones are
    accepted at the length the step control gives them, each with its bracketed fold,
    and the warning is given once. Refining every one again cut each step by 16 while
    the step control only doubled it: the branch crawled and never got anywhere."""
    b, calls = _ambiguous_from_zero_on(monkeypatch, caplog, max_steps=400)
    assert b.status == "finished" and b.stop_reason == "lambda_max"
    folds = [sp for sp in b.special_points if sp.kind == "fold"]
    assert len(folds) >= 3 and all(sp.status == "bracketed" for sp in folds)
    assert "(as in the step before)" in folds[-1].detail
    # steps examined: each accepted one, and the refinements of the first only
    assert len(calls) == len(folds) + stepper_module.MAX_REFINEMENTS
    warned = [r for r in caplog.records if "possible fold pair" in r.getMessage()]
    assert len(warned) == 1
    # after the first report the steps grow back instead of shrinking
    first = min(sp.index for sp in folds)
    steps = np.diff(b.arc_length)[first + 1:]
    assert steps.size >= 2 and steps[-1] > 2 * steps[0]


def test_a_near_singular_minimum_left_bracketed_is_reported_with_a_warning(caplog):
    """A minimizer stopped before its bound (one iteration allowed) cannot rule out a
    pair inside its bracket: the minimum is reported bracketed, with a warning."""
    from tests.continuation.options_exact import exact_options
    from tests.problems.multi_fold import MultiFold

    p = MultiFold(alpha=0.9)  # positive minima k − α of K: near-singular points
    with caplog.at_level(logging.WARNING, logger="peelcont.continuation.stepper"):
        b = continuation(p, exact_options(lambda_max=p.lambda_max, max_step=0.2,
                                          n_eigenvalues=1, max_location_iterations=1))
    near = b.special("near-singular")
    assert near and all(sp.status == "bracketed" for sp in near)
    warned = [r for r in caplog.records if "only bracketed" in r.getMessage()]
    assert len(warned) == len(near)
