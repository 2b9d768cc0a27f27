"""The studies: each reproduces one figure or table of the paper from the library.

A study is a module ``peelcont.studies.NAME_WITH_UNDERSCORES`` that defines, at module
level,

- ``NAME``: a string literal, the study's command-line name (``partial-work-radius`` for
  ``partial_work_radius.py``);
- a docstring whose first line names the figure or table it reproduces (shown by
  ``peelcont study --list``), the rest stating the parameters;
- ``run(quick: bool = False) -> dict``: computes, never plots nor writes. The dict is
  JSON-serialisable without NaN and holds at least ``"key"``, the study's key numbers
  (what a test asserts and what ``peelcont study`` prints); ``quick`` selects the coarse
  module-level parameters, which must run in seconds;
- ``write(result, out_dir=None) -> list[Path]``: writes ``NAME.csv``, ``NAME.json`` and
  ``NAME.png`` into ``out_dir`` (default: the current folder), each atomically;
- ``main(argv=None)``: the entry point, with ``--quick`` and ``--out``.

Modules whose name starts with ``_`` are the studies' shared helpers: ``_common``
(writers, output folder, figure, ``main``), ``_branches`` (the traced strips of the FE
studies, all through :func:`peelcont.api.trace_scene`) and ``_partial_work``. The studies
ship inside the package, so ``peelcont study`` works from any installation;
:mod:`peelcont.studies_cli` finds them by reading (not importing) the package's files.

The repository's ``studies/`` folder keeps one runnable script per study that calls
:func:`script_main`, the figures of the gallery, and the developer's benchmark scripts
(which are not studies: they time the machine they run on and need a source checkout).
"""

from __future__ import annotations

import sys
from pathlib import Path


def script_main(name: str, script: str) -> None:
    """Run the study ``name`` as the script ``script`` (a ``studies/NAME.py`` file) and exit.

    The arguments are the script's command line; without ``--out`` the files go to
    ``output/`` next to the script (the repository's ``studies/output``) rather than
    into the current folder, as ``peelcont study`` would.
    """
    from peelcont.studies_cli import load_study

    argv = sys.argv[1:]
    if not any(a == "--out" or a.startswith("--out=") for a in argv):
        argv += ["--out", str(Path(script).resolve().parent / "output")]
    sys.exit(load_study(name).main(argv))
