"""Drawing a branch: special points that crowd into a bar are drawn as one band, counted."""

from types import SimpleNamespace

import numpy as np

from peelcont.continuation.plot import DENSE_FRACTION, dense_runs, plot_branch
from peelcont.continuation.special_points import SpecialPoint


def point(kind, lam, reaction):
    return SpecialPoint(kind=kind, status="located", index=0, lam=float(lam),
                        reaction=float(reaction), arc_length=0.0, precision=0.0,
                        test_value=0.0, inertia=0, eigenvalue=float("nan"), energies={},
                        state=np.zeros(1))


def plateau_branch(folds: int):
    """A dead-load peel in caricature: λ rises to 1, then stands (within 1e-4) while the
    reaction climbs from 2 to 8 with a fold pair per 'element'; two folds far apart at
    the end. Spans: λ 1, reaction 10."""
    lam = np.concatenate([np.linspace(0.0, 1.0, 50), np.full(200, 1.0),
                          np.linspace(1.0, 0.2, 50)])
    reaction = np.concatenate([np.linspace(0.0, 2.0, 50), np.linspace(2.0, 8.0, 200),
                               np.linspace(8.0, 10.0, 50)])
    crowded = [point("fold", 1.0 + 1e-4 * (i % 2), r)
               for i, r in enumerate(np.linspace(2.0, 8.0, folds))]
    apart = [point("fold", 0.6, 9.0), point("fold", 0.2, 10.0)]
    return SimpleNamespace(lam=lam, reaction=reaction, stable=np.arange(lam.size) < 100,
                           special_points=crowded + apart + [point("snap-off", 1.0, 2.0)])


def markers(ax, marker):
    return [ln for ln in ax.get_lines() if ln.get_marker() == marker
            and ln.get_linestyle() == "None"]


def test_a_crowd_of_folds_is_one_counted_band_and_the_others_stay_markers():
    ax = plot_branch(plateau_branch(300))  # folds 6/299 = 0.02 apart of a span of 10
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "fold: 300 in a dense run (band)" in labels
    assert "fold" in labels and "snap-off" in labels
    assert len(markers(ax, "o")) == 2  # only the two folds far apart, not 302 markers
    band = [ln for ln in ax.get_lines() if ln.get_label() == "fold: 300 in a dense run (band)"]
    assert len(band) == 1 and len(band[0].get_xdata()) == 300


def test_folds_farther_apart_than_a_marker_are_each_drawn():
    # 30 folds over a reaction span of 6 of the branch's 10: 0.2 apart, 2 % > 1 %
    ax = plot_branch(plateau_branch(31))
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert not any("dense run" in label for label in labels)
    assert len(markers(ax, "o")) == 33


def test_dense_runs_split_at_the_first_gap():
    pts = [point("fold", 0.0, r) for r in (0.0, 0.001, 0.002, 0.5, 0.501)]
    single, runs = dense_runs(pts, 1.0, 1.0)
    assert [len(r) for r in runs] == [3] and [sp.reaction for sp in single] == [0.5, 0.501]
    assert DENSE_FRACTION * 1.0 < 0.5  # the gap is wider than the neighbour distance
