"""The eigensolver as an object: :func:`~peelcont.linalg.eigen.lowest_eigenpairs` with
counts of which method gave each result.

The lowest eigenpairs come from one of several methods, tried in order until one is
certified (:mod:`peelcont.linalg.eigen`). The order is fixed, but which one succeeds
depends on the spectrum: a warm start that no longer fits, a penalty-stiff tangent or
a cluster at the k-th eigenvalue moves a call to a costlier method. The counts say
what was used; a continuation keeps one solver and reports its counts with the branch.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from peelcont.linalg.eigen import lowest_eigenpairs

#: The methods, in the order they are tried, as :meth:`EigenCounts.record` names them.
METHODS = ("dense", "warm", "second_guess", "lanczos", "refined", "widened", "fallback")


@dataclass
class EigenCounts:
    """How many calls each method answered, and the work of the block iteration.

    Attributes
    ----------
    calls : int
        Calls with k > 0.
    dense : int
        LAPACK by design: a matrix below ``LANCZOS_MIN_SIZE``, a diagonal one, or more
        than ``LANCZOS_MAX_COUNT`` eigenvalues asked.
    warm : int
        Block inverse iteration from the guess (the previous point's eigenvectors or
        their extrapolation), certified.
    second_guess : int
        The same from the second guess, after the first was not certified.
    lanczos : int
        Shift-invert Lanczos from the fixed start vector, certified.
    refined : int
        Lanczos not certified alone, its Ritz vectors refined by block inverse iteration
        and certified (penalty-stiff spectra, clusters).
    widened : int
        No k lowest pairs certified, but the k + 1 or k + 2 lowest (the cold path for a
        wider block: a cluster across λ_{k−1}, λ_k), of which the first k are returned.
    fallback : int
        LAPACK after every iterative method failed (the costly path: O(n² kd), with the
        n × n matrix of the tridiagonal reduction for the vectors).
    block_iterations : int
        Steps of block inverse iteration in the certified results (warm, second guess,
        refined, widened).
    rejected_starts : int
        Warm starts that did not converge or were not certified before the result.
    """

    calls: int = 0
    dense: int = 0
    warm: int = 0
    second_guess: int = 0
    lanczos: int = 0
    refined: int = 0
    widened: int = 0
    fallback: int = 0
    block_iterations: int = 0
    rejected_starts: int = 0

    def record(self, method: str, iterations: int = 0, rejected: int = 0) -> None:
        """Count one call answered by ``method`` (one of :data:`METHODS`)."""
        if method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
        self.calls += 1
        setattr(self, method, getattr(self, method) + 1)
        self.block_iterations += int(iterations)
        self.rejected_starts += int(rejected)

    def add(self, other: "EigenCounts") -> None:
        """Add another's counts to these."""
        for name, value in asdict(other).items():
            setattr(self, name, getattr(self, name) + value)

    def to_dict(self) -> dict:
        return asdict(self)


class EigenSolver:
    """The k lowest eigenpairs of banded symmetric matrices, call after call, with counts.

    A call takes the arguments of :func:`~peelcont.linalg.eigen.lowest_eigenpairs` and
    returns what it returns; :attr:`counts` sums which method answered, and
    :attr:`last_method` names the last one.

    Examples
    --------
    >>> solver = EigenSolver()
    >>> values, vectors = solver(ab, 3, lt=fact.lt, negative=fact.negative_count,
    ...                          guess=previous_vectors)            # doctest: +SKIP
    >>> solver.counts.fallback                                       # doctest: +SKIP
    0
    """

    def __init__(self) -> None:
        self.counts = EigenCounts()
        self.last_method: str | None = None

    def __call__(self, ab, k, *, lt=None, negative=None, guess=None, second_guess=None,
                 with_guards=False):
        before = self.counts.to_dict()
        out = lowest_eigenpairs(ab, k, lt=lt, negative=negative, guess=guess,
                                second_guess=second_guess, counts=self.counts,
                                with_guards=with_guards)
        after = self.counts.to_dict()
        self.last_method = next((m for m in METHODS if after[m] != before[m]), None)
        return out
