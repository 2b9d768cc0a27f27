"""The gallery's figures are not older than the code that draws them.

For each figure of studies/gallery/ the manifest (studies/gallery/manifest.json) records
the sha256 of its inputs (the study's modules, its scenes, its mode; see
studies/gallery/regenerate.py) when the PNG was made. Here they are hashed again from the
checkout, files only, no study is run: a difference names the stale figure, the changed
files and the command that regenerates it. The second half shows that the check can
fail: a changed input, mode or PNG makes a figure stale.
"""

from __future__ import annotations

import json
import re
import shutil

import pytest

from studies.gallery import regenerate as gallery

README = gallery.ROOT / "README.md"


def test_the_gallery_the_readme_shows_is_the_one_regenerated():
    shown = set(re.findall(r"studies/gallery/([\w-]+)\.png", README.read_text("utf-8")))
    on_disk = {p.stem for p in gallery.GALLERY_DIR.glob("*.png")}
    assert shown == on_disk == set(gallery.GALLERY) == set(gallery.load_manifest())


@pytest.mark.parametrize("name", sorted(gallery.GALLERY))
def test_committed_figure_is_fresh(name):
    recorded = gallery.load_manifest().get(name)
    if recorded is not None and recorded.get("inputs_sha256") is None:
        pytest.xfail(gallery.staleness(name, recorded))
    problem = gallery.staleness(name, recorded)
    assert problem is None, problem


def test_study_inputs_follow_its_imports():
    files = gallery.input_files(gallery.GALLERY["stiffness-curves"])
    assert {"peelcont/studies/stiffness_curves.py", "peelcont/studies/_branches.py",
            "peelcont/studies/_common.py", "peelcont/scene/builtin/gecko.toml"} <= set(files)
    assert "peelcont/studies/max_force.py" not in files
    # a study's own import of another study is followed too
    assert "peelcont/studies/pure_bending.py" in gallery.study_sources("kendall-angle")
    assert "peelcont/studies/_sweep.py" in gallery.study_sources("max-force")


@pytest.fixture
def copy_of_inputs(tmp_path):
    """A checkout holding only the stiffness-curves figure's inputs and its PNG, with a
    manifest entry recorded from it."""
    figure = gallery.GALLERY["stiffness-curves"]
    for rel in gallery.input_files(figure):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(gallery.ROOT / rel, tmp_path / rel)
    png = tmp_path / "studies" / "gallery" / "stiffness-curves.png"
    png.parent.mkdir(parents=True)
    png.write_bytes(b"\x89PNG\r\n\x1a\n a figure")
    return tmp_path, gallery.entry(figure, tmp_path)


def test_a_recorded_figure_is_fresh_in_its_own_checkout(copy_of_inputs):
    root, recorded = copy_of_inputs
    assert gallery.staleness("stiffness-curves", recorded, root) is None


def test_a_changed_input_makes_the_figure_stale(copy_of_inputs):
    root, recorded = copy_of_inputs
    helper = root / "peelcont" / "studies" / "_branches.py"
    helper.write_text(helper.read_text("utf-8") + "\n# drawn differently\n", "utf-8")
    problem = gallery.staleness("stiffness-curves", recorded, root)
    assert problem == ("stiffness-curves.png is older than peelcont/studies/_branches.py; "
                       "run python studies/gallery/regenerate.py --only stiffness-curves")


def test_a_changed_scene_makes_the_figure_stale(copy_of_inputs):
    root, recorded = copy_of_inputs
    scene = root / "peelcont" / "scene" / "builtin" / "gecko.toml"
    scene.write_bytes(scene.read_bytes().replace(b"300", b"301", 1))
    assert "gecko.toml" in gallery.staleness("stiffness-curves", recorded, root)


def test_another_mode_is_another_hash(copy_of_inputs):
    root, recorded = copy_of_inputs
    quick = gallery.GalleryFigure("stiffness-curves", "", study="stiffness-curves",
                                  quick=True)
    assert gallery.inputs_hash(quick, root) != recorded["inputs_sha256"]


def test_a_png_not_written_by_the_command_is_stale(copy_of_inputs):
    root, recorded = copy_of_inputs
    (root / "studies" / "gallery" / "stiffness-curves.png").write_bytes(b"by hand")
    assert "is not the PNG its command wrote" in gallery.staleness("stiffness-curves",
                                                                    recorded, root)


def test_an_unrecorded_figure_is_stale_with_its_command():
    problem = gallery.staleness("shapes", {"png": "shapes.png", "inputs_sha256": None,
                                           "note": "made before its inputs were recorded"})
    assert problem == ("shapes.png: made before its inputs were recorded; "
                       "run python studies/gallery/regenerate.py --only shapes")
    assert "no manifest entry" in gallery.staleness("shapes", None)


def test_check_lists_the_stale_figures(tmp_path, monkeypatch, capsys):
    manifest = json.loads(gallery.MANIFEST.read_text("utf-8"))["figures"]
    manifest["shapes"] = {**manifest["shapes"], "inputs_sha256": "0" * 64}
    monkeypatch.setattr(gallery, "load_manifest", lambda path=None: manifest)
    assert gallery.main(["--check", "--only", "shapes"]) == 1
    assert capsys.readouterr().out.startswith("shapes.png is older than its settings; run ")


def test_unknown_figure_is_one_line_and_exit_2(capsys):
    with pytest.raises(SystemExit) as exc:
        gallery.main(["--only", "no-such-figure"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "unknown figure 'no-such-figure'" in err


def test_gallery_copy_is_scaled_to_the_gallery_width_with_a_palette(tmp_path):
    from PIL import Image

    made = tmp_path / "made.png"
    Image.new("RGBA", (2000, 800), (255, 255, 255, 255)).save(made)
    gallery.gallery_png(made, tmp_path / "scaled.png", 1000)
    with Image.open(tmp_path / "scaled.png") as scaled:
        assert scaled.size == (1000, 400) and scaled.mode == "P"
    gallery.gallery_png(made, tmp_path / "as-made.png", None)
    assert (tmp_path / "as-made.png").read_bytes() == made.read_bytes()
