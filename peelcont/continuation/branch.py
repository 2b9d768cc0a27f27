"""The result of a continuation run: one equilibrium branch and what was found on it.

A :class:`Branch` is always returned, whatever happened (STYLE 5): a finished branch, a
failed one up to the failure, an interrupted one up to the last accepted point. It holds
the per-point arrays (named once, in :mod:`~peelcont.continuation.fields`), the special
points, a selection of state vectors, status and message and the work counters: generic
fields only. A model's post-processing (``problem.result``) may return a subclass with
its own results, e.g. :class:`peelcont.model.PeelingBranch`. ``save``/``load`` write
and read three files, each atomically:

``STEM.npz``   every array, the kept states and the special points' states;
``STEM.csv``   the curve, one row per accepted point, for spreadsheets and plots;
``STEM.json``  the summary: status, counters, special points, the fields' descriptions
               and the options used (and a subclass's results).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peelcont.continuation.counters import Counters
from peelcont.continuation.fields import (EIGENVALUE_PREFIX, ENERGY_PREFIX, FIELDS,
                                          POINT_FIELDS, STORED, VALUE_PREFIX, descriptions)
from peelcont.continuation.special_points import SpecialPoint
from peelcont.io import atomic_save_npz, atomic_write_json, atomic_write_text, jsonable, load_npz

#: Per-point arrays of a branch, in CSV column order after ``index`` (from the schema).
POINT_ARRAYS = tuple(f.name for f in POINT_FIELDS)

#: npz key prefixes of the named columns.
_NPZ_ENERGY, _NPZ_VALUE = "energy__", "value__"


@dataclass(eq=False)
class Branch:
    """An equilibrium branch R(q, λ) = 0 traced by pseudo-arclength continuation.

    Attributes
    ----------
    lam, reaction, arc_length, tangent_lambda, reaction_rate, inertia, det_sign,
    newton_iterations, step, work : (N,) ndarray
        The per-point fields (:data:`peelcont.continuation.fields.POINT_FIELDS` says what
        each is); ``stable = inertia == 0``.
    energies : dict of str to (N,) ndarray
        Empty for a problem without energies.
    lowest_eigenvalues : (N, k) ndarray
        k = ``n_eigenvalues`` (nan where not computed).
    special_points : list of SpecialPoint
        In arc-length order.
    state_indices : (M,) ndarray of int
    states : (M, n) ndarray
        q at the points ``state_indices``.
    status : str
        "finished", "failed", "interrupted" (or "running" for a snapshot).
    message, stop_reason : str
    counters : Counters
    wall_time : float
        Seconds spent stepping (excluding problem construction and JIT of the problem's
        kernels before the first step).
    control_kind : str
    options : dict
    values : dict of str to (N,) ndarray
        The problem's named per-point values (``Linearization.values``).
    """

    lam: np.ndarray
    reaction: np.ndarray
    arc_length: np.ndarray
    tangent_lambda: np.ndarray
    reaction_rate: np.ndarray
    inertia: np.ndarray
    det_sign: np.ndarray
    newton_iterations: np.ndarray
    step: np.ndarray
    work: np.ndarray
    energies: dict
    lowest_eigenvalues: np.ndarray
    special_points: list
    state_indices: np.ndarray
    states: np.ndarray
    status: str
    message: str
    stop_reason: str
    counters: Counters
    wall_time: float
    control_kind: str
    options: dict = field(default_factory=dict)
    values: dict = field(default_factory=dict)

    # --- derived quantities ---------------------------------------------------------

    def __len__(self) -> int:
        return int(self.lam.size)

    @property
    def n_points(self) -> int:
        return len(self)

    @property
    def success(self) -> bool:
        """True if the run ended by one of its stop conditions (status "finished")."""
        return self.status == "finished"

    @property
    def stable(self) -> np.ndarray:
        return self.inertia == 0

    def special(self, kind: str) -> list:
        """Special points of one kind, in arc-length order."""
        return [sp for sp in self.special_points if sp.kind == kind]

    def state(self, index: int) -> np.ndarray:
        """q at point ``index`` (must be one of ``state_indices``)."""
        hits = np.flatnonzero(self.state_indices == index)
        if not hits.size:
            raise KeyError(f"state {index} was not kept (state_stride); kept: "
                           f"{self.state_indices[:10].tolist()}...")
        return self.states[hits[0]]

    def generic_fields(self) -> dict:
        """The :class:`Branch` fields of this branch, by name (to build a subclass)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(Branch)}

    # --- summaries and files ----------------------------------------------------------

    def summary(self) -> dict:
        """JSON-safe summary (what ``STEM.json`` holds)."""
        return jsonable({
            "status": self.status, "success": self.success, "message": self.message,
            "stop_reason": self.stop_reason, "control_kind": self.control_kind,
            "points": len(self), **self._results(),
            "counters": self.counters.to_dict(), "wall_time": self.wall_time,
            "special_points": [sp.summary() for sp in self.special_points],
            "fields": descriptions(), "options": self.options,
        })

    def _results(self) -> dict:
        """A subclass's results, in the summary after ``points`` (none here)."""
        return {}

    @classmethod
    def _results_from_summary(cls, summary: dict) -> dict:
        """The constructor arguments of :meth:`_results` read back (none here)."""
        return {}

    def _arrays(self) -> dict:
        arrays = {name: np.asarray(getattr(self, name)) for name in STORED}
        arrays["lowest_eigenvalues"] = self.lowest_eigenvalues
        for prefix, named in ((_NPZ_ENERGY, self.energies), (_NPZ_VALUE, self.values)):
            for k, v in named.items():
                arrays[f"{prefix}{k}"] = np.asarray(v, dtype=float)
        arrays["state_indices"] = self.state_indices
        arrays["states"] = self.states
        n = self.states.shape[1] if self.states.ndim == 2 else 0
        arrays["special_states"] = (np.array([sp.state for sp in self.special_points])
                                    if self.special_points else np.empty((0, n)))
        return arrays

    def _columns(self):
        """(header, columns, kinds) of the CSV: the schema's fields, then the named
        columns (energies, point values, eigenvalues)."""
        k = self.lowest_eigenvalues.shape[1] if self.lowest_eigenvalues.ndim == 2 else 0
        header = ["index", *POINT_ARRAYS]
        cols = [getattr(self, name) for name in POINT_ARRAYS]
        kinds = [FIELDS[name].kind for name in POINT_ARRAYS]
        for prefix, named in ((ENERGY_PREFIX, self.energies), (VALUE_PREFIX, self.values)):
            header += [f"{prefix}{e}" for e in named]
            cols += list(named.values())
            kinds += ["float"] * len(named)
        header += [f"{EIGENVALUE_PREFIX}{j}" for j in range(k)]
        cols += [self.lowest_eigenvalues[:, j] for j in range(k)]
        kinds += ["float"] * k
        return header, cols, kinds

    def csv_text(self) -> str:
        """The curve as CSV: one row per accepted point."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        header, cols, kinds = self._columns()
        w.writerow(header)
        for i in range(len(self)):
            w.writerow([i] + [repr(float(c[i])) if kind == "float" else int(c[i])
                              for c, kind in zip(cols, kinds)])
        return buf.getvalue()

    def save(self, directory, stem: str = "branch", *, arrays=None, summary=None,
             csv_header: str = "") -> dict:
        """Write ``STEM.npz``, ``STEM.csv`` and ``STEM.json`` into ``directory`` (created
        if missing), each atomically. Returns the paths by suffix.

        ``arrays`` (extra npz entries), ``summary`` (extra top-level JSON fields) and
        ``csv_header`` (lines above the csv's header row) add a caller's records, e.g. a
        run's identity, in the same single write of each file."""
        d = Path(directory)
        d.mkdir(parents=True, exist_ok=True)
        paths = {"npz": d / f"{stem}.npz", "csv": d / f"{stem}.csv", "json": d / f"{stem}.json"}
        atomic_save_npz(paths["npz"], {**self._arrays(), **(arrays or {})})
        atomic_write_text(paths["csv"], csv_header + self.csv_text())
        atomic_write_json(paths["json"], {**self.summary(), **(summary or {})})
        return paths

    @classmethod
    def load(cls, directory, stem: str = "branch") -> "Branch":
        """Read a branch written by :meth:`save` (a subclass reads its results too)."""
        d = Path(directory)
        arrays = load_npz(d / f"{stem}.npz")
        summary = json.loads((d / f"{stem}.json").read_text(encoding="utf-8"))
        specials = [SpecialPoint.from_summary(s, arrays["special_states"][i])
                    for i, s in enumerate(summary["special_points"])]

        def named(prefix):
            return {k[len(prefix):]: v for k, v in arrays.items() if k.startswith(prefix)}

        wall = summary["wall_time"]
        return cls(**{name: arrays[name] for name in STORED},
                   energies=named(_NPZ_ENERGY), values=named(_NPZ_VALUE),
                   lowest_eigenvalues=arrays["lowest_eigenvalues"],
                   special_points=specials, state_indices=arrays["state_indices"],
                   states=arrays["states"], status=summary["status"],
                   message=summary["message"], stop_reason=summary["stop_reason"],
                   counters=Counters.from_dict(summary["counters"]),
                   wall_time=math.nan if wall is None else float(wall),
                   control_kind=summary["control_kind"], options=summary["options"],
                   **cls._results_from_summary(summary))

    def plot(self, ax=None, **kwargs):
        """Reaction against λ: stable parts solid, unstable dashed, special points marked.

        See :func:`peelcont.continuation.plot.plot_branch` for the keyword arguments.
        """
        from peelcont.continuation.plot import plot_branch
        return plot_branch(self, ax=ax, **kwargs)

    def to_dataframe(self):
        """The points as a table: a pandas DataFrame, else a numpy record array
        (:func:`peelcont.continuation.table.branch_table`)."""
        from peelcont.continuation.table import branch_table
        return branch_table(self)
