"""Errors say what the user did, summaries what they hold, progress shows (issue 17,
parts 3 and 4), replayed."""

from __future__ import annotations

import io
import json
import time

import pytest

from peelcont import runner
from peelcont.cli import main
from tests.hardening.helpers import FORCE, one_error_line


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_a_broken_relation_blames_the_key_the_user_set(capsys):
    # min_step = 100 used to blame max_step of the built-in scene
    assert main(["check", "gecko", "--set", "continuation.min_step=100"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert line.startswith("peelcont: error: --set continuation.min_step=100: conflicts with "
                           "continuation.max_step = 50.0 of built-in scene gecko")


@pytest.mark.parametrize("override, key", [
    ("geometry.height=1e-300", "geometry.height"), ("geometry.height=1e-100", "geometry.height"),
    ("adhesion.hamaker=1e300", "adhesion.hamaker"), ("material.E=1e300", "material.E"),
    ("material.E=1e-300", "material.E"), ("mesh.elements=10000000", "mesh.elements"),
    ("continuation.tolerance=0.9", "continuation.tolerance"),
])
@pytest.mark.parametrize("command", ["run", "analytic", "check"])
def test_the_fuzz_findings_are_one_line_errors(cwd, capsys, override, key, command):
    """Each used to be a traceback, a hang, leaked overflow warnings, a 3e-303 printed as
    a result, a run until killed, or an empty folder."""
    t0 = time.monotonic()
    assert main([command, "gecko", "--set", override]) == 2
    assert time.monotonic() - t0 < 5
    out, err = capsys.readouterr()
    assert out == ""
    assert one_error_line(err).startswith(f"peelcont: error: --set {override}: ")
    assert list(cwd.iterdir()) == []


def test_memory_is_estimated_before_a_mesh_is_allocated(monkeypatch, capsys):
    from peelcont.scene import resources

    monkeypatch.setattr(resources, "available_memory", lambda: 2**30)  # 1 GB
    assert main(["check", "gecko", "--set", "mesh.elements=500000"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert line.startswith("peelcont: error: --set mesh.elements=500000: needs about")
    assert "GB are available" in line
    assert main(["check", "gecko", "--set", "mesh.elements=20000"]) == 0


@pytest.mark.parametrize("overrides, fragment", [
    (["geometry.height=500", "geometry.length=200"], "more than geometry.length"),
    (["geometry.height=50"], "not slender"),
    (["continuation.tolerance=0.005"], "continuation.tolerance = 0.005 is above 0.001"),
])
@pytest.mark.parametrize("command", ["check", "analytic"])
def test_questionable_input_is_warned_before_the_command(capsys, overrides, fragment,
                                                         command):
    args = [x for o in overrides for x in ("--set", o)]
    assert main([command, "gecko", *args]) == 0
    err = capsys.readouterr().err
    warnings = [ln for ln in err.splitlines() if ln.startswith("peelcont: warning: ")]
    assert len(warnings) == 1 and fragment in warnings[0], err


def test_run_warns_before_it_starts(cwd, capsys, monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("no tracing expected")
    monkeypatch.setattr("peelcont.api.trace_scene", refuse)
    with pytest.raises(AssertionError):
        main(["run", "gecko", "--set", "geometry.height=500"])
    assert "peelcont: warning: geometry.height = 500 nm" in capsys.readouterr().err


def test_the_force_control_summary_names_quantities_by_what_they_are(cwd, capsys):
    assert main(["run", *FORCE, "--set", "continuation.max_steps=300", "--out", "f",
                 "--json"]) == 0
    s = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert s["control"] == "force" and s["lambda_quantity"] == "force"
    assert s["snap_off_force"] == s["snap_off_lambda"]  # λ is the force under a dead load
    assert s["snap_off_u"] == s["snap_off_reaction"]    # the reaction is the displacement
    # the snap-off of a pulled strip: a force of about 0.1 N/m at a lift of tens of nm
    assert 0 < s["snap_off_force"] < 1 and 1 < s["snap_off_u"] < 200
    assert s["final_force"] is not None and s["final_u"] is not None
    assert s["peak_force"] >= s["snap_off_force"]


def test_a_run_without_snap_off_says_so(cwd, capsys):
    assert main(["run", "gecko", "--set", "mesh.elements=20", "--set",
                 "continuation.max_steps=20", "--out", "s", "--no-plot"]) == 0
    out = capsys.readouterr().out
    assert "snap-off: none on the traced branch" in out


def test_work_agreement_false_is_said_in_the_text():
    from types import SimpleNamespace

    s = {"status": "finished", "message": "m", "initial_gap": 0.25, "lambda_quantity": "u",
         "reaction_quantity": "force", "peak_u": 1.0, "peak_force": 0.1,
         "snap_off_lambda": None, "peeling_work": 1.0, "peeling_work_energy": 1.2,
         "work_agreement": False, "last_fold_u": None, "adhesion_left_at_end": None,
         "points": 3, "newton_iterations": 9, "rejected_steps": 0, "wall_time": 0.1,
         "compile_time": 0.0, "special_points": []}
    c = SimpleNamespace(kind="kinematic", lambda_name="u", lambda_unit="nm",
                        reaction_name="P", reaction_unit="N/m")
    text = runner.format_summary(s, SimpleNamespace(control=c))
    assert "work_agreement: false" in text and "none on the traced branch" in text


class _Pipe(io.StringIO):
    def isatty(self):
        return False


def test_progress_lines_when_stderr_is_not_a_terminal(cwd, monkeypatch):
    stream = _Pipe()
    bar = runner._ProgressBar(stream)
    bar.log_every = 0.0  # every point (the CLI's is 10 s)
    monkeypatch.setattr(runner, "_ProgressBar", lambda: bar)
    assert main(["run", "gecko", "--set", "mesh.elements=20", "--set",
                 "continuation.max_steps=5", "--out", "p", "--no-plot"]) == 0
    lines = [ln for ln in stream.getvalue().splitlines() if ln.startswith("peelcont: progress:")]
    assert len(lines) == 5 and "points, u = " in lines[-1]
    assert "\r" not in stream.getvalue()


def test_progress_lines_are_rate_bounded(monkeypatch):
    from types import SimpleNamespace

    stream = _Pipe()
    bar = runner._ProgressBar(stream)
    bar.attach(SimpleNamespace(control=SimpleNamespace(
        lambda_name="u", lambda_unit="nm", reaction_name="P", reaction_unit="N/m")))
    p = SimpleNamespace(index=0, lam=1.0, reaction=0.1, stable=True, step=0.1,
                        status="running")
    clock = {"t": bar.t0}
    monkeypatch.setattr(runner.time, "monotonic", lambda: clock["t"])
    clock["t"] = 0.0
    bar.t0 = bar.last = 0.0
    for i in range(120):  # 120 points over 30 s: three lines, at 10, 20 and 30 s
        clock["t"] += 0.25
        bar(p)
    assert stream.getvalue().count("peelcont: progress:") == 3


def test_a_cold_compile_is_announced_and_timed_apart():
    from numba import njit

    from peelcont.compilation import watch

    seen = []

    @njit(cache=False)
    def fresh(x):  # never compiled before: a real numba compilation
        return x * 2.0 + 1.0

    with watch(lambda: seen.append(time.monotonic()), after=0.0) as clock:
        assert fresh(1.0) == 3.0
    assert clock.seconds > 0 and len(seen) == 1
    with watch(lambda: seen.append(0), after=0.0) as again:
        assert fresh(2.0) == 5.0  # compiled: no event
    assert again.seconds == 0 and len(seen) == 1


def test_wall_time_and_compile_time_are_reported_apart(cwd, capsys):
    assert main(["run", "gecko", "--set", "mesh.elements=20", "--set",
                 "continuation.max_steps=30", "--out", "w", "--no-plot", "--json"]) == 0
    s = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert s["compile_time"] >= 0 and 0 < s["wall_time"]
    saved = json.loads((cwd / "w" / "gecko.json").read_text())
    assert saved["run"]["compile_time"] == s["compile_time"]
    assert saved["run"]["wall_time"] == s["wall_time"]


def test_default_folder_carries_the_overrides_and_the_figure_its_parameters(cwd, capsys):
    from peelcont.runner import plot_title

    assert main(["run", "gecko", "--set", "material.E=20", "--set", "mesh.elements=20",
                 "--set", "continuation.max_steps=10", "--set", "material.nu=0.2"]) == 0
    # nu = 0.2 is the scene's own value: not an override that changed anything
    folder = cwd / "gecko-E20-elements20-max_steps10"
    assert (folder / "gecko.csv").exists() and (folder / "gecko.png").exists()
    saved = json.loads((folder / "gecko.json").read_text())
    changed = [tuple(kv) for kv in saved["run"]["changed"]]
    assert changed == [("material.E", 20.0), ("mesh.elements", 20),
                       ("continuation.max_steps", 10)]
    title = plot_title("gecko", changed)
    assert "material.E = 20.0" in title and "mesh.elements = 20" in title
    # without overrides: the scene's name, as before
    assert plot_title("gecko") == "gecko"
