"""The progress bar counts finished, failed and remaining points."""

from __future__ import annotations

import io

import pytest

from peelcont.sweep.progress import SweepProgress


def test_the_bar_shows_finished_failed_and_remaining_with_reused_points_done():
    pytest.importorskip("tqdm")
    stream = io.StringIO()
    bar = SweepProgress(5, reused=2, enabled=True, stream=stream)
    bar.update(True)
    bar.update(False)
    assert (bar.finished, bar.failed, bar.remaining) == (1, 1, 1)
    bar.close()
    text = stream.getvalue()
    assert "4/5" in text and "finished 3, failed 1, remaining 1" in text


def test_no_bar_when_disabled():
    stream = io.StringIO()
    bar = SweepProgress(3, enabled=False, stream=stream)
    bar.update(True)
    bar.close()
    assert stream.getvalue() == "" and bar.remaining == 2
