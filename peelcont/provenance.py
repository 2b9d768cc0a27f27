"""What identifies a run: the hash of its full resolved scene and the code version.

A checkpoint and every result file record both (:func:`run_identity`), so that a
resumed run can be refused when it would continue a branch computed with other
physics or other options (:func:`first_difference`), and so that a result file says
which scene and which code produced it.

The scene is hashed in its resolved form (every key, defaults filled in), as the
canonical JSON of its flattened ``section.key -> value`` table: two scenes that
compute the same thing hash alike whatever file or overrides they came from.
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path

#: Keys that may differ between a checkpoint and the run resuming it: they change
#: neither the physics nor the path of the continuation, only where it stops, what is
#: written or how the scene is described (the engine's ``PATH_NEUTRAL`` options and
#: the ``[output]`` section).
RESUME_NEUTRAL = ("description", "continuation.max_steps", "continuation.stop",
                  "continuation.lambda_max", "continuation.lambda_min")
RESUME_NEUTRAL_SECTIONS = ("output",)


def flat_scene(scene) -> dict:
    """The resolved scene as ``{"section.key": value}`` (every key, absent optional
    keys as None), in the order of the scene's sections."""
    import dataclasses

    from peelcont.scene.scene import SECTION_TYPES

    flat = {"name": scene.name, "description": scene.description}
    for section in SECTION_TYPES:
        for f in dataclasses.fields(getattr(scene, section)):
            flat[f"{section}.{f.name}"] = getattr(getattr(scene, section), f.name)
    return flat


def scene_hash(scene) -> str:
    """SHA-256 of the canonical JSON of :func:`flat_scene` (hex)."""
    text = json.dumps(flat_scene(scene), sort_keys=True, allow_nan=False,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """SHA-256 over the package's Python sources (path and content of each), so that a
    changed kernel or engine is a changed code version even without a new release."""
    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()


def code_version() -> str:
    """``peelcont VERSION+SOURCEHASH12``."""
    from peelcont import __version__

    return f"peelcont {__version__}+{source_hash()[:12]}"


def run_identity(scene, options: dict | None = None, *, forced_from: dict | None = None) -> dict:
    """The record a checkpoint and each result file carry.

    Parameters
    ----------
    scene : Scene
    options : dict, optional
        The engine options as a dict (``ContinuationOptions.to_dict()``).
    forced_from : dict, optional
        The identity of the checkpoint a ``--resume --force`` continued despite a
        difference: kept in the record, so that a mixed branch says so.
    """
    record = {"scene_sha256": scene_hash(scene), "code_version": code_version(),
              "scene": {k: v for k, v in flat_scene(scene).items()}}
    if options is not None:
        record["options"] = dict(options)
    if forced_from is not None:
        record["resumed_with_force_from"] = {k: forced_from.get(k) for k in
                                             ("scene_sha256", "code_version")}
    return record


def _neutral(key: str) -> bool:
    return key in RESUME_NEUTRAL or key.split(".", 1)[0] in RESUME_NEUTRAL_SECTIONS


def first_difference(saved: dict, current: dict) -> str | None:
    """The first key (in scene order, then the options, then the code version) whose
    value differs between two :func:`run_identity` records and that matters for a
    resume, as ``"key = saved (checkpoint) vs current (now)"``; None if none does."""
    a, b = saved.get("scene") or {}, current.get("scene") or {}
    for key in [*b, *(k for k in a if k not in b)]:
        if _neutral(key):
            continue
        if a.get(key, "<absent>") != b.get(key, "<absent>"):
            return f"{key} = {_show(a.get(key, '<absent>'))} in the checkpoint, " \
                   f"{_show(b.get(key, '<absent>'))} now"
    oa, ob = saved.get("options") or {}, current.get("options") or {}
    from peelcont.continuation.options import ContinuationOptions
    neutral = set(ContinuationOptions.PATH_NEUTRAL)
    for key in [*ob, *(k for k in oa if k not in ob)]:
        if key in neutral:
            continue
        if oa.get(key, "<absent>") != ob.get(key, "<absent>"):
            return f"option {key} = {_show(oa.get(key, '<absent>'))} in the checkpoint, " \
                   f"{_show(ob.get(key, '<absent>'))} now"
    if saved.get("code_version") != current.get("code_version"):
        return f"code version {saved.get('code_version')} in the checkpoint, " \
               f"{current.get('code_version')} now"
    return None


def _show(value) -> str:
    from peelcont.scene.toml_literal import toml_literal
    try:
        return toml_literal(value)
    except Exception:  # noqa: BLE001 - a value of an old record, shown as it is
        return repr(value)


__all__ = ["RESUME_NEUTRAL", "code_version", "first_difference", "flat_scene",
           "run_identity", "scene_hash", "source_hash"]
