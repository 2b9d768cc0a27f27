"""The scene commands of the CLI: ``scenes``, ``show-scene``, ``check``, and bad input.

Bad input must give exit status 2, exactly one line on stderr starting with
``peelcont: error:`` and naming the key, no traceback, and nothing in the cwd.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib

import pytest

from peelcont.cli import main
from peelcont.scene import builtin_names, load_scene, scene_from_dict, scene_to_toml


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    """An empty working folder, to check that nothing is created in it."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_scenes_lists_every_builtin_with_its_description(cwd, capsys):
    assert main(["scenes"]) == 0
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert err == ""
    assert [line.split()[0] for line in lines] == builtin_names()
    for line, name in zip(lines, builtin_names()):
        assert line.endswith(load_scene(name).description)
    assert list(cwd.iterdir()) == []


@pytest.mark.parametrize("name", ["gecko", "pure-bending", "kendall-angle"])
def test_show_scene_prints_toml_that_loads_back(name, cwd, capsys):
    assert main(["show-scene", name]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert out == scene_to_toml(load_scene(name))
    assert scene_from_dict(tomllib.loads(out)) == load_scene(name)
    assert list(cwd.iterdir()) == []


def test_show_scene_applies_overrides(cwd, capsys):
    assert main(["show-scene", "gecko", "--set", "material.E=20",
                 "--set", "loading.control=force"]) == 0
    document = tomllib.loads(capsys.readouterr().out)
    assert document["material"]["E"] == 20.0
    assert document["loading"]["control"] == "force"


@pytest.mark.parametrize("argv, expected", [
    (["check", "gecko"], "gecko: ok"),
    (["check", "kendall-angle", "--set", "mesh.elements=1200"], "kendall-angle: ok"),
    (["check", "gecko", "--set", "name=stiff", "--set", "material.E=2000"], "stiff: ok"),
])
def test_check_accepts_a_valid_scene(argv, expected, cwd, capsys):
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert out == expected + "\n" and err == ""
    assert list(cwd.iterdir()) == []


def test_check_accepts_a_scene_file_and_show_scene_writes_one(cwd, capsys):
    assert main(["show-scene", "pure-bending", "--set", "name=mine"]) == 0
    (cwd / "mine.toml").write_text(capsys.readouterr().out, encoding="utf-8")
    assert main(["check", "mine.toml"]) == 0
    assert capsys.readouterr().out == "mine: ok\n"
    assert load_scene("mine.toml").loading.control == "rotation"


BAD_INPUT = [
    # (argv, text of a scene file to create first or None, fragments of the error line)
    (["check", "gecko", "--set", "material.nu=0.7"], None,
     ["material.nu=0.7", "-1 < nu < 0.5"]),
    (["show-scene", "gecko", "--set", "material.Nu=0.3"], None,
     ["material.Nu", "did you mean material.nu?"]),
    (["check", "gecko", "--set", "mesh.elements"], None, ["mesh.elements", "no '='"]),
    (["check", "gecko", "--set", "mesh.elements=2.5"], None, ["mesh.elements", "integer"]),
    (["check", "gecko", "--set", "loading.control=forse"], None,
     ["loading.control", '"force"']),
    (["check", "gecko", "--set", "solver.tol=1"], None, ["unknown section [solver]"]),
    (["check", "geko"], None, ["unknown scene 'geko'", "gecko"]),
    (["show-scene", "missing.toml"], None, ["scene file not found: missing.toml"]),
    (["check", "bad.toml"], "[material]\nE = \n", ["bad.toml", "invalid TOML", "line 2"]),
    (["check", "bad.toml"], "[material]\nE = -2\n", ["bad.toml", "material.E = -2.0",
                                                     "1e-09 <= E <= 1e+09"]),
    (["check", "bad.toml"], "[geometry]\nadhesive_length = 250\n",
     ["geometry.adhesive_length = 250.0", "geometry.length = 200.0"]),
    (["show-scene", "bad.toml"], "[beam]\nshear = 1\n", ["beam.shear = 1", "true or false"]),
]


@pytest.mark.parametrize("argv, file_text, fragments", BAD_INPUT,
                         ids=[" ".join(a) for a, _, _ in BAD_INPUT])
def test_bad_input_is_one_error_line_and_exit_2(argv, file_text, fragments, cwd, capsys):
    if file_text is not None:
        (cwd / "bad.toml").write_text(file_text, encoding="utf-8")
    before = sorted(cwd.iterdir())
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1 and err.endswith("\n")
    assert lines[0].startswith("peelcont: error: ")
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in lines[0]
    assert sorted(cwd.iterdir()) == before          # no output folder, no file


def test_run_with_a_bad_scene_creates_no_folder(cwd, capsys):
    pytest.importorskip("peelcont.runner", reason="the run command is not there yet")
    assert main(["run", "gecko", "--set", "material.nu=0.7"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("peelcont: error: ") and "material.nu" in err
    assert list(cwd.iterdir()) == []


def _run_cli(*args: str, cwd) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run([sys.executable, "-m", "peelcont.cli", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=60)


def test_real_process_show_scene(tmp_path):
    result = _run_cli("show-scene", "gecko", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert scene_from_dict(tomllib.loads(result.stdout)) == load_scene("gecko")
    assert list(tmp_path.iterdir()) == []


def test_real_process_bad_override(tmp_path):
    result = _run_cli("check", "gecko", "--set", "material.nu=0.7", cwd=tmp_path)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.splitlines() == [
        "peelcont: error: --set material.nu=0.7: must satisfy -1 < nu < 0.5"]
    assert list(tmp_path.iterdir()) == []


def test_check_defaults_to_the_built_in_scene(capsys):
    """``peelcont check`` without a scene checks gecko, as ``run`` and ``verify`` run it."""
    assert main(["check"]) == 0
    assert "gecko" in capsys.readouterr().out
