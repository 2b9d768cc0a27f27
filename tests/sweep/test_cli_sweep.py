"""``peelcont sweep``: the JSON line, reruns, bad input, a missing Dask, the table API."""

from __future__ import annotations

import json
import sys

import pytest

from peelcont.cli import main
from tests.sweep.common import QUICK_FIXED

FIXED = [a for f in QUICK_FIXED for a in ("--set", f)]


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _json(capsys):
    out = capsys.readouterr().out
    return json.loads(out.strip().splitlines()[-1]), out


def test_json_line_has_every_point_under_its_keys_and_a_rerun_reuses_them(cwd, capsys):
    argv = ["sweep", "gecko", "--param", "material.E=2,20", "--param",
            "adhesion.hamaker=0.1,0.2", *FIXED, "--workers", "1", "--json", "--out", "s"]
    assert main(argv) == 0
    first, out = _json(capsys)
    assert first["failed"] == 0 and len(first["points"]) == 4
    assert [(p["material.E"], p["adhesion.hamaker"]) for p in first["points"]] == [
        (2.0, 0.1), (2.0, 0.2), (20.0, 0.1), (20.0, 0.2)]
    for p in first["points"]:
        assert p["status"] == "finished" and p["skipped"] is False
        for k in ("peak_force", "snap_off_u", "peeling_work", "peeling_work_energy"):
            assert isinstance(p[k], float)
    assert "W (int P du)" in out
    files = {p.name for p in (cwd / "s").iterdir()}
    assert {"manifest.json", "summary.csv", "summary.json", "points",
            "peak_force-vs-material.E.png", "peeling_work-vs-adhesion.hamaker.png"} <= files
    assert len(list((cwd / "s" / "points").glob("*.json"))) == 4
    assert not list((cwd / "s").rglob("*.tmp"))
    csv_lines = (cwd / "s" / "summary.csv").read_text().splitlines()
    assert csv_lines[0].startswith("material.E,adhesion.hamaker,status,stop_reason,peak_force")
    assert len(csv_lines) == 5

    # extend the sweep: the four points are reused, the new ones computed
    argv[3] = "material.E=2,20,200"
    assert main(argv) == 0
    second, _ = _json(capsys)
    assert [p["skipped"] for p in second["points"]] == [True] * 4 + [False] * 2
    for a, b in zip(first["points"], second["points"]):
        assert {k: v for k, v in a.items() if k != "skipped"} == {
            k: v for k, v in b.items() if k != "skipped"}


def test_failed_points_are_recorded_with_their_message_and_the_others_go_on(cwd, capsys):
    # E = 1e-6 GPa: the adhered flat strip is not stable (its initial solve raises); and
    # steps of at least 50 with 2 Newton iterations cannot leave u = 0 (the branch fails)
    hard = [f"continuation.{k}" for k in ("initial_step=50", "max_step=50",
                                          "max_lambda_step=100", "max_iterations=2",
                                          "target_iterations=1")]
    argv = ["sweep", "gecko", "--zip", "--param", "material.E=20,1e-6,20", "--param",
            "continuation.min_step=1e-7,1e-7,50", *FIXED, *[a for h in hard for a in
                                                            ("--set", h)],
            "--workers", "1", "--json", "--out", "s", "--no-plot"]
    assert main(argv) == 1
    result, out = _json(capsys)
    ok, raised, failed = result["points"]
    assert result["failed"] == 2
    assert ok["status"] == "finished" and ok["snap_off_u"] > 0
    assert raised["status"] == "error" and "not a stable equilibrium" in raised["message"]
    assert raised["peak_force"] is None
    assert failed["status"] == "failed" and "below min_step = 50" in failed["message"]
    assert "not a stable equilibrium" in out and "below min_step" in out
    # failures are results: a rerun reuses them, --retry-failed computes them again
    assert main(argv) == 1
    assert [p["skipped"] for p in _json(capsys)[0]["points"]] == [True, True, True]
    assert main([*argv, "--retry-failed"]) == 1
    assert [p["skipped"] for p in _json(capsys)[0]["points"]] == [True, False, False]


