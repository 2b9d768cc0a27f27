"""Regenerate the README's gallery (the figures in studies/gallery/) and record their inputs.

``python studies/gallery/regenerate.py [--only NAME ...] [--check] [--list]``

Every figure of the gallery is made by one command, in the mode the README shows:
:data:`GALLERY` lists them (four studies in full mode, as ``peelcont study NAME`` runs
them, and the sweep of the README's "Parameter sweeps" section). Without ``--only``
every figure is regenerated, the PNG copied into studies/gallery/ and its entry in
``studies/gallery/manifest.json`` rewritten; ``--only NAME`` (repeatable) regenerates those
alone. ``--check`` regenerates nothing: it prints each figure whose recorded inputs differ
from the checkout's (what ``tests/studies/test_gallery_fresh.py`` asserts) and exits 1 if
there is one. Run it from any folder: it runs the peelcont of its own checkout.

What a figure's inputs are (its hash, :func:`inputs_hash`): the sha256 of each file that
chooses its parameters or draws it, and the settings it ran with. For a study, its module
and every ``peelcont.studies`` module it imports, transitively (``_branches``, ``_sweep``,
``pure_bending`` …; ``_common`` is among them, as it writes the PNG), and the built-in
scene files it traces; for the sweep, the ``peelcont.sweep`` modules that parse its values,
compute a point's record and draw the figure, and the scene. The settings are the mode
(``quick``: false) or the sweep's command line, and how the PNG was copied (the study
figures scaled to 1000 pixels wide with a 256-colour palette, as the gallery's have always
been; the sweep's figure as the sweep wrote it). The engine, the model and the kernels are
not inputs: a change there that moves a figure's numbers is what the studies' own tests
check (against docs/theory.md), not this hash; after one, regenerate the whole gallery.

The manifest also records each PNG's own sha256, so that a PNG replaced by hand, not by
this command, shows as stale too. A figure whose PNG was not made by this command from
the checkout's inputs has ``"inputs_sha256": null`` and a note saying why.
"""

from __future__ import annotations

import argparse
import ast
import datetime
import hashlib
import json
import logging
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

#: The checkout this script belongs to.
ROOT = Path(__file__).resolve().parents[2]

#: The gallery folder and its manifest.
GALLERY_DIR = ROOT / "studies" / "gallery"
MANIFEST = GALLERY_DIR / "manifest.json"

#: Colours of the palette of a scaled-down gallery PNG.
COLOURS = 256

#: The command that regenerates one figure (``{name}``), as a user types it in the checkout.
COMMAND = "python studies/gallery/regenerate.py --only {name}"


@dataclass(frozen=True)
class GalleryFigure:
    """One figure of the gallery and the command that makes it.

    Attributes
    ----------
    name : str
        The figure's name: its PNG is ``studies/gallery/NAME.png``.
    made_by : str
        The command line a user would type for the same figure.
    study : str or None
        The study that draws it (run in full mode unless ``quick``), or None for a sweep.
    quick : bool
        The study's mode.
    sweep_argv : tuple of str
        For a sweep: the ``peelcont sweep`` arguments (the folder is added).
    sweep_png : str
        For a sweep: the figure's file in the sweep folder.
    scenes : tuple of str
        The built-in scenes it traces (peelcont/scene/builtin/NAME.toml).
    sources : tuple of str
        Further source files (checkout-relative) that compute or draw it.
    width : int or None
        The gallery's copy is scaled down to this width in pixels and reduced to a
        palette of :data:`COLOURS` colours (:func:`gallery_png`), as the README's study
        figures have been since the gallery began; None: copied as written.
    """

    name: str
    made_by: str
    study: str | None = None
    quick: bool = False
    sweep_argv: tuple = ()
    sweep_png: str = ""
    scenes: tuple = ("gecko",)
    sources: tuple = field(default=())
    width: int | None = 1000

    def settings(self) -> dict:
        """What it ran with and how its PNG was copied, as hashed."""
        copy = {"width": self.width, "colours": COLOURS if self.width else None}
        if self.study is not None:
            return {"study": self.study, "quick": self.quick, **copy}
        return {"sweep": list(self.sweep_argv), "figure": self.sweep_png, **copy}


#: The gallery: the figures the README shows, each in the mode it shows it in (full mode
#: for the studies: 8 strips in Fig 8a, the 300-element E0 strip of Table 1 in Fig 7).
GALLERY = {f.name: f for f in (
    GalleryFigure("stiffness-curves", "peelcont study stiffness-curves",
                  study="stiffness-curves"),
    GalleryFigure("max-force", "peelcont study max-force", study="max-force"),
    GalleryFigure("shapes", "peelcont study shapes", study="shapes"),
    GalleryFigure("accuracy-cost", "peelcont study accuracy-cost", study="accuracy-cost"),
    GalleryFigure("sweep-peeling-work",
                  "peelcont sweep gecko --param material.E=0.2:20000:9:log "
                  "--set continuation.stop=snap-off --out E-sweep",
                  sweep_argv=("sweep", "gecko", "--param", "material.E=0.2:20000:9:log",
                              "--set", "continuation.stop=snap-off", "--no-progress"),
                  sweep_png="peeling_work-vs-material.E.png",
                  sources=("peelcont/sweep/spec.py", "peelcont/sweep/values.py",
                           "peelcont/sweep/point.py", "peelcont/sweep/figures.py"),
                  width=None),
)}


