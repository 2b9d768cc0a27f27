"""The complete mutable state of a continuation run (what a checkpoint stores).

Everything the next step depends on is here and nowhere else — the last accepted points
(with tangents), the proposed step, the flags of the stop conditions, the history that
becomes the :class:`~peelcont.continuation.branch.Branch` — so that saving it and loading
it gives a run that continues bit for bit like an uninterrupted one.
"""

from __future__ import annotations

import math
import mmap
from dataclasses import dataclass, field

import numpy as np

from peelcont.continuation.counters import Counters

#: Accepted points kept with their full data (the near-singular test needs three).
RECENT = 3
#: Bytes of one chunk of stored states (see :meth:`History.take_states`): mapped on its
#: own (:func:`_state_chunk`), so that it counts in the resident memory only as far as
#: its rows are written, and is returned to the system when freed.
STATE_CHUNK_BYTES = 64 * 2**20
#: Size of the pages a chunk asks the kernel for where it can (Linux's transparent huge
#: pages): a state is written to memory never touched before, and backing it with small
#: pages costs one page fault per 4 KiB, more than copying the state itself.
HUGE_PAGE = 2 * 2**20


def _state_chunk(rows: int, n: int) -> np.ndarray:
    """An uninitialized (rows, n) float array of its own anonymous mapping, advised to
    use huge pages (:data:`HUGE_PAGE`) where the system offers them; np.empty elsewhere.
    Its base is the mapping, freed with the last view of it."""
    advise = getattr(mmap, "MADV_HUGEPAGE", None)
    if advise is None:
        return np.empty((rows, n))
    try:
        mapping = mmap.mmap(-1, 8 * rows * n + HUGE_PAGE,
                            flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
        mapping.madvise(advise)
    except (OSError, ValueError):
        return np.empty((rows, n))
    start = np.frombuffer(mapping, dtype=np.uint8, count=1).ctypes.data
    return np.ndarray((rows, n), dtype=float, buffer=mapping, offset=-start % HUGE_PAGE)


@dataclass(frozen=True)
class HeldExtremum:
    """A reaction extremum detected in the accepted step a → b and held, not yet
    located: a problem's ripple rule judges a turn by the turn before it, so the first
    turn of a pair of ripples looks like a turn of the branch until the second comes.
    It is held while the branch stays within the problem's ``ripple_span`` of it; if
    the next turn is a ripple of it and it a ripple of that turn, both are counted and
    neither located, otherwise it is located from a → b as it would have been at once.

    Attributes
    ----------
    index : int
        Index of a among the accepted points.
    a, b : Point
        The step's ends.
    detection : Detection
        What the ripple rule saw (:class:`~peelcont.continuation.events.Detection`); its
        ``kind`` ("reaction-max" or "reaction-min") is the extremum's.
    """

    index: int
    a: object
    b: object
    detection: object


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
    values: dict = field(default_factory=dict)  # the problem's named per-point values
    states: dict = field(default_factory=dict)  # point index -> q (rows of _chunk arrays)
    _chunk: np.ndarray | None = field(default=None, repr=False, compare=False)
    _used: int = field(default=0, repr=False, compare=False)
    _where: dict = field(default_factory=dict, repr=False, compare=False)  # i -> chunk, row
    #: the stored states known to be, in ascending index, the consecutive rows of one
    #: chunk from the first one's (index ``_first``) on: how many, and the last index
    #: (:meth:`take_states` hands them over without a check when that is all of them)
    _in_order: int = field(default=0, repr=False, compare=False)
    _first: int = field(default=-1, repr=False, compare=False)
    _last: int = field(default=-1, repr=False, compare=False)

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
        _append_named(self.energies, point.energies, i)
        _append_named(self.values, point.values, i)
        if keep_state:
            self.keep_state(i, point.q)

    def keep_state(self, i: int, q) -> None:
        """Store q as the state of point ``i`` (if it has none yet), in the next row of
        a chunk of :data:`STATE_CHUNK_BYTES` (see :meth:`take_states`)."""
        if i in self.states:
            return
        q = np.asarray(q, dtype=float)
        c = self._chunk
        if c is None or self._used == c.shape[0] or c.shape[1] != q.size:
            rows = max(1, STATE_CHUNK_BYTES // max(1, 8 * q.size))
            c = self._chunk = _state_chunk(rows, q.size)
            self._used = 0
        row = c[self._used]
        row[:] = q
        stored = len(self.states)
        if stored == self._in_order and (stored == 0 or (
                i > self._last and self._where[self._first] == (id(c), self._used - stored))):
            if stored == 0:
                self._first = i
            self._in_order, self._last = stored + 1, i
        self.states[i] = row
        self._where[i] = (id(c), self._used)
        self._used += 1

    def take_states(self, n: int):
        """(indices, states): the stored states as one (m, n) array, ascending by point.

        The usual case — every state in consecutive rows of one chunk, in order — is a
        view of that chunk: no copy. Otherwise the rows are copied into a new array and
        the history keeps views of it instead, so that chunks are released as it fills
        (chunks are large enough to be mapped, and unmapped, on their own): the peak is
        one copy of the states plus a chunk, not two copies. The array is read-only (the
        history shares it).
        """
        idx = np.array(sorted(self.states), dtype=np.int64)
        first = self._where.get(int(idx[0])) if idx.size else None
        if first is not None and (self._in_order == idx.size or all(
                self._where.get(int(i)) == (first[0], first[1] + j)
                for j, i in enumerate(idx.tolist()))):
            out = self.states[int(idx[0])].base[first[1]:first[1] + idx.size]
        else:
            out = np.empty((idx.size, n))
            self._chunk, self._used, self._in_order = None, 0, 0  # new states: a new chunk
            for j, i in enumerate(idx.tolist()):
                out[j] = self.states[i]
                self.states[i] = out[j]
                self._where.pop(i, None)
        out = out.view()
        out.flags.writeable = False
        return idx, out

    def truncate(self, n: int) -> None:
        """Drop every point from index ``n`` on (undoes :meth:`append`)."""
        for name in self.SCALARS + self.INTS + ("eigenvalues",):
            del getattr(self, name)[n:]
        for named in (self.energies, self.values):
            for k in list(named):
                del named[k][n:]
                if n == 0:
                    del named[k]
        for i in [i for i in self.states if i >= n]:
            del self.states[i]
            self._where.pop(i, None)
            self._in_order = 0

    def eigenvalue_matrix(self) -> np.ndarray:
        """(n_points, k) lowest eigenvalues, nan-padded where fewer were computed."""
        try:  # the usual case: the same number at every point
            out = np.array(self.eigenvalues, dtype=float)
        except ValueError:  # (ragged)
            out = None
        if out is not None and out.ndim == 2:
            return out
        k = max((e.size for e in self.eigenvalues), default=0)
        out = np.full((len(self.eigenvalues), k), np.nan)
        for i, e in enumerate(self.eigenvalues):
            out[i, :e.size] = e
        return out


def _append_named(columns: dict, new: dict, i: int) -> None:
    """Append the named values ``new`` of point ``i`` to ``columns`` (name -> list), nan
    where a name is missing on either side."""
    if new.keys() == columns.keys():  # (every point has the same names: one pass)
        for k, v in new.items():
            columns[k].append(v)
        return
    for k, v in new.items():
        if k not in columns:
            columns[k] = [math.nan] * i
        columns[k].append(v)
    for vals in columns.values():
        if len(vals) < i + 1:
            vals.append(math.nan)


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
    spent : list of str
        Kinds of the ``once`` events that can no longer fire (fired, or not armed at the
        start).
    initial_stable : bool
    mu_max : float
        Largest lowest-eigenvalue seen on a stable point (near-singular criterion).
    reaction_scale : float
        Largest |reaction| seen so far (the scale of ``reaction_tolerance``).
    wall_time : float
        Seconds spent in ``step()`` (summed over resumed sessions).
    held : HeldExtremum or None
        A detected reaction extremum not yet located: the next turn may still show it
        the first of a pair of ripples (see :class:`HeldExtremum`).
    """

    recent: list
    next_step: float
    history: History = field(default_factory=History)
    special_points: list = field(default_factory=list)
    counters: Counters = field(default_factory=Counters)
    status: str = "running"
    message: str = ""
    stop_reason: str = ""
    spent: list = field(default_factory=list)
    initial_stable: bool = True
    mu_max: float = -math.inf
    reaction_scale: float = 0.0
    wall_time: float = 0.0
    held: HeldExtremum | None = None

    @property
    def current(self):
        return self.recent[-1]

    @property
    def n_points(self) -> int:
        return len(self.history)
