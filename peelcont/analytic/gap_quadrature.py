"""Gauss–Legendre rule for integrands along a linearly opening gap (used by S8, S8b).

The rigid-strip integrals run over x ∈ [0, x_end] with the bottom face at
r(x) = r_start + slope·x. Their integrands are analytic in r except at r = 0 (the
Lennard-Jones pole, S3–S5), and vary on the scale r itself: sharply near the substrate,
slowly far from it. Panels whose end gaps are in a fixed ratio q therefore all look the
same to Gauss–Legendre: mapped to [−1, 1], the pole sits at t = −(q+1)/(q−1), so the
rule on n points converges like ρ^(−2n) with ρ = |t| + √(t² − 1). With q = 2 (ρ ≈ 5.8)
and n = 16 that is ≈ 1e-24 per panel, i.e. full double precision with a few panels per
decade of gap, vectorised and without an adaptive loop inside the optimisers.
"""

from __future__ import annotations

import math

import numpy as np

#: Ratio of the gaps at the two ends of a panel.
PANEL_RATIO = 2.0

#: Gauss–Legendre points per panel.
POINTS_PER_PANEL = 16

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(POINTS_PER_PANEL)


def gap_quadrature(x_end, r_start, slope):
    """Nodes and weights on [0, x_end] graded geometrically in the gap r(x).

    Parameters
    ----------
    x_end : float
        Length of the integration interval, nm (> 0).
    r_start : float
        Gap at x = 0, nm (> 0).
    slope : float
        dr/dx ≥ 0 (the strip's inclination).

    Returns
    -------
    x, weights : ndarray
        Quadrature nodes and weights, so that ∫_0^{x_end} f dx ≈ Σ weights f(x).
    """
    if not (x_end > 0 and r_start > 0 and slope >= 0):
        raise ValueError(f"need x_end > 0, r_start > 0, slope >= 0; got "
                         f"{x_end}, {r_start}, {slope}")
    ratio = 1.0 + slope * x_end / r_start
    panels = max(1, math.ceil(math.log(ratio) / math.log(PANEL_RATIO)))
    if panels == 1:
        breaks = np.array([0.0, x_end])
    else:
        gaps = r_start * ratio ** (np.arange(panels + 1) / panels)
        breaks = (gaps - r_start) / slope
        breaks[0], breaks[-1] = 0.0, x_end
    half = 0.5 * np.diff(breaks)
    mid = 0.5 * (breaks[1:] + breaks[:-1])
    x = (mid[:, None] + half[:, None] * _NODES[None, :]).ravel()
    weights = (half[:, None] * _WEIGHTS[None, :]).ravel()
    return x, weights