# --- inputs --------------------------------------------------------------------------

def _studies_imports(path: Path) -> set[str]:
    """Stems of the ``peelcont.studies`` modules that the file ``path`` imports."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    stems = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "peelcont.studies":
                stems.update(alias.name for alias in node.names)
            elif node.module.startswith("peelcont.studies."):
                stems.add(node.module.split(".")[2])
        elif isinstance(node, ast.Import):
            stems.update(alias.name.split(".")[2] for alias in node.names
                         if alias.name.startswith("peelcont.studies."))
    return stems


def study_sources(study: str, root: Path = ROOT) -> list[str]:
    """The study's module and every ``peelcont.studies`` module it imports, transitively,
    as checkout-relative paths, sorted."""
    folder = root / "peelcont" / "studies"
    todo, seen = [study.replace("-", "_")], set()
    while todo:
        stem = todo.pop()
        path = folder / f"{stem}.py"
        if stem in seen or not path.is_file():
            continue
        seen.add(stem)
        todo.extend(_studies_imports(path))
    return sorted(f"peelcont/studies/{stem}.py" for stem in seen)


def input_files(figure: GalleryFigure, root: Path = ROOT) -> list[str]:
    """The checkout-relative files a figure's hash covers (module docstring), sorted."""
    files = set(figure.sources)
    if figure.study is not None:
        files.update(study_sources(figure.study, root))
    files.update(f"peelcont/scene/builtin/{scene}.toml" for scene in figure.scenes)
    return sorted(files)


def file_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def input_hashes(figure: GalleryFigure, root: Path = ROOT) -> dict[str, str]:
    """sha256 of each input file, by checkout-relative path."""
    return {rel: file_sha256(root / rel) for rel in input_files(figure, root)}


def _combined(hashes: dict, settings: dict) -> str:
    h = hashlib.sha256()
    for rel, digest in sorted(hashes.items()):
        h.update(f"{rel} {digest}\n".encode())
    h.update(json.dumps(settings, sort_keys=True).encode())
    return h.hexdigest()


def inputs_hash(figure: GalleryFigure, root: Path = ROOT) -> str:
    """One sha256 over the input files' hashes (path and hash, sorted) and the settings."""
    return _combined(input_hashes(figure, root), figure.settings())


# --- the manifest --------------------------------------------------------------------

def load_manifest(path: Path = MANIFEST) -> dict:
    """The manifest's figures, by name (empty if there is no manifest yet)."""
    if not Path(path).is_file():
        return {}
    return json.loads(Path(path).read_text(encoding="utf-8"))["figures"]


def write_manifest(figures: dict, path: Path = MANIFEST) -> None:
    """Write the manifest: a note on what it holds and the figures, by name."""
    about = ("Per gallery figure: the command that makes it, the sha256 of each input file "
             "and of the settings (inputs_sha256), and of the PNG it wrote. Inputs: "
             "see studies/gallery/regenerate.py; regenerate with " + COMMAND)
    text = json.dumps({"about": about, "figures": dict(sorted(figures.items()))},
                      indent=2, ensure_ascii=False) + "\n"
    tmp = Path(path).with_suffix(".json.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def entry(figure: GalleryFigure, root: Path = ROOT, png: Path | None = None,
          inputs: dict | None = None) -> dict:
    """The manifest entry of a figure whose PNG was just made from ``inputs`` (the
    checkout's :func:`input_hashes` by default)."""
    png = root / "studies" / "gallery" / f"{figure.name}.png" if png is None else png
    inputs = input_hashes(figure, root) if inputs is None else inputs
    return {"png": f"{figure.name}.png", "made_by": figure.made_by,
            "command": COMMAND.format(name=figure.name), "settings": figure.settings(),
            "inputs": inputs, "inputs_sha256": _combined(inputs, figure.settings()),
            "png_sha256": file_sha256(png),
            "generated": datetime.datetime.now(datetime.timezone.utc)
            .strftime("%Y-%m-%dT%H:%M:%SZ")}


