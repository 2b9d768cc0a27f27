"""``verify_scene`` passes for every kernel combination, Gauss-point count, control and a
cutoff, at states of a traced branch and at the stress states."""

from __future__ import annotations

import pytest

from peelcont.verify import VerifyOptions, verify_scene
from tests.verify.helpers import small_scene, worst_by_check

COMBOS = [(shear, sr, uf) for shear in (True, False) for sr in (True, False)
          for uf in (True, False)]


def combo_sets(shear, sr, uf):
    return [f"beam.shear={str(shear).lower()}",
            f"adhesion.section_rotation={str(sr).lower()}",
            f"adhesion.upper_face={str(uf).lower()}"]


def assert_passes(report, points):
    assert report.passed, report.format()
    branch = [s for s in report.states if s.kind == "branch"]
    assert len(branch) == points  # the branch was traced far enough to have them
    assert report.branch.startswith("traced: finished")
    for s in report.states:
        assert {(c.name, c.part) for c in s.checks} == {
            ("gradient", "total"), ("gradient", "adhesion"), ("tangent", "total"),
            ("tangent", "adhesion"), ("dR/dλ", "free"), ("restriction", "free")}
        for c in s.checks:
            assert 0.0 <= c.worst.error <= c.tolerance
    return branch


@pytest.mark.parametrize("combo", COMBOS, ids=lambda c: "-".join(
    n for n, on in zip(("shear", "rotated", "upper"), c) if on) or "none")
def test_every_kernel_combination(combo):
    report = verify_scene(small_scene(*combo_sets(*combo)), points=2)
    assert_passes(report, 2)
    series = sum(s.exercised.series_points for s in report.states)
    # the full kernel's series branch is exercised (by the vertical stress states)
    assert (series > 0) == (combo[1] and combo[2])


@pytest.mark.parametrize("gauss", [1, 16])
def test_gauss_points(gauss):
    assert_passes(verify_scene(small_scene(f"adhesion.gauss_points={gauss}"), points=2), 2)


@pytest.mark.parametrize("control", ["rotation", "force"])
def test_other_controls(control):
    sets = ['continuation.lambda_max=1.5'] if control == "rotation" else \
        ["continuation.max_lambda_step=0.01", "material.E=0.2"]
    assert_passes(verify_scene(small_scene(*sets, control=control), points=2), 2)


def test_cutoff_at_branch_states():
    """With a cutoff the branch states skip quadrature points beyond it (the front must
    move before snap-off for that: 150 elements, where coarser meshes snap off with the
    front still at L_c); R and K are still each other's derivatives there."""
    scene = small_scene("adhesion.cutoff=10.0", "mesh.elements=150")
    report = verify_scene(scene, options=VerifyOptions(points=3, stress=False))
    branch = assert_passes(report, 3)
    assert all(s.exercised.skipped_points > 0 for s in branch)


def test_stiff_strip():
    """E = 1e6 E0: the beam dominates every column of the total tangent; the adhesion is
    still checked on its own scale."""
    report = verify_scene(small_scene("material.E=2e6"), points=2)
    assert_passes(report, 2)
    worst = worst_by_check(report)
    assert worst[("tangent", "adhesion")] > 0.0  # measured, not skipped


@pytest.mark.slow
@pytest.mark.parametrize("gauss", [1, 4, 16])
@pytest.mark.parametrize("combo", COMBOS, ids=lambda c: "-".join(
    n for n, on in zip(("shear", "rotated", "upper"), c) if on) or "none")
def test_every_combination_and_gauss_count_on_a_finer_mesh(combo, gauss):
    scene = small_scene(*combo_sets(*combo), f"adhesion.gauss_points={gauss}",
                        "mesh.elements=80")
    assert_passes(verify_scene(scene, options=VerifyOptions(points=6)), 6)


@pytest.mark.slow
@pytest.mark.parametrize("cutoff", [2.0, 5.0, 10.0, 20.0])
def test_cutoffs_on_the_default_mesh(cutoff):
    """Cutoffs on 300 elements, at branch states up to the snap-off (the smooth switch
    of symbolic/adhesion.py: 2 and 5 nm stalled on the former hard cut)."""
    scene = small_scene(f"adhesion.cutoff={cutoff}", "mesh.elements=300")
    report = verify_scene(scene, points=6)
    branch = assert_passes(report, 6)
    assert any(s.exercised.skipped_points > 0 for s in branch)


def test_a_short_branch_is_said_in_the_verdict():
    """Asking for more branch states than the branch has points checks each point once
    and says so."""
    report = verify_scene(small_scene("continuation.max_steps=3"),
                          options=VerifyOptions(points=10, stress=False))
    assert report.passed
    assert 0 < report.branch_states < 10
    assert f"only {report.branch_states} of 10 branch states" in report.verdict()
    assert report.summary()["branch_states_asked"] == 10
    # the trace ended by the step bound, which the report states as such (not from its
    # status line)
    assert report.stopped_short and report.summary()["stopped_short"]


def test_a_trace_that_stopped_short_is_named_in_the_verdict():
    """A traced branch that ended by max_steps (or failed) is named in the one-line
    verdict, which the text output prints, not only in the JSON's ``branch``."""
    from peelcont.verify.report import VerifyReport

    def report(branch, short):
        return VerifyReport("gecko", 10, 8, (1e-6,), 1e-6, branch, [], 0, short)

    assert "max_steps" in report("traced: finished (max_steps)", True)._shortfall()
    assert "failed" in report("traced: failed (no convergence)", True)._shortfall()
    assert report("traced: finished (snap-off)", False)._shortfall() == ""
    assert report("saved: /tmp/x", False)._shortfall() == ""


def test_the_trace_is_bounded(monkeypatch):
    """verify traces at most TRACE_MAX_STEPS steps whatever the scene's max_steps."""
    import peelcont.runner as runner
    from peelcont.scene import load_scene
    from peelcont.verify.adapter import TRACE_MAX_STEPS, ModelAdapter

    seen = {}

    def fake_run_scene(scene, out, plot=False):
        seen.update(max_steps=scene.continuation.max_steps, stop=scene.continuation.stop)
        raise RuntimeError("stop here")

    monkeypatch.setattr(runner, "run_scene", fake_run_scene)
    adapter = ModelAdapter(load_scene("gecko", ["continuation.max_steps=1000000"]))
    with pytest.raises(RuntimeError, match="stop here"):
        adapter.trace_branch()
    assert seen == {"max_steps": TRACE_MAX_STEPS, "stop": "snap-off"}
