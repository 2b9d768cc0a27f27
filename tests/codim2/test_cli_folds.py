"""``peelcont folds``: its JSON last line, its files, and bad input (exit 2, one line on
stderr, nothing written)."""

from __future__ import annotations

import json

import pytest

from peelcont.cli import main


def test_folds_json_and_files(tmp_path, capsys):
    out = tmp_path / "f"
    rc = main(["folds", "--set", "mesh.elements=100", "--param", "material.E=2:20", "--log",
               "--out", str(out), "--json"])
    captured = capsys.readouterr()
    assert rc == 0
    obj = json.loads(captured.out.strip().splitlines()[-1])
    assert obj["status"] == "finished"
    assert obj["cusps"] == []
    es = [p["material.E"] for p in obj["points"]]
    assert es[0] == pytest.approx(2.0) and es[-1] == pytest.approx(20.0)
    for p in obj["points"]:
        assert set(p) >= {"material.E", "u", "force", "peeling_work"}
        assert p["u"] > 0 and p["peeling_work"] > 0
    for ext in ("csv", "json", "png"):
        assert (out / f"gecko-folds.{ext}").is_file()


@pytest.mark.parametrize("param,why", [
    ("material.E", "KEY=LO:HI"),
    ("material.E=a:3", "numbers"),
    ("material.E=3:2", "LO < HI"),
    ("material.E=20:30", "must lie in"),
    ("beam.shear=0:1", "not a numeric scene key"),
    ("material.E=-1:3", "material.E"),
])
def test_folds_bad_input(tmp_path, capsys, param, why):
    out = tmp_path / "never"
    rc = main(["folds", "--param", param, "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2
    assert len(err) == 1 and why in err[0]
    assert not out.exists()


def test_folds_log_needs_positive_range(capsys):
    assert main(["folds", "--param", "material.E=0:3", "--log"]) == 2
    assert "LO > 0" in capsys.readouterr().err


def test_fold_curve_study_quick(tmp_path):
    """The study in quick mode: its contract, the cusp, and the fold-vs-branch agreement."""
    from peelcont.studies import fold_curve
    from tests.studies.contract import assert_follows_contract

    result = fold_curve.run(quick=True)
    assert_follows_contract("fold-curve", result)
    key = result["key"]
    assert key["status"] == "finished"
    (cusp,) = key["cusps"]
    assert 1e3 < cusp["E_over_E0"] < 1e4 and cusp["status"] == "located"
    # the curve's own cusp record, as `peelcont folds --json` gives it: the parameter
    # under its scene key, u and the tolerance of u
    (c,) = result["curve"]["cusps"]
    assert c["material.E"] == cusp["E"] and c["u"] == cusp["u"]
    assert 0 < c["tolerance"] == cusp["tolerance"] < 1e-3 * c["u"]
    assert len(key["agreement"]) == 2
    assert key["max_relative_difference_u"] < 1e-6
    assert key["max_relative_difference_W"] < 1e-6
    paths = fold_curve.write(result, tmp_path)
    assert sorted(p.suffix for p in paths) == [".csv", ".json", ".png"]


def test_folds_refuse_a_cutoff(tmp_path, capsys):
    out = tmp_path / "never"
    rc = main(["folds", "--set", "adhesion.cutoff=5", "--param", "material.E=1:3",
               "--out", str(out)])
    assert rc == 2 and "adhesion.cutoff" in capsys.readouterr().err
    assert not out.exists()
