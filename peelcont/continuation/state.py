"""The complete mutable state of a continuation run (what a checkpoint stores).

Everything the next step depends on is here and nowhere else — the last accepted points
(with tangents), the proposed step, the flags of the stop conditions, the history that
becomes the :class:`~peelcont.continuation.branch.Branch` — so that saving it and loading
it gives a run that continues bit for bit like an uninterrupted one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from peelcont.continuation.counters import Counters

#: Accepted points kept with their full data (the near-singular test needs three).
RECENT = 3


@dataclass
class History:
    """Per-point arrays of the branch, grown one accepted point at a time."""

    lam: list = field(default_factory=list)
    reaction: list = field(default_factory=list)
    arc_length: list = field(default_factory=list)
    tangent_lambda: list = field(default_factory=list)
    reaction_rate: list = field(default_factory=list)
    inertia: list = field(default_factory=list)
    det_sign: list = field(default_factory=list)
    newton_iterations: list = field(default_factory=list)
    step: list = field(default_factory=list)
    work: list = field(default_factory=list)
    eigenvalues: list = field(default_factory=list)
    energies: dict = field(default_factory=dict)
    states: dict = field(default_factory=dict)  # point index -> q

    SCALARS = ("lam", "reaction", "arc_length", "tangent_lambda", "reaction_rate", "step",
               "work")
    INTS = ("inertia", "det_sign", "newton_iterations")

    def __len__(self) -> int:
        return len(self.lam)

    def append(self, point, work: float, keep_state: bool) -> None:
        i = len(self.lam)
        self.lam.append(point.lam)
        self.reaction.append(point.reaction)
        self.arc_length.append(point.arc_length)
        self.tangent_lambda.append(point.tl)
        self.reaction_rate.append(point.reaction_rate)
        self.inertia.append(point.inertia)
        self.det_sign.append(point.det_sign)
        self.newton_iterations.append(point.newton_iterations)
        self.step.append(point.step)
        self.work.append(work)
        self.eigenvalues.append(np.asarray(point.eigenvalues, dtype=float))
        for k, v in point.energies.items():
            if k not in self.energies:
                self.energies[k] = [math.nan] * i
            self.energies[k].append(v)
        for k, vals in self.energies.items():
            if len(vals) < i + 1:
                vals.append(math.nan)
        if keep_state:
            self.states[i] = np.array(point.q, dtype=float)

    def truncate(self, n: int) -> None:
        """Drop every point from index ``n`` on (undoes :meth:`append`)."""
        for name in self.SCALARS + self.INTS + ("eigenvalues",):
            del getattr(self, name)[n:]
        for k in list(self.energies):
            del self.energies[k][n:]
            if n == 0:
                del self.energies[k]
        for i in [i for i in self.states if i >= n]:
            del self.states[i]

    def eigenvalue_matrix(self) -> np.ndarray:
        """(n_points, k) lowest eigenvalues, nan-padded where fewer were computed."""
        k = max((e.size for e in self.eigenvalues), default=0)
        out = np.full((len(self.eigenvalues), k), np.nan)
        for i, e in enumerate(self.eigenvalues):
            out[i, :e.size] = e
        return out


@dataclass
class ContinuationState:
    """The stepper's state.

    Attributes
    ----------
    recent : list of Point
        The last accepted points (at most :data:`RECENT`), the newest last.
    next_step : float
        The step the next ``step()`` starts from (before capping).
    history : History
    special_points : list of SpecialPoint
    counters : Counters
    status, message, stop_reason : str
    snap_off_armed : bool
        True while the first loss of stability is still to be found (the initial state
        was stable and no snap-off has been seen).
    initial_stable : bool
    mu_max : float
        Largest lowest-eigenvalue seen on a stable point (near-singular criterion).
    reaction_scale : float
        Largest |reaction| seen so far (the scale of ``reaction_tolerance``).
    wall_time : float
        Seconds spent in ``step()`` (summed over resumed sessions).
    """

    recent: list
    next_step: float
    history: History = field(default_factory=History)
    special_points: list = field(default_factory=list)
    counters: Counters = field(default_factory=Counters)
    status: str = "running"
    message: str = ""
    stop_reason: str = ""
    snap_off_armed: bool = True
    initial_stable: bool = True
    mu_max: float = -math.inf
    reaction_scale: float = 0.0
    wall_time: float = 0.0

    @property
    def current(self):
        return self.recent[-1]

    @property
    def n_points(self) -> int:
        return len(self.history)
