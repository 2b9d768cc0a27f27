"""What the figures of the FE studies show, asserted on the drawn artists (quick mode).

The figures are drawn from the quick results (their branches are cached per session,
``peelcont/studies/_branches.py``) and rendered with Agg, so that positions are in
display points: a dashed line must span a visible length, stars must not overlap, a
legend must not print a doubled label or a force that is numerical residue.
"""

from __future__ import annotations

import copy
import functools
import math
import re

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg

from peelcont import studies_cli
from peelcont.studies import _branches, stiffness_curves


@functools.cache
def quick(name):
    return studies_cli.load_study(name).run(quick=True)


def drawn(fig):
    FigureCanvasAgg(fig).draw()
    return fig


def extent_points(ax, line) -> float:
    """Diagonal of ``line``'s data inside ``ax``'s view, in display points."""
    xy = np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float)
    (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    inside = xy[(xy[:, 0] >= x0) & (xy[:, 0] <= x1) & (xy[:, 1] >= y0) & (xy[:, 1] <= y1)]
    if len(inside) < 2:
        return 0.0
    px = ax.transData.transform(inside)
    span = px.max(axis=0) - px.min(axis=0)
    return float(math.hypot(*span)) * 72.0 / ax.figure.dpi


# --- stiffness-curves (Fig 8a) --------------------------------------------------------

def zoom_axes(fig):
    return {ax.get_title().splitlines()[0]: ax for ax in fig.axes
            if ax.get_xlabel() == "u − u_s (nm)"}


def test_every_snap_off_has_a_zoom_where_the_unstable_part_shows_dashed():
    result = quick("stiffness-curves")
    fig = drawn(stiffness_curves.plot(result))
    zooms = zoom_axes(fig)
    with_snap = [label for label, n in result["key"]["strips"].items()
                 if n["snap_off_u"] is not None]
    assert with_snap and sorted(zooms) == sorted(with_snap)
    for label in with_snap:
        ax = zooms[label]
        dashed = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
        assert dashed, label
        # at least a fifth of the panel's diagonal: several dashes, not a dot under a star
        diagonal = math.hypot(ax.bbox.width, ax.bbox.height) * 72.0 / fig.dpi
        assert max(extent_points(ax, ln) for ln in dashed) > 0.2 * diagonal, label


def test_the_unstable_part_is_there_to_draw():
    """The zooms are not empty frames: every traced strip with a snap-off carries points
    past it, drawn as a piece of its own."""
    for label, pieces in quick("stiffness-curves")["curves"].items():
        if quick("stiffness-curves")["key"]["strips"][label]["snap_off_u"] is not None:
            assert any(not p["stable"] and len(p["u"]) >= 2 for p in pieces), label


def crowded_result():
    """The quick result with four soft-strip snap-offs as crowded as Table 1's
    (README: u_s = 185, 172, 148, 111 nm, forces near Kendall's 30.6 mN/m): copies of the
    E0 strip's curve moved to those stars."""
    result = copy.deepcopy(quick("stiffness-curves"))
    base_label = "E/E0=1"
    base = result["curves"][base_label]
    numbers = result["key"]["strips"][base_label]
    curves, strips = {}, {}
    for u_s, P_s, name in ((184.7, 0.0239, "a"), (171.8, 0.0251, "b"), (147.9, 0.0286, "c"),
                           (110.8, 0.0358, "d")):
        du, fP = u_s - numbers["snap_off_u"], P_s / numbers["snap_off_force"]
        curves[name] = [{"u": list(np.add(p["u"], du)), "P": list(np.multiply(p["P"], fP)),
                         "stable": p["stable"]} for p in base]
        strips[name] = {**numbers, "snap_off_u": u_s, "snap_off_force": P_s,
                        "near_singular": []}
    result["curves"], result["key"]["strips"] = curves, strips
    return result


def star_positions(ax):
    return np.array([ax.transData.transform((ln.get_xdata()[0], ln.get_ydata()[0]))
                     for ln in ax.get_lines() if ln.get_marker() == "*"])


def test_crowded_snap_off_stars_are_apart_on_the_linear_panel():
    fig = drawn(stiffness_curves.plot(crowded_result()))
    left = fig.axes[0]
    crowd = next(ax for ax in fig.axes if ax.get_title().startswith("snap-offs at u"))
    star = stiffness_curves.STAR_SIZE * fig.dpi / 72.0  # marker size in pixels

    def closest(ax):
        xy = star_positions(ax)
        assert len(xy) == 4
        d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
        return d[np.triu_indices(4, 1)].min()

    assert closest(left) < star  # the log–log panel cannot separate them ...
    assert closest(crowd) > 1.5 * star  # ... the linear one does


# --- shapes (Fig 7) -------------------------------------------------------------------

def shapes_legend():
    fig = studies_cli.load_study("shapes").plot(quick("shapes"))
    return [t.get_text() for t in fig.axes[0].get_legend().get_texts()]


def test_shapes_legend_names_each_shape_once_and_prints_no_residue():
    labels = shapes_legend()
    assert len(labels) == 5
    assert not any(re.search(r"u=\d+: u =", label) for label in labels)  # no "u=50: u = 50"
    assert "u = 50 nm: P = " in labels[2] and "u = 100 nm: P = " in labels[3]
    assert not any(re.search(r"\de-\d", label) for label in labels)  # no -1.88e-06
    assert labels[0].startswith("initial: u = 0.00 nm, P = 0 (|P| < ")


def test_force_resolution_is_the_force_of_half_the_printed_u_step():
    """The flat strip's force is below the resolution and every loaded shape's above it;
    the resolution is the initial stiffness times 0.005 nm."""
    result = quick("shapes")
    res, shapes = result["key"]["force_resolution"], result["key"]["shapes"]
    assert abs(shapes["initial"]["P"]) < res
    assert all(abs(s["P"]) > 100 * res for name, s in shapes.items() if name != "initial")
    trace = _branches.trace_to_snap_off(_branches.fig8a_strip(1.0, 150))
    b = trace.branch
    assert res == pytest.approx(0.005 * (b.reaction[1] - b.reaction[0])
                                / (b.lam[1] - b.lam[0]), rel=1e-12)


@pytest.mark.parametrize("factor, printed", [(0.5, "P = 0 (|P| < 0.02 mN/m)"),
                                             (2.0, "P = 0.04 mN/m")])
def test_shape_label_at_the_resolution(factor, printed):
    res = 2e-5
    assert _branches.shape_label("initial", 0.0, factor * res, res).endswith(printed)
    assert _branches.shape_label("u=30", 30.0, 0.01, None) == "u = 30 nm: P = 10 mN/m"
