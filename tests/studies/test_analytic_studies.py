"""The analytic studies of issue 5 in quick mode, and the ``peelcont study`` command.

Every reference is docs/theory.md §6 (its table as transcribed once in
``tests/analytic/theory_values.py``) or physics that docs/theory.md states; none is a
study's own earlier output. The key numbers do not depend on the grid (maxima and crossings
are refined by root finding), so the quick runs are checked against the full digits of
docs/theory.md §6.
"""

from __future__ import annotations

import argparse
import csv
import functools
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import peelcont
from peelcont import studies_cli
from peelcont.cli import main

from ..analytic.theory_values import PARTIAL_WORK_CHECK, THEORY_TABLE, assert_matches_theory
from tests.studies.contract import assert_follows_contract

#: The source checkout these tests run in (its studies/ holds the scripts).
REPOSITORY = Path(__file__).resolve().parents[2]

ANALYTIC = ("kendall", "partial-work-radius", "partial-work-height", "partial-work-angle",
            "rigid-limits")

THEORY = {key: (stated, factor, approximate)
          for key, stated, factor, approximate in THEORY_TABLE}


def assert_theory(value, key):
    stated, factor, approximate = THEORY[key]
    assert_matches_theory(value, stated, factor, approximate)


def assert_check_values(check):
    """docs/theory.md §6 (S9) check: h = 10 nm, R0 = 50 nm, α_d = π/2."""
    assert (check["h"], check["R0"]) == (PARTIAL_WORK_CHECK["h"], PARTIAL_WORK_CHECK["R0"])
    assert_matches_theory(check["w_T_over_w_inf"], PARTIAL_WORK_CHECK["w_T"],
                          approximate=True)
    assert_matches_theory(check["w_M_over_w_inf"], PARTIAL_WORK_CHECK["w_M"],
                          approximate=True)


@functools.cache
def quick(name):
    """The quick-mode result of the study ``name``, computed once per session."""
    return studies_cli.load_study(name).run(quick=True)


# --- the contract -------------------------------------------------------------------

@pytest.mark.parametrize("name", ANALYTIC)
def test_study_follows_the_contract(name):
    assert_follows_contract(name, quick(name))


