"""The plot Figs 4 and 5 share: w_T/w∞ and w_M/w∞ (S9) against one parameter, one line
per value of the other, with the docs/theory.md §6 check value starred."""

from __future__ import annotations

from peelcont.studies._common import figure


def plot_partial_works(result, x_key: str, xlabel: str, families, family_label):
    """Two panels (w_T, w_M) of ``result["table"]`` against column ``x_key``.

    ``families`` are the values of the other parameter, ``family_label(value)`` names a
    line and the table's column suffix (e.g. "h=10", "R0=50").
    """
    table, check = result["table"], result["key"]["check"]
    fig, axes = figure(2)
    for value in families:
        for ax, part in zip(axes, ("w_T", "w_M")):
            ax.semilogx(table[x_key], table[f"{part}_over_w_inf_{family_label(value)}"],
                        label=family_label(value).replace("=", " = ") + " nm")
    for ax, part in zip(axes, ("w_T", "w_M")):
        ax.plot(check[x_key], check[f"{part}_over_w_inf"], "k*", ms=9,
                label=f"h = {check['h']:g}, R0 = {check['R0']:g} (check value)")
        ax.set(xlabel=xlabel, ylabel=f"{part} / w∞", title=f"{part}, α_d = 90°")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize="small")
    return fig
