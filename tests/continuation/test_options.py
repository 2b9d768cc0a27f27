"""Options are frozen, validated on construction, and round-trip through JSON."""

import dataclasses
import json
import math

import pytest

from peelcont.continuation import ContinuationOptions, OptionsError
from peelcont.errors import PeelcontError


def test_defaults_are_valid_and_frozen():
    o = ContinuationOptions()
    with pytest.raises(dataclasses.FrozenInstanceError):
        o.max_step = 1.0
    assert o.with_changes(max_step=1.0).max_step == 1.0


@pytest.mark.parametrize("changes,field", [
    ({"initial_step": 0.0}, "initial_step"),
    ({"min_step": 1.0, "max_step": 0.5, "initial_step": 1.0}, "min_step"),
    ({"max_lambda_step": -1.0}, "max_lambda_step"),
    ({"tolerance": 2.0}, "tolerance"),
    ({"tolerance": math.nan}, "tolerance"),
    ({"target_iterations": 20}, "target_iterations"),
    ({"max_steps": 0}, "max_steps"),
    ({"lambda_min": 5.0, "lambda_max": 1.0}, "lambda_min"),
    ({"stop": "never"}, "stop"),
    ({"bordered_solver": "cramer"}, "bordered_solver"),
    ({"factorization": "qr"}, "factorization"),
    ({"n_eigenvalues": -1}, "n_eigenvalues"),
    ({"max_retries": 2.5}, "max_retries"),
    ({"jump_factor": 0.0}, "jump_factor"),
    ({"max_angle": 4.0}, "max_angle"),
    ({"max_growth": 0.5}, "max_growth"),
    ({"checkpoint_every": 5}, "checkpoint_path"),
    ({"locate": ("fold", "cusp")}, "locate"),
    ({"stop": "snap-off", "locate": ("fold",)}, "stop"),
    ({"near_singular_ratio": 0.0}, "near_singular_ratio"),
    ({"minimum_tolerance": 0.0}, "minimum_tolerance"),
    ({"minimum_tolerance": 1.0}, "minimum_tolerance"),
    ({"initial_direction": 0}, "initial_direction"),
    ({"max_step": "big"}, "max_step"),
])
def test_invalid_options_name_the_field(changes, field):
    with pytest.raises(OptionsError, match=f"continuation.{field}") as info:
        ContinuationOptions(**changes)
    assert isinstance(info.value, PeelcontError) and isinstance(info.value, ValueError)


def test_replace_revalidates():
    with pytest.raises(OptionsError):
        dataclasses.replace(ContinuationOptions(), max_step=-1.0)


def test_dict_round_trip_through_json():
    o = ContinuationOptions(max_lambda_step=0.25, lambda_max=400.0, locate=("fold",),
                            checkpoint_every=3, checkpoint_path="x.npz")
    d = json.loads(json.dumps(o.to_dict(), allow_nan=False))
    assert ContinuationOptions.from_dict(d) == o
    assert ContinuationOptions.from_dict(ContinuationOptions().to_dict()) == ContinuationOptions()
    with pytest.raises(OptionsError, match="unknown"):
        ContinuationOptions.from_dict({"max_stpe": 1.0})


def test_integers_given_as_floats_and_initial_step_above_max():
    o = ContinuationOptions(max_steps=10.0, initial_step=3.0, max_step=1.0)
    assert o.max_steps == 10 and isinstance(o.max_steps, int)