@pytest.mark.parametrize("argv,fragment", [
    (["--param", "material.E=-1,2"], "material.E = -1.0: must satisfy 1e-09 <= E <= 1e+09"),
    (["--param", "material.Ex=1"], "unknown key material.Ex"),
    (["--param", "material.E=1:9:x"], "range count"),
    (["--param", "geometry.adhesive_length=100,300"], "sweep point"),
    (["--param", "material.E=1,2", "--param", "material.nu=0.1", "--zip"], "as many"),
    (["--param", "material.E=1,2", "--scheduler", "nowhere"], "--scheduler nowhere"),
    (["--param", "material.E=1,2", "--workers", "0"], "--workers 0"),
    (["--param", "material.E=1,2", "--figure", "colour"], "--figure colour"),
    (["nosuchscene", "--param", "material.E=1,2"], "nosuchscene"),
    ([], "no parameter"),
])
def test_bad_input_is_one_line_exit_2_and_nothing_written(cwd, capsys, argv, fragment):
    assert main(["sweep", *argv, "--out", "s"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("peelcont: error: ") and fragment in err
    assert not (cwd / "s").exists()


def test_missing_dask_says_how_to_install_it(cwd, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    assert main(["sweep", "--param", "material.E=1,2", "--scheduler", "local",
                 "--out", "s"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and 'pip install -e ".[dask]"' in err
    assert not (cwd / "s").exists()


def test_a_changed_base_scene_is_refused_unless_forced(cwd, capsys):
    argv = ["sweep", "--param", "material.E=2,20", *FIXED, "--workers", "1", "--out", "s",
            "--no-plot", "--json"]
    assert main(argv) == 0
    capsys.readouterr()
    manifest = (cwd / "s" / "manifest.json").read_text()
    assert main([*argv, "--set", "adhesion.hamaker=0.2"]) == 2
    err = capsys.readouterr().err
    assert "another base scene (adhesion.hamaker: 0.1 -> 0.2)" in err and "--force" in err
    assert (cwd / "s" / "manifest.json").read_text() == manifest
    assert main([*argv, "--set", "adhesion.hamaker=0.2", "--force"]) == 0
    assert [p["skipped"] for p in _json(capsys)[0]["points"]] == [False, False]


def test_a_folder_with_other_files_is_not_swept_into(cwd, capsys):
    (cwd / "s").mkdir()
    (cwd / "s" / "thesis.tex").write_text("keep me")
    assert main(["sweep", "--param", "material.E=2", "--out", "s"]) == 2
    assert "holds other files" in capsys.readouterr().err


def test_a_sweep_file_runs_like_the_command_line(cwd, capsys):
    (cwd / "e.sweep.toml").write_text(
        '[sweep]\nscene = "gecko"\n[sweep.set]\nmesh.elements = 100\n'
        'continuation.stop = "snap-off"\ncontinuation.eigenvalues = 0\n'
        '[sweep.parameters]\nmaterial.E = [2.0, 20.0]\n')
    assert main(["sweep", "e.sweep.toml", "--workers", "1", "--no-plot", "--json"]) == 0
    from_file, _ = _json(capsys)
    assert from_file["folder"] == "e.sweep"
    assert main(["sweep", "--param", "material.E=2,20", *FIXED, "--workers", "1",
                 "--no-plot", "--json", "--out", "cli"]) == 0
    from_cli, _ = _json(capsys)
    strip = ("skipped", "wall_time", "setup_time", "jit_compiles")
    assert ([{k: v for k, v in p.items() if k not in strip} for p in from_file["points"]]
            == [{k: v for k, v in p.items() if k not in strip} for p in from_cli["points"]])


def test_the_library_returns_a_table(cwd):
    pd = pytest.importorskip("pandas")
    from peelcont.sweep import load_table, sweep
    table = sweep("gecko", {"material.E": [2.0, 20.0]},
                  fixed=dict(zip(("mesh.elements", "continuation.stop",
                                  "continuation.eigenvalues"), (100, "snap-off", 0))),
                  out="lib", workers=1, figures=())
    assert isinstance(table, pd.DataFrame)
    assert list(table["material.E"]) == [2.0, 20.0]
    assert (table["status"] == "finished").all()
    assert table.equals(load_table("lib"))


def test_without_pandas_the_table_is_a_record_array(cwd, monkeypatch):
    import numpy as np
    from peelcont.sweep.table import as_table
    monkeypatch.setitem(sys.modules, "pandas", None)
    rows = [{"material.E": 2.0, "status": "finished", "peak_force": 0.1, "skipped": False},
            {"material.E": 20.0, "status": "failed", "peak_force": None, "skipped": True}]
    t = as_table(rows, ("material.E",))
    assert isinstance(t, np.recarray)
    assert t["material.E"].tolist() == [2.0, 20.0]
    assert t.peak_force[0] == 0.1 and np.isnan(t.peak_force[1])
    assert t.status.tolist() == ["finished", "failed"]
