"""The front door: ``import peelcont`` is cheap, ``peelcont.trace`` is the pipeline of
``peelcont run``, and a branch comes out as a table with or without pandas."""

from __future__ import annotations

import csv
import io
import subprocess
import sys

import numpy as np
import pytest

import peelcont
from peelcont.api import trace_scene
from peelcont.continuation import continuation
from peelcont.runner import run_scene
from peelcont.scene import load_scene
from tests.continuation.options_exact import exact_options
from tests.problems.adhesive_spring import AdhesiveSpring

#: A short, coarse gecko branch: 30 elements up to u = 5 nm (past the peak force).
SMALL = {"mesh.elements": 30, "continuation.lambda_max": 5.0}


def test_import_peelcont_imports_neither_numpy_nor_the_engine():
    code = ("import sys, peelcont; assert peelcont.__version__; "
            "print(sorted(m for m in ('numpy', 'scipy', 'numba', 'peelcont.continuation') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60).stdout
    assert out.strip() == "[]"


def test_public_names():
    from peelcont.continuation import Branch, ContinuationOptions
    from peelcont.scene import Scene

    assert peelcont.Branch is Branch and peelcont.ContinuationOptions is ContinuationOptions
    assert peelcont.Scene is Scene and peelcont.load_scene is load_scene
    assert {"trace", "load_scene", "Scene", "Branch", "ContinuationOptions"} <= set(dir(peelcont))
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        peelcont.nope  # noqa: B018


@pytest.fixture(scope="module")
def small_branch():
    return peelcont.trace("gecko", SMALL)


def test_trace_is_the_pipeline_of_run(small_branch, tmp_path):
    """A name with a mapping, a Scene with strings and ``peelcont run``'s run_scene give
    the same branch, point for point."""
    scene = load_scene("gecko", [f"{k}={v}" for k, v in SMALL.items()])
    for branch in (peelcont.trace(scene), run_scene(scene, tmp_path, plot=False)[0],
                   peelcont.trace(peelcont.Scene(), [f"{k}={v}" for k, v in SMALL.items()])):
        assert branch.status == small_branch.status == "finished"
        np.testing.assert_array_equal(branch.lam, small_branch.lam)
        np.testing.assert_array_equal(branch.reaction, small_branch.reaction)
    assert small_branch.stop_reason == "lambda_max" and small_branch.lam[-1] == pytest.approx(5.0)
    assert {p.name for p in tmp_path.iterdir()} == {
        "gecko.npz", "gecko.csv", "gecko.json", "gecko.scene.toml"}


def test_trace_passes_the_problems_terminal_events(monkeypatch):
    """Whoever calls trace, the problem's terminal events are located: one that is
    already negative at the first step ends every branch there."""
    from peelcont.model import PeelingProblem

    def at_once(self):
        def ends(point):
            return 1.0 - point.lam  # crosses zero at u = 1 nm
        ends.terminal, ends.direction = True, -1
        return [ends]

    monkeypatch.setattr(PeelingProblem, "events", at_once)
    branch = peelcont.trace("gecko", SMALL)
    assert branch.status == "finished" and branch.lam[-1] == pytest.approx(1.0, abs=1e-8)


def test_until_options_and_events_reach_the_stepper():
    traced = trace_scene("gecko", SMALL, options={"n_eigenvalues": 1},
                         until=lambda stepper, point: "enough" if stepper.n_points >= 4 else None)
    assert traced.ended_by == "enough" and len(traced.branch) == 4
    # asked at the initial point too: a reason there ends the branch before any step
    first = trace_scene("gecko", SMALL, until=lambda stepper, point: "at once")
    assert first.ended_by == "at once" and len(first.branch) == 1
    assert traced.branch.lowest_eigenvalues.shape[1] == 1
    assert traced.problem.scene is traced.scene and traced.scene.mesh.elements == 30


def test_bad_override_is_a_scene_error_before_anything_runs(tmp_path):
    with pytest.raises(peelcont.errors.SceneError, match="material.nu"):
        peelcont.trace("gecko", {"material.nu": 0.7}, out=tmp_path / "o")
    assert not (tmp_path / "o").exists()


# --- the branch as a table ------------------------------------------------------------

@pytest.fixture(scope="module")
def spring_branch():
    return continuation(AdhesiveSpring(), exact_options(n_eigenvalues=2, lambda_max=6.0))


def _csv_columns(branch):
    rows = list(csv.reader(io.StringIO(branch.csv_text())))
    return rows[0], np.array(rows[1:], dtype=float)


def test_dataframe_has_the_csv_columns_and_values(spring_branch):
    pd = pytest.importorskip("pandas")
    df = spring_branch.to_dataframe()
    assert isinstance(df, pd.DataFrame)
    header, values = _csv_columns(spring_branch)
    assert [df.index.name, *df.columns] == header
    np.testing.assert_array_equal(df.index.to_numpy(), values[:, 0])
    np.testing.assert_array_equal(df.to_numpy(dtype=float), values[:, 1:])
    assert df["stable"].dtype == bool and df["inertia"].dtype == np.int64


def test_record_array_without_pandas(spring_branch, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    table = spring_branch.to_dataframe()
    assert isinstance(table, np.recarray)
    header, values = _csv_columns(spring_branch)
    assert list(table.dtype.names) == header
    np.testing.assert_array_equal(np.column_stack([table[n].astype(float) for n in header]),
                                  values)
    np.testing.assert_array_equal(table.lam, spring_branch.lam)
    assert table.stable.dtype == bool and "eigenvalue_0" in header


def test_out_is_created_and_holds_the_run_files(tmp_path):
    """A folder that does not exist yet is created before the first checkpoint is due;
    a finished run removes its checkpoint."""
    out = tmp_path / "new" / "E20"
    branch = peelcont.trace("gecko", {**SMALL, "output.checkpoint_every": 2}, out=out)
    assert branch.status == "finished"
    assert {p.name for p in out.iterdir()} == {
        "gecko.npz", "gecko.csv", "gecko.json", "gecko.scene.toml", "gecko.png"}
