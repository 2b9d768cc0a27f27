"""Built-in scenes and scene_to_toml: what they hold, and that writing reads back equal."""

from __future__ import annotations

import math
import tomllib
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from peelcont.scene import (SECTION_TYPES, Adhesion, Continuation, Geometry, Material, Scene,
                            builtin_names, load_scene, scene_from_dict, scene_to_toml)
from peelcont.scene.builtin_scenes import builtin_text

BUILTINS = ["gecko", "kendall-angle", "pure-bending"]


def test_builtin_names():
    assert builtin_names() == BUILTINS


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_scene_is_named_after_its_file_and_described_on_one_line(name):
    scene = load_scene(name)
    assert scene.name == name
    assert tomllib.loads(builtin_text(name))["name"] == name
    assert 20 < len(scene.description) < 200
    assert "\n" not in scene.description
    assert scene.description.isascii()


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_scene_puts_the_adhesive_end_on_a_node(name):
    scene = load_scene(name)
    nodes = scene.geometry.adhesive_length / scene.element_length
    assert nodes == pytest.approx(round(nodes), abs=1e-9)


def test_gecko_is_the_reference_strip_of_theory_3():
    scene = load_scene("gecko")
    assert scene.geometry == Geometry(length=200, height=10, adhesive_length=150)
    assert scene.material == Material(E=2, nu=0.2, shear_factor=5 / 6)
    assert scene.adhesion == Adhesion(hamaker=0.1, r0=0.4, gauss_points=4)
    assert scene.adhesion.section_rotation and scene.adhesion.upper_face
    assert scene.adhesion.cutoff is None
    assert scene.mesh.elements == 300
    assert scene.beam.shear
    assert scene.loading.control == "displacement"
    assert scene.continuation.max_lambda_step == 0.25       # Δu <= 0.25 nm
    # and it is exactly the default Scene, under its own name
    assert scene == replace(Scene(), name="gecko", description=scene.description)
    assert (scene.EA, scene.EI) == (20.0, pytest.approx(166.667, abs=1e-3))


def test_pure_bending_is_the_gecko_strip_under_rotation_control():
    scene, gecko = load_scene("pure-bending"), load_scene("gecko")
    assert scene.loading.control == "rotation"
    for section in ("geometry", "material", "adhesion", "mesh", "beam"):
        assert getattr(scene, section) == getattr(gecko, section)
    assert scene.continuation.stop == "lambda_max"
    assert 1.5 <= scene.continuation.lambda_max <= 3.0            # rad
    assert scene.continuation.max_lambda_step == 0.01             # rad
    # the plateau starts when the 50 nm free arm is bent to R0 = 52.13 nm (theory §6)
    assert scene.continuation.lambda_max > (scene.geometry.length
                                            - scene.geometry.adhesive_length) / 52.13


def test_kendall_angle_is_a_soft_strip_under_force_control_at_45_degrees():
    scene = load_scene("kendall-angle")
    assert scene.loading.control == "force"
    assert scene.loading.angle == 45.0
    assert scene.material.E == 0.2
    assert scene.mesh.elements == 600
    # Kendall's force (docs/theory.md §6) lies well inside the continuation's lambda range
    w = 15 ** (1 / 3) * scene.adhesion.hamaker / (16 * math.pi * scene.adhesion.r0**2)
    c = 1 - math.cos(math.radians(scene.loading.angle))
    kendall = scene.EA * (math.sqrt(c * c + 2 * w / scene.EA) - c)
    assert kendall == pytest.approx(0.0967, abs=1e-4)
    assert "0.0967 N/m" in scene.description
    assert scene.continuation.lambda_max > 3 * kendall
    assert scene.continuation.max_lambda_step < kendall / 20


# --- the writer ------------------------------------------------------------------------

VARIANTS = {
    "cutoff and rotation_length set": lambda s: replace(
        s, adhesion=replace(s.adhesion, cutoff=1.5),
        continuation=replace(s.continuation, rotation_length=2.0)),
    "awkward description": lambda s: replace(
        s, description='quote " backslash \\ tab \t newline \n unicode \u00e9\u03bd\U0001F98E'),
    "awkward floats": lambda s: replace(
        s, material=replace(s.material, E=1e-9 * (1 + 2**-52), nu=-0.1 + 1e-17,
                            shear_factor=1 / 3),
        continuation=replace(s.continuation, tolerance=0.01 - 2**-60, min_step=5e-324)),
    "switched off": lambda s: replace(
        s, beam=replace(s.beam, shear=False),
        adhesion=replace(s.adhesion, section_rotation=False, upper_face=False)),
}


def _variants():
    for name in BUILTINS:
        yield pytest.param(name, None, id=name)
        for label in VARIANTS:
            yield pytest.param(name, label, id=f"{name}-{label}")


@pytest.mark.parametrize("name, variant", list(_variants()))
def test_written_scene_loads_back_equal(name, variant, tmp_path):
    scene = load_scene(name)
    if variant is not None:
        scene = VARIANTS[variant](scene)
    text = scene_to_toml(scene)
    assert text.isascii() and text.endswith("\n")
    assert scene_from_dict(tomllib.loads(text)) == scene
    path = tmp_path / "written.toml"
    path.write_text(text, encoding="utf-8")
    assert load_scene(str(path)) == scene


@pytest.mark.parametrize("name", BUILTINS)
def test_writer_writes_every_key_in_its_section(name):
    scene = load_scene(name)
    document = tomllib.loads(scene_to_toml(scene))
    text = scene_to_toml(scene)
    assert list(document) == ["name", "description", *SECTION_TYPES]
    for section, cls in SECTION_TYPES.items():
        for key in cls.params():
            value = getattr(getattr(scene, section), key)
            if value is None:      # TOML has no null: a comment says the key is absent
                assert f"# {key} (absent)" in text
                assert key not in document[section]
            else:
                assert document[section][key] == value


def test_writer_comments_carry_units_and_ranges():
    text = scene_to_toml(Scene())
    lines = {line.split("=")[0].strip(): line for line in text.splitlines() if " = " in line}
    assert "[GPa]" in lines["E"] and "1e-09 <= E <= 1e+09" in lines["E"]
    assert "-1 < nu < 0.5" in lines["nu"]
    assert "[nm]" in lines["length"]
    assert "adhesive_length <= length" in lines["adhesive_length"]
    assert "min_step <= initial_step <= max_step" in lines["initial_step"]
    assert "one of displacement, rotation, force" in lines["control"]


@settings(max_examples=60, deadline=None)
@given(E=st.floats(min_value=1e-9, max_value=1e9),
       nu=st.floats(min_value=-0.999, max_value=0.499),
       elements=st.integers(min_value=2, max_value=10**6),
       description=st.text(max_size=40),
       cutoff=st.one_of(st.none(), st.floats(min_value=1e-9, max_value=1e9)))
def test_round_trip_of_random_scenes(E, nu, elements, description, cutoff):
    scene = Scene(description=description, material=Material(E=E, nu=nu),
                  mesh=replace(Scene().mesh, elements=elements),
                  adhesion=Adhesion(cutoff=cutoff),
                  continuation=Continuation(lambda_max=E * 1e8))
    assert scene_from_dict(tomllib.loads(scene_to_toml(scene))) == scene
