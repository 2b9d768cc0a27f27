"""The result of a continuation run: one equilibrium branch and what was found on it.

A :class:`Branch` is always returned, whatever happened (STYLE 5): a finished branch, a
failed one up to the failure, an interrupted one up to the last accepted point. It holds
per-point arrays, the special points, a selection of state vectors, status and message,
the work counters and the peeling work both ways. ``save``/``load`` write and read three
files, each atomically:

``STEM.npz``   every array, the kept states and the special points' states;
``STEM.csv``   the curve, one row per accepted point, for spreadsheets and plots;
``STEM.json``  the summary: status, peak, snap-off point, peeling work, counters, special
               points and the options used.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peelcont.continuation.counters import Counters
from peelcont.continuation.special_points import SpecialPoint
from peelcont.io import atomic_save_npz, atomic_write_json, atomic_write_text, jsonable, load_npz

#: Per-point arrays of a branch, in CSV column order after ``index``.
POINT_ARRAYS = ("lam", "reaction", "arc_length", "stable", "inertia", "newton_iterations",
                "step", "work", "tangent_lambda", "reaction_rate", "det_sign")


@dataclass(eq=False)
class Branch:
    """An equilibrium branch R(q, λ) = 0 traced by pseudo-arclength continuation.

    Attributes
    ----------
    lam, reaction, arc_length : (N,) ndarray
        Control parameter, its conjugate reaction, pseudo-arclength from the start.
    tangent_lambda, reaction_rate : (N,) ndarray
        dλ/ds and d(reaction)/ds along the unit tangent.
    inertia : (N,) ndarray of int
        Negative eigenvalues of K_qq; ``stable = inertia == 0``.
    det_sign : (N,) ndarray of int
        Sign of the bordered determinant (branch-point test function).
    newton_iterations : (N,) ndarray of int
    step : (N,) ndarray
        Arc-length step that reached each point (0 for the first).
    work : (N,) ndarray
        Work of the control from the start (∫ reaction dλ for a kinematic control,
        ∫ λ d(reaction) for a load), Hermite quadrature.
    energies : dict of str to (N,) ndarray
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
    peeling_work, peeling_work_energy, peeling_work_trapezoid : float
        See :func:`peelcont.continuation.work.peeling_work`.
    work_relative_difference : float
    work_agreement : bool
    peeling_work_until : str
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
    peeling_work: float = math.nan
    peeling_work_energy: float = math.nan
    peeling_work_trapezoid: float = math.nan
    work_relative_difference: float = math.nan
    work_agreement: bool = False
    peeling_work_until: str = "none"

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

    @property
    def snap_off(self) -> SpecialPoint | None:
        """The first loss of stability along the branch, or None."""
        return next((sp for sp in self.special_points if sp.kind == "snap-off"), None)

    def special(self, kind: str) -> list:
        """Special points of one kind, in arc-length order."""
        return [sp for sp in self.special_points if sp.kind == kind]

    def _peak(self):
        best_p, best_l = -math.inf, math.nan
        if len(self):
            i = int(np.argmax(self.reaction))
            best_p, best_l = float(self.reaction[i]), float(self.lam[i])
        for sp in self.special("reaction-max"):
            if sp.reaction > best_p:
                best_p, best_l = sp.reaction, sp.lam
        return best_p, best_l

    @property
    def peak_reaction(self) -> float:
        """Largest reaction on the branch (accepted points and located maxima)."""
        return self._peak()[0] if len(self) else math.nan

    @property
    def peak_lambda(self) -> float:
        """λ at :attr:`peak_reaction`."""
        return self._peak()[1] if len(self) else math.nan

    def state(self, index: int) -> np.ndarray:
        """q at point ``index`` (must be one of ``state_indices``)."""
        hits = np.flatnonzero(self.state_indices == index)
        if not hits.size:
            raise KeyError(f"state {index} was not kept (state_stride); kept: "
                           f"{self.state_indices[:10].tolist()}...")
        return self.states[hits[0]]

    # --- summaries and files ----------------------------------------------------------

    def summary(self) -> dict:
        """JSON-safe summary (what ``STEM.json`` holds)."""
        so = self.snap_off
        return jsonable({
            "status": self.status, "success": self.success, "message": self.message,
            "stop_reason": self.stop_reason, "control_kind": self.control_kind,
            "points": len(self), "peak_reaction": self.peak_reaction,
            "peak_lambda": self.peak_lambda,
            "snap_off": None if so is None else so.summary(),
            "snap_off_lambda": None if so is None else so.lam,
            "snap_off_reaction": None if so is None else so.reaction,
            "peeling_work": self.peeling_work, "peeling_work_energy": self.peeling_work_energy,
            "peeling_work_trapezoid": self.peeling_work_trapezoid,
            "work_relative_difference": self.work_relative_difference,
            "work_agreement": self.work_agreement,
            "peeling_work_until": self.peeling_work_until,
            "counters": self.counters.to_dict(), "wall_time": self.wall_time,
            "special_points": [sp.summary() for sp in self.special_points],
            "options": self.options,
        })

    def _arrays(self) -> dict:
        arrays = {name: np.asarray(getattr(self, name)) for name in POINT_ARRAYS
                  if name != "stable"}
        arrays["lowest_eigenvalues"] = self.lowest_eigenvalues
        for k, v in self.energies.items():
            arrays[f"energy__{k}"] = np.asarray(v, dtype=float)
        arrays["state_indices"] = self.state_indices
        arrays["states"] = self.states
        n = self.states.shape[1] if self.states.ndim == 2 else 0
        arrays["special_states"] = (np.array([sp.state for sp in self.special_points])
                                    if self.special_points else np.empty((0, n)))
        return arrays

    def csv_text(self) -> str:
        """The curve as CSV: one row per accepted point."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        ekeys = list(self.energies)
        k = self.lowest_eigenvalues.shape[1] if self.lowest_eigenvalues.ndim == 2 else 0
        w.writerow(["index", *POINT_ARRAYS, *[f"energy_{e}" for e in ekeys],
                    *[f"eigenvalue_{j}" for j in range(k)]])
        cols = [getattr(self, name) for name in POINT_ARRAYS]
        for i in range(len(self)):
            row = [i]
            for name, col in zip(POINT_ARRAYS, cols):
                v = col[i]
                row.append(int(v) if name in ("stable", "inertia", "newton_iterations",
                                              "det_sign") else repr(float(v)))
            row += [repr(float(self.energies[e][i])) for e in ekeys]
            row += [repr(float(x)) for x in self.lowest_eigenvalues[i]] if k else []
            w.writerow(row)
        return buf.getvalue()

    def save(self, directory, stem: str = "branch") -> dict:
        """Write ``STEM.npz``, ``STEM.csv`` and ``STEM.json`` into ``directory`` (created
        if missing), each atomically. Returns the paths by suffix."""
        d = Path(directory)
        d.mkdir(parents=True, exist_ok=True)
        paths = {"npz": d / f"{stem}.npz", "csv": d / f"{stem}.csv", "json": d / f"{stem}.json"}
        atomic_save_npz(paths["npz"], self._arrays())
        atomic_write_text(paths["csv"], self.csv_text())
        atomic_write_json(paths["json"], self.summary())
        return paths

    @classmethod
    def load(cls, directory, stem: str = "branch") -> "Branch":
        """Read a branch written by :meth:`save`."""
        d = Path(directory)
        arrays = load_npz(d / f"{stem}.npz")
        summary = json.loads((d / f"{stem}.json").read_text(encoding="utf-8"))

        def num(x):
            return math.nan if x is None else float(x)

        specials = [SpecialPoint.from_summary(s, arrays["special_states"][i])
                    for i, s in enumerate(summary["special_points"])]
        energies = {k[len("energy__"):]: v for k, v in arrays.items() if k.startswith("energy__")}
        return cls(**{name: arrays[name] for name in POINT_ARRAYS if name != "stable"},
                   energies=energies, lowest_eigenvalues=arrays["lowest_eigenvalues"],
                   special_points=specials, state_indices=arrays["state_indices"],
                   states=arrays["states"], status=summary["status"],
                   message=summary["message"], stop_reason=summary["stop_reason"],
                   counters=Counters.from_dict(summary["counters"]),
                   wall_time=num(summary["wall_time"]), control_kind=summary["control_kind"],
                   options=summary["options"], peeling_work=num(summary["peeling_work"]),
                   peeling_work_energy=num(summary["peeling_work_energy"]),
                   peeling_work_trapezoid=num(summary["peeling_work_trapezoid"]),
                   work_relative_difference=num(summary["work_relative_difference"]),
                   work_agreement=bool(summary["work_agreement"]),
                   peeling_work_until=summary["peeling_work_until"])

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
