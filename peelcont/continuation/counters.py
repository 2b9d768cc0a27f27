"""Work counters of a continuation run (what it cost, for reports and benchmarks)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass


@dataclass
class Counters:
    """Cumulative counts; the stepper commits a step's counts only when the step is
    accepted (or fails), so a resumed run counts exactly like an uninterrupted one.

    Attributes
    ----------
    steps : int
        Accepted continuation steps.
    newton_iterations : int
        Newton corrections, on accepted and rejected steps and during location.
    linearizations : int
        Calls of ``problem.linearize``.
    factorizations : int
        Factorizations of K_qq (one per correction plus one per solved point).
    rejected_steps : int
        Steps rejected and retried shorter (no convergence, branch-jump guard, Δλ cap,
        inadmissible state).
    fallback_solves : int
        Bordered solves that needed the fold fallback (a deflated pivot or the LU path).
    lu_factorizations : int
        Factorizations where the LDLᵀ broke down and banded LU was used.
    eigen_solves : int
        Calls of the banded eigensolver.
    location_solves : int
        Corrector runs spent locating special points.
    fold_pairs : int
        Steps retried because they held a pair of folds that the signs of dλ/ds at
        their ends do not show (:mod:`~peelcont.continuation.pairs`).
    ripple_extrema, ripple_minima : int
        Reaction extrema and near-singular minima that the problem's ripple rule
        classified as ripples of its discretization: counted, not located
        (:class:`~peelcont.continuation.events.Detection`).
    eigen_dense, eigen_warm, eigen_second_guess, eigen_lanczos, eigen_refined, \
eigen_widened, eigen_fallback : int
        Which method of :class:`peelcont.linalg.EigenSolver` answered each eigensolve
        (:class:`peelcont.linalg.EigenCounts` says what each is); ``eigen_fallback``
        counts the costly LAPACK calls after every iterative method failed.
    """

    steps: int = 0
    newton_iterations: int = 0
    linearizations: int = 0
    factorizations: int = 0
    rejected_steps: int = 0
    fallback_solves: int = 0
    lu_factorizations: int = 0
    eigen_solves: int = 0
    location_solves: int = 0
    fold_pairs: int = 0
    ripple_extrema: int = 0
    ripple_minima: int = 0
    eigen_dense: int = 0
    eigen_warm: int = 0
    eigen_second_guess: int = 0
    eigen_lanczos: int = 0
    eigen_refined: int = 0
    eigen_widened: int = 0
    eigen_fallback: int = 0

    @classmethod
    def zero(cls) -> "Counters":
        """All counts 0 (a step's own counters: the generated ``__init__`` sets each of
        the fields one by one)."""
        new = Counters.__new__(Counters)  # (copy(), written out: a step's first call)
        new.__dict__.update(_ZERO.__dict__)
        return new

    def add(self, other: "Counters") -> None:
        """Add ``other``'s counts to these (:meth:`plus`, in place)."""
        self.__dict__.update(self.plus(other).__dict__)

    def plus(self, other: "Counters") -> "Counters":
        """A new Counters with the sums, this one unchanged (a commit replaces the run's
        counters, so that an interrupted commit leaves the old ones as they were)."""
        sums = dict(self.__dict__)
        for name, value in other.__dict__.items():  # (a step's counts are mostly zeros)
            if value:
                sums[name] += value
        new = Counters.__new__(Counters)
        new.__dict__.update(sums)
        return new

    def record(self, method: str, iterations: int = 0, rejected: int = 0) -> None:
        """The eigensolver's ``counts`` (the interface of
        :meth:`peelcont.linalg.eigensolver.EigenCounts.record`): a call that used
        ``method``, counted in ``eigen_<method>``."""
        self.__dict__["eigen_" + method] += 1

    def copy(self) -> "Counters":
        new = Counters.__new__(Counters)
        new.__dict__.update(self.__dict__)
        return new

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Counters":
        return cls(**{k: int(v) for k, v in d.items()})


_ZERO = Counters()
