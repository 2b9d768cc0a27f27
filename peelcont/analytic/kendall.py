"""Kendall's peeling force of an extensible strip without bending stiffness (theory §6).

Energy balance of a front advancing under a dead force F at the angle α (Kendall 1975):

.. math:: \\frac{F}{EA} = \\sqrt{(1-\\cos\\alpha)^2 + \\frac{2w}{Eh}} - (1-\\cos\\alpha)

with EA = E h per width (docs/theory.md §3: E, not E/(1−ν²)). Written this way the formula
loses digits twice: 1 − cos α cancels for small α, and the difference of the root and
a = 1 − cos α cancels when a² ≫ 2w/(Eh) (the inextensible limit F → w / a). Both are
removed algebraically: a = 2 sin²(α/2) and √(a² + g) − a = g / (√(a² + g) + a).
"""

from __future__ import annotations

import numpy as np


def kendall_force(E, h, w, alpha):
    """Kendall peeling force per width at the angle ``alpha``.

    Parameters
    ----------
    E : float or array_like
        Young's modulus, GPa.
    h : float or array_like
        Strip thickness, nm; EA = E h in N/m.
    w : float or array_like
        Work of adhesion, J/m² (e.g. γ w∞).
    alpha : float or array_like
        Peeling angle to the substrate, rad (0 ≤ α ≤ π).

    Returns
    -------
    ndarray or float
        F in N/m, broadcast over the arguments. F = √(2 w E h) at α = 0 and
        F ≈ w / (1 − cos α) when w/(E h) ≪ 1 − cos α.
    """
    E, h, w, alpha = (np.asarray(v, dtype=float) for v in (E, h, w, alpha))
    axial = E * h
    g = 2.0 * w / axial
    a = 2.0 * np.sin(0.5 * alpha) ** 2
    force = axial * g / (np.sqrt(a * a + g) + a)
    return force if force.ndim else float(force)
