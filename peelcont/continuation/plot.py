"""Drawing a branch: reaction against λ, stability by line style, special points marked.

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
        Mark the special points (one legend entry per kind).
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
        for sp in branch.special_points:
            m, c, size = MARKERS.get(sp.kind, ("x", "k", 7))
            name = sp.kind if sp.located else f"{sp.kind} (bracketed)"
            ax.plot([sp.lam], [sp.reaction], m, ms=size, color=c,
                    mfc=c if sp.located else "none", ls="none",
                    label=None if name in seen else name)
            seen.add(name)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if seen:
        ax.legend(fontsize="small")
    return ax
