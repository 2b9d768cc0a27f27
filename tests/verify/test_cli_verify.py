"""``peelcont verify``: output, JSON line, exit status, saved branches and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from peelcont import runner  # noqa: F401  (binds its progress bar's sys.stderr before capsys)
from peelcont.cli import main
from peelcont.scene import builtin_names
from tests.verify.helpers import SMALL

SETS = [x for s in SMALL for x in ("--set", s)]


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_lines_verdict_and_json(capsys):
    assert main(["verify", "gecko", *SETS, "--points", "2", "--json"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    summary = json.loads(lines[-1])
    assert summary["verdict"] == "pass" and summary["scene"] == "gecko"
    assert summary["n_dofs"] == 75 and summary["failures"] == []
    names = [s["state"] for s in summary["states"]]
    assert names[0] == "initial" and sum(n.startswith("branch-") for n in names) == 2
    assert {"vertical", "compressed", "large-rotation"} <= set(names)
    assert summary["worst"]["error"] <= summary["tolerance"]
    assert lines[-2].startswith("verify gecko: pass")
    assert lines[0].startswith("verify gecko: 75 DOFs (73 free); central differences")
    state_lines = lines[1:-2]
    assert len(state_lines) == len(names)
    assert all(line.startswith("pass ") for line in state_lines)
    assert "series:" in state_lines[names.index("vertical")]


def test_a_saved_branch_is_read_with_its_scene(cwd, capsys):
    assert main(["run", "gecko", *SETS, "--set", 'continuation.stop="snap-off"',
                 "--set", "continuation.eigenvalues=0", "--no-plot", "--out", "res"]) == 0
    saved = json.loads((cwd / "res" / "gecko.json").read_text())
    capsys.readouterr()
    assert main(["verify", "--branch", "res", "--points", "3", "--no-stress", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["branch"] == "saved: res" and summary["n_dofs"] == 75
    branch = [s for s in summary["states"] if s["kind"] == "branch"]
    assert len(branch) == 3
    # the last state checked is the saved branch's last point
    assert branch[-1]["state"] == f"branch-{saved['points'] - 1}"
    assert branch[-1]["lambda"] == np.load(cwd / "res" / "gecko.npz")["lam"][-1]


@pytest.mark.parametrize("args, message", [
    (["--points", "-1"], "--points -1: must be an integer >= 0"),
    (["--points", "two"], "--points two: must be an integer >= 0"),
    (["--branch", "nowhere"], "--branch nowhere: not a folder"),
    (["--set", "mesh.elements=0"], "mesh.elements"),
])
def test_bad_input_is_one_line_and_exit_2(cwd, capsys, args, message):
    assert main(["verify", "gecko", *args]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and message in err


def test_a_branch_of_another_mesh_is_refused(cwd, capsys):
    assert main(["run", "gecko", *SETS, "--set", 'continuation.stop="snap-off"',
                 "--set", "continuation.eigenvalues=0", "--no-plot", "--out", "res"]) == 0
    capsys.readouterr()
    assert main(["verify", "gecko", "--set", "mesh.elements=30", "--branch", "res"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1
    assert "has states of 73 unknowns, the scene has 91" in err


@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_scene_passes_at_its_start_and_one_branch_state(name, capsys):
    """The shipped meshes and settings, the stress states left to the smaller tests."""
    assert main(["verify", name, "--points", "1", "--no-stress", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["verdict"] == "pass"
    assert [s["kind"] for s in summary["states"]] == ["initial", "branch"]


@pytest.mark.slow
@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_scene_passes_with_the_defaults(name, capsys):
    assert main(["verify", name, "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["verdict"] == "pass" and len(summary["states"]) == 1 + 4 + 5


def test_a_corrupt_branch_file_is_refused(cwd, capsys):
    (cwd / "res").mkdir()
    (cwd / "res" / "gecko.npz").write_bytes(b"not a zip")
    assert main(["verify", "gecko", "--branch", "res"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1
    assert "--branch res: cannot read gecko.npz" in err


def test_branch_points_are_spread_and_end_at_the_last():
    from peelcont.verify.check import pick_points
    assert pick_points(101, 4) == [25, 50, 75, 100]
    assert pick_points(3, 5) == [1, 2]  # fewer points than asked: each once
    assert pick_points(1, 3) == [] and pick_points(50, 0) == []
