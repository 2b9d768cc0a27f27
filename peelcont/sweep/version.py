"""The code version a sweep records: the package version and a hash of its sources.

Results computed by different code must not be mixed in one table silently, and a
version number alone does not change with every edit of a development checkout, so the
version is ``__version__`` plus the first 12 hex digits of a SHA-256 over every ``.py``
file of the package (relative path and bytes, in sorted order). It is the same on every
machine that runs the same code, which is what a cluster's workers are checked against.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path


@functools.cache
def code_version() -> str:
    """``"0.1.0+1a2b3c4d5e6f"`` (module docstring)."""
    import peelcont

    root = Path(peelcont.__file__).resolve().parent
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        if "__pycache__" in path.parts:
            continue
        h.update(path.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return f"{peelcont.__version__}+{h.hexdigest()[:12]}"
