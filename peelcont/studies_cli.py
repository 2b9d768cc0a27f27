"""``peelcont study``: find, list and run the studies of the repository's ``studies/``.

A study is a script ``studies/NAME_WITH_UNDERSCORES.py`` that reproduces one figure or
table. It is found by reading (not importing) every ``studies/*.py`` and keeping those
that define, at module level,

- ``NAME``: a string literal, the study's command-line name (``partial-work-radius`` for
  ``partial_work_radius.py``);
- a docstring whose first line names the figure or table it reproduces (shown by
  ``--list``), the rest stating the parameters;
- ``run(quick: bool = False) -> dict``: computes, never plots nor writes. The dict is
  JSON-serialisable without NaN and holds at least ``"key"``, the study's key numbers
  (what a test asserts and what this command prints); ``quick`` selects the coarse
  module-level parameters, which must run in seconds;
- ``write(result, out_dir=None) -> list[Path]``: writes ``NAME.csv``, ``NAME.json`` and
  ``NAME.png`` into ``out_dir`` (default ``studies/output``), each atomically;
- ``main(argv=None)``: the script's entry point, with ``--quick`` and ``--out``.

``studies/_common.py`` provides the writers, the output folder, a figure and ``main``.
Files without ``NAME`` and ``run`` (helpers starting with ``_``, ``benchmark_*`` and
other scripts) are not studies, whatever their name. Reading the files with :mod:`ast`
keeps ``--list`` cheap and free of side effects: a study is imported only to run it.

The studies live next to the package in the source tree, so they exist only in an
editable install (or a checkout); otherwise :class:`StudyError` says so.
"""

from __future__ import annotations

import ast
import importlib.util
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import peelcont
from peelcont.errors import PeelcontError


class StudyError(PeelcontError, LookupError):
    """No studies folder, an unknown study name, or two studies with one name."""


@dataclass(frozen=True)
class StudyInfo:
    """A study found in ``studies/``: its name, file and the first line of its docstring."""

    name: str
    path: Path
    summary: str


def studies_dir() -> Path:
    """The repository's ``studies/`` folder, next to the installed package's folder."""
    path = Path(peelcont.__file__).resolve().parent.parent / "studies"
    if not path.is_dir():
        raise StudyError(f"no studies folder at {path}: the studies ship with the source "
                         "tree only; install peelcont from a checkout with pip install -e .")
    return path


def default_output_dir() -> Path:
    """Where ``peelcont study`` writes unless told otherwise: ``studies/output``."""
    return studies_dir() / "output"


def _inspect(path: Path) -> StudyInfo | None:
    """The study defined in ``path``, or None if it defines no ``NAME`` and ``run``."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    name, has_run = None, False
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == "run":
            has_run = True
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if (any(isinstance(t, ast.Name) and t.id == "NAME" for t in targets)
                    and isinstance(node.value, ast.Constant)
                    and isinstance(node.value.value, str)):
                name = node.value.value
    if name is None or not has_run:
        return None
    doc = ast.get_docstring(tree) or ""
    return StudyInfo(name=name, path=path, summary=doc.strip().splitlines()[0] if doc else "")


def discover() -> dict[str, StudyInfo]:
    """Every study of ``studies/``, by name, in file-name order."""
    found: dict[str, StudyInfo] = {}
    for path in sorted(studies_dir().glob("*.py")):
        info = _inspect(path)
        if info is None:
            continue
        if info.name in found:
            raise StudyError(f"study name {info.name!r} defined by both "
                             f"{found[info.name].path.name} and {path.name}")
        found[info.name] = info
    return found


def load_study(name: str):
    """Import the study ``name`` and return its module.

    The studies folder goes on ``sys.path`` (so ``import _common`` works as it does when
    the file runs as a script); the module is registered under a private name, so a
    study called like an installed package cannot shadow it or be shadowed.
    """
    studies = discover()
    if name not in studies:
        known = ", ".join(studies) or "none"
        raise StudyError(f"unknown study {name!r}; known studies: {known}")
    path = studies[name].path
    folder = str(path.parent)
    if folder not in sys.path:
        sys.path.insert(0, folder)
    module_name = f"_peelcont_study_{path.stem}"
    if module_name in sys.modules:
        return sys.modules[module_name]
    spec = importlib.util.spec_from_file_location(module_name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[module_name]
        raise
    return module


def format_study_list(studies: dict[str, StudyInfo]) -> str:
    """One line per study: its name and the first line of its docstring."""
    width = max((len(n) for n in studies), default=0)
    return "\n".join(f"{name:<{width}}  {info.summary}".rstrip()
                     for name, info in studies.items())


def format_key_numbers(key: dict, prefix: str = "") -> list[str]:
    """A study's key numbers (possibly nested dicts) as ``path = value`` lines."""
    lines = []
    for name, value in key.items():
        if isinstance(value, dict):
            lines += format_key_numbers(value, f"{prefix}{name}.")
        elif isinstance(value, float):
            lines.append(f"{prefix}{name} = {value:.6g}")
        else:
            lines.append(f"{prefix}{name} = {value}")
    return lines


def study_command(args) -> int:
    """``peelcont study [NAME] [--list] [--quick] [--out DIR]``.

    Without a name (or with ``--list``) it lists the studies. Otherwise it runs the study,
    writes its files (into ``args.out`` if the parser provides it, else
    :func:`default_output_dir`) and prints its key numbers and the run time.
    """
    if args.list or args.name is None:
        print(format_study_list(discover()))
        return 0
    module = load_study(args.name)
    out = getattr(args, "out", None)
    out = default_output_dir() if out is None else Path(out)
    start = time.perf_counter()
    result = module.run(quick=args.quick)
    elapsed = time.perf_counter() - start
    paths = module.write(result, out)
    lines = format_key_numbers(result["key"])
    lines.append(f"{args.name}: run {elapsed:.2f} s{' (quick)' if args.quick else ''}; "
                 f"wrote {', '.join(p.name for p in paths)} in {out}")
    print("\n".join(lines))
    return 0
