"""Atomic file writing: a file is either its old version or its complete new one.

Results and checkpoints are written to a temporary file in the *same folder* (so that the
final rename never crosses a file system), flushed and fsync'ed, then moved over the
target with :func:`os.replace`, which is atomic on POSIX and Windows. A crash or Ctrl-C
in the middle leaves the previous file intact and at most a stray ``.tmp`` file, which
is removed on the error paths this module sees.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import uuid
from pathlib import Path

import numpy as np


@contextlib.contextmanager
def atomic_open(path, mode: str = "wb", encoding: str | None = None):
    """Open a temporary sibling of ``path`` for writing; replace ``path`` on success.

    Parameters
    ----------
    path : str or Path
        Final file name. Its folder must exist.
    mode : {"wb", "w"}
    encoding : str, optional
        For text mode (default UTF-8).

    Examples
    --------
    >>> with atomic_open("out.txt", "w") as f:   # doctest: +SKIP
    ...     f.write("all or nothing")
    """
    if mode not in ("wb", "w"):
        raise ValueError("atomic_open writes only ('wb' or 'w')")
    path = Path(path)
    # A new file under a name no other writer uses, opened like any new file, so that it
    # gets the permissions of the umask (mkstemp's would be private to the user).
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{uuid.uuid4().hex[:12]}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0),
                 0o666)
    try:
        kwargs = {} if "b" in mode else {"encoding": encoding or "utf-8", "newline": ""}
        with os.fdopen(fd, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_write_bytes(path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically."""
    with atomic_open(path, "wb") as f:
        f.write(data)
    return Path(path)


def atomic_write_text(path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_open(path, "w") as f:
        f.write(text)
    return Path(path)


#: Time stamp of every member of an ``.npz`` written here: the same arrays give the same
#: bytes whenever they are written (numpy's own ``savez`` stamps the current time), so a
#: resumed run's files can be compared byte for byte with an uninterrupted run's.
NPZ_DATE_TIME = (1980, 1, 1, 0, 0, 0)


def npz_bytes(arrays: dict, compressed: bool = True) -> bytes:
    """The bytes of an ``.npz`` holding ``arrays`` (what ``numpy.savez[_compressed]``
    writes, readable by ``numpy.load``, with fixed member time stamps and no pickle)."""
    import zipfile

    buf = io.BytesIO()
    method = zipfile.ZIP_DEFLATED if compressed else zipfile.ZIP_STORED
    with zipfile.ZipFile(buf, "w", compression=method) as zf:
        for name, value in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=NPZ_DATE_TIME)
            info.compress_type = method
            info.external_attr = 0o644 << 16
            with zf.open(info, "w", force_zip64=True) as f:
                np.lib.format.write_array(f, np.asanyarray(value), allow_pickle=False)
    return buf.getvalue()


def atomic_save_npz(path, arrays: dict, compressed: bool = True) -> Path:
    """Write ``arrays`` as an ``.npz`` to ``path`` atomically (:func:`npz_bytes`)."""
    return atomic_write_bytes(path, npz_bytes(arrays, compressed))


def load_npz(path) -> dict:
    """Read an ``.npz`` written by :func:`atomic_save_npz` into a dict (no pickle)."""
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def jsonable(obj):
    """A copy of ``obj`` that :func:`json.dumps` writes as standard JSON: numpy scalars
    and arrays become Python numbers and lists, non-finite floats become None."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        v = float(obj)
        return v if math.isfinite(v) else None
    return obj


def atomic_write_json(path, obj, indent: int | None = 2) -> Path:
    """Write ``obj`` as standard JSON (see :func:`jsonable`) atomically."""
    return atomic_write_text(path, json.dumps(jsonable(obj), indent=indent,
                                              allow_nan=False) + "\n")
