"""The FE studies of issue 5 in quick mode: Figs 7, 8a, 8b, 9, Table 1 and the snap energy.

Every reference is independent of the studies' output: docs/theory.md §6 values (Kendall's
90° force, the free rigid strip's P∞,free, the finite-h film's gap and adhesion energy, the
pure-bending radius, the Lennard-Jones potential V of S5), the boundary
conditions of docs/theory.md §4, the statics of the unloaded arm, the scaling identity
between Figs 8a and 8b, and the energy identity of a conservative system
(docs/theory.md §8). No number is a study's earlier output pasted in. The quick runs share
their traced branches within the session (``peelcont/studies/_branches.py`` caches them), so
the module costs about 20 s.
"""

from __future__ import annotations

import csv
import functools
import json
import math

import numpy as np
import pytest

from peelcont import studies_cli
from peelcont.analytic import (equilibrium_gap, equilibrium_gap_finite_h,
                               traction_potential, work_of_adhesion_finite_h)

from ..analytic.theory_values import THEORY_TABLE, assert_matches_theory
from tests.studies.contract import assert_follows_contract

FE = ("shapes", "stiffness-curves", "adhesion-curves", "soft-stiff-shapes", "peeling-work",
      "snap-energy")

THEORY = {key: (stated, factor, approximate)
          for key, stated, factor, approximate in THEORY_TABLE}

#: Strip geometry (docs/theory.md §3), nm.
L, H, L_C = 200.0, 10.0, 150.0

#: docs/theory.md §8: the two peeling works must agree; the engine's default tolerance.
WORK_TOLERANCE = 1e-6


def assert_theory(value, key):
    stated, factor, approximate = THEORY[key]
    assert_matches_theory(value, stated, factor, approximate)


@functools.cache
def quick(name):
    """The quick-mode result of the study ``name``, computed once per session."""
    return studies_cli.load_study(name).run(quick=True)


def branches():
    """The studies' shared helper module."""
    from peelcont.studies import _branches

    return _branches


# --- the contract -------------------------------------------------------------------

@pytest.mark.parametrize("name", FE)
def test_study_follows_the_contract(name):
    assert_follows_contract(name, quick(name))


