"""The sweep folder: a manifest, a lock, and one result file per point.

Layout::

    DIR/manifest.json          base scene, parameter table, code version, the points
    DIR/sweep.lock             held (flock) by the sweep running in DIR
    DIR/points/KEY.json        one point: its full scene, swept values and result
    DIR/summary.{csv,json}     the table of every point (written at the end)
    DIR/FIELD-vs-KEY.png       figures

``KEY`` is the first 16 hex digits of the SHA-256 of the point's full resolved scene
(canonical JSON of :func:`peelcont.scene.scene_to_dict`; with a point function, of the
scene and the function's name): the same scene always has the same file, whichever
sweep, order or grid it came from, so extending a sweep by more values reuses every
point already computed. Each file is written atomically (:mod:`peelcont.io`) and
carries a SHA-256 checksum of its content, so a truncated or altered file is detected
and its point computed again.

The lock is an advisory ``flock`` on ``sweep.lock``: the operating system releases it
when its process dies, however it dies, so a killed sweep never leaves a stale lock
behind (on a network file system that does not support ``flock`` the lock may not
protect; run one sweep per folder there).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import socket
import time
from pathlib import Path

from peelcont.io import atomic_write_text, jsonable
from peelcont.sweep.errors import SweepBusyError, SweepError, SweepMismatchError

log = logging.getLogger(__name__)

#: Format of the manifest and point files.
FORMAT = 1
MANIFEST = "manifest.json"
LOCK = "sweep.lock"
POINTS = "points"
KEY_DIGITS = 16


def canonical(obj) -> str:
    """JSON with sorted keys and no spaces: equal objects give equal text."""
    return json.dumps(jsonable(obj), sort_keys=True, separators=(",", ":"),
                      allow_nan=False)


def scene_key(scene_dict: dict) -> str:
    """The point's name: SHA-256 of its full scene's canonical JSON, 16 hex digits."""
    return hashlib.sha256(canonical(scene_dict).encode()).hexdigest()[:KEY_DIGITS]


def point_key(scene_dict: dict, point: str | None = None) -> str:
    """The file name of a point: :func:`scene_key`, or with a point function (which
    computes something else from the same scene) the hash of both."""
    if point is None:
        return scene_key(scene_dict)
    return scene_key({"scene": scene_dict, "point": point})


def _checksum(record: dict) -> str:
    body = {k: v for k, v in record.items() if k != "checksum"}
    return hashlib.sha256(canonical(body).encode()).hexdigest()


def first_difference(a, b, prefix="") -> str | None:
    """The first key path where two nested dicts differ, e.g. ``material.nu: 0.2 -> 0.3``."""
    if isinstance(a, dict) and isinstance(b, dict):
        for k in list(a) + [k for k in b if k not in a]:
            d = first_difference(a.get(k), b.get(k), f"{prefix}{k}.")
            if d:
                return d
        return None
    if a != b:
        return f"{prefix.rstrip('.')}: {a!r} -> {b!r}"
    return None


class SweepFolder:
    """One sweep folder (module docstring)."""

    def __init__(self, path) -> None:
        self.path = Path(path)
        self._lock_fd = None

    @property
    def points_dir(self) -> Path:
        return self.path / POINTS

    def result_path(self, key: str) -> Path:
        return self.points_dir / f"{key}.json"

    # --- creation and lock --------------------------------------------------------------

    def create(self) -> None:
        """Create the folder and its ``points`` folder (SweepError if impossible)."""
        if self.path.exists() and not self.path.is_dir():
            raise SweepError(f"--out {self.path}: exists and is not a folder")
        try:
            self.points_dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise SweepError(f"--out {self.path}: cannot create the folder "
                             f"({exc.strerror})") from None
        if not os.access(self.path, os.W_OK):
            raise SweepError(f"--out {self.path}: the folder is not writable")

    @contextlib.contextmanager
    def locked(self):
        """Hold the folder's lock; SweepBusyError if another sweep holds it."""
        path = self.path / LOCK
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            if not _try_lock(fd):
                holder = _read_holder(fd)
                raise SweepBusyError(f"{self.path} is in use by another sweep ({holder}); "
                                     "wait for it to finish or use another --out folder")
            os.ftruncate(fd, 0)
            os.write(fd, f"pid {os.getpid()} on {socket.gethostname()} since "
                         f"{time.strftime('%Y-%m-%d %H:%M:%S')}\n".encode())
            self._lock_fd = fd
            yield self
        finally:
            self._lock_fd = None
            os.close(fd)  # releases the lock

    # --- manifest -----------------------------------------------------------------------

    def read_manifest(self) -> dict | None:
        path = self.path / MANIFEST
        if not path.exists():
            return None
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise SweepError(f"{path}: unreadable manifest ({exc}); use --force to "
                             "rewrite it") from None

    def check_manifest(self, manifest: dict, *, force: bool) -> dict | None:
        """Refuse a folder swept from another base scene or code (unless ``force``).

        Returns the previous manifest (None for a new folder).
        """
        try:
            old = self.read_manifest()
        except SweepError:
            if force:
                return None
            raise
        if old is None or force:
            return old
        if old.get("format") != FORMAT:
            raise SweepMismatchError(f"{self.path}: manifest format {old.get('format')!r}, "
                                     f"expected {FORMAT}; use --force to rewrite it")
        if old.get("base_scene_key") != manifest["base_scene_key"]:
            diff = first_difference(old.get("base_scene"), manifest["base_scene"])
            raise SweepMismatchError(
                f"{self.path} was swept from another base scene ({diff}); use another "
                "--out folder, or --force to sweep the new scene here (results of "
                "unchanged points are reused)")
        if old.get("code_version") != manifest["code_version"]:
            raise SweepMismatchError(
                f"{self.path} was swept with peelcont {old.get('code_version')}, this is "
                f"{manifest['code_version']}; use another --out folder, or --force to "
                "recompute its points with this code")
        return old

    def write_manifest(self, manifest: dict) -> None:
        atomic_write_text(self.path / MANIFEST,
                          json.dumps(jsonable(manifest), indent=1, allow_nan=False) + "\n")

    # --- results ------------------------------------------------------------------------

    def save_result(self, key: str, record: dict) -> None:
        """Write point ``key``'s record atomically, with its checksum."""
        record = jsonable(dict(record, format=FORMAT, key=key))
        record["checksum"] = _checksum(record)
        atomic_write_text(self.result_path(key),
                          json.dumps(record, indent=1, allow_nan=False) + "\n")

    def load_result(self, key: str, code_version: str) -> dict | None:
        """Point ``key``'s record if it exists, is intact and was computed by this code.

        A corrupt file (unreadable, checksum or key mismatch) or one written by other
        code is logged and treated as absent: its point is computed again.
        """
        path = self.result_path(key)
        if not path.exists():
            return None
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
            ok = (isinstance(record, dict) and record.get("checksum") == _checksum(record)
                  and record.get("key") == key
                  and point_key(record["scene"], record.get("point")) == key
                  and isinstance(record.get("result"), dict))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError,
                ValueError):
            ok = False
        if not ok:
            log.warning("%s: corrupt result file (checksum or content); computing the "
                        "point again", path)
            return None
        if record.get("code_version") != code_version:
            log.info("%s: computed by peelcont %s; computing it again with %s", path,
                     record.get("code_version"), code_version)
            return None
        return record


def _try_lock(fd) -> bool:
    try:
        import fcntl
    except ImportError:  # pragma: no cover - Windows
        import msvcrt
        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
            return True
        except OSError:
            return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except BlockingIOError:
        return False


def _read_holder(fd) -> str:
    try:
        os.lseek(fd, 0, os.SEEK_SET)
        text = os.read(fd, 200).decode(errors="replace").strip()
    except OSError:
        text = ""
    return text or "holder unknown"
