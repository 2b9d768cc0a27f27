"""reference_values and its table: every theory §6 row, JSON, the table layout, the CLI."""

import json
import math
import sys
from types import SimpleNamespace

import pytest

from peelcont import cli
from peelcont.analytic import (
    format_reference_table,
    kendall_force,
    pure_bending_moment,
    reference_values,
    rigid_fixed_rotation_force,
    work_of_adhesion,
)
from peelcont.analytic.reference_rows import REFERENCE_ROWS

from .scenes import make_scene
from .theory_values import THEORY_TABLE, assert_matches_theory

REQUIRED_KEYS = {
    "work_of_adhesion", "equilibrium_gap", "equilibrium_gap_finite_h", "kendall_force_90",
    "pure_bending_moment", "pure_bending_radius", "rigid_fixed_rotation_force",
    "rigid_free_rotation_force", "rigid_free_rotation_angle", "rigid_free_strip_force",
    "rigid_free_strip_u", "limit_work", "max_tension",
}


@pytest.mark.parametrize("key, stated, factor, approximate", THEORY_TABLE,
                         ids=[row[0] for row in THEORY_TABLE])
def test_theory_table_row(gecko_reference, key, stated, factor, approximate):
    """Each docs/theory.md §6 value: relative 1e-4, or half a unit in its last digit where
    docs/theory.md §6 says ≈ (theory_values docstring)."""
    assert_matches_theory(gecko_reference[key], stated, factor, approximate)


def test_keys_types_and_json(gecko_reference):
    assert REQUIRED_KEYS <= gecko_reference.keys()
    assert all(type(v) is float and math.isfinite(v) for v in gecko_reference.values())
    assert json.loads(json.dumps(gecko_reference)) == gecko_reference
    assert list(gecko_reference) == [row[0] for row in REFERENCE_ROWS]


def test_uses_the_scene():
    """Another strip and adhesion: the values follow the scene, not the defaults."""
    scene = make_scene(E=20.0, height=5.0, length=120.0, adhesive_length=80.0,
                       hamaker=0.05, r0=0.35)
    values = reference_values(scene)
    w = work_of_adhesion(0.05, 0.35)
    assert values["work_of_adhesion"] == pytest.approx(w, rel=1e-15)
    assert values["kendall_force_90"] == pytest.approx(kendall_force(20.0, 5.0, w, math.pi / 2))
    assert values["pure_bending_moment"] == pytest.approx(pure_bending_moment(20.0, 5.0, w))
    assert values["rigid_fixed_rotation_force"] == pytest.approx(
        rigid_fixed_rotation_force(80.0, 0.05, 0.35))
    assert values["limit_work"] == pytest.approx(w * 80.0)


def test_needs_only_the_documented_attributes():
    scene = SimpleNamespace(
        geometry=SimpleNamespace(length=200.0, height=10.0, adhesive_length=150.0),
        material=SimpleNamespace(E=2.0), adhesion=SimpleNamespace(hamaker=0.1, r0=0.4))
    assert reference_values(scene)["kendall_force_90"] > 0


def test_table_lists_every_value_with_its_unit(gecko_reference):
    table = format_reference_table(gecko_reference)
    lines = table.splitlines()
    assert len(lines) == len(gecko_reference)
    for line, (key, symbol, description, unit) in zip(lines, REFERENCE_ROWS):
        assert line.startswith(description) and symbol in line and line.endswith(unit)
        assert f"{gecko_reference[key]:.7g}" in line
    # the value column is right-aligned: every value ends at the same column
    ends = {line.index(f"{gecko_reference[key]:.7g}") + len(f"{gecko_reference[key]:.7g}")
            for line, (key, *_) in zip(lines, REFERENCE_ROWS)}
    assert len(ends) == 1


def test_table_keeps_unknown_keys():
    table = format_reference_table({"work_of_adhesion": 0.03, "extra_value": 1.5})
    assert "extra_value" in table and "1.5" in table and "J/m^2" in table


@pytest.fixture
def stub_scene_loader(monkeypatch):
    """Make ``peelcont.scene.load_scene`` return the gecko namespace, whatever the real
    scene package currently does: this tests the analytic side of the CLI only."""
    calls = []

    def load_scene(source=None, overrides=()):
        calls.append((source, list(overrides)))
        return make_scene()

    monkeypatch.setitem(sys.modules, "peelcont.scene", SimpleNamespace(load_scene=load_scene))
    # the CLI also prints the scene's warnings (issue 17); the gecko namespace has none
    monkeypatch.setitem(sys.modules, "peelcont.scene.advice",
                        SimpleNamespace(scene_warnings=lambda scene: []))
    return calls


def test_cli_json(stub_scene_loader, capsys, gecko_reference):
    assert cli.main(["analytic", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert printed == pytest.approx(gecko_reference, rel=1e-12)
    assert stub_scene_loader == [(None, [])]


def test_cli_table(stub_scene_loader, capsys, gecko_reference):
    assert cli.main(["analytic", "gecko", "--set", "material.E=2"]) == 0
    assert capsys.readouterr().out.strip() == format_reference_table(gecko_reference)
    assert stub_scene_loader == [("gecko", ["material.E=2"])]


def test_real_gecko_scene_gives_the_same_values(gecko_reference):
    scene_module = pytest.importorskip("peelcont.scene")
    values = reference_values(scene_module.load_scene("gecko"))
    assert values == pytest.approx(gecko_reference, rel=1e-12)


@pytest.mark.parametrize("changes", [dict(length=5.0, adhesive_length=2.0),
                                     dict(length=1000.0, adhesive_length=20.0),
                                     dict(height=0.5), dict(r0=0.6, hamaker=10.0)])
def test_other_geometries_give_finite_values(changes):
    values = reference_values(make_scene(**changes))
    assert all(math.isfinite(v) for v in values.values())
    assert values["rigid_free_strip_force"] < values["rigid_free_rotation_force"] \
        < values["rigid_fixed_rotation_force"]


def test_missing_maximum_is_nan_with_warning(caplog):
    """A hinged strip 20 times thicker than long: P(α) of (S8) grows until its lever
    vanishes, so P∞,2 does not exist; the other values are still reported."""
    with caplog.at_level("WARNING", logger="peelcont.analytic.reference"):
        values = reference_values(make_scene(height=100.0, length=5.0, adhesive_length=5.0))
    assert math.isnan(values["rigid_free_rotation_force"])
    assert math.isnan(values["rigid_free_rotation_angle"])
    assert math.isfinite(values["rigid_free_strip_force"])
    assert "rigid_free_rotation" in caplog.text