@pytest.mark.parametrize("name", FE)
def test_write_produces_csv_json_png(name, tmp_path):
    module = studies_cli.load_study(name)
    result = quick(name)
    paths = module.write(result, tmp_path)
    expected = {f"{name}.csv", f"{name}.json", f"{name}.png"}
    assert {p.name for p in paths} == expected
    assert {p.name for p in tmp_path.iterdir()} == expected
    with open(tmp_path / f"{name}.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(result["table"])
    assert len(rows) - 1 == len(next(iter(result["table"].values())))
    assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- shapes (Fig 7) -----------------------------------------------------------------

def test_shapes_are_the_requested_states():
    shapes = quick("shapes")["key"]["shapes"]
    assert list(shapes) == ["initial", "peak", "u=50", "u=100", "snap-off"]
    assert shapes["initial"]["u"] == 0.0
    assert (shapes["u=50"]["u"], shapes["u=100"]["u"]) == (50.0, 100.0)
    key = quick("shapes")["key"]
    assert shapes["peak"]["u"] == key["peak_u"] and shapes["snap-off"]["u"] == key["snap_off_u"]
    assert key["snap_off_kind"] == "fold"  # displacement control: stability is lost at a fold


def test_shapes_initial_strip_is_the_flat_film():
    """docs/theory.md §6: the adhered strip settles flat at the finite-h film's equilibrium
    gap, a little above the thick-film r_eq at which docs/theory.md §4 places the reference
    axis and so the held end X = L (the smallest gap)."""
    initial = quick("shapes")["key"]["shapes"]["initial"]
    assert initial["max_abs_rotation_deg"] < 1e-4
    assert initial["free_end_gap"] == pytest.approx(equilibrium_gap_finite_h(H), rel=1e-12)
    assert initial["min_gap"] == pytest.approx(equilibrium_gap(), rel=1e-12)
    assert equilibrium_gap() < equilibrium_gap_finite_h(H)
    assert abs(initial["internal_energy"]) < 1e-12
    assert initial["adhesion_energy"] == pytest.approx(-work_of_adhesion_finite_h(H) * L_C,
                                                       rel=1e-9)


def test_shapes_satisfy_the_boundary_conditions_and_arm_statics():
    """docs/theory.md §3/§4: the pulled end sits at (L, y0 + u) with y0 = r_eq + h/2; the
    unloaded arm X > L_c carries exactly the end force and its moment."""
    key = quick("shapes")["key"]
    y0 = equilibrium_gap() + 0.5 * H
    for name, s in key["shapes"].items():
        assert s["end_x"] == pytest.approx(L, abs=1e-12), name
        assert s["end_y"] == pytest.approx(y0 + s["u"], abs=1e-12), name
    assert key["arm_statics_max"] < 1e-9


def test_shapes_peel_progressively():
    """Physics: as u grows the front recedes from L_c, the free end slides towards the
    pulled one (frictionless), the arm turns up; the force peak lies between Kendall's
    force and the free rigid strip's (docs/theory.md §6)."""
    shapes = list(quick("shapes")["key"]["shapes"].values())
    fronts = [s["peel_front_X"] for s in shapes]
    slides = [s["free_end_x"] for s in shapes]
    turns = [s["end_rotation_deg"] for s in shapes]
    assert fronts[0] == L_C and all(a > b for a, b in zip(fronts[1:], fronts[2:]))
    assert all(a < b for a, b in zip(slides, slides[1:]))
    assert all(a < b for a, b in zip(turns, turns[1:])) and turns[-1] < 90.0
    peak = quick("shapes")["key"]["peak_force"]
    assert float(THEORY["kendall_force_90"][0]) * 1e-3 < peak < float(
        THEORY["rigid_free_strip_force"][0])


def test_shapes_front_curvature_is_set_by_the_work_of_adhesion():
    """docs/theory.md §6: bending energy EI κ²/2 = w∞ at the front gives the radius
    R0 = 52.130 nm; the Lennard-Jones process zone spreads the bend, so the sharpest radius
    is a little larger (the cohesive zone is some R0/10 long)."""
    key = quick("shapes")["key"]
    assert_theory(key["pure_bending_radius"], "pure_bending_radius")
    for name in ("u=50", "u=100", "snap-off"):
        assert 1.0 < key["min_curvature_radius_over_R0"][name] < 1.3, name


# --- stiffness-curves (Fig 8a) --------------------------------------------------------

def test_stiffness_curves_limits_are_theory_values():
    key = quick("stiffness-curves")["key"]
    assert_theory(key["kendall_force_90"], "kendall_force_90")
    assert_theory(key["P_inf_free"], "rigid_free_strip_force")
    assert_theory(key["P_inf_free_u"], "rigid_free_strip_u")


def test_stiffness_curves_softest_tends_to_kendall():
    """docs/theory.md §8: as E → 0 the peak force tends to Kendall's 90° value, from above
    (bending stiffness only adds to the force), and the approach is monotone in E."""
    key = quick("stiffness-curves")["key"]
    strips = key["strips"]
    ratios = [strips[k]["peak_force"] / key["kendall_force_90"] for k in strips]
    assert 1.0 < key["softest_peak_over_kendall"] < 1.05
    assert ratios[0] == key["softest_peak_over_kendall"]
    assert all(a < b for a, b in zip(ratios, ratios[1:]))


def test_stiffness_curves_stiffest_tends_to_the_free_rigid_strip():
    """docs/theory.md §8: as E → ∞ the peak force rises towards P∞,free (S8b) from below and
    its u falls towards that limit's u ≈ 0.133 nm."""
    key = quick("stiffness-curves")["key"]
    strips = list(key["strips"].values())
    gaps = [key["P_inf_free"] - s["peak_force"] for s in strips]
    assert all(g > 0 for g in gaps) and all(a > b for a, b in zip(gaps, gaps[1:]))
    assert 0.3 < key["stiffest_peak_over_rigid"] < 1.0
    us = [s["peak_u"] for s in strips]
    assert all(a > b for a, b in zip(us, us[1:])) and us[-1] > key["P_inf_free_u"]


def test_stiffness_curves_energy_identity_and_stiff_near_fold():
    """docs/theory.md §8: the two peeling works agree on every strip; a stiff strip (E ≳
    1e3 E0) reports how close it came to a fold before its snap-off."""
    strips = quick("stiffness-curves")["key"]["strips"]
    for label, s in strips.items():
        assert s["work_relative_difference"] < WORK_TOLERANCE, label
        assert s["peeling_work_energy"] == pytest.approx(s["peeling_work"], rel=WORK_TOLERANCE)
    stiff = strips["E/E0=10000"]
    assert stiff["snap_off_u"] is not None and stiff["snap_off_status"] == "located"
    near = stiff["near_singular"]
    assert near and 0.0 < near[0]["eigenvalue"] and near[0]["u"] < stiff["snap_off_u"]
    assert strips["E/E0=0.1"]["ended_by"] == "lambda_max"  # quick: only past its peak


# --- adhesion-curves (Fig 8b) ---------------------------------------------------------

def test_adhesion_curves_match_fig8a_by_scaling():
    """docs/theory.md §8: P(γE, A_H) = γ P(E, A_H/γ) at equal u, exactly; independent traces
    agree to the Newton and location tolerances."""
    key = quick("adhesion-curves")["key"]
    assert key["scaling_max_relative_difference"] < 1e-8
    nontrivial = [c for c in key["scaling"].values() if c["gamma"] != 1.0]
    assert len(nontrivial) >= 2
    for check in nontrivial:
        assert check["points_compared"] >= 100
        assert check["max_newton_iterations"] <= 10


def test_adhesion_curves_weaker_adhesion_peels_at_lower_force_and_smaller_u():
    strips = quick("adhesion-curves")["key"]["strips"]
    ordered = sorted(strips.items(), key=lambda kv: float(kv[0].split("=")[1]))
    forces = [s["peak_force"] for _, s in ordered]
    snaps = [s["snap_off_u"] for _, s in ordered]
    assert all(a < b for a, b in zip(forces, forces[1:]))
    assert all(a < b for a, b in zip(snaps, snaps[1:]))
    for label, s in strips.items():
        assert s["work_relative_difference"] < WORK_TOLERANCE, label


# --- soft-stiff-shapes (Fig 9) --------------------------------------------------------

def test_soft_stiff_shapes_bend_on_the_pure_bending_scale():
    """docs/theory.md §6: R0 ∝ √E, so the soft (E0/10) and stiff (10 E0) strips' fronts
    differ in radius by √100 = 10; each sharpest radius lies a little above its R0."""
    key = quick("soft-stiff-shapes")["key"]
    stiff, soft = key["stiff/weak"], key["soft/strong"]
    assert stiff["pure_bending_radius"] / soft["pure_bending_radius"] == pytest.approx(10.0)
    radius_stiff = stiff["shapes"]["snap-off"]["min_curvature_radius"]
    radius_soft = soft["shapes"]["end of trace"]["min_curvature_radius"]
    assert radius_stiff / radius_soft == pytest.approx(10.0, rel=0.2)
    for strip in (stiff, soft):
        assert 1.0 < strip["min_curvature_radius_over_R0"]["peak"] < 1.4
        assert strip["arm_statics_max"] < 1e-9


def test_soft_strip_peels_like_kendall_at_90_degrees():
    """Kendall's limit (docs/theory.md §6): a soft strip's arm stands up (α → 90°) and the
    force settles near Kendall's 90° value; the stiff strip's arm stays inclined."""
    key = quick("soft-stiff-shapes")["key"]
    soft_end = key["soft/strong"]["shapes"]["end of trace"]
    stiff_end = key["stiff/weak"]["shapes"]["snap-off"]
    assert soft_end["end_rotation_deg"] > 75.0 > 45.0 > stiff_end["end_rotation_deg"]
    kendall = float(THEORY["kendall_force_90"][0]) * 1e-3
    assert soft_end["P"] == pytest.approx(kendall, rel=0.03)


# --- peeling-work (Table 1) -----------------------------------------------------------

def test_peeling_work_both_ways_agree():
    """docs/theory.md §8: W = ∫ P du = Π(snap-off) − Π(0) for a conservative system."""
    result = quick("peeling-work")
    key = result["key"]
    assert key["max_relative_difference"] < WORK_TOLERANCE
    for label, row in key["strips"].items():
        assert row["W_energy"] == pytest.approx(row["W_integral"], rel=WORK_TOLERANCE), label
        assert row["W_energy"] == pytest.approx(
            row["adhesion_released"] + row["elastic_energy_at_snap_off"]
            - row["initial_internal_energy"], rel=1e-12)
        assert row["elastic_energy_at_snap_off"] > 0.0


def test_peeling_work_starts_from_the_flat_film():
    """docs/theory.md §6: the initial adhesion energy is the finite-h film's, −w_h L_c, and
    the strip is (all but) unstrained; the limit work w∞ L_c is 4.5997 nJ/m (theory §6)."""
    key = quick("peeling-work")["key"]
    assert_theory(key["limit_work"], "limit_work")
    flat = -work_of_adhesion_finite_h(H) * L_C
    assert key["flat_film_adhesion_energy"] == pytest.approx(flat, rel=1e-12)
    for label, row in key["strips"].items():
        assert row["initial_adhesion_energy"] == pytest.approx(flat, rel=1e-9), label
        # unstrained but for the arm's bend from the film's gap to r_eq at the held end
        assert abs(row["initial_internal_energy"]) < 1e-10 * key["limit_work"], label


def test_peeling_work_markdown_table():
    result = quick("peeling-work")
    lines = result["markdown"].strip().splitlines()
    rows = list(result["key"]["strips"].values())
    assert len(lines) == 2 + len(rows)
    assert lines[0].startswith("| E/E0 |") and set(lines[1]) <= set("|-: ")
    for line, row in zip(lines[2:], rows):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert float(cells[0]) == row["E_over_E0"]
        assert float(cells[2]) == pytest.approx(row["W_integral"], abs=5e-7)
        assert float(cells[3]) == pytest.approx(row["W_energy"], abs=5e-7)


# --- snap-energy ----------------------------------------------------------------------

def test_snap_energy_e0_lands_on_the_branch():
    """The E0 strip snaps onto a stable state of its own branch; the energy released
    equals the area the branch encloses from the snap-off point to that state (the energy
    identity along the unstable part, docs/theory.md §8), and the strip that lands there has
    let go of nearly everything: the force it needs is almost nothing."""
    row = quick("snap-energy")["key"]["strips"]["E/E0=1"]
    assert row["state_after"] == "on the branch"
    assert row["candidates"] and row["segment_u"][0] < row["snap_off_u"] < row["segment_u"][1]
    assert row["lowest_eigenvalue_after"] > 0.0
    assert 0.0 < row["released"] < row["peeling_work"]
    assert row["area_difference_over_peeling_work"] < WORK_TOLERANCE
    assert abs(row["force_after"]) < 0.01 * row["snap_off_force"]
    assert row["adhesion_after"] > row["adhesion_before"]  # less is adhered after the snap


def test_snap_energy_stiffest_has_no_state_after_on_its_branch():
    """The 1e4 E0 strip snaps only when standing on its free end; its branch holds no
    stable state at that u, and the state after is found off the branch."""
    row = quick("snap-energy")["key"]["strips"]["E/E0=10000"]
    assert row["candidates"] == [] and row["segment_u"] is None
    assert row["state_after"].startswith("standing on its free end")
    assert row["lowest_eigenvalue_after"] > 0.0 and row["released"] > 0.0


def test_hanging_strip_is_unstrained_and_its_adhesion_is_the_lennard_jones_potential():
    """The detached end state: the strip hanging straight from its pulled end has no
    strain energy (S1), and its vertical sections (cos θ = 0, the series of S6, W = h T)
    integrate to h [V(r_top) − V(r_bottom)] over the adhesive part (S5, V' = T)."""
    from peelcont.model import PeelingProblem
    from peelcont.scene import load_scene

    module = studies_cli.load_study("snap-energy")
    problem = PeelingProblem(load_scene("gecko", ["mesh.elements=150"]))
    y0 = problem.y0
    for u in (200.0, 250.0):
        kind, q, _ = module.off_branch_state(problem, u)
        assert kind.startswith("detached")
        energies = problem.energies(q, u)
        assert abs(energies["internal"]) < 1e-20
        bottom = y0 + u - L
        expected = H * (traction_potential(bottom + L_C) - traction_potential(bottom))
        assert energies["adhesion"] == pytest.approx(expected, rel=1e-6)
        x, y, th = problem.deformed_axis(q, u)
        assert np.allclose(x, L) and np.allclose(th, math.pi / 2)
        assert y[-1] == pytest.approx(y0 + u)
