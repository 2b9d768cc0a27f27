"""The arithmetic of the point-cost benchmark (studies/benchmark_point_cost.py) on
synthetic rounds: the ratio of a point to its linearizations and the savings of a
switch. No timing assertions."""

from __future__ import annotations

import pytest

from studies import benchmark_point_cost as pc


def _branch(cpu, points, linearizations):
    return {"wall_time": 2 * cpu, "cpu_time": cpu, "points": points,
            "kernel_time": 2e-3 * linearizations,  # 1 ms of CPU each, at the wall's rate
            "linearizations": linearizations, "newton_iterations": points,
            "eigen_solves": points, "status": "finished", "snap_off_u": 150.0}


def test_ratio_and_savings_from_the_rounds():
    # default: 100 points, 200 linearizations of 1 ms each -> kernels 2 ms per point;
    # 3 ms per point without eigenvalues, 5 ms with: ratios 1.5 and 2.5
    default = {"lin": [1e-3, 1e-3, 1e-3], "0": [_branch(0.3, 100, 200)] * 3,
               "3": [_branch(0.5, 100, 200)] * 3}
    # a switch: linearizations 20 % cheaper, points 10 % cheaper
    switch = {"lin": [0.8e-3] * 3, "0": [_branch(0.27, 100, 200)] * 3,
              "3": [_branch(0.45, 100, 200)] * 3}
    out = pc.summarize({"default": default, "gauss_points = 1": switch})
    d = out["default"]
    assert d["0"]["ratio"] == pytest.approx(1.5)
    assert d["3"]["ratio"] == pytest.approx(2.5)
    assert d["0"]["in_run_ratio"] == pytest.approx(1.5)  # the same from one trace
    assert d["3"]["in_run_ratio"] == pytest.approx(2.5)
    assert d["0"]["kernels_per_point"] == pytest.approx(2e-3)
    assert d["eigen_per_point"] == pytest.approx(2e-3)
    s = out["gauss_points = 1"]
    assert s["linearization_saving"] == pytest.approx(0.2)
    assert s["0"]["saving"] == pytest.approx(0.1)
    assert s["3"]["saving"] == pytest.approx(0.1)
    rows = pc.table_rows(out, pc.QUICK, quick=True)
    ratios = [r for r in rows if r["quantity"].startswith("point / its linearizations")]
    assert [r["status"] for r in ratios] == ["quick", "quick"]
    assert {r["target"] for r in ratios} == {"≤ 1.5 ×", "≤ 2 ×"}
    in_run = [r for r in rows if r["quantity"].startswith("in-run point")]
    assert [r["value"] for r in in_run] == pytest.approx([1.5, 2.5])
    assert [r["status"] for r in in_run] == ["quick", "quick"]
    assert any(r["quantity"] == "gauss_points = 1" and "saving +10.0 % per point" in r["note"]
               for r in rows)


def test_shear_rows_per_point():
    counts = {"GA_s = 1 EA": {"points": 100, "linearizations": 200, "newton_iterations": 95,
                              "predictor_only": 5, "snap_off_u": 148.9},
              "shear-rigid element": {"points": 50, "linearizations": 103,
                                      "newton_iterations": 50, "predictor_only": 0,
                                      "snap_off_u": None}}
    rows = pc.shear_rows(counts, pc.QUICK)
    assert [r["quantity"] for r in rows] == ["GA_s = 1 EA", "shear-rigid element"]
    assert [r["value"] for r in rows] == pytest.approx([2.0, 2.06])
    assert "0.950 Newton corrections per point, 5 of 100 points" in rows[0]["note"]
    assert rows[1]["note"].startswith("2.060 linearizations per point;")
    assert "snap-off at —" in rows[1]["note"]
