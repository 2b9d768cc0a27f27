"""``peelcont run``: files, summary, JSON line, bad input, interruption."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from peelcont import runner
from peelcont.cli import main

QUICK = ["--set", "mesh.elements=60", "--set", 'continuation.stop="snap-off"',
         "--set", "continuation.max_lambda_step=1.0", "--set", "continuation.eigenvalues=1"]


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_run_writes_branch_files_and_json_summary(cwd, capsys):
    assert main(["run", "gecko", *QUICK, "--json", "--out", "res"]) == 0
    out = capsys.readouterr().out
    summary = json.loads(out.strip().splitlines()[-1])
    for key in runner.SUMMARY_KEYS:
        assert key in summary
    assert summary["status"] == "finished"
    assert summary["snap_off_u"] is not None and summary["snap_off_u"] > summary["peak_u"]
    # the two peeling works agree (theory §8 energy identity); with this coarse mesh and
    # Δu ≤ 1 nm the integral of P du is only good to ~1e-4 (the engine's tests check 1e-6)
    assert math.isclose(summary["peeling_work"], summary["peeling_work_energy"], rel_tol=1e-4)
    files = sorted(p.name for p in (cwd / "res").iterdir())
    for suffix in ("csv", "json", "npz", "png", "scene.toml"):
        assert f"gecko.{suffix}" in files
    assert not any(name.endswith(".tmp") for name in files)
    saved = json.loads((cwd / "res" / "gecko.json").read_text())
    assert saved["points"] == summary["points"]
    # the run's work counters, consistent with the top-level counts
    counters = summary["counters"]
    assert counters["newton_iterations"] == summary["newton_iterations"]
    assert counters["steps"] >= summary["points"] - 1
    assert counters["linearizations"] >= summary["points"] + summary["newton_iterations"]
    assert {"location_solves", "ripple_extrema", "ripple_minima"} <= set(counters)
    assert "peak P" in out and "snap-off" in out


def test_default_output_folder_is_named_after_the_scene(cwd, capsys):
    # the folder carries the overrides that changed the scene (issue 17), in scene order
    assert main(["run", *QUICK, "--no-plot"]) == 0
    folder = cwd / "gecko-elements60-max_lambda_step1-stopsnap-off-eigenvalues1"
    assert (folder / "gecko.csv").exists()
    assert not (folder / "gecko.png").exists()


@pytest.mark.parametrize("argv,fragment", [
    (["run", "gecko", "--set", "material.E=-1"], "material.E"),
    (["run", "nosuchscene"], "nosuchscene"),
    (["run", "missing.toml"], "missing.toml"),
    (["run", "gecko", "--set", "mesh.elements=1"], "mesh.elements"),
])
def test_bad_input_is_one_line_exit_2_and_no_folder(cwd, capsys, argv, fragment):
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert err.count("\n") == 1 and err.startswith("peelcont: error: ") and fragment in err
    assert "Traceback" not in err
    assert list(cwd.iterdir()) == []


def test_out_that_is_a_file_is_an_error(cwd, capsys):
    (cwd / "taken").write_text("precious")
    assert main(["run", "gecko", *QUICK, "--out", "taken"]) == 2
    assert (cwd / "taken").read_text() == "precious"
    assert "taken" in capsys.readouterr().err


def test_ctrl_c_keeps_a_partial_branch(cwd, capsys, monkeypatch):
    calls = {"n": 0}
    original = runner._ProgressBar.__call__

    def interrupting(self, p):
        calls["n"] += 1
        if calls["n"] == 15:
            raise KeyboardInterrupt
        return original(self, p)

    monkeypatch.setattr(runner._ProgressBar, "__call__", interrupting)
    assert main(["run", "gecko", *QUICK, "--out", "part", "--json"]) == 130
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["status"] == "interrupted"
    saved = json.loads((cwd / "part" / "gecko.json").read_text())
    assert saved["status"] == "interrupted" and saved["points"] == summary["points"] >= 15
    with np.load(cwd / "part" / "gecko.npz") as z:
        assert np.all(np.isfinite(z["lam"])) and z["lam"].size == summary["points"]


def test_resume_after_ctrl_c_gives_the_same_branch_bit_for_bit(cwd, capsys, monkeypatch):
    assert main(["run", "gecko", *QUICK, "--out", "whole", "--no-plot"]) == 0
    calls = {"n": 0}
    original = runner._ProgressBar.__call__

    def interrupting(self, p):
        calls["n"] += 1
        if calls["n"] == 20:
            raise KeyboardInterrupt
        return original(self, p)

    monkeypatch.setattr(runner._ProgressBar, "__call__", interrupting)
    assert main(["run", "gecko", *QUICK, "--out", "split", "--no-plot"]) == 130
    monkeypatch.setattr(runner._ProgressBar, "__call__", original)
    assert main(["run", "gecko", *QUICK, "--out", "split", "--no-plot", "--resume"]) == 0
    with np.load(cwd / "whole" / "gecko.npz") as a, np.load(cwd / "split" / "gecko.npz") as b:
        for key in ("lam", "reaction", "arc_length", "states", "energy__total"):
            assert np.array_equal(a[key], b[key]), key


def test_resume_without_checkpoint_is_an_error(cwd, capsys):
    assert main(["run", "gecko", *QUICK, "--out", "fresh", "--resume"]) == 2
    assert "no checkpoint" in capsys.readouterr().err
    assert list(cwd.iterdir()) == []


LOOSE = ["--set", "mesh.elements=120", "--set", 'continuation.stop="snap-off"',
         "--set", "continuation.eigenvalues=0", "--set", "continuation.reaction_tolerance=1e-4",
         "--no-plot"]


def _identity(cwd):
    return json.loads((cwd / "res" / "gecko.json").read_text())


def test_energy_identity_beyond_1e8_is_a_warning_with_its_size(cwd, capsys, caplog):
    """A coarse resolution of the reaction leaves the two peeling works ~1e-7 apart: the
    run warns (logging; the CLI's handler puts it on stderr) with the difference and the
    key that controls it, and still exits 0."""
    import logging

    with caplog.at_level(logging.WARNING, logger="peelcont.model.identity"):
        assert main(["run", "gecko", *LOOSE, "--json", "--out", "res"]) == 0
    out = capsys.readouterr().out
    summary = json.loads(out.strip().splitlines()[-1])
    rel = abs(summary["peeling_work"] / summary["peeling_work_energy"] - 1)
    assert rel > 1e-8
    assert "energy identity off by" in caplog.text and f"{rel:.2e}"[:3] in caplog.text
    assert summary["identity_warning"].startswith("energy identity off by")
    assert "lower continuation.reaction_tolerance" in summary["identity_warning"]


def test_strict_makes_the_identity_warning_an_error(cwd, capsys):
    assert main(["run", "gecko", *LOOSE, "--strict", "--out", "res"]) == 1
    captured = capsys.readouterr()
    err = captured.err
    # one line saying why --strict fails, not the warning (logged before) again
    assert err.count("energy identity off by") <= 1
    errors = [line for line in err.splitlines() if line.startswith("peelcont: error:")]
    assert len(errors) == 1 and "--strict: the energy identity is off by" in errors[0]
    assert (cwd / "res" / "gecko.npz").exists()  # the results stay written
    # stdout does not call the two works in agreement
    work = next(line for line in captured.out.splitlines() if line.startswith("peeling work"))
    assert "agree" not in work.replace("DISAGREE", "") and "off by" in work


def test_strict_passes_a_run_whose_identity_holds(cwd, capsys):
    assert main(["run", "gecko", "--set", 'continuation.stop="snap-off"', "--set",
                 "continuation.eigenvalues=0", "--no-plot", "--strict", "--out", "res"]) == 0
    assert "energy identity" not in capsys.readouterr().err


def test_summary_names_a_mesh_the_rule_finds_too_coarse_for_its_target(cwd, capsys):
    """A stiff strip past the cusp on 100 elements: adequate for the process zone, but
    the rule estimates W to 2e-2 (docs/mesh.md measured 2.2e-2), far from the target
    1e-3: the summary says so and names the mesh "auto" would pick. The default gecko
    run (3.8e-4 estimated) has no such line."""
    assert main(["run", "gecko", "--set", "material.E=2e4", "--set", "mesh.elements=100",
                 "--set", 'continuation.stop="snap-off"', "--set",
                 "continuation.eigenvalues=0", "--no-plot", "--out", "stiff"]) == 0
    lines = [x for x in capsys.readouterr().out.splitlines() if x.startswith("mesh:")]
    assert len(lines) == 1 and "2.0e-02" in lines[0] and "gives 448" in lines[0]
    assert main(["run", "gecko", "--set", 'continuation.stop="snap-off"', "--set",
                 "continuation.eigenvalues=0", "--no-plot", "--out", "default"]) == 0
    assert not [x for x in capsys.readouterr().out.splitlines() if x.startswith("mesh:")]
