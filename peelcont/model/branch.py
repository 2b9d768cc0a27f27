"""The peeling model's post-processing of a traced branch (docs/theory.md §8).

The engine traces a generic :class:`~peelcont.continuation.branch.Branch`; what a
peeling experiment asks of it is computed here, from the branch alone:

* the snap-off point: the first loss of stability (the special point the engine's
  ``locate = "snap-off"`` reports);
* the peeling work both ways: the Hermite integral of the control's work up to the
  snap-off point (``Branch.work`` and the point's own ``work``) and the energy identity
  W = Π(snap-off) − Π(0) from ``energies["total"]``, with their agreement against
  ``work_tolerance``;
* the peak of the reaction along the branch (accepted points and located maxima).

:class:`PeelingBranch` is a Branch with these results as attributes; ``summary()`` and
``save()`` include them and ``PeelingBranch.load`` reads them back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from peelcont.continuation.branch import Branch
from peelcont.continuation.special_points import SpecialPoint
from peelcont.continuation.work import relative_difference, trapezoid_work

#: The kind of the first loss of stability (``ContinuationOptions.locate``'s name).
SNAP_OFF = "snap-off"

#: Default agreement of the two peeling works (``ContinuationOptions.work_tolerance``'s).
WORK_TOLERANCE = 1e-6


@dataclass(eq=False)
class PeelingBranch(Branch):
    """A branch with the peeling results.

    Attributes
    ----------
    peeling_work : float
        Hermite integral of the control's work along the stable branch from the start to
        the *located* snap-off point (not to the last grid point).
    peeling_work_energy : float
        ``energies["total"]`` at the snap-off state minus at the initial state.
    peeling_work_trapezoid : float
        The trapezoid rule over the same points (a cross-check, O(h²)).
    work_relative_difference : float
    work_agreement : bool
        ``work_relative_difference <= work_tolerance``.
    peeling_work_until : str
        "snap-off" (or "snap-off (bracketed)"); without a snap-off point the stable part
        ends at the last point before the inertia first becomes positive ("last stable
        point") or at the end of the branch ("end of branch"); "none ..." without a
        stable start (the values are then nan).
    """

    peeling_work: float = math.nan
    peeling_work_energy: float = math.nan
    peeling_work_trapezoid: float = math.nan
    work_relative_difference: float = math.nan
    work_agreement: bool = False
    peeling_work_until: str = "none"

    @classmethod
    def from_branch(cls, branch: Branch, problem=None) -> "PeelingBranch":
        """The peeling results of ``branch`` (``problem`` is not needed: everything
        comes from the branch; the argument keeps the post-processing's signature)."""
        fields = branch.generic_fields()
        tol = float(fields["options"].get("work_tolerance", WORK_TOLERANCE))
        return cls(**fields, **peeling_work(branch, tol))

    @property
    def snap_off(self) -> SpecialPoint | None:
        """The first loss of stability along the branch, or None."""
        return next((sp for sp in self.special_points if sp.kind == SNAP_OFF), None)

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

    def _results(self) -> dict:
        so = self.snap_off
        return {"peak_reaction": self.peak_reaction, "peak_lambda": self.peak_lambda,
                "snap_off": None if so is None else so.summary(),
                "snap_off_lambda": None if so is None else so.lam,
                "snap_off_reaction": None if so is None else so.reaction,
                **{k: getattr(self, k) for k in _RESULTS}}

    @classmethod
    def _results_from_summary(cls, summary: dict) -> dict:
        def num(x):
            return math.nan if x is None else float(x)
        out = {k: num(summary[k]) for k in _RESULTS[:4]}
        out.update(work_agreement=bool(summary["work_agreement"]),
                   peeling_work_until=summary["peeling_work_until"])
        return out


_RESULTS = ("peeling_work", "peeling_work_energy", "peeling_work_trapezoid",
            "work_relative_difference", "work_agreement", "peeling_work_until")


def peeling_work(branch: Branch, tolerance: float) -> dict:
    """The peeling work up to the snap-off point, both ways (see :class:`PeelingBranch`)."""
    n = len(branch)
    total = branch.energies.get("total")
    out = {"peeling_work": math.nan, "peeling_work_energy": math.nan,
           "peeling_work_trapezoid": math.nan, "work_relative_difference": math.nan,
           "work_agreement": False, "peeling_work_until": "none"}
    if n == 0 or branch.inertia[0] != 0:
        out["peeling_work_until"] = "none (the initial state is unstable)" if n else "none"
        return out
    snap = next((sp for sp in branch.special_points if sp.kind == SNAP_OFF), None)
    if snap is not None:
        last = snap.index
        w = snap.work
        we = snap.energies["total"] - total[0] if total is not None else math.nan
        until = "snap-off" if snap.located else "snap-off (bracketed)"
        ends = ([snap.lam], [snap.reaction])
    else:
        unstable = np.flatnonzero(branch.inertia != 0)
        last = int(unstable[0]) - 1 if unstable.size else n - 1
        w = float(branch.work[last])
        we = float(total[last] - total[0]) if total is not None else math.nan
        until = "last stable point" if unstable.size else "end of branch"
        ends = ([], [])
    lam = list(branch.lam[:last + 1]) + ends[0]
    P = list(branch.reaction[:last + 1]) + ends[1]
    rel = relative_difference(w, we)
    out.update(peeling_work=float(w), peeling_work_energy=float(we),
               peeling_work_trapezoid=trapezoid_work(lam, P, branch.control_kind),
               work_relative_difference=float(rel), work_agreement=bool(rel <= tolerance),
               peeling_work_until=until)
    return out
