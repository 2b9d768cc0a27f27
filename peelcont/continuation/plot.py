"""Drawing a branch: reaction against λ, stability by line style, special points marked.

Special points of one kind that crowd together (a dense run: at least
:data:`DENSE_RUN` of them in branch order, each within :data:`DENSE_FRACTION` of the
branch's λ span and of its reaction span of the next, so that their markers would merge
into one bar; e.g. the folds of a front hopping from node to node under a dead load)
are drawn as one translucent band along them, not marker by marker, and the legend says
how many it holds.

matplotlib is imported only here and only when a plot is asked for. Without an ``ax`` a
bare :class:`matplotlib.figure.Figure` is created (no pyplot, no global backend, so it
works headless and inside any application); save it with ``ax.figure.savefig(...)``.
"""

from __future__ import annotations

import numpy as np

from peelcont.continuation.fields import FIELDS

#: Marker per special-point kind (hollow when only bracketed).
MARKERS = {"snap-off": ("*", "C3", 14), "fold": ("o", "C1", 7),
           "branch-point": ("s", "C2", 7), "reaction-max": ("^", "C4", 8),
           "reaction-min": ("v", "C4", 8), "near-singular": ("D", "C5", 6)}

_JUNCTION_KINDS = ("snap-off", "fold", "branch-point")

#: Consecutive special points of one kind closer than this fraction of the branch's λ
#: span and of its reaction span are neighbours of a dense run (a marker is wider).
DENSE_FRACTION = 0.01

#: Fewest neighbouring points that make a dense run.
DENSE_RUN = 3


def _polylines(branch):
    """Polylines (lam, reaction, stable) split where the stability changes; a located
    special point in the step where it changes becomes the junction."""
    lam, P, stable = branch.lam, branch.reaction, branch.stable
    by_index = {}
    for sp in branch.special_points:
        if sp.kind in _JUNCTION_KINDS and sp.index not in by_index:
            by_index[sp.index] = sp
    lines = []
    if len(lam) == 0:
        return lines
    cur_x, cur_y, cur_s = [lam[0]], [P[0]], bool(stable[0])
    for i in range(len(lam) - 1):
        s_next = bool(stable[i + 1])
        if s_next == cur_s:
            cur_x.append(lam[i + 1])
            cur_y.append(P[i + 1])
            continue
        sp = by_index.get(i)
        jx, jy = (sp.lam, sp.reaction) if sp is not None else (lam[i + 1], P[i + 1])
        cur_x.append(jx)
        cur_y.append(jy)
        lines.append((np.array(cur_x), np.array(cur_y), cur_s))
        cur_x, cur_y, cur_s = [jx], [jy], s_next
        if sp is not None:
            cur_x.append(lam[i + 1])
            cur_y.append(P[i + 1])
    lines.append((np.array(cur_x), np.array(cur_y), cur_s))
    return lines


def _span(values) -> float:
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    return float(finite.max() - finite.min()) if finite.size else 0.0


def dense_runs(points, lam_span: float, reaction_span: float):
    """Split ``points`` (special points of one kind, in branch order) into those drawn
    one by one and the dense runs (module docstring).

    Returns
    -------
    single : list
        The points outside every dense run.
    runs : list of lists
        Each dense run, in branch order.
    """
    def near(a, b):
        return (abs(b.lam - a.lam) <= DENSE_FRACTION * lam_span
                and abs(b.reaction - a.reaction) <= DENSE_FRACTION * reaction_span)

    groups, current = [], []
    for sp in points:
        if current and not near(current[-1], sp):
            groups.append(current)
            current = []
        current.append(sp)
    if current:
        groups.append(current)
    single = [sp for g in groups if len(g) < DENSE_RUN for sp in g]
    return single, [g for g in groups if len(g) >= DENSE_RUN]


def _mark_special(ax, branch, seen):
    """Markers of the special points, dense runs as bands (module docstring)."""
    by_kind = {}
    for sp in branch.special_points:
        by_kind.setdefault(sp.kind, []).append(sp)
    lam_span, reaction_span = _span(branch.lam), _span(branch.reaction)
    for kind, points in by_kind.items():
        m, c, size = MARKERS.get(kind, ("x", "k", 7))
        single, runs = dense_runs(points, lam_span, reaction_span)
        for sp in single:
            name = kind if sp.located else f"{kind} (bracketed)"
            ax.plot([sp.lam], [sp.reaction], m, ms=size, color=c,
                    mfc=c if sp.located else "none", ls="none",
                    label=None if name in seen else name)
            seen.add(name)
        if runs:
            n = sum(len(run) for run in runs)
            runs_text = "a dense run" if len(runs) == 1 else f"{len(runs)} dense runs"
            name = f"{kind}: {n} in {runs_text} (band)"
            for run in runs:
                ax.plot([sp.lam for sp in run], [sp.reaction for sp in run], "-",
                        color=c, lw=size, alpha=0.35, solid_capstyle="round", zorder=1,
                        label=None if name in seen else name)
                seen.add(name)


def plot_branch(branch, ax=None, *, color="C0", label=None, xlabel=FIELDS["lam"].label,
                ylabel=FIELDS["reaction"].label, special=True):
    """Draw ``branch`` on ``ax`` (a new Figure's axes if None) and return the axes.

    Parameters
    ----------
    branch : Branch
    ax : matplotlib Axes, optional
    color : str
        Colour of the curve.
    label : str, optional
        Prefix of the legend entries of the curve.
    xlabel, ylabel : str
    special : bool
        Mark the special points (one legend entry per kind; a dense run of one kind as a
        band, with its count).
    """
    if ax is None:
        from matplotlib.figure import Figure
        fig = Figure(figsize=(6.4, 4.2), layout="constrained")
        ax = fig.add_subplot()
    seen = set()
    prefix = f"{label}: " if label else ""
    for x, y, st in _polylines(branch):
        name = f"{prefix}{'stable' if st else 'unstable'}"
        ax.plot(x, y, "-" if st else "--", color=color, lw=1.5,
                label=None if name in seen else name)
        seen.add(name)
    if special:
        _mark_special(ax, branch, seen)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if seen:
        ax.legend(fontsize="small")
    return ax
