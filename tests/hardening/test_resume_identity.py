"""Checkpoints that identify their run (issue 17, part 1): replayed defects.

A resume with another scene (``--set material.E=20`` on an E = 2 checkpoint) used to
continue it and overwrite the E = 2 results next to a scene file saying E = 20; damaged
checkpoints gave BadZipFile / EOFError / ValueError tracebacks; a checkpoint of other
options or another mesh raised CheckpointError as a traceback with exit 1.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from peelcont import provenance
from peelcont.cli import main
from peelcont.io import atomic_save_npz, load_npz
from tests.hardening.helpers import DISP, files_bytes, interrupt_at, one_error_line, raise_ctrl_c


@pytest.fixture
def partial(tmp_path, monkeypatch, capsys):
    """A run of DISP into tmp/part interrupted at its 25th point (checkpoint kept)."""
    monkeypatch.chdir(tmp_path)
    original = interrupt_at(monkeypatch, 25, raise_ctrl_c)
    assert main(["run", *DISP, "--out", "part"]) == 130
    monkeypatch.setattr("peelcont.runner._ProgressBar.__call__", original)
    capsys.readouterr()
    folder = tmp_path / "part"
    assert (folder / "gecko.checkpoint").exists()
    return folder


def test_checkpoint_and_results_record_the_scene_hash_and_code_version(partial):
    from peelcont.continuation.checkpoint import read_metadata
    from peelcont.scene import load_scene

    scene = load_scene(DISP[0], [DISP[i + 1] for i, a in enumerate(DISP) if a == "--set"])
    meta = read_metadata(partial / "gecko.checkpoint")
    assert meta["scene_sha256"] == provenance.scene_hash(scene)
    assert meta["code_version"] == provenance.code_version()
    assert meta["scene"]["material.E"] == 2.0
    saved = json.loads((partial / "gecko.json").read_text())
    assert saved["run"]["scene_sha256"] == meta["scene_sha256"]
    assert saved["run"]["code_version"] == meta["code_version"]
    npz = load_npz(partial / "gecko.npz")
    assert str(npz["run_scene_sha256"]) == meta["scene_sha256"]
    assert str(npz["run_code_version"]) == meta["code_version"]
    first = f"# scene sha256 {meta['scene_sha256']}, {meta['code_version']}"
    assert (partial / "gecko.scene.toml").read_text().startswith(first)
    csv_lines = (partial / "gecko.csv").read_text().splitlines()
    assert csv_lines[0] == first and csv_lines[1].startswith("index,lam,reaction,")


@pytest.mark.parametrize("override, key", [
    ("material.E=20", "material.E"),
    ("mesh.elements=24", "mesh.elements"),
    ("continuation.tolerance=1e-9", "continuation.tolerance"),
    ('loading.control="force"', "loading.control"),
])
def test_resume_with_another_scene_is_refused_naming_the_key(partial, capsys, override, key):
    before = files_bytes(partial, suffixes=("csv", "npz", "json", "scene.toml", "checkpoint"))
    assert main(["run", *DISP, "--set", override, "--out", "part", "--resume"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert f"{key} = " in line and "--force" in line and "another run" in line
    # nothing was overwritten: the E = 2 results stay next to their own scene file
    assert files_bytes(partial, suffixes=("csv", "npz", "json", "scene.toml",
                                          "checkpoint")) == before


def test_resume_with_another_code_version_is_refused(partial, capsys, monkeypatch):
    monkeypatch.setattr(provenance, "code_version", lambda: "peelcont 9.9.9+feedface")
    assert main(["run", *DISP, "--out", "part", "--resume"]) == 2
    assert "code version" in one_error_line(capsys.readouterr().err)


def test_resume_force_continues_and_records_it(partial, capsys):
    # a cutoff far beyond any gap of this run changes the scene's hash, not its path
    assert main(["run", *DISP, "--set", "adhesion.cutoff=1000", "--out", "part", "--resume"]) == 2
    assert "adhesion.cutoff" in one_error_line(capsys.readouterr().err)
    assert main(["run", *DISP, "--set", "adhesion.cutoff=1000", "--out", "part", "--resume",
                 "--force"]) == 0
    saved = json.loads((partial / "gecko.json").read_text())
    forced = saved["run"]["resumed_with_force_from"]
    assert forced["scene_sha256"] != saved["run"]["scene_sha256"]
    assert saved["run"]["scene"]["adhesion.cutoff"] == 1000.0
    assert "resumed with --force" in (partial / "gecko.scene.toml").read_text()


def test_force_without_resume_is_a_usage_error(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as info:
        main(["run", *DISP, "--force"])
    assert info.value.code == 2
    assert list(tmp_path.iterdir()) == []


def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def _flip(path):
    data = bytearray(path.read_bytes())
    i = len(data) // 3
    data[i] ^= 0x10
    path.write_bytes(bytes(data))


def _replace_by_text(path):
    path.write_text("not a checkpoint\n")


def _replace_by_other_npz(path):
    np.savez(path.with_suffix(".tmp.npz"), a=np.arange(3))
    path.with_suffix(".tmp.npz").replace(path)


def _empty(path):
    path.write_bytes(b"")


def _pickled(path):
    np.savez(path.with_suffix(".tmp.npz"), meta=np.array([{"format": 1}], dtype=object))
    path.with_suffix(".tmp.npz").replace(path)


def _unrecorded(path):
    arrays = load_npz(path)
    meta = json.loads(str(arrays["meta"]))
    del meta["metadata"]
    arrays["meta"] = np.array(json.dumps(meta))
    atomic_save_npz(path, arrays, compressed=False)


@pytest.mark.parametrize("damage, fragment", [
    (_truncate, "damaged"), (_flip, "damaged"), (_replace_by_text, "damaged"),
    (_replace_by_other_npz, "damaged"), (_empty, "damaged"), (_pickled, "damaged"),
    (_unrecorded, "records no scene"),
])
def test_a_damaged_checkpoint_is_refused_in_one_line(partial, capsys, damage, fragment):
    damage(partial / "gecko.checkpoint")
    assert main(["run", *DISP, "--out", "part", "--resume"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert fragment in line and "without --resume" in line
    assert "allow_pickle" not in line


def test_another_runs_checkpoint_copied_in_is_refused(tmp_path, partial, capsys, monkeypatch):
    """A checkpoint of another mesh put in place of this run's one."""
    other = ["--set", "mesh.elements=30"]
    original = interrupt_at(monkeypatch, 15, raise_ctrl_c)
    assert main(["run", *DISP, *other, "--out", "other"]) == 130
    monkeypatch.setattr("peelcont.runner._ProgressBar.__call__", original)
    capsys.readouterr()
    (tmp_path / "other" / "gecko.checkpoint").replace(partial / "gecko.checkpoint")
    assert main(["run", *DISP, "--out", "part", "--resume"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert "mesh.elements = 30 in the checkpoint, 20 now" in line
