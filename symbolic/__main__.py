"""``python -m symbolic [--check] [--out DIR]``: write or verify the generated kernels.

``--check`` regenerates into a temporary folder and exits 1 with a unified diff if
anything differs from the committed ``peelcont/_generated/`` (docs/theory.md §7).
"""

from __future__ import annotations

import argparse
import difflib
import sys
import tempfile
from pathlib import Path

from symbolic import adhesion, assembly, beam, fold, lennard_jones
from symbolic.codegen import REPO, header, render_module

GENERATED = REPO / "peelcont" / "_generated"
SYMBOLIC = REPO / "symbolic"

#: generated module name → (symbolic module, sources whose hashes go in the header). A
#: module's header names the sources of the kernels it calls too: numba's cache of a
#: jitted caller is keyed on the caller's file content alone, so without them a
#: regenerated callee would leave the caller's cached machine code stale.
MODULES = {
    "lennard_jones": (lennard_jones, ("lennard_jones",)),
    "beam": (beam, ("beam",)),
    "adhesion": (adhesion, ("adhesion", "lennard_jones")),
    "assembly": (assembly, ("assembly", "beam", "adhesion", "lennard_jones")),
    "fold": (fold, ("fold", "beam", "adhesion", "lennard_jones")),
}


def generate(out_dir: Path) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, (module, deps) in MODULES.items():
        sources = [SYMBOLIC / f"{d}.py" for d in deps] + [SYMBOLIC / "codegen.py"]
        if hasattr(module, "render"):
            text = "\n".join(header(name, sources)) + "\n" + module.render()
        else:
            text = render_module(name, module.kernels(), sources)
        path = out_dir / f"{name}.py"
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written


def check() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(Path(tmp))
        status = 0
        for path in fresh:
            committed = GENERATED / path.name
            new = path.read_text(encoding="utf-8").splitlines(keepends=True)
            old = committed.read_text(encoding="utf-8").splitlines(keepends=True) if committed.exists() else []
            if new != old:
                status = 1
                sys.stdout.writelines(difflib.unified_diff(
                    old, new, fromfile=f"committed/{path.name}", tofile=f"regenerated/{path.name}"))
        if status == 0:
            print(f"generated kernels are in sync ({len(fresh)} files)")
        else:
            print("generated kernels differ from symbolic/: run `python -m symbolic`", file=sys.stderr)
        return status


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m symbolic", description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true", help="verify instead of writing")
    p.add_argument("--out", type=Path, default=GENERATED, help="output folder")
    args = p.parse_args(argv)
    if args.check:
        return check()
    for path in generate(args.out):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