@pytest.mark.parametrize("name", ANALYTIC)
def test_write_produces_csv_json_png_atomically(name, tmp_path):
    module = studies_cli.load_study(name)
    result = quick(name)
    paths = module.write(result, tmp_path)
    expected = {f"{name}.csv", f"{name}.json", f"{name}.png"}
    assert {p.name for p in paths} == expected
    assert {p.name for p in tmp_path.iterdir()} == expected  # no temporary file left
    summary = json.loads((tmp_path / f"{name}.json").read_text())
    assert summary == json.loads(json.dumps({k: v for k, v in result.items() if k != "table"}))
    with open(tmp_path / f"{name}.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(result["table"])
    assert len(rows) - 1 == len(next(iter(result["table"].values())))
    assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- kendall (Fig 2) ----------------------------------------------------------------

def test_kendall_matches_theory():
    key = quick("kendall")["key"]
    assert_theory(key["w_inf"], "work_of_adhesion")
    assert_theory(key["w_inf_over_Eh"], "work_of_adhesion_over_Eh")
    assert_theory(key["force_90"], "kendall_force_90")
    assert key["force_90_by_gamma"]["gamma=1"] == key["force_90"]


def test_kendall_normalised_limits():
    """docs/theory.md §6: F/F_ref = √γ at α = 0 and → γ when w/(Eh) ≪ 1 − cos α. Expanding
    Kendall's root, F/F_ref = γ (1 − O((γ − 1) w/(Eh))) at 180°, so the deviation is
    bounded by w∞/(Eh) itself."""
    key = quick("kendall")["key"]
    small = float(THEORY["work_of_adhesion_over_Eh"][0])
    for gamma in (0.5, 1.0, 2.0):
        label = f"gamma={gamma:g}"
        assert key["F_over_Fref_at_0"][label] == pytest.approx(math.sqrt(gamma), rel=1e-12)
        assert key["F_over_Fref_at_180"][label] == pytest.approx(gamma, rel=small)
        # α = 0: F = √(2 w E h), all of the adhesion paid by stretching
        assert key["F_over_EA_at_0"][label] == pytest.approx(math.sqrt(2 * gamma * small),
                                                             rel=1e-4)


def test_kendall_curves():
    table = quick("kendall")["table"]
    assert table["alpha_deg"][0] == 0 and table["alpha_deg"][-1] == 180
    for gamma in ("0.5", "1", "2"):
        force = table[f"F_over_EA_gamma={gamma}"]
        assert all(a > b for a, b in zip(force, force[1:]))  # F falls with α
    assert all(r == pytest.approx(1.0, rel=1e-14) for r in table["F_over_Fref_gamma=1"])


# --- partial works (Figs 4, 5, 6) ---------------------------------------------------

def test_partial_work_radius():
    key = quick("partial-work-radius")["key"]
    assert_theory(key["w_inf"], "work_of_adhesion")
    assert_check_values(key["check"])
    totals = key["total_over_w_inf_at_R0_max"]
    for h in ("3", "10", "30"):  # docs/theory.md §6: w_T + w_M → w∞ for h ≳ 3 nm
        assert totals[f"h={h}"] == pytest.approx(1.0, abs=0.02)
    assert totals["h=0.5"] < 0.9  # docs/theory.md §6: well below w∞ under h ≈ 1 nm
    crossings = key["moment_share_crossing_h_over_R0"]
    for h in ("3", "10", "30"):  # theory §6: w_M exceeds 5 % of the total when h/R0 > 0.1
        assert 0.1 / 1.5 < crossings[f"h={h}"] < 0.1 * 1.5


def test_partial_work_radius_curves():
    result = quick("partial-work-radius")
    table = result["table"]
    for h in result["parameters"]["heights"]:
        w_m = table[f"w_M_over_w_inf_h={h:g}"]
        assert all(a > b for a, b in zip(w_m, w_m[1:]))  # the moment matters less as R0 grows
        total = [t + m for t, m in zip(table[f"w_T_over_w_inf_h={h:g}"], w_m)]
        assert all(0 < t < 1 for t in total)


def test_partial_work_height():
    key = quick("partial-work-height")["key"]
    assert_check_values(key["check"])
    assert set(key["h_at_total_fraction"]) == {f"R0={r:g}" for r in (5, 10, 20, 50, 100, 500)}
    for radius, h in key["h_at_total_fraction"].items():
        # docs/theory.md §6: well below w∞ under h ≈ 1 nm, w∞ for h ≳ 3 nm; 95 % lies
        # in between
        assert 0.5 < h < 3.0, radius
        assert key["total_over_w_inf_at_h_thick"][radius] == pytest.approx(1.0, abs=0.02)
        assert key["total_over_w_inf_at_h_min"][radius] < 0.9


def test_partial_work_angle():
    key = quick("partial-work-angle")["key"]
    cases = key["cases"]
    assert_check_values(cases["h=10,R0=50"])
    # docs/theory.md §6: saturation needs α_d ≳ 20° (reference strip, R0 near its 52 nm)
    assert 10.0 < cases["h=10,R0=50"]["saturation_angle_deg"] < 25.0
    # the face opens like R0 α²/2: a wider circle saturates at a smaller angle
    angles = [cases[f"h=10,R0={r}"]["saturation_angle_deg"] for r in (5, 50, 500)]
    assert angles[0] > angles[1] > angles[2]


def test_partial_work_angle_curves_grow_and_saturate():
    result = quick("partial-work-angle")
    table = result["table"]
    for label, case in result["key"]["cases"].items():
        for part in ("w_T", "w_M"):
            works = table[f"{part}_over_w_inf_{label}"]
            assert works[0] == 0.0
            assert all(b >= a for a, b in zip(works, works[1:]))
            assert works[-1] == pytest.approx(case[f"{part}_over_w_inf"], rel=1e-9)


# --- rigid limits -------------------------------------------------------------------

def test_rigid_limits_match_theory():
    key = quick("rigid-limits")["key"]
    assert_theory(key["P_inf_1"], "rigid_fixed_rotation_force")
    assert_theory(key["P_inf_2"]["force"], "rigid_free_rotation_force")
    assert_theory(key["P_inf_2"]["angle"], "rigid_free_rotation_angle")
    assert_theory(key["P_inf_free"]["force"], "rigid_free_strip_force")
    assert_theory(key["P_inf_free"]["u"], "rigid_free_strip_u")
    assert_theory(key["P_inf_free"]["v"], "rigid_free_strip_v")


def test_rigid_limits_order_and_curves():
    result = quick("rigid-limits")
    key, table = result["key"], result["table"]
    # rotation spreads the gaps, a free corner gives way: P∞,free < P∞,2 < P∞,1
    assert key["P_inf_free"]["force"] < key["P_inf_2"]["force"] < key["P_inf_1"]
    assert max(table["P_hinged"]) <= key["P_inf_2"]["force"] * (1 + 1e-9)
    assert max(table["P_free"]) <= key["P_inf_free"]["force"] * (1 + 1e-9)
    assert all(v < 0 for v in table["v_free"])  # S8b: the free corner presses into the wall


# --- peelcont study -----------------------------------------------------------------

def test_study_list(capsys):
    assert main(["study", "--list"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    lines = {line.split()[0]: line for line in out.splitlines()}
    for name in ANALYTIC:
        assert lines[name].endswith(studies_cli.discover()[name].summary)
    assert "kernel-timing" not in lines and "_common" not in lines


def test_study_runs_and_writes_into_the_output_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(studies_cli, "default_output_dir", lambda: tmp_path)
    assert main(["study", "kendall", "--quick"]) == 0
    lines = capsys.readouterr().out.splitlines()
    printed = {k: v for k, _, v in (line.partition(" = ") for line in lines[:-1])}
    assert_theory(float(printed["force_90"]), "kendall_force_90")  # printed to 6 digits
    assert lines[-1].startswith("kendall: run ") and "(quick)" in lines[-1]
    assert {p.name for p in tmp_path.iterdir()} == {"kendall.csv", "kendall.json",
                                                   "kendall.png"}


def test_study_command_honours_out(tmp_path, capsys):
    args = argparse.Namespace(name="kendall", list=False, quick=True, out=str(tmp_path / "o"))
    assert studies_cli.study_command(args) == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["kendall.csv",
                                                                 "kendall.json", "kendall.png"]


def test_study_script_runs_standalone(tmp_path):
    """The repository's thin script runs the package's study."""
    script = REPOSITORY / "studies" / "kendall.py"
    proc = subprocess.run([sys.executable, str(script), "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kendall.csv", "kendall.json",
                                                         "kendall.png"]


def test_every_study_has_its_script():
    """One runnable script per study in the repository's studies/, and no script of a
    study the package does not have."""
    scripts = {p.stem for p in (REPOSITORY / "studies").glob("*.py")
               if "script_main(" in p.read_text(encoding="utf-8")}
    assert scripts == {info.path.stem for info in studies_cli.discover().values()}
    for name, info in studies_cli.discover().items():
        text = (REPOSITORY / "studies" / info.path.name).read_text(encoding="utf-8")
        assert f'script_main("{name}", __file__)' in text
        assert text.splitlines()[0] == '"""' + info.summary


def test_unknown_study_is_one_line_error(capsys):
    assert main(["study", "no-such-study"]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert len(err.splitlines()) == 1
    assert err.startswith("peelcont: error: unknown study 'no-such-study'")
    assert all(name in err for name in ANALYTIC)


def test_studies_are_found_in_an_installed_package_without_the_source_tree(tmp_path):
    """Only the package, copied into a fresh folder (no studies/ next to it, no checkout on
    the path): ``peelcont study`` lists the studies from the package and writes a study's
    files into the current folder."""
    site, work = tmp_path / "site", tmp_path / "work"
    shutil.copytree(Path(peelcont.__file__).parent, site / "peelcont",
                    ignore=shutil.ignore_patterns("__pycache__"))
    work.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "peelcont.cli", *args], cwd=work,
                              env=env, capture_output=True, text=True, timeout=300,
                              check=False)

    where = subprocess.run([sys.executable, "-c", "import peelcont; print(peelcont.__file__)"],
                           cwd=work, env=env, capture_output=True, text=True, check=True)
    assert Path(where.stdout.strip()).parent == site / "peelcont"
    listed = cli("study", "--list")
    assert listed.returncode == 0, listed.stderr
    assert {line.split()[0] for line in listed.stdout.splitlines()} == set(
        studies_cli.discover())
    ran = cli("study", "kendall", "--quick")
    assert ran.returncode == 0, ran.stderr
    assert sorted(p.name for p in work.iterdir()) == ["kendall.csv", "kendall.json",
                                                     "kendall.png"]
    assert not (site / "peelcont" / "studies" / "output").exists()


def test_discovery_keeps_only_modules_with_name_and_run(tmp_path, monkeypatch):
    files = {
        "_helper.py": "def run(): pass\n",
        "benchmark_speed.py": '"""Not a study."""\ndef run(): pass\n',
        "benchmark_study.py": '"""A benchmark that is a study."""\nNAME = "bench"\n'
                              "def run(quick=False): return {}\n",
        "no_run.py": 'NAME = "no-run"\n',
        "plain.py": '"""Plain study.\n\nMore."""\nNAME = "plain"\ndef run(quick=False): pass\n',
    }
    for file, text in files.items():
        (tmp_path / file).write_text(text)
    monkeypatch.setattr(studies_cli, "studies_dir", lambda: tmp_path)
    found = studies_cli.discover()
    assert list(found) == ["bench", "plain"]
    assert found["plain"].summary == "Plain study."
    (tmp_path / "plain_again.py").write_text('NAME = "plain"\ndef run(quick=False): pass\n')
    with pytest.raises(studies_cli.StudyError, match="both"):
        studies_cli.discover()


def test_writers_refuse_nan_and_leave_nothing(tmp_path):
    from peelcont.studies import _common

    with pytest.raises(ValueError):
        _common.write_json(tmp_path / "x.json", {"a": math.nan})
    with pytest.raises(ValueError):
        _common.write_csv(tmp_path / "x.csv", {"a": [1.0, math.inf]})
    with pytest.raises(ValueError):
        _common.write_csv(tmp_path / "x.csv", {"a": [1.0], "b": [1.0, 2.0]})
    assert list(tmp_path.iterdir()) == []


def test_study_files_get_the_umask_permissions(tmp_path):
    """peelcont.io's atomic files are created like any new file (readable by others under
    the usual umask), not private to the user as a temporary file would be."""
    from peelcont.studies import _common

    mask = os.umask(0)
    os.umask(mask)
    path = _common.write_json(tmp_path / "x.json", {"a": 1})
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask
