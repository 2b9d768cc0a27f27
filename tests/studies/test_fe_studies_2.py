"""The FE studies max-force, kendall-angle, pure-bending and accuracy-cost in quick mode.

References, none of them a study's own output: docs/theory.md §6 (its table as transcribed
in ``tests/analytic/theory_values.py``); Kendall's formula and the pure-bending moment
evaluated here from the expressions of docs/theory.md §6; the finite-thickness work of
adhesion computed here from (S4)/(S5); the energy balance of a peel whose adhered part is
held at X = 0 (derived in ``studies/kendall_angle.py``, solved here as a quadratic with
numpy); the free rigid strip's P∞,free (S8b); the formal second order of the discretisation.
"""

from __future__ import annotations

import csv
import functools
import json
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from peelcont import studies_cli
from peelcont.cli import main

from ..analytic.theory_values import THEORY_TABLE, assert_matches_theory
from tests.studies.contract import assert_follows_contract

FE = ("max-force", "kendall-angle", "pure-bending", "accuracy-cost")
#: Files a study writes besides its csv, json and png.
EXTRA_FILES = {"accuracy-cost": {"accuracy-cost.md", "accuracy-cost-recommendation.csv"}}

THEORY = {key: (stated, factor, approximate)
          for key, stated, factor, approximate in THEORY_TABLE}

HAMAKER, R0, H = 0.1, 0.4, 10.0           # GPa nm³, nm, nm (docs/theory.md §3)
W_INF = float(THEORY["work_of_adhesion"][0]) * 1e-3   # J/m²
P_INF_FREE = float(THEORY["rigid_free_strip_force"][0])
P_INF_2 = float(THEORY["rigid_free_rotation_force"][0])


def assert_theory(value, key):
    stated, factor, approximate = THEORY[key]
    assert_matches_theory(value, stated, factor, approximate)


@functools.cache
def quick(name):
    """The quick-mode result of the study ``name``, computed once per session."""
    return studies_cli.load_study(name).run(quick=True)


def kendall(E, alpha, w=W_INF):
    """docs/theory.md §6: F = EA (√((1 − cos α)² + 2w/(Eh)) − (1 − cos α)), EA = E h."""
    a = 1.0 - math.cos(alpha)
    return E * H * (math.sqrt(a * a + 2.0 * w / (E * H)) - a)


def held_kendall(E, alpha, w):
    """Positive root f = F/EA of ½ sin²α f² + (1 − cos α) f − w/(Eh) = 0."""
    roots = np.roots([0.5 * math.sin(alpha) ** 2, 1.0 - math.cos(alpha), -w / (E * H)])
    return E * H * max(r.real for r in roots if abs(r.imag) < 1e-15)


@functools.cache
def finite_h_work():
    """w_h = V(r1) − V(r1 + h) at the film's gap, T(r1) = T(r1 + h), from (S4), (S5)."""
    def T(r):
        return HAMAKER / (2 * math.pi * R0**3) * ((R0 / r) ** 9 / 45 - (R0 / r) ** 3 / 3)

    def V(r):
        return HAMAKER / (2 * math.pi * R0**2) * (-(R0 / r) ** 8 / 360 + (R0 / r) ** 2 / 6)

    r1 = brentq(lambda r: T(r) - T(r + H), 15 ** (-1 / 6) * R0, 5 ** (-1 / 6) * R0,
                xtol=1e-15)
    return V(r1) - V(r1 + H)


# --- the contract -------------------------------------------------------------------

@pytest.mark.parametrize("name", FE)
def test_study_follows_the_contract(name):
    assert_follows_contract(name, quick(name))


@pytest.mark.parametrize("name", FE)
def test_write_produces_csv_json_png(name, tmp_path):
    paths = studies_cli.load_study(name).write(quick(name), tmp_path)
    expected = {f"{name}.csv", f"{name}.json", f"{name}.png"} | EXTRA_FILES.get(name, set())
    assert {p.name for p in paths} == expected
    assert {p.name for p in tmp_path.iterdir()} == expected
    table = quick(name)["table"]
    with open(tmp_path / f"{name}.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(table) and len(rows) - 1 == len(next(iter(table.values())))
    assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_finite_h_work_is_just_below_w_inf():
    """The reference used below: the upper face costs 0.08 % of w∞ at h = 10 nm."""
    assert 0.999 * W_INF < finite_h_work() < W_INF


# --- max-force (Fig 10) -------------------------------------------------------------

def test_max_force_limits_match_theory():
    limits = quick("max-force")["key"]["limits"]
    assert_theory(limits["kendall_90_E0"], "kendall_force_90")
    assert_theory(limits["P_inf_2"], "rigid_free_rotation_force")
    assert_theory(limits["P_inf_free"], "rigid_free_strip_force")


def test_max_force_soft_end_approaches_kendall():
    """docs/theory.md §8: as E → 0 the maximum tends to Kendall's 90° force (at that E). At
    E0/10 a bending overshoot of a few per cent remains, always above Kendall."""
    soft = quick("max-force")["key"]["softest"]
    E = 2.0 * soft["EI_over_EI0"]
    assert soft["EI_over_EI0"] <= 0.1
    assert 1.0 < soft["P_max"] / kendall(E, math.pi / 2) < 1.05


def test_max_force_reference_strip_is_near_twice_kendall():
    """docs/theory.md §1: for the gecko spatula the peak force is close to twice
    Kendall's."""
    e0 = quick("max-force")["key"]["E0"]
    assert 1.6 < e0["P_max"] / (float(THEORY["kendall_force_90"][0]) * 1e-3) < 2.0


def test_max_force_stiff_end_approaches_the_free_rigid_strip():
    """docs/theory.md §8 (S8b): as E → ∞ the maximum tends to P∞,free from below, not to
    P∞,2; its lift to the free strip's u ≈ 0.133 nm."""
    stiff = quick("max-force")["key"]["at_1e6"]
    assert stiff["EI_over_EI0"] == pytest.approx(1e6)
    assert 0.97 < stiff["P_max"] / P_INF_FREE < 1.0
    assert stiff["P_max"] < P_INF_2
    assert float(THEORY["rigid_free_strip_u"][0]) < stiff["u_at_max"] < 0.2


def test_max_force_grows_and_moves_to_small_lifts_with_stiffness():
    result = quick("max-force")
    rows = sorted(result["rows"], key=lambda r: r["EI_over_EI0"])
    forces = [r["P_max"] for r in rows]
    lifts = [r["u_at_max"] for r in rows]
    assert all(a < b for a, b in zip(forces, forces[1:]))
    assert all(a > b for a, b in zip(lifts, lifts[1:]))
    for r in rows:  # the refinement only polishes the best accepted point
        assert r["refined"]
        assert r["P_max_accepted"] <= r["P_max"] <= r["P_max_accepted"] * (1 + 1e-3)
        assert r["status"] in ("running", "finished")


# --- kendall-angle ------------------------------------------------------------------

def test_kendall_angle_plateau_at_90_degrees_is_kendall():
    """At 90° the adhered part carries no tension: Kendall's formula holds exactly, with
    the film's own work of adhesion; the w∞ of docs/theory.md §6 is 0.08 % above it."""
    row = next(r for r in quick("kendall-angle")["rows"] if r["angle_deg"] == 90.0)
    E = 0.2
    assert row["plateau_force"] == pytest.approx(kendall(E, math.pi / 2), rel=2e-3)
    assert row["plateau_force"] == pytest.approx(kendall(E, math.pi / 2, finite_h_work()),
                                                 rel=3e-4)


def test_kendall_angle_plateau_is_the_held_energy_balance_at_every_angle():
    rows = quick("kendall-angle")["rows"]
    assert len(rows) >= 2
    for row in rows:
        alpha = math.radians(row["angle_deg"])
        expected = held_kendall(0.2, alpha, finite_h_work())
        assert row["plateau_force"] == pytest.approx(expected, rel=1e-3), row["angle_deg"]
        assert row["plateau_spread"] < 0.01  # neutral: λ stays put while the front moves


def test_kendall_angle_small_angles_exceed_kendall_by_the_adhered_tension():
    """Below 90° the held adhered part is stretched by F cos α / EA, which raises the
    force above Kendall's by about cos²α f / (2 (1 − cos α + f)), f = F/EA (the two
    balances linearised in their difference): 3.7 % at 45°."""
    row = next(r for r in quick("kendall-angle")["rows"] if r["angle_deg"] == 45.0)
    alpha = math.radians(45.0)
    ratio = row["plateau_force"] / kendall(0.2, alpha)
    f = row["plateau_force"] / (0.2 * H)
    estimate = math.cos(alpha) ** 2 * f / (2 * (1 - math.cos(alpha) + f))
    assert ratio > 1.03
    assert ratio - 1 == pytest.approx(estimate, rel=0.05)


# --- pure-bending -------------------------------------------------------------------

def test_pure_bending_analytic_values_match_theory():
    key = quick("pure-bending")["key"]
    assert_theory(key["M_analytic"], "pure_bending_moment")
    assert_theory(key["R0"], "pure_bending_radius")


def test_pure_bending_plateau_is_the_analytic_moment():
    """M = √(2 EI w): within 0.1 % of the value of docs/theory.md §6 with w∞, within
    1e-4 with w_h."""
    key = quick("pure-bending")["key"]
    EI = 2.0 * H**3 / 12.0
    assert abs(key["relative_difference"]) < 1e-3
    assert key["M_plateau"] == pytest.approx(math.sqrt(2 * EI * finite_h_work()), rel=1e-4)
    assert key["plateau_spread"] < 1e-3


def test_pure_bending_front_rolls_a_circle_of_radius_R0():
    """On the plateau the front advances R0 = EI/M per radian of end rotation."""
    key = quick("pure-bending")["key"]
    assert key["front_speed"] == pytest.approx(float(THEORY["pure_bending_radius"][0]),
                                               rel=1e-3)


def test_pure_bending_prints_the_relative_difference(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(studies_cli, "default_output_dir", lambda: tmp_path)
    assert main(["study", "pure-bending", "--quick"]) == 0
    printed = dict(line.split(" = ") for line in capsys.readouterr().out.splitlines()
                   if " = " in line)
    assert abs(float(printed["relative_difference"])) < 1e-3
    assert_theory(float(printed["M_analytic"]), "pure_bending_moment")


# --- accuracy-cost ------------------------------------------------------------------

def _accuracy(ratio="100"):
    result = quick("accuracy-cost")
    return result, [r for r in result["runs"] if r["E_ratio_label"] == ratio]


def test_accuracy_cost_reference_converges_at_second_order():
    """Doubling the mesh shrinks every result's change by about 2² = 4 (linear elements,
    midpoint rule: formal order 2), so the reference is Richardson's."""
    result, _ = _accuracy()
    info = result["stiffness"]["100"]
    runs = info["reference_runs"]
    assert len(runs) == 3 and all(b["elements"] == 2 * a["elements"]
                                  for a, b in zip(runs, runs[1:]))
    for q in ("peak_force", "snap_off_u", "peeling_work"):
        steps = np.diff([r[q] for r in runs])
        assert np.all(steps < 0), q  # each converges from above, monotonically
        order = math.log2(steps[0] / steps[1])
        assert 1.5 < order < 2.5, (q, order)
        ref = info["reference"][q]
        assert ref["method"] == "richardson"
        assert ref["value"] == pytest.approx(runs[-1][q] + steps[1] / 3, rel=1e-14)


def test_accuracy_cost_quadrature_converges_with_gauss_points():
    _, mine = _accuracy()
    runs = {r["gauss_points"]: r for r in mine if r["axis"] in ("gauss_points", "shipped")}
    assert sorted(runs) == [1, 2, 4, 8]
    for q in ("peak_force", "snap_off_u", "peeling_work"):
        gap = [abs(runs[g][q] - runs[8][q]) / abs(runs[8][q]) for g in (1, 2, 4)]
        assert gap[0] > 10 * gap[1], q
        assert gap[1] >= gap[2] and gap[2] < 1e-7, q


def test_accuracy_cost_step_cap_leaves_located_results_alone():
    """Peak and snap-off are located special points, so the Δu cap changes only the cost;
    the work integral changes at the level of the energy identity."""
    _, mine = _accuracy()
    a = next(r for r in mine if r["shipped"])
    b = next(r for r in mine if r["axis"] == "max_lambda_step")
    assert b["points"] < a["points"]
    assert b["peak_force"] == pytest.approx(a["peak_force"], rel=1e-7)
    assert b["snap_off_u"] == pytest.approx(a["snap_off_u"], rel=1e-7)
    assert b["peeling_work"] == pytest.approx(a["peeling_work"], rel=1e-6)


def test_accuracy_cost_timings_are_medians_of_repeats():
    result, mine = _accuracy()
    for r in mine:
        assert r["repeats"] == result["parameters"]["repeats"] >= 3, r["label"]
        assert r["wall_time"] == pytest.approx(float(np.median(r["wall_times"])))
        assert r["wall_time_min"] <= r["wall_time"] <= r["wall_time_max"]


def test_accuracy_cost_energy_identity_and_recommendation():
    result, mine = _accuracy()
    for r in mine:
        assert r["status"] == "finished", r["label"]
        assert r["work_relative_difference"] < 1e-6, r["label"]
    shipped = [r for r in mine if r["shipped"]]
    assert len(shipped) == 1 and shipped[0]["label"] == "shipped default"
    # the shipped mesh is fine at 100 E0: errors near 1e-4 at most (docs/mesh.md)
    assert shipped[0]["error"] < 1e-3
    rec = result["recommendation"]["100"]
    for target in ("1e-02", "1e-03"):
        best = rec[target]["setting"]
        assert best is not None and best["error_bound"] <= float(target)
        assert best["wall_time"] <= min(r["wall_time"] for r in mine
                                        if r["error_bound"] <= float(target))
    # an "auto" mesh for the shipped 1e-3 meets 1e-3 by the measurement too
    auto = next(r for r in mine if r["axis"] == "elements" and r["elements"] == "auto")
    assert auto["error"] < 1e-3 < next(
        r for r in mine if r["axis"] == "elements" and r["elements"] != "auto")["error"]
