"""Branch results: derived values, save/load round trip, CSV/JSON contents, plot."""

import csv
import json
import math

import numpy as np
import pytest

from peelcont.continuation import Branch, continuation
from peelcont.model import PeelingBranch
from tests.continuation.options_exact import exact_options
from tests.problems.adhesive_spring import AdhesiveSpring
from tests.continuation.test_checkpoint import assert_identical


@pytest.fixture(scope="module")
def branch():
    return continuation(AdhesiveSpring(), exact_options(n_eigenvalues=2, state_stride=4,
                                                              max_lambda_step=0.1))


def test_derived_quantities(branch):
    p = AdhesiveSpring()
    peak = p.expected[0]
    assert branch.peak_reaction == pytest.approx(peak.reaction, abs=1e-12)
    assert branch.peak_lambda == pytest.approx(peak.lam, abs=1e-9)
    assert branch.snap_off.kind == "snap-off"
    assert branch.lowest_eigenvalues.shape == (len(branch), 1)  # n = 1: one eigenvalue
    last = len(branch) - 1
    assert all(i % 4 == 0 or i == last for i in branch.state_indices)
    assert 0 in branch.state_indices and last in branch.state_indices
    with pytest.raises(KeyError):
        branch.state(1)
    assert np.array_equal(branch.stable, branch.inertia == 0)


def test_save_load_round_trip(tmp_path, branch):
    paths = branch.save(tmp_path / "out", "peel")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == \
        ["peel.csv", "peel.json", "peel.npz"]
    loaded = PeelingBranch.load(tmp_path / "out", "peel")
    assert_identical(branch, loaded)
    generic = Branch.load(tmp_path / "out", "peel")  # the generic fields alone
    assert type(generic) is Branch and generic.lam.tobytes() == branch.lam.tobytes()
    assert loaded.work_agreement == branch.work_agreement
    assert loaded.peeling_work_until == branch.peeling_work_until
    assert loaded.options == branch.options
    assert loaded.summary() == branch.summary()
    # JSON is standard (no NaN/Infinity) and carries the headline numbers
    text = paths["json"].read_text()
    summary = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard {c}"))
    for key in ("status", "peak_reaction", "peak_lambda", "snap_off_lambda",
                "snap_off_reaction", "peeling_work", "peeling_work_energy", "points",
                "counters", "wall_time"):
        assert key in summary
    assert summary["points"] == len(branch)


def test_csv_holds_the_curve(tmp_path, branch):
    paths = branch.save(tmp_path, "b")
    with open(paths["csv"], newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(branch)
    lam = np.array([float(r["lam"]) for r in rows])
    assert lam.tobytes() == branch.lam.tobytes()  # repr round-trips floats exactly
    assert [int(r["stable"]) for r in rows] == branch.stable.astype(int).tolist()
    assert "energy_total" in rows[0] and "eigenvalue_0" in rows[0]


def test_plot_is_headless_and_marks_stability(branch, tmp_path):
    ax = branch.plot()
    styles = {line.get_linestyle() for line in ax.get_lines() if len(line.get_xdata()) > 1}
    assert styles == {"-", "--"}
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"stable", "unstable", "snap-off", "fold", "reaction-max"} <= labels
    ax.figure.savefig(tmp_path / "b.png")
    assert (tmp_path / "b.png").stat().st_size > 1000
    # the stable polyline ends at the located snap-off point
    so = branch.snap_off
    stable_lines = [ln for ln in ax.get_lines() if ln.get_linestyle() == "-"]
    assert stable_lines[0].get_xdata()[-1] == so.lam


def test_empty_branch_of_a_failed_start():
    from tests.problems.domain import Barrier

    class Outside(Barrier):
        q0 = np.array([3.0])
    b = continuation(Outside(), exact_options())
    assert len(b) == 0 and math.isnan(b.peak_reaction) and b.snap_off is None
    b.plot()  # does not raise
