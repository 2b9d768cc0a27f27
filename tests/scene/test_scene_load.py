"""load_scene: where a scene comes from, and every way a scene file can be wrong."""

from __future__ import annotations

from pathlib import Path

import pytest

from peelcont.errors import SceneError
from peelcont.scene import Scene, builtin_names, load_scene, scene_from_dict, scene_to_dict


def write(tmp_path: Path, text: str, name: str = "case.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_no_source_is_the_gecko_scene():
    assert load_scene() == load_scene("gecko")
    assert load_scene(None).name == "gecko"


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_name_loads_that_scene(name):
    assert load_scene(name).name == name


def test_existing_file_is_loaded_and_named_after_its_stem(tmp_path):
    path = write(tmp_path, "[material]\nE = 20\n", "stiff.toml")
    scene = load_scene(str(path))
    assert scene.name == "stiff"
    assert scene.material.E == 20.0 and type(scene.material.E) is float
    assert scene.geometry == Scene().geometry           # absent sections: defaults
    assert load_scene(path) == scene                    # a Path works too


def test_name_key_in_the_file_wins_over_the_stem(tmp_path):
    path = write(tmp_path, 'name = "soft"\ndescription = "a soft strip"\n', "x.toml")
    scene = load_scene(str(path))
    assert (scene.name, scene.description) == ("soft", "a soft strip")


def test_a_file_stem_unsafe_for_a_folder_is_made_safe(tmp_path):
    path = write(tmp_path, "", "my strip (v2).toml")
    assert load_scene(str(path)).name == "my-strip-v2-"


def test_an_existing_file_without_toml_suffix_is_used(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write(tmp_path, "[mesh]\nelements = 50\n", "gecko")
    assert load_scene("gecko").mesh.elements == 50     # the file shadows the built-in


def test_empty_file_gives_the_defaults(tmp_path):
    scene = load_scene(str(write(tmp_path, "")))
    assert scene == Scene(name="case")


@pytest.mark.parametrize("source, fragment", [
    ("missing.toml", "scene file not found: missing.toml"),
    ("sub/missing", "scene file not found: sub/missing"),
    ("geko", "unknown scene 'geko' (did you mean gecko?)"),
    ("nothing-like-it", "built-in scenes: gecko, kendall-angle, pure-bending"),
])
def test_missing_file_or_unknown_name(source, fragment, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SceneError) as info:
        load_scene(source)
    assert fragment in str(info.value)


def test_a_directory_is_not_a_scene_file(tmp_path):
    folder = tmp_path / "dir.toml"
    folder.mkdir()
    with pytest.raises(SceneError, match="scene file not found: .*dir.toml \\(a directory\\)"):
        load_scene(str(folder))


def test_a_path_object_that_does_not_exist(tmp_path):
    with pytest.raises(SceneError, match="scene file not found"):
        load_scene(tmp_path / "gecko")


def test_not_utf8(tmp_path):
    path = tmp_path / "latin.toml"
    path.write_bytes(b'description = "caf\xe9"\n')
    with pytest.raises(SceneError, match="latin.toml: not UTF-8 text"):
        load_scene(str(path))


BAD_FILES = [
    # (file text, fragments of the one-line message)
    ("[material]\nE = \n", ["invalid TOML", "line 2, column 5"]),
    ("[material\nE = 2\n", ["invalid TOML", "line 1"]),
    ("[material]\nE = 2\nE = 3\n", ["invalid TOML", "line 3"]),
    ("[materials]\nE = 2\n", ["unknown section [materials]", "did you mean [material]?",
                              "allowed sections: geometry, material, adhesion"]),
    ("[solver]\n", ["unknown section [solver]", "allowed sections"]),
    ("[material]\nNu = 0.3\n", ["unknown key material.Nu", "did you mean material.nu?",
                                "allowed keys in [material]: E, nu, shear_factor"]),
    ("[adhesion]\ngauss = 3\n", ["unknown key adhesion.gauss",
                                 "did you mean adhesion.gauss_points?"]),
    ("[continuation]\nmax_step_size = 1\n", ["continuation.max_step_size",
                                             "did you mean continuation.max_step?"]),
    ("[material.extra]\nE = 2\n", ["unknown key material.extra"]),
    ("nme = 'x'\n", ["unknown top-level key nme", "did you mean name?"]),
    ("E = 2\n", ["unknown top-level key E", "[material]"]),
    ("geometry = 3\n", ["geometry = 3: must be a table [geometry]"]),
    ('name = "a b"\n', ['name = "a b": must be a non-empty string']),
    ("description = 1\n", ["description = 1: must be a string"]),
    ("[material]\nnu = 0.7\n", ["material.nu = 0.7: must satisfy -1 < nu < 0.5"]),
    ("[material]\nE = true\n", ["material.E = true: must be a number", "got a boolean"]),
    ("[mesh]\nelements = 300.0\n", ["mesh.elements = 300.0: must be an integer",
                                    "got a float"]),
    ("[beam]\nshear = 1\n", ["beam.shear = 1: must be true or false"]),
    ("[loading]\ncontrol = 'Force'\n", ['loading.control = "Force": must be one of',
                                        'did you mean "force"?']),
    ("[adhesion]\ncutoff = 1979-05-27\n", ["adhesion.cutoff = 1979-05-27",
                                           "got a date"]),
    ("[geometry]\nlength = 100\n", ["geometry.adhesive_length = 150.0",
                                    "adhesive_length <= geometry.length = 100.0"]),
    ("[continuation]\ninitial_step = 60.0\n", ["continuation.initial_step = 60.0",
                                              "min_step <= initial_step <= max_step"]),
    ("[continuation]\nmax_step = 1e-9\n", ["continuation.max_step = 1e-09",
                                           "max_step >= min_step"]),
]


@pytest.mark.parametrize("text, fragments", BAD_FILES, ids=[t for t, _ in BAD_FILES])
def test_bad_file_gives_one_line_naming_file_and_key(text, fragments, tmp_path):
    path = write(tmp_path, text)
    with pytest.raises(SceneError) as info:
        load_scene(str(path))
    message = str(info.value)
    assert message.startswith(f"{path}: ")
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message


def test_error_in_a_builtin_scene_is_labelled_with_its_name():
    # the relation is broken by the override, so the override is blamed (issue 17) and
    # the built-in scene's key it conflicts with is named with the scene's label
    with pytest.raises(SceneError, match=r"^--set geometry\.length=100: conflicts with "
                                         r"geometry\.adhesive_length = 150\.0 of built-in "
                                         r"scene gecko: "):
        load_scene("gecko", ["geometry.length=100"])


def test_scene_from_dict_and_back():
    data = {"name": "t", "material": {"E": 3}, "adhesion": {"cutoff": 2.0}}
    scene = scene_from_dict(data)
    assert scene.material.E == 3.0 and scene.adhesion.cutoff == 2.0
    assert scene_from_dict(scene_to_dict(scene)) == scene
    assert "rotation_length" not in scene_to_dict(scene)["continuation"]   # absent: left out
