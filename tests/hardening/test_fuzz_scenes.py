"""Fuzzing the scene input (issue 17): valid scenes never crash, invalid ones are one line.

Valid scenes are drawn key by key from the schema's ranges (tests/hardening/strategies),
with tiny meshes and few steps so that the default suite stays bounded; the ``slow``
hypothesis profile draws many more. A run either gives finite numbers or reports a
numerical failure (status "failed" and a message); the analytic limits are finite or
null (a limit that does not exist for the geometry) and never leak a floating-point
warning. Invalid values give exit 2 and one ``peelcont: error: --set KEY...`` line from
every command that reads a scene, and ``run`` leaves no folder.
"""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from peelcont.cli import main
from peelcont.errors import PeelcontError
from peelcont.scene import load_scene
from tests.hardening.strategies import examples, invalid_override, valid_overrides


def _finite(values):
    return all(v is None or (isinstance(v, (int, float)) and math.isfinite(v))
               for v in values)


@settings(max_examples=examples(40))
@given(overrides=valid_overrides(physics_only=True))
def test_analytic_limits_of_valid_scenes_are_finite_or_null(overrides):
    from peelcont.analytic import reference_values

    scene = load_scene("gecko", overrides)
    with warnings.catch_warnings(), np.errstate(over="raise", invalid="raise", divide="raise"):
        warnings.simplefilter("error", RuntimeWarning)  # an overflow warning fails here
        values = reference_values(scene)
    cleaned = {k: (None if isinstance(v, float) and math.isnan(v) else v)
               for k, v in values.items()}
    assert _finite(cleaned.values()), {k: v for k, v in cleaned.items() if not _finite([v])}


@settings(max_examples=examples(6))
@given(overrides=valid_overrides())
def test_valid_scenes_run_to_finite_results_or_a_clear_failure(overrides, tmp_path_factory):
    import peelcont

    try:
        branch = peelcont.trace("gecko", overrides)
    except PeelcontError as exc:  # a rejection of the scene by the model: one line
        assert "\n" not in str(exc) and str(exc)
        return
    assert branch.status in ("finished", "failed", "running")
    if branch.status == "failed":
        assert isinstance(branch.message, str) and branch.message
    for name in ("lam", "reaction", "arc_length"):
        assert np.all(np.isfinite(getattr(branch, name))), name
    for e in branch.energies.values():
        assert np.all(np.isfinite(e))
    if branch.states.size:
        assert np.all(np.isfinite(branch.states))
    summary = branch.summary()
    json.dumps(summary, allow_nan=False)  # finite or null, never NaN


def _one_line_error(capsys, rc, path):
    out, err = capsys.readouterr()
    assert rc == 2, (rc, out, err)
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"peelcont: error: --set {path}"), err
    assert "Traceback" not in err


@settings(max_examples=examples(60))
@given(bad=invalid_override(), command=st.sampled_from(["check", "analytic", "show-scene"]))
def test_invalid_values_are_one_line_for_every_command(bad, command, capsys):
    path, override = bad
    rc = main([command, "gecko", "--set", override])
    _one_line_error(capsys, rc, path)


@settings(max_examples=examples(15))
@given(bad=invalid_override())
def test_invalid_values_in_run_leave_no_folder(bad, capsys, tmp_path_factory, monkeypatch):
    path, override = bad
    where = tmp_path_factory.mktemp("run")
    monkeypatch.chdir(where)
    rc = main(["run", "gecko", "--set", override])
    _one_line_error(capsys, rc, path)
    assert list(where.iterdir()) == []
