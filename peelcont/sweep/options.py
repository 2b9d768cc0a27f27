"""How a sweep runs: :class:`SweepOptions`, frozen and validated."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.sweep.errors import SweepError
from peelcont.sweep.executors import MAX_ATTEMPTS
from peelcont.sweep.figures import DEFAULT_FIELDS
from peelcont.sweep.point import RESULT_FIELDS


@dataclass(frozen=True)
class SweepOptions:
    """Options of :func:`peelcont.sweep.run_sweep`.

    Parameters
    ----------
    workers : int or None
        Worker processes (None: one per core); 1 runs the points in this process. With
        ``scheduler="local"``, the LocalCluster's workers.
    scheduler : str or None
        None: the local process pool. ``"local"``: a Dask LocalCluster.
        ``"tcp://HOST:PORT"``: an existing Dask scheduler.
    force : bool
        Sweep a folder whose manifest names another base scene or code version (points
        computed by other code are computed again).
    retry_failed : bool
        Compute again the points an earlier run recorded as failed (a numerical failure
        is deterministic, so by default it is reused like a success).
    max_attempts : int
        Times a point is handed to a worker that dies before it is recorded as lost.
    progress : bool or None
        Progress bar on stderr: None when stderr is a terminal, True always, False never.
    figures : tuple of str
        Summary fields drawn against every swept parameter; empty: no figures.
    """

    workers: int | None = None
    scheduler: str | None = None
    force: bool = False
    retry_failed: bool = False
    max_attempts: int = MAX_ATTEMPTS
    progress: bool | None = None
    figures: tuple[str, ...] = DEFAULT_FIELDS

    def __post_init__(self) -> None:
        if self.workers is not None and (isinstance(self.workers, bool)
                                         or not isinstance(self.workers, int)
                                         or self.workers < 1):
            raise SweepError(f"--workers {self.workers}: must be an integer >= 1")
        if not isinstance(self.max_attempts, int) or self.max_attempts < 1:
            raise SweepError(f"max_attempts {self.max_attempts}: must be an integer >= 1")
        object.__setattr__(self, "figures", tuple(self.figures))
        numeric = [f for f in RESULT_FIELDS if f not in ("status", "stop_reason", "message",
                                                          "worker", "code_version")]
        for f in self.figures:
            if f not in numeric:
                raise SweepError(f"--figure {f}: not a numeric summary field; allowed: "
                                 f"{', '.join(numeric)}")
