"""One point: the adapter traces like ``peelcont run``; failures become results."""

from __future__ import annotations

from peelcont.scene import load_scene, scene_to_dict
from peelcont.sweep.point import RESULT_FIELDS, _interrupted, execute, run_point
from tests.sweep.common import QUICK_FIXED, numbers, single_run


def test_run_point_gives_peelcont_runs_numbers():
    overrides = [*QUICK_FIXED, "material.E=20.0"]
    assert numbers(run_point(load_scene("gecko", overrides))) == numbers(
        single_run(overrides))


def test_execute_returns_every_field_and_turns_an_exception_into_an_error():
    good = execute(scene_to_dict(load_scene("gecko", [*QUICK_FIXED, "material.E=20.0"])))
    assert set(good) == set(RESULT_FIELDS) and good["status"] == "finished"
    assert good["code_version"] and good["worker"] and good["total_time"] >= good["wall_time"]
    bad = execute(scene_to_dict(load_scene("gecko", [*QUICK_FIXED, "material.E=1e-6"])))
    assert bad["status"] == "error" and bad["message"].startswith("EquilibriumError: ")
    assert set(bad) == set(RESULT_FIELDS) and bad["peak_force"] is None


def test_ctrl_c_inside_a_numba_call_is_still_ctrl_c():
    try:
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt:
            raise SystemError("CPUDispatcher(...) returned a result with an exception set")
    except SystemError as exc:
        assert _interrupted(exc)
    assert not _interrupted(ValueError("singular"))


def test_a_worker_running_other_code_has_its_points_recorded_as_errors(tmp_path,
                                                                       monkeypatch):
    import peelcont.sweep.version
    from peelcont.sweep.options import SweepOptions
    from peelcont.sweep.run import run_sweep
    from peelcont.sweep.spec import SweepSpec

    # the worker (here: this process, after the driver took its version) reports other code
    monkeypatch.setattr(peelcont.sweep.version, "code_version", lambda: "0.0.1+0123456789ab")
    spec = SweepSpec.from_strings("gecko", ["material.E=20"], "grid", QUICK_FIXED)
    result = run_sweep(spec, tmp_path / "s", SweepOptions(workers=1, figures=(),
                                                          progress=False))
    (row,) = result.rows
    assert row["status"] == "error" and "install the same code on every worker" in row[
        "message"] and "0.0.1+0123456789ab" in row["message"]
