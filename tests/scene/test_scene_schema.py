"""The scene schema: defaults, validation on construction, derived stiffnesses."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from peelcont.errors import SceneError
from peelcont.scene import (SECTION_TYPES, Adhesion, Beam, Continuation, Geometry, Loading,
                            Material, Mesh, Output, Scene, SceneValueError)

# The defaults of the task's schema table, written out so the code is checked
# against the table and not against itself.
DEFAULTS = {
    "geometry": {"length": 200.0, "height": 10.0, "adhesive_length": 150.0},
    "material": {"E": 2.0, "nu": 0.2, "shear_factor": 5 / 6},
    "adhesion": {"hamaker": 0.1, "r0": 0.4, "gauss_points": 4, "section_rotation": True,
                 "cos_factor": None, "moment": None, "upper_face": True, "cutoff": None},
    "mesh": {"elements": 300, "target_error": 1e-3},
    "beam": {"shear": True},
    "loading": {"control": "displacement", "angle": 90.0, "stiffness": 0.01},
    "continuation": {"initial_step": 0.05, "min_step": 1e-7, "max_step": 50.0,
                     "max_lambda_step": 0.25, "target_iterations": 4, "max_iterations": 15,
                     "tolerance": 1e-8, "reaction_tolerance": 3e-6, "max_steps": 100000,
                     "lambda_max": 400.0, "lambda_min": 0.0,
                     "stop": "detached", "rotation_length": None, "lambda_weight": 1.0,
                     "eigenvalues": 3, "locate_ripples": False},
    "output": {"state_stride": 1, "checkpoint_every": 500, "plot": True},
}


@pytest.mark.parametrize("section", list(DEFAULTS))
def test_defaults_match_the_schema_table(section):
    instance = SECTION_TYPES[section]()
    assert dataclasses.asdict(instance) == DEFAULTS[section]


def test_scene_fields_are_name_description_and_the_sections_in_order():
    names = [f.name for f in dataclasses.fields(Scene)]
    assert names == ["name", "description", *DEFAULTS]
    assert list(SECTION_TYPES) == list(DEFAULTS)
    for name, cls in SECTION_TYPES.items():
        assert cls.section_name == name


@pytest.mark.parametrize("cls", list(SECTION_TYPES.values()), ids=list(SECTION_TYPES))
def test_every_key_is_documented_in_the_class_docstring(cls):
    doc = cls.__doc__
    for name in cls.params():
        assert f"\n    {name} : " in doc, f"{cls.__name__}.{name} missing from Parameters"


# --- derived stiffnesses (docs/theory.md §3) ----------------------------------------------


def test_gecko_stiffnesses_are_the_theory_numbers():
    scene = Scene()
    assert scene.EA == pytest.approx(20.0, rel=1e-15)           # N/m
    assert scene.EI == pytest.approx(166.6666666666667, rel=1e-14)  # nN nm
    assert scene.G == pytest.approx(2.0 / 2.4, rel=1e-15)       # GPa
    assert scene.material.G == scene.G
    assert scene.GA_s == pytest.approx(5 / 6 * 2.0 / 2.4 * 10.0, rel=1e-15)  # 6.944 N/m
    assert scene.GA_s == pytest.approx(6.944444444444445, rel=1e-14)
    assert scene.element_length == pytest.approx(2.0 / 3.0, rel=1e-15)
    assert scene.rotation_length == 10.0


@pytest.mark.parametrize("E, h, nu, k_s, elements", [
    (2.0, 10.0, 0.2, 5 / 6, 300),
    (2000.0, 1.0, 0.0, 1.0, 50),
    (0.0667, 25.0, 0.45, 0.8, 3000),
    (1.0, 3.0, -0.9, 5 / 6, 2),
])
def test_stiffness_formulas(E, h, nu, k_s, elements):
    scene = Scene(geometry=Geometry(height=h), mesh=Mesh(elements=elements),
                  material=Material(E=E, nu=nu, shear_factor=k_s))
    G = E / (2 * (1 + nu))
    assert scene.EA == pytest.approx(E * h)
    assert scene.EI == pytest.approx(E * h**3 / 12)
    assert scene.G == pytest.approx(G)
    assert scene.GA_s == pytest.approx(k_s * G * h)
    assert scene.element_length == pytest.approx(200.0 / elements)
    # E itself, not the plane-strain modulus E / (1 - nu^2) (docs/theory.md §3)
    if nu != 0:
        assert scene.EA != pytest.approx(E * h / (1 - nu**2))


def test_rotation_length_given_overrides_the_height():
    scene = Scene(continuation=Continuation(rotation_length=3.5))
    assert scene.rotation_length == 3.5


# --- validation: every key's range, with the key path in the message -------------------

BAD_VALUES = [
    # (section class, keyword arguments, key path, fragment of the message)
    (Geometry, {"length": 0}, "geometry.length", "0.1 <= length <= 1e+06"),
    (Geometry, {"length": -200}, "geometry.length", "0.1 <= length <= 1e+06"),
    (Geometry, {"height": 0.0}, "geometry.height", "0.01 <= height <= 100000"),
    (Geometry, {"adhesive_length": 0}, "geometry.adhesive_length", "adhesive_length >= 0.01"),
    (Geometry, {"adhesive_length": 200.5}, "geometry.adhesive_length",
     "adhesive_length <= geometry.length = 200.0"),
    (Geometry, {"length": 100}, "geometry.adhesive_length", "geometry.length = 100.0"),
    (Material, {"E": 0}, "material.E", "1e-09 <= E <= 1e+09"),
    (Material, {"E": -2.0}, "material.E", "1e-09 <= E <= 1e+09 (GPa)"),
    (Material, {"nu": 0.7}, "material.nu", "must satisfy -1 < nu < 0.5"),
    (Material, {"nu": 0.5}, "material.nu", "-1 < nu < 0.5"),
    (Material, {"nu": -1}, "material.nu", "-1 < nu < 0.5"),
    (Material, {"shear_factor": 0}, "material.shear_factor", "0.01 <= shear_factor <= 10"),
    (Adhesion, {"hamaker": 0}, "adhesion.hamaker", "1e-09 <= hamaker <= 1000"),
    (Adhesion, {"r0": -0.4}, "adhesion.r0", "0.001 <= r0 <= 10"),
    (Adhesion, {"gauss_points": 0}, "adhesion.gauss_points", "1 <= gauss_points <= 16"),
    (Adhesion, {"gauss_points": 17}, "adhesion.gauss_points", "1 <= gauss_points <= 16"),
    (Adhesion, {"cutoff": 0}, "adhesion.cutoff", "cutoff > 0"),
    (Mesh, {"elements": 1}, "mesh.elements", "2 <= elements <= 1000000"),
    (Loading, {"angle": 0}, "loading.angle", "0 < angle <= 180"),
    (Loading, {"angle": 180.5}, "loading.angle", "0 < angle <= 180"),
    (Loading, {"control": "forse"}, "loading.control", 'did you mean "force"?'),
    (Loading, {"control": "Force"}, "loading.control",
     'one of "displacement", "rotation", "force"'),
    (Continuation, {"initial_step": 0}, "continuation.initial_step", "initial_step > 0"),
    (Continuation, {"initial_step": 1e-8}, "continuation.initial_step",
     "min_step <= initial_step <= max_step"),
    (Continuation, {"initial_step": 60.0}, "continuation.initial_step",
     "min_step <= initial_step <= max_step"),
    (Continuation, {"min_step": 0}, "continuation.min_step", "min_step > 0"),
    (Continuation, {"max_step": 0}, "continuation.max_step", "max_step > 0"),
    (Continuation, {"max_step": 1e-8}, "continuation.max_step", "max_step >= min_step"),
    (Continuation, {"max_lambda_step": 0}, "continuation.max_lambda_step",
     "max_lambda_step > 0"),
    (Continuation, {"target_iterations": 0}, "continuation.target_iterations",
     "target_iterations >= 1"),
    (Continuation, {"target_iterations": 16}, "continuation.target_iterations",
     "target_iterations <= max_iterations = 15"),
    (Continuation, {"max_iterations": 1, "target_iterations": 1},
     "continuation.max_iterations", "2 <= max_iterations <= 200"),
    (Continuation, {"tolerance": 0}, "continuation.tolerance", "1e-15 <= tolerance <= 0.01"),
    (Continuation, {"tolerance": 0.9}, "continuation.tolerance", "1e-15 <= tolerance <= 0.01"),
    (Continuation, {"max_steps": 0}, "continuation.max_steps", "max_steps >= 1"),
    (Continuation, {"lambda_max": 0}, "continuation.lambda_max", "lambda_max > 0"),
    (Continuation, {"lambda_min": 0.5}, "continuation.lambda_min", "lambda_min <= 0"),
    (Continuation, {"stop": "never"}, "continuation.stop",
     'one of "detached", "snap-off", "lambda_max"'),
    (Continuation, {"rotation_length": 0}, "continuation.rotation_length",
     "rotation_length > 0"),
    (Continuation, {"lambda_weight": -1}, "continuation.lambda_weight", "lambda_weight > 0"),
    (Continuation, {"eigenvalues": -1}, "continuation.eigenvalues", "0 <= eigenvalues <= 10"),
    (Continuation, {"eigenvalues": 11}, "continuation.eigenvalues", "0 <= eigenvalues <= 10"),
    (Output, {"state_stride": -1}, "output.state_stride", "state_stride >= 0"),
    (Output, {"checkpoint_every": -500}, "output.checkpoint_every", "checkpoint_every >= 0"),
]


@pytest.mark.parametrize("cls, kwargs, path, fragment", BAD_VALUES,
                         ids=[f"{p}={list(k.values())}" for _, k, p, _ in BAD_VALUES])
def test_out_of_range_value_names_the_key_path(cls, kwargs, path, fragment):
    with pytest.raises(SceneValueError) as info:
        cls(**kwargs)
    message = str(info.value)
    assert isinstance(info.value, SceneError)
    assert info.value.path == path
    assert message.startswith(f"{path} = ")
    assert fragment in message
    assert "\n" not in message


def test_out_of_range_message_names_the_allowed_range():
    with pytest.raises(SceneError, match=r"^material\.nu = 0\.7: must satisfy -1 < nu < 0\.5$"):
        Material(nu=0.7)


BAD_TYPES = [
    (Material, "E", True, "a number", "got a boolean"),
    (Material, "E", "2", "a number", "got a string"),
    (Material, "E", [2.0], "a number", "got an array"),
    (Material, "E", None, "a number", "got nothing"),
    (Material, "nu", math.nan, "finite", "nu = nan"),
    (Geometry, "length", math.inf, "finite", "length = inf"),
    (Mesh, "elements", True, "an integer", "got a boolean"),
    (Mesh, "elements", 300.0, "an integer", "got a float"),
    (Adhesion, "gauss_points", 4.5, "an integer", "got a float"),
    (Adhesion, "cutoff", "none", "or absent (no cutoff)", "got a string"),
    (Adhesion, "section_rotation", 1, "true or false", "got an integer"),
    (Adhesion, "upper_face", "true", "true or false", "got a string"),
    (Beam, "shear", 0, "true or false", "got an integer"),
    (Output, "plot", None, "true or false", "got nothing"),
    (Output, "state_stride", False, "an integer", "got a boolean"),
    (Loading, "control", 1, "one of", "got an integer"),
    (Continuation, "stop", True, "one of", "got a boolean"),
    (Continuation, "max_steps", 1e5, "an integer", "got a float"),
    (Continuation, "tolerance", {"value": 1e-9}, "a number", "got a table"),
]


@pytest.mark.parametrize("cls, key, value, allowed, got", BAD_TYPES,
                         ids=[f"{c.section_name}.{k}={v!r}" for c, k, v, _, _ in BAD_TYPES])
def test_wrong_type_names_the_key_and_what_is_allowed(cls, key, value, allowed, got):
    with pytest.raises(SceneValueError) as info:
        cls(**{key: value})
    message = str(info.value)
    assert message.startswith(f"{cls.section_name}.{key} = ")
    assert allowed in message
    assert got in message


@pytest.mark.parametrize("cls, kwargs", [
    (Geometry, {"adhesive_length": 200.0}),                       # L_c = L
    (Material, {"nu": -0.999}), (Material, {"nu": 0.499}),
    (Adhesion, {"gauss_points": 1}), (Adhesion, {"gauss_points": 16}),
    (Adhesion, {"cutoff": 5.0}), (Adhesion, {"cutoff": None}),
    (Mesh, {"elements": 2}),
    (Loading, {"angle": 180}), (Loading, {"control": "rotation"}),
    (Continuation, {"min_step": 0.05, "initial_step": 0.05, "max_step": 0.05}),
    (Continuation, {"target_iterations": 15, "max_iterations": 15}),
    (Continuation, {"eigenvalues": 10, "stop": "snap-off"}),
    (Output, {"state_stride": 0, "checkpoint_every": 0, "plot": False}),
])
def test_values_at_the_edge_of_the_range_are_accepted(cls, kwargs):
    section = cls(**kwargs)
    for key, value in kwargs.items():
        assert getattr(section, key) == value


@pytest.mark.parametrize("value", [200, np.float64(200.0), np.int64(200), np.float32(200)])
def test_numbers_are_stored_as_python_floats(value):
    geometry = Geometry(length=value)
    assert type(geometry.length) is float
    assert geometry.length == 200.0


def test_numpy_integer_is_stored_as_python_int():
    mesh = Mesh(elements=np.int64(40))
    assert type(mesh.elements) is int and mesh.elements == 40


def test_sections_are_frozen_and_replace_validates_again():
    material = Material()
    with pytest.raises(dataclasses.FrozenInstanceError):
        material.E = 3.0
    assert dataclasses.replace(material, E=3).E == 3.0
    with pytest.raises(SceneError, match=r"^material\.E = -3"):
        dataclasses.replace(material, E=-3)
    scene = Scene()
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.material = material


@pytest.mark.parametrize("name", ["gecko", "E0.1", "soft_strong-2", "A"])
def test_scene_name_accepts_folder_safe_names(name):
    assert Scene(name=name).name == name


@pytest.mark.parametrize("name", ["", "a/b", "..", ".hidden", "-x", "two words", 3, None])
def test_scene_name_rejects_names_unsafe_for_a_folder(name):
    with pytest.raises(SceneValueError, match=r"^name = .*: must be a non-empty string"):
        Scene(name=name)


@pytest.mark.parametrize("field, value, fragment", [
    ("description", 3, "description = 3: must be a string"),
    ("description", "\ud800", "no lone surrogates"),
    ("material", Geometry(), "material = "),
    ("geometry", {"length": 200.0}, "must be a Geometry section"),
])
def test_scene_rejects_bad_description_and_section_types(field, value, fragment):
    with pytest.raises(SceneValueError) as info:
        Scene(**{field: value})
    assert fragment in str(info.value)