def staleness(name: str, recorded: dict | None, root: Path = ROOT) -> str | None:
    """Why the committed figure ``name`` is not what its inputs make, or None if it is.

    The message names the figure, the input files that changed and the command that
    regenerates it.
    """
    figure = GALLERY[name]
    command = COMMAND.format(name=name)
    if recorded is None:
        return f"{name}: no manifest entry; run {command}"
    if recorded.get("inputs_sha256") is None:
        note = recorded.get("note", "its inputs were not recorded")
        return f"{name}.png: {note}; run {command}"
    if inputs_hash(figure, root) != recorded["inputs_sha256"]:
        now, then = input_hashes(figure, root), recorded.get("inputs", {})
        changed = sorted(p for p in set(now) | set(then) if now.get(p) != then.get(p))
        what = ", ".join(changed) if changed else "its settings"
        return f"{name}.png is older than {what}; run {command}"
    png = root / "studies" / "gallery" / recorded["png"]
    if not png.is_file() or file_sha256(png) != recorded["png_sha256"]:
        return f"{name}.png is not the PNG its command wrote; run {command}"
    return None


# --- regenerating --------------------------------------------------------------------

def _make_study(figure: GalleryFigure, folder: Path) -> Path:
    from peelcont.studies_cli import load_study

    module = load_study(figure.study)
    result = module.run(quick=figure.quick)
    module.write(result, folder)
    return folder / f"{figure.study}.png"


def _make_sweep(figure: GalleryFigure, folder: Path) -> Path:
    from peelcont.cli import main

    out = folder / "sweep"
    status = main([*figure.sweep_argv, "--out", str(out)])
    if status != 0:
        raise RuntimeError(f"{figure.name}: peelcont sweep exited with status {status}")
    return out / figure.sweep_png


def gallery_png(made: Path, target: Path, width: int | None) -> None:
    """Copy the PNG ``made`` to ``target`` atomically: scaled down to ``width`` pixels
    (if wider; Lanczos) and reduced to :data:`COLOURS` colours, or as it is if ``width``
    is None."""
    tmp = target.with_suffix(".png.tmp")
    if width is None:
        shutil.copyfile(made, tmp)
    else:
        from PIL import Image

        with Image.open(made) as image:
            rgb = image.convert("RGB")
        if rgb.width > width:
            rgb = rgb.resize((width, round(rgb.height * width / rgb.width)), Image.LANCZOS)
        rgb.quantize(COLOURS).save(tmp, format="PNG", optimize=True)
    tmp.replace(target)


def regenerate(figure: GalleryFigure, root: Path = ROOT) -> dict:
    """Make ``figure`` in a temporary folder, copy its PNG into the gallery and return its
    manifest entry."""
    target = root / "studies" / "gallery" / f"{figure.name}.png"
    inputs = input_hashes(figure, root)
    with tempfile.TemporaryDirectory() as tmp:
        made = (_make_study if figure.study is not None else _make_sweep)(figure, Path(tmp))
        if input_hashes(figure, root) != inputs:
            raise RuntimeError(f"{figure.name}: its inputs changed while it was made; "
                               "nothing written")
        gallery_png(made, target, figure.width)
    return entry(figure, root, target, inputs)


def _own_peelcont() -> None:
    """Import the peelcont of this checkout, not an installed one."""
    sys.path.insert(0, str(ROOT))
    import peelcont

    if Path(peelcont.__file__).resolve().parent != ROOT / "peelcont":
        raise SystemExit(f"regenerate: imported peelcont from {peelcont.__file__}, "
                         f"not from this checkout {ROOT}")


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--only", action="append", default=None, metavar="NAME",
                        help=f"regenerate this figure only (repeatable): {', '.join(GALLERY)}")
    parser.add_argument("--check", action="store_true",
                        help="regenerate nothing; list the stale figures (exit 1 if any)")
    parser.add_argument("--list", action="store_true", help="list the figures and exit")
    args = parser.parse_args(argv)
    unknown = [n for n in args.only or () if n not in GALLERY]
    if unknown:
        print(f"regenerate: unknown figure {unknown[0]!r}; the gallery has "
              f"{', '.join(GALLERY)}", file=sys.stderr)
        raise SystemExit(2)
    return args


def main(argv=None) -> int:
    args = parse_args(argv)
    names = args.only or list(GALLERY)
    manifest = load_manifest()
    if args.list:
        for name, figure in GALLERY.items():
            print(f"{name:<20} {figure.made_by}")
        return 0
    if args.check:
        stale = [s for s in (staleness(n, manifest.get(n)) for n in names) if s]
        print("\n".join(stale) if stale else f"{len(names)} gallery figures up to date")
        return 1 if stale else 0
    _own_peelcont()
    logging.basicConfig(level=logging.WARNING, format="peelcont: %(levelname)s: %(message)s")
    for name in names:
        start = time.perf_counter()
        manifest[name] = regenerate(GALLERY[name])
        write_manifest(manifest)
        print(f"{name}: {time.perf_counter() - start:.1f} s, wrote "
              f"studies/gallery/{name}.png ({GALLERY[name].made_by})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
