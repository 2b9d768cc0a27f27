"""Checkpoints: the full stepper state in one ``.npz``, written atomically.

Every float is stored as float64 in a numpy array (or as JSON text, whose ``repr``-based
float formatting round-trips exactly), so a stepper restored from a checkpoint continues
bit for bit like the one that wrote it. No pickle: the file holds only arrays and one
JSON header, and is safe to load from anywhere.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os

import numpy as np

from peelcont.continuation.counters import Counters
from peelcont.continuation.events import Detection
from peelcont.continuation.options import ContinuationOptions
from peelcont.continuation.point import Point
from peelcont.continuation.special_points import SpecialPoint
from peelcont.continuation.state import ContinuationState, HeldExtremum, History
from peelcont.io import atomic_save_npz, load_npz

FORMAT = "peelcont-checkpoint-2"  # 2: once-events spent, named point values


class CheckpointError(ValueError):
    """The checkpoint does not belong to this problem or these options."""


#: Caller-supplied records by checkpoint path (see :func:`attach_metadata`).
_METADATA: dict[str, dict] = {}


def _key(path) -> str:
    return os.path.abspath(os.fspath(path))


def attach_metadata(path, metadata: dict | None) -> None:
    """Have every checkpoint saved at ``path`` carry ``metadata`` (JSON-able), whoever
    saves it (the stepper checkpoints on its own schedule, so its caller cannot pass the
    record at each save); None detaches. :func:`read_metadata` reads it back. The
    caller decides what the record means (peelcont.api stores the run's identity and
    checks it before resuming)."""
    if metadata is None:
        _METADATA.pop(_key(path), None)
    else:
        json.dumps(metadata, allow_nan=False)  # fail now, not at the first checkpoint
        _METADATA[_key(path)] = metadata


def read_metadata(path) -> dict | None:
    """The record :func:`attach_metadata` gave the checkpoint at ``path`` (None if it
    was written without one)."""
    meta = json.loads(str(load_npz(path)["meta"]))
    return meta.get("metadata")


def problem_fingerprint(problem) -> dict:
    return {"size": int(problem.size), "bandwidth": int(problem.bandwidth),
            "control_kind": str(problem.control_kind)}


def save_checkpoint(path, state: ContinuationState, options: ContinuationOptions,
                    problem) -> None:
    """Write ``state`` (and the options and problem fingerprint) to ``path`` atomically."""
    h = state.history
    arrays = {}
    for name in History.SCALARS:
        arrays[f"h_{name}"] = np.asarray(getattr(h, name), dtype=float)
    for name in History.INTS:
        arrays[f"h_{name}"] = np.asarray(getattr(h, name), dtype=np.int64)
    arrays["h_eigenvalues"] = h.eigenvalue_matrix()
    arrays["h_eig_counts"] = np.array([e.size for e in h.eigenvalues], dtype=np.int64)
    for k, v in h.energies.items():
        arrays[f"h_energy__{k}"] = np.asarray(v, dtype=float)
    for k, v in h.values.items():
        arrays[f"h_value__{k}"] = np.asarray(v, dtype=float)
    idx = sorted(h.states)
    arrays["h_state_indices"] = np.array(idx, dtype=np.int64)
    arrays["h_states"] = (np.array([h.states[i] for i in idx]) if idx
                          else np.empty((0, int(problem.size))))
    for i, p in enumerate(state.recent):
        arrays.update(p.to_arrays(f"r{i}_"))
    held = state.held
    if held is not None:
        arrays.update(held.a.to_arrays("held_a_"))
        arrays.update(held.b.to_arrays("held_b_"))
    arrays["sp_states"] = (np.array([sp.state for sp in state.special_points])
                           if state.special_points else np.empty((0, int(problem.size))))
    arrays["next_step"] = np.array(state.next_step, dtype=float)
    arrays["mu_max"] = np.array(state.mu_max, dtype=float)
    arrays["reaction_scale"] = np.array(state.reaction_scale, dtype=float)
    arrays["wall_time"] = np.array(state.wall_time, dtype=float)
    meta = {"format": FORMAT, "options": options.to_dict(),
            "problem": problem_fingerprint(problem), "counters": state.counters.to_dict(),
            "status": state.status, "message": state.message,
            "stop_reason": state.stop_reason, "spent": list(state.spent),
            "initial_stable": state.initial_stable, "n_recent": len(state.recent),
            "energy_keys": list(h.energies), "value_keys": list(h.values),
            "special_points": [sp.summary() for sp in state.special_points],
            "held": None if held is None else {
                "index": held.index,
                "detection": dataclasses.asdict(held.detection)}}
    if _key(path) in _METADATA:
        meta["metadata"] = _METADATA[_key(path)]
    arrays["meta"] = np.array(json.dumps(meta))
    atomic_save_npz(path, arrays, compressed=False)


def load_checkpoint(path, problem=None):
    """Read a checkpoint. Returns ``(state, options)``.

    Raises
    ------
    CheckpointError
        If the file is not a checkpoint, or ``problem`` does not match its fingerprint.
    """
    data = load_npz(path)
    try:
        meta = json.loads(str(data["meta"]))
    except KeyError as exc:
        raise CheckpointError(f"{path} is not a peelcont checkpoint") from exc
    if meta.get("format") != FORMAT:
        raise CheckpointError(f"{path}: unknown checkpoint format {meta.get('format')!r}")
    if problem is not None and meta["problem"] != problem_fingerprint(problem):
        raise CheckpointError(f"{path} was written for a problem {meta['problem']}, not "
                              f"{problem_fingerprint(problem)}")
    options = ContinuationOptions.from_dict(meta["options"])
    h = History()
    for name in History.SCALARS:
        setattr(h, name, [float(v) for v in data[f"h_{name}"]])
    for name in History.INTS:
        setattr(h, name, [int(v) for v in data[f"h_{name}"]])
    eig = data["h_eigenvalues"]
    h.eigenvalues = [np.array(eig[i, :c]) for i, c in enumerate(data["h_eig_counts"])]
    h.energies = {k: [float(v) for v in data[f"h_energy__{k}"]] for k in meta["energy_keys"]}
    h.values = {k: [float(v) for v in data[f"h_value__{k}"]] for k in meta["value_keys"]}
    h.states = {int(i): np.array(q) for i, q in zip(data["h_state_indices"], data["h_states"])}
    recent = [Point.from_arrays(data, f"r{i}_") for i in range(meta["n_recent"])]
    specials = [SpecialPoint.from_summary(s, data["sp_states"][i])
                for i, s in enumerate(meta["special_points"])]
    state = ContinuationState(recent=recent, next_step=float(data["next_step"]), history=h,
                              special_points=specials,
                              counters=Counters.from_dict(meta["counters"]),
                              status=meta["status"], message=meta["message"],
                              stop_reason=meta["stop_reason"],
                              spent=list(meta["spent"]),
                              initial_stable=bool(meta["initial_stable"]),
                              mu_max=float(data["mu_max"]),
                              reaction_scale=float(data["reaction_scale"]),
                              wall_time=float(data["wall_time"]))
    held = meta.get("held")
    if held is not None:
        seen = dict(held["detection"], neighbours=tuple(held["detection"]["neighbours"]))
        state.held = HeldExtremum(int(held["index"]),
                                  Point.from_arrays(data, "held_a_"),
                                  Point.from_arrays(data, "held_b_"), Detection(**seen))
    if not math.isfinite(state.next_step):
        raise CheckpointError(f"{path}: corrupt step length")
    return state, options
