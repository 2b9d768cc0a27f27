"""The benchmark of issue 6 at toy sizes: structure and sanity, never timings.

Every part runs with :data:`TINY` and the table is built from them; these checks run
with ``-m slow`` (the parts take about 15 s), the default run keeps the script's shape.
The cold start compiles every kernel (10–30 s), so its row is checked here with a warm
start measured by the same subprocess, and the real cold start runs in the slow test of
the whole quick mode.
"""

from __future__ import annotations

import json
import math

import pytest

from peelcont import studies_cli
from studies import benchmark as bench

TINY = bench.Settings(repeats=1, long_repeats=1, elements=30, micro_rounds=3, calls=20,
                      sample_states=2, table1_elements=20, memory_elements=(30,),
                      scaling_elements=(20, 40), scaling_u_max=1.0, peer_elements=30,
                      peer_u_max=1.0, floor_repeats=1, floor_peak_sweeps=20,
                      floor_mix_sweeps=4)

#: The rows every table must have, section by section (quantities in order).
GECKO_ROWS = ("time (set-up + continuation)", "points", "Newton iterations")
EXPECTED = {
    "iteration": (
        "engine, per linearize-factor-solve cycle", "engine, per counted Newton correction",
        "assembly: beam", "assembly: adhesion", "state scatter and free-DOF extraction",
        "factorization (banded LDLᵀ, numba)", "bordered solve (R and ∂R/∂λ in one sweep)",
        "energies (once per point, per iteration)", "Python overhead", "inertia",
        "eigenvalues, 3 lowest, Lanczos (per call)", "eigenvalues, 3 lowest, LAPACK (per call)",
        "eigenvalues in the default branch (per point)"),
    "gecko branch, to snap-off, 3 eigenvalues": GECKO_ROWS,
    "gecko branch, to snap-off, 0 eigenvalues": GECKO_ROWS,
    "gecko branch, whole branch, 3 eigenvalues": GECKO_ROWS,
    "gecko branch, whole branch, 0 eigenvalues": GECKO_ROWS,
    "Table 1 set": ("1 worker", "2 workers", "slowest branch (1 worker)"),
    "start-up": ("cold (empty numba cache)", "warm (cache populated)"),
    "scaling": ("20 elements, per point", "40 elements, per point"),
    "peer": ("peer, per point", "production, per point, 3 eigenvalues", "speed-up, 3 eigenvalues",
             "production, per point, 0 eigenvalues", "speed-up, 0 eigenvalues"),
    "floor": ("floor of one iteration", "engine iteration / floor", "numerical parts / floor",
              "beam / its floor", "adhesion / its floor", "factorization / its floor",
              "solves / its floor"),
    "targets": tuple(t[0] for t in bench.TARGETS.values()),
}
#: A difference of two separately timed branches: noise may make it ≤ 0 at toy sizes.
DIFFERENCES = {"eigenvalues in the default branch (per point)"}


#: The parts take about 15 s at toy sizes: the checks of the table run with -m slow,
#: with the whole quick mode; the default run keeps the script's shape.
SLOW = pytest.mark.slow


@pytest.fixture(scope="module")
def parts():
    bench.warm_up()
    out = {"gecko": bench.gecko_branches(TINY)}
    snap = out["gecko"]["snap_off"]
    out["iteration"] = bench.iteration_split(TINY, snap)
    out["peer"] = bench.peer(TINY)
    out["scaling"] = bench.scaling(TINY)
    out["floor"] = bench.floor(TINY, out["iteration"])
    out["table1"] = bench.table1_set(TINY)
    out["memory"] = bench.memory(TINY)
    warm = bench._median_runs([bench._child(TINY.elements)])
    out["startup"] = {"cold": warm, "warm": warm}  # the cold start: see the docstring
    return out


@pytest.fixture(scope="module")
def result(parts):
    return bench.assemble(parts, TINY, True, bench.machine())


def test_script_has_the_study_shape_but_is_not_a_study():
    """A developer's script of the checkout (it needs the repository's ``symbolic``):
    shaped like a study, but not one of the installed ``peelcont study`` list."""
    assert bench.NAME == "benchmark" and "benchmark" not in studies_cli.discover()
    for attribute in ("run", "write", "main"):
        assert callable(getattr(bench, attribute))


