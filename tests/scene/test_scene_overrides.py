"""``--set section.key=value`` overrides: parsing, applying, and their errors."""

from __future__ import annotations

from dataclasses import replace

import pytest

from peelcont.errors import SceneError
from peelcont.scene import apply_overrides, load_scene, parse_override
from peelcont.scene.overrides import parse_value


@pytest.mark.parametrize("text, value", [
    ("true", True),
    ("false", False),
    ("20", 20),
    ("-3", -3),
    ("1e-3", 1e-3),
    ("2.5", 2.5),
    ("1_000", 1000),
    ('"force"', "force"),
    ("'snap-off'", "snap-off"),
    ("force", "force"),                 # bare string: TOML cannot read it
    ("snap-off", "snap-off"),
    (".5", 0.5),                        # not TOML, but a number to Python
    ("[1, 2]", [1, 2]),
    ("1 = 2", "1 = 2"),                 # would add a second TOML key: taken as text
])
def test_parse_value_reads_toml_then_numbers_then_bare_strings(text, value):
    parsed = parse_value(text)
    assert parsed == value
    assert type(parsed) is type(value)


def test_parse_override_splits_path_and_value():
    override = parse_override("material.E=20")
    assert (override.section, override.key, override.value) == ("material", "E", 20)
    assert override.path == "material.E"
    assert override.text == "material.E=20"
    spaced = parse_override(" loading.control = force ")
    assert (spaced.section, spaced.key, spaced.value) == ("loading", "control", "force")
    top = parse_override('description="two words"')
    assert (top.section, top.key, top.value, top.path) == (None, "description", "two words",
                                                           "description")


@pytest.mark.parametrize("text, fragment", [
    ("material.E", "no '='"),
    ("material.E=", "empty value"),
    ("material.E=  ", "empty value"),
    ("=20", "expected SECTION.KEY=VALUE"),
    ("E=20", "expected SECTION.KEY=VALUE"),
    ("materials.E=20", "unknown section [materials] (did you mean [material]?)"),
    ("solver.tol=1", "unknown section [solver]"),
    ("material.Nu=0.3", "unknown key material.Nu (did you mean material.nu?)"),
    ("mesh.n=3", "allowed keys in [mesh]: elements"),
    ("material.E.x=1", "unknown section [material.E]"),
])
def test_malformed_override_names_the_override(text, fragment):
    with pytest.raises(SceneError) as info:
        parse_override(text)
    message = str(info.value)
    assert message.startswith(f"--set {text}: ")
    assert fragment in message
    assert "\n" not in message


@pytest.mark.parametrize("override, path, expected", [
    ("material.E=20", ("material", "E"), 20.0),
    ("material.E=1e-3", ("material", "E"), 1e-3),
    ("mesh.elements=600", ("mesh", "elements"), 600),
    ("beam.shear=false", ("beam", "shear"), False),
    ("adhesion.upper_face=false", ("adhesion", "upper_face"), False),
    ("adhesion.cutoff=2", ("adhesion", "cutoff"), 2.0),
    ("loading.control=force", ("loading", "control"), "force"),
    ('loading.control="rotation"', ("loading", "control"), "rotation"),
    ("loading.angle=45", ("loading", "angle"), 45.0),
    ("continuation.stop=snap-off", ("continuation", "stop"), "snap-off"),
    ("continuation.rotation_length=1", ("continuation", "rotation_length"), 1.0),
    ("output.plot=false", ("output", "plot"), False),
])
def test_override_sets_the_value_in_the_scene(override, path, expected):
    scene = load_scene("gecko", [override])
    section, key = path
    value = getattr(getattr(scene, section), key)
    assert value == expected and type(value) is type(expected)
    gecko = load_scene("gecko")      # and nothing else changed
    assert scene == replace(gecko, **{section: replace(getattr(gecko, section), **{key: expected})})


def test_overrides_apply_in_order_and_the_last_wins():
    scene = load_scene("gecko", ["material.E=20", "mesh.elements=50", "material.E=0.2"])
    assert scene.material.E == 0.2 and scene.mesh.elements == 50
    assert scene.EA == pytest.approx(2.0)


def test_override_of_name_and_description():
    scene = load_scene("gecko", ["name=stiff", "description=E times ten"])
    assert (scene.name, scene.description) == ("stiff", "E times ten")


def test_overrides_can_repair_a_file_and_combine_keys(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text("[geometry]\nlength = 100\nadhesive_length = 150\n", encoding="utf-8")
    with pytest.raises(SceneError, match="adhesive_length"):
        load_scene(str(path))
    scene = load_scene(str(path), ["geometry.adhesive_length=80"])
    assert scene.geometry.adhesive_length == 80.0


def test_a_single_string_is_one_override():
    assert load_scene("gecko", "mesh.elements=40").mesh.elements == 40


def test_apply_overrides_leaves_the_document_alone():
    document = {"material": {"E": 2.0}}
    out = apply_overrides(document, [parse_override("material.E=5"),
                                     parse_override("mesh.elements=9")])
    assert out == {"material": {"E": 5}, "mesh": {"elements": 9}}
    assert document == {"material": {"E": 2.0}}


def test_override_of_a_section_that_is_not_a_table():
    with pytest.raises(SceneError, match=r"^--set geometry.length=3: \[geometry\] is not a table"):
        apply_overrides({"geometry": 3}, [parse_override("geometry.length=3")])


@pytest.mark.parametrize("override, fragment", [
    ("material.nu=0.7", "must satisfy -1 < nu < 0.5"),
    ("material.E=abc", "must be a number with 1e-09 <= E <= 1e+09 (GPa), got a string"),
    ("material.E=true", "got a boolean"),
    ("mesh.elements=2.5", "must be an integer"),
    ("mesh.elements=1", "2 <= elements <= 1000000"),
    ("loading.control=forse", 'did you mean "force"?'),
    ("beam.shear=yes", "must be true or false, got a string"),
    ("continuation.tolerance=inf", "must be finite"),
    ("continuation.initial_step=60", "min_step <= initial_step <= max_step"),
    ("name=../x", "must be a non-empty string"),
])
def test_a_bad_value_is_blamed_on_its_override(override, fragment):
    with pytest.raises(SceneError) as info:
        load_scene("gecko", [override])
    message = str(info.value)
    assert message.startswith(f"--set {override}: ")
    assert fragment in message


def test_a_later_override_is_blamed_when_it_set_the_bad_value():
    with pytest.raises(SceneError, match=r"^--set material\.E=-1: "):
        load_scene("gecko", ["material.E=5", "material.E=-1"])
