"""The progress bar of a sweep: points done of all, finished / failed / remaining, ETA.

A tqdm bar on stderr when stderr is a terminal (tqdm decides; ``enabled=True`` forces
it); nothing otherwise, so a log or a pipe gets no control characters. Points reused
from an earlier run count as done from the start, and tqdm's rate (hence the ETA) is
taken over the points computed in this run only.
"""

from __future__ import annotations

import sys


class SweepProgress:
    """Progress over ``total`` points, ``reused`` of them already done."""

    def __init__(self, total: int, reused: int = 0, *, enabled: bool | None = None,
                 stream=None, label: str = "sweep"):
        self.finished = 0
        self.failed = 0
        self.reused = reused
        self.total = total
        self._bar = None
        if enabled is False:
            return
        try:
            from tqdm import tqdm
        except ImportError:  # tqdm is a dependency; a broken install just has no bar
            return
        self._bar = tqdm(total=total, initial=reused, unit="point", desc=label,
                         file=stream or sys.stderr, disable=None if enabled is None else False,
                         dynamic_ncols=True, smoothing=0.1)
        self._postfix(refresh=True)

    @property
    def remaining(self) -> int:
        return self.total - self.reused - self.finished - self.failed

    def _postfix(self, refresh=False):
        if self._bar is not None:
            self._bar.set_postfix_str(f"finished {self.finished + self.reused}, failed "
                                      f"{self.failed}, remaining {self.remaining}",
                                      refresh=refresh)

    def update(self, ok: bool) -> None:
        """One more point done; ``ok`` False if it failed."""
        if ok:
            self.finished += 1
        else:
            self.failed += 1
        if self._bar is not None:
            self._postfix()
            self._bar.update(1)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