@SLOW
def test_table_has_every_row(result):
    expected = dict(EXPECTED, **{"peak memory": ("numba's own floor",
                                                 "30 elements, to snap-off")})
    found = {}
    for row in result["rows"]:
        found.setdefault(row["section"], []).append(row["quantity"])
    assert found == {k: list(v) for k, v in expected.items()}
    assert result["table"]["quantity"] == [r["quantity"] for r in result["rows"]]


@SLOW
def test_memory_reports_numba_s_own_floor_below_the_run(parts):
    """The floor row measures a process that runs numba at all; a run holds more."""
    for r in parts["memory"].values():
        assert 50e6 < r["numba_floor"] < r["rss_peak"]
        assert r["rss_import"] < r["rss_peak"]


@SLOW
def test_numbers_are_finite_and_positive(result):
    for row in result["rows"]:
        assert math.isfinite(row["value"]), row
        if row["quantity"] not in DIFFERENCES:
            assert row["value"] > 0, row


@SLOW
def test_parts_are_consistent(parts):
    it = parts["iteration"]
    assert it["engine"] == pytest.approx(it["python"] + it["numerical"] + it["extraction"]
                                         + it["energies"])
    snap = parts["gecko"]["snap_off"]
    assert snap["3"]["snap_off_u"] is not None and snap["3"]["status"] == "finished"
    assert snap["3"]["points"] == snap["0"]["points"]  # eigenvalues only observe
    assert snap["3"]["eigen_solves"] > 0 == snap["0"]["eigen_solves"]
    whole = parts["gecko"]["whole"]["3"]
    assert whole["points"] > snap["3"]["points"]
    # both worker counts trace the same 8 branches to snap-off
    runs = [parts["table1"][str(w)]["branches"] for w in bench.WORKERS]
    assert [b["ratio"] for b in runs[0]] == list(bench.TABLE1_RATIOS)
    assert [b["points"] for b in runs[0]] == [b["points"] for b in runs[1]]
    assert all(b["status"] == "finished" and b["snap_off_u"] for b in runs[0])
    # the peer and production cover the same range
    p = parts["peer"]
    assert p["peer"]["u_end"] == pytest.approx(TINY.peer_u_max)
    assert p["production_3"]["u_end"] == pytest.approx(TINY.peer_u_max)
    mem = parts["memory"]["30"]
    assert mem["rss_peak"] >= mem["rss_setup"] >= mem["rss_import"] > mem["rss_start"] > 0
    assert mem["states_bytes"] > 0
    for kind in ("ratio_to_linear", "per_iteration_ratio_to_linear"):
        assert parts["scaling"]["20"][kind] == pytest.approx(1.0)


@SLOW
def test_targets_carry_no_verdict_in_quick_mode(result):
    assert set(result["targets"]) == set(bench.TARGETS)
    for t in result["targets"].values():
        assert t["status"] == "quick" and t["met"] is None
        assert t["note"]  # the measurement that bounds the target
        assert math.isfinite(t["value"]) and t["value"] > 0


@SLOW
def test_verdicts_of_full_mode(parts):
    verdict = bench.targets(parts, quick=False)
    for key, t in verdict.items():
        bound, sense = bench.TARGETS[key][1], bench.TARGETS[key][3]
        assert t["met"] == (t["value"] <= bound if sense == "<=" else t["value"] >= bound)
        assert t["status"] == ("met" if t["met"] else "not met")


@SLOW
def test_write_and_format(result, tmp_path):
    paths = bench.write(result, tmp_path)
    assert sorted(p.name for p in paths) == ["benchmark.csv", "benchmark.json",
                                             "benchmark.png"]
    saved = json.loads((tmp_path / "benchmark.json").read_text())
    assert saved["rows"] == json.loads(json.dumps(result["rows"]))
    assert len((tmp_path / "benchmark.csv").read_text().splitlines()) == len(result["rows"]) + 1
    text = bench.format_table(result)
    for row in result["rows"]:
        assert row["quantity"] in text


@pytest.mark.slow
def test_quick_mode_runs_whole():
    """The quick mode end to end, cold start included (tens of seconds)."""
    res = bench.run(quick=True)
    assert {r["section"] for r in res["rows"]} >= set(EXPECTED)
    for row in res["rows"]:
        assert math.isfinite(row["value"])
    json.dumps(res, allow_nan=False)
