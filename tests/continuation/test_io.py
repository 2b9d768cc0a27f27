"""Atomic file writing (peelcont.io): all or nothing, no stray temporary files."""

import json

import numpy as np
import pytest

from peelcont.io import (atomic_open, atomic_save_npz, atomic_write_json, atomic_write_text,
                         jsonable, load_npz)


def test_text_and_npz_round_trip(tmp_path):
    atomic_write_text(tmp_path / "a.txt", "héllo")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo"
    arrays = {"x": np.arange(5.0), "s": np.array("text")}
    atomic_save_npz(tmp_path / "a.npz", arrays)
    back = load_npz(tmp_path / "a.npz")
    assert back["x"].tobytes() == arrays["x"].tobytes() and str(back["s"]) == "text"


def test_failure_keeps_the_old_file_and_no_temporaries(tmp_path):
    target = tmp_path / "keep.txt"
    atomic_write_text(target, "old")
    with pytest.raises(RuntimeError):
        with atomic_open(target, "w") as f:
            f.write("half of the new")
            raise RuntimeError("crash while writing")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"]


def test_json_is_standard(tmp_path):
    obj = {"a": np.float64(np.nan), "b": [np.int64(3), np.inf], "c": np.array([1.5, 2.0]),
           "d": np.bool_(True)}
    atomic_write_json(tmp_path / "x.json", obj)
    assert json.loads((tmp_path / "x.json").read_text()) == \
        {"a": None, "b": [3, None], "c": [1.5, 2.0], "d": True}
    assert jsonable({"k": (1, 2)}) == {"k": [1, 2]}


def test_only_writing_modes():
    with pytest.raises(ValueError):
        with atomic_open("x", "r"):
            pass
