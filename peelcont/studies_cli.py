"""``peelcont study``: find, list and run the studies of :mod:`peelcont.studies`.

The studies are modules of the package (their contract is in :mod:`peelcont.studies`),
so they are found in any installation, editable or not, without the source tree. A
study is found by reading (not importing) every ``peelcont/studies/*.py`` and keeping
those that define ``NAME`` (a string literal) and ``run`` at module level; modules whose
name starts with ``_`` are helpers. Reading the files with :mod:`ast` keeps ``--list``
cheap and free of side effects: a study is imported only to run it.
"""

from __future__ import annotations

import ast
import importlib
import importlib.resources
import time
from dataclasses import dataclass
from pathlib import Path

from peelcont.errors import PeelcontError

#: The package holding the studies.
PACKAGE = "peelcont.studies"


class StudyError(PeelcontError, LookupError):
    """An unknown study name, or two studies with one name."""


@dataclass(frozen=True)
class StudyInfo:
    """A study of :mod:`peelcont.studies`: its name, module, file and the first line of
    its docstring."""

    name: str
    module: str
    path: Path
    summary: str


def studies_dir():
    """The folder of :mod:`peelcont.studies`, wherever the package is installed."""
    return importlib.resources.files(PACKAGE)


def default_output_dir() -> Path:
    """Where ``peelcont study`` writes unless told otherwise: the current folder."""
    return Path.cwd()


def _inspect(path) -> StudyInfo | None:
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
    stem = path.name[:-len(".py")]
    return StudyInfo(name=name, module=f"{PACKAGE}.{stem}", path=path,
                     summary=doc.strip().splitlines()[0] if doc else "")


def discover() -> dict[str, StudyInfo]:
    """Every study of :mod:`peelcont.studies`, by name, in file-name order."""
    found: dict[str, StudyInfo] = {}
    files = sorted((p for p in studies_dir().iterdir()
                    if p.name.endswith(".py") and not p.name.startswith("_")),
                   key=lambda p: p.name)
    for path in files:
        info = _inspect(path)
        if info is None:
            continue
        if info.name in found:
            raise StudyError(f"study name {info.name!r} defined by both "
                             f"{found[info.name].path.name} and {path.name}")
        found[info.name] = info
    return found


def load_study(name: str):
    """Import the study ``name`` and return its module."""
    studies = discover()
    if name not in studies:
        known = ", ".join(studies) or "none"
        raise StudyError(f"unknown study {name!r}; known studies: {known} (the benchmarks "
                         "are scripts of a source checkout: python studies/benchmark.py)")
    return importlib.import_module(studies[name].module)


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
    :func:`default_output_dir`, the current folder) and prints its key numbers and the
    run time.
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
