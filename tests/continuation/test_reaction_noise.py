"""The reaction's rounding floor (``problem.reaction_noise``): the step control does not
ask to resolve the reaction finer than its rounding (peelcont/continuation/step_control.py)."""

from __future__ import annotations

import math

import pytest

from peelcont.continuation import ContinuationOptions, continuation
from peelcont.continuation.step_control import NOISE_FACTOR, StepMeasure, judge
from tests.continuation.test_ripples import Rippled

NOISE = 1e-6


def _measure(error, noise):
    return StepMeasure(distance=0.0, cosine=1.0, angle=0.0, backward=0.0, dlam=0.01,
                       reaction_error=error, reaction_noise=noise)


def test_the_reaction_guard_allows_the_rounding_of_both_ends():
    options = ContinuationOptions(reaction_tolerance=3e-6)
    assert "reaction unresolved" in judge(_measure(1e-5, 0.0), 0.1, options).reason
    assert judge(_measure(1e-5, 1e-5 / NOISE_FACTOR), 0.1, options) is None
    assert judge(_measure(3e-6, 0.0), 0.1, options) is None


class Noisy(Rippled):
    """The smooth reaction λ e^(1−λ) (K = 1) from λ = 0.5, with a deterministic error of
    up to NOISE (a stand-in for rounding: it does not shrink with the step), and
    optionally the hook that says so."""

    lam0 = 0.5

    def __init__(self, hook):
        super().__init__(rule=False)
        self.q0[0] = self.lam0
        if hook:
            self.reaction_noise = lambda point: NOISE

    @staticmethod
    def g(lam):
        return 1.0, 0.0, 0.0

    @staticmethod
    def p(lam):
        return lam * math.exp(1 - lam), (1 - lam) * math.exp(1 - lam)

    def reaction(self, q, lam):
        return super().reaction(q, lam) + NOISE * math.sin(1e7 * lam)


def _run(hook):
    options = ContinuationOptions(max_lambda_step=0.05, lambda_max=4.0, n_eigenvalues=0,
                                  stop="lambda_max", reaction_tolerance=1e-7,
                                  locate=("fold",))
    return continuation(Noisy(hook), options)


def test_a_reaction_with_rounding_is_not_resolved_below_it():
    stated = _run(True)
    assert stated.status == "finished" and stated.lam[-1] == pytest.approx(4.0)
    unstated = _run(False)
    # asked to resolve the error itself, the run shortens its steps to no avail
    assert unstated.status == "failed" and "reaction unresolved" in unstated.message
