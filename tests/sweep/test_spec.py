"""Sweep specifications: grid and zip order, sweep files, validation of every point."""

from __future__ import annotations

import pytest

from peelcont.sweep.errors import SweepError
from peelcont.sweep.spec import SweepSpec, is_sweep_file, load_sweep_file


def test_grid_is_nested_loops_in_the_order_given_and_zip_pairs_values():
    grid = SweepSpec.from_strings("gecko", ["material.E=1,2", "mesh.elements=100,200,300"])
    assert [tuple(p.values()) for p in grid.combinations()] == [
        (1.0, 100), (1.0, 200), (1.0, 300), (2.0, 100), (2.0, 200), (2.0, 300)]
    z = SweepSpec.from_strings("gecko", ["material.E=1,2", "mesh.elements=100,200"], "zip")
    assert [tuple(p.values()) for p in z.combinations()] == [(1.0, 100), (2.0, 200)]
    z = SweepSpec.from_strings("gecko", ["material.E=1,2,1", "mesh.elements=100,100,200"],
                               "zip")  # a zipped list may repeat a value
    assert [tuple(p.values()) for p in z.combinations()] == [(1.0, 100), (2.0, 100),
                                                             (1.0, 200)]


def test_every_point_scene_carries_its_values_and_the_fixed_overrides():
    spec = SweepSpec.from_strings("gecko", ["material.E=0.2:20:3:log"], "grid",
                                  ["mesh.elements=100"])
    scenes = spec.scenes()
    assert [s.material.E for _, s in scenes] == [0.2, 2.0, 20.0]
    assert {s.mesh.elements for _, s in scenes} == {100}
    assert spec.base_scene().material.E == 2.0  # the gecko scene's own


@pytest.mark.parametrize("params,mode,fragment", [
    (["material.E=1,2", "material.E=3"], "grid", "swept twice"),
    (["material.E=1,2,1.0"], "grid", "the value 1.0 is given twice"),
    (["material.E=1,2", "material.nu=0.1"], "zip", "as many values"),
    (["material=1"], "grid", "SECTION.KEY"),
    (["materiel.E=1"], "grid", "unknown section"),
    (["material.E"], "grid", "no '='"),
    ([], "grid", "no parameter"),
])
def test_bad_specs_are_refused(params, mode, fragment):
    with pytest.raises(SweepError, match=fragment):
        SweepSpec.from_strings("gecko", params, mode)


def test_a_point_breaking_a_rule_between_keys_is_named():
    spec = SweepSpec.from_strings("gecko", ["geometry.adhesive_length=100,300"])
    with pytest.raises(SweepError) as info:
        spec.scenes()
    msg = str(info.value)
    assert msg.startswith("sweep point geometry.adhesive_length=300.0: ")
    assert "adhesive_length <= geometry.length" in msg and "--set" not in msg


def test_a_sweep_file_names_its_scene_relative_to_itself(tmp_path):
    (tmp_path / "strip.toml").write_text('name = "strip"\n[material]\nE = 4.0\n')
    sweep = tmp_path / "strip.sweep.toml"
    sweep.write_text('[sweep]\nscene = "strip.toml"\nmode = "zip"\nout = "res"\n'
                     '[sweep.set]\nmesh.elements = 120\n'
                     '[sweep.parameters]\nmaterial.E = "1:3:3"\n'
                     'adhesion.hamaker = [0.05, 0.1, 0.2]\n')
    assert is_sweep_file(sweep) and not is_sweep_file(tmp_path / "strip.toml")
    spec, out = load_sweep_file(sweep)
    assert out == tmp_path / "res"
    assert spec.mode == "zip" and spec.keys == ("material.E", "adhesion.hamaker")
    scenes = spec.scenes()
    assert [(s.name, s.material.E, s.adhesion.hamaker, s.mesh.elements)
            for _, s in scenes] == [("strip", 1.0, 0.05, 120), ("strip", 2.0, 0.1, 120),
                                    ("strip", 3.0, 0.2, 120)]


@pytest.mark.parametrize("text,fragment", [
    ('[sweep]\nscene = "gecko"\n', "sweep.parameters"),
    ('[sweep]\nparameters = {"material.E" = [1]}\ncolour = 1\n', "unknown key sweep.colour"),
    ('[sweep.parameters]\nmaterial.E = [-1]\n', "1e-09 <= E <= 1e+09"),
    ('[sweep.parameters]\nmaterial.E = 3\n', "array of values"),
    ('[sweep.parameters]\nmaterial.E = [1]\n[material]\nE = 2\n', "one [sweep] table"),
])
def test_bad_sweep_files_are_one_line(tmp_path, text, fragment):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(SweepError) as info:
        load_sweep_file(path)
    assert fragment in str(info.value) and "\n" not in str(info.value)
