"""Figures: log axes where values span decades, failed points marked as such."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from peelcont.sweep.figures import plot_field, spans_decades, write_figures  # noqa: E402


def _row(E, A, status="finished", **fields):
    base = {"material.E": E, "adhesion.hamaker": A, "status": status, "peak_force": None,
            "snap_off_u": None}
    return base | fields


ROWS = [_row(0.2, 0.1, peak_force=0.02, snap_off_u=36.5),
        _row(20.0, 0.1, peak_force=0.15, snap_off_u=67.7),
        _row(2000.0, 0.1, "failed"),
        _row(0.2, 0.2, peak_force=0.03, snap_off_u=40.0),
        _row(20.0, 0.2, peak_force=0.2),             # finished without a snap-off point
        _row(2000.0, 0.2, peak_force=1.2, snap_off_u=8.0)]


def test_spans_decades():
    assert spans_decades([0.2, 20.0]) and not spans_decades([1.0, 99.0])
    assert not spans_decades([-1.0, 1000.0]) and not spans_decades([None])


def test_a_field_against_a_key_has_one_line_per_other_value_and_marks_what_is_missing():
    import matplotlib.pyplot as plt
    ax = plot_field(ROWS, "material.E", "snap_off_u", ("material.E", "adhesion.hamaker"))
    assert ax.get_xscale() == "log" and ax.get_yscale() == "linear"
    lines = {l.get_label(): l for l in ax.get_lines()}
    assert {"adhesion.hamaker = 0.1", "adhesion.hamaker = 0.2", "failed",
            "no snap_off_u"} <= set(lines)
    assert list(lines["failed"].get_xdata()) == [2000.0]
    assert list(lines["no snap_off_u"].get_xdata()) == [20.0]
    assert list(lines["adhesion.hamaker = 0.2"].get_xdata()) == [0.2, 2000.0]
    assert ax.get_xlabel() == "material.E [GPa]" and ax.get_ylabel() == "snap_off_u [nm]"
    plt.close(ax.figure)


def test_figures_are_written_for_every_field_and_key(tmp_path):
    paths = write_figures(tmp_path, ROWS, ("material.E", "adhesion.hamaker"),
                          ("peak_force", "snap_off_u"))
    assert sorted(p.name for p in paths) == sorted(
        f"{y}-vs-{x}.png" for y in ("peak_force", "snap_off_u")
        for x in ("material.E", "adhesion.hamaker"))
    assert all(p.read_bytes().startswith(b"\x89PNG") for p in paths)
