"""Pure-bending peel of an inextensible strip by an end moment (docs/theory.md §6).

A strip of bending stiffness EI = E h³/12 peeled by a moment M alone detaches along a
circle; the energy balance of the advancing front, M²/(2 EI) = w, gives the plateau

.. math:: M = \\sqrt{2\\,EI\\,w} = E h^2 \\sqrt{\\frac{w}{6 E h}}, \\qquad
          R_0 = \\frac{EI}{M} = h \\sqrt{\\frac{E h}{24 w}}

This is the rotation-controlled scene of docs/theory.md §3 and the radius R0 used in (S9).
"""

from __future__ import annotations

import numpy as np


def pure_bending_moment(E, h, w):
    """Peeling moment per width M = E h² √(w / (6 E h)).

    Parameters
    ----------
    E : float or array_like
        Young's modulus, GPa.
    h : float or array_like
        Thickness, nm.
    w : float or array_like
        Work of adhesion, J/m².

    Returns
    -------
    float or ndarray
        M in nN (GPa·nm²).
    """
    E, h, w = (np.asarray(v, dtype=float) for v in (E, h, w))
    moment = E * h**2 * np.sqrt(w / (6.0 * E * h))
    return moment if moment.ndim else float(moment)


def pure_bending_radius(E, h, w):
    """Radius of the peeled circle R0 = EI / M = h √(E h / (24 w)); nm.

    Arguments as in :func:`pure_bending_moment`.
    """
    E, h, w = (np.asarray(v, dtype=float) for v in (E, h, w))
    radius = h * np.sqrt(E * h / (24.0 * w))
    return radius if radius.ndim else float(radius)
