"""The sweep folder: point keys, checksummed results, the lock, the manifest checks."""

from __future__ import annotations

import json
import os

import pytest

from peelcont.scene import load_scene, scene_to_dict
from peelcont.sweep.errors import SweepBusyError, SweepError, SweepMismatchError
from peelcont.sweep.store import SweepFolder, first_difference, scene_key


def _scene(*overrides):
    return scene_to_dict(load_scene("gecko", list(overrides)))


def test_the_key_is_a_function_of_the_full_scene_only():
    a = _scene("material.E=20")
    b = _scene("material.E=20.0", "mesh.elements=300")  # the same scene, written otherwise
    c = _scene("material.E=20.000000000000004")          # the next double
    assert scene_key(a) == scene_key(b) != scene_key(c)
    assert len(scene_key(a)) == 16 and int(scene_key(a), 16) >= 0
    # dict order does not matter
    assert scene_key(dict(reversed(list(a.items())))) == scene_key(a)


def _record(scene):
    return {"code_version": "v1", "values": {"material.E": 20.0}, "scene": scene,
            "result": {"status": "finished", "peak_force": 0.1}, "attempts": 1}


def test_a_result_reads_back_and_damage_is_detected(tmp_path, caplog):
    folder = SweepFolder(tmp_path / "s")
    folder.create()
    scene = _scene("material.E=20")
    key = scene_key(scene)
    folder.save_result(key, _record(scene))
    assert folder.load_result(key, "v1")["result"]["peak_force"] == 0.1
    assert folder.load_result(key, "v2") is None  # other code: computed again
    path = folder.result_path(key)
    text = path.read_text()
    path.write_text(text.replace("0.1", "0.2"))  # a changed digit: checksum mismatch
    assert folder.load_result(key, "v1") is None
    path.write_text(text[: len(text) // 2])       # truncated
    assert folder.load_result(key, "v1") is None
    assert "corrupt result file" in caplog.text
    # a valid record under another point's name
    other = scene_key(_scene("material.E=30"))
    path.write_text(text)
    os.replace(path, folder.result_path(other))
    assert folder.load_result(other, "v1") is None


def test_the_lock_keeps_a_second_sweep_out_and_is_released(tmp_path):
    folder = SweepFolder(tmp_path / "s")
    folder.create()
    with folder.locked():
        with pytest.raises(SweepBusyError) as info:
            with SweepFolder(tmp_path / "s").locked():
                pass
        assert f"pid {os.getpid()}" in str(info.value)
    with SweepFolder(tmp_path / "s").locked():  # released on exit
        pass


def test_the_manifest_refuses_another_base_scene_or_code_unless_forced(tmp_path):
    folder = SweepFolder(tmp_path / "s")
    folder.create()
    base = _scene("mesh.elements=100")
    m = {"format": 1, "code_version": "v1", "base_scene": base,
         "base_scene_key": scene_key(base)}
    assert folder.check_manifest(m, force=False) is None
    folder.write_manifest(m)
    assert folder.check_manifest(m, force=False)["code_version"] == "v1"
    other = _scene("mesh.elements=120")
    m2 = dict(m, base_scene=other, base_scene_key=scene_key(other))
    with pytest.raises(SweepMismatchError, match=r"mesh\.elements: 100 -> 120"):
        folder.check_manifest(m2, force=False)
    with pytest.raises(SweepMismatchError, match="swept with peelcont v1, this is v2"):
        folder.check_manifest(dict(m, code_version="v2"), force=False)
    assert folder.check_manifest(m2, force=True)["code_version"] == "v1"
    (folder.path / "manifest.json").write_text("{")
    with pytest.raises(SweepError, match="unreadable manifest"):
        folder.check_manifest(m, force=False)
    assert folder.check_manifest(m, force=True) is None
    assert json.loads(json.dumps(m))  # plain JSON


def test_first_difference_names_the_key_path():
    assert first_difference({"a": {"b": 1, "c": 2}}, {"a": {"b": 1, "c": 3}}) == "a.c: 2 -> 3"
    assert first_difference({"a": 1}, {"a": 1}) is None
