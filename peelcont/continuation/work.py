r"""Work of the control along the branch (the quadrature; the energy identity it must
satisfy is a model's post-processing, e.g. :class:`peelcont.model.PeelingBranch`).

For a kinematic control the work done on the system is W = ∫ P dλ (P the reaction); for
a dead load it is W = ∫ λ dP (P the displacement along the load). Because the system is
conservative, W between two equilibria equals the change of the stored energy
``energies["total"]`` (docs/theory.md §8: W_peel = Π(snap-off) − Π(initial)); their
difference measures the quadrature error of W and the consistency of the problem's energy,
reaction and residual.

Quadrature: on each step the branch is parametrized by the pseudo-arclength σ ∈ [0, h]
of that step, σ(x) = ⟨t_a, x − x_a⟩_W. Both f (the integrand) and g (the integrator)
are represented by cubic Hermite interpolants from their values and σ-derivatives at the
two ends; the derivatives come from the unit tangents: dλ/dσ = t_λ / ⟨t_a, t⟩_W and
dP/dσ = (dP/ds) / ⟨t_a, t⟩_W (at the start ⟨t_a, t_a⟩ = 1). The product f g' is a
polynomial of degree 5, integrated exactly by 3-point Gauss–Legendre. The error is
O(h⁴) per unit length of branch instead of the trapezoid's O(h²), which is what lets the
two peeling-work values agree to ~1e-8 at the paper's output density (Δu = 0.25 nm).
"""

from __future__ import annotations

import numpy as np

_GX, _GW = np.polynomial.legendre.leggauss(3)
_T = 0.5 * (_GX + 1.0)  # nodes on [0, 1]
_W = 0.5 * _GW
# cubic Hermite basis on [0, 1] and their derivatives at the Gauss nodes
_H = np.array([2 * _T**3 - 3 * _T**2 + 1, _T**3 - 2 * _T**2 + _T,
               -2 * _T**3 + 3 * _T**2, _T**3 - _T**2])
_DH = np.array([6 * _T**2 - 6 * _T, 3 * _T**2 - 4 * _T + 1,
                -6 * _T**2 + 6 * _T, 3 * _T**2 - 2 * _T])


#: The same tables as Python floats, node by node: scalar arithmetic on three nodes is
#: several times faster than numpy's on arrays of three (this runs once per step).
_NODES = tuple(zip(_W.tolist(), *(row.tolist() for row in _H), *(row.tolist() for row in _DH)))
# (weight, H0..H3, H0′..H3′ at each node, for hermite_work)
_W0, _A0, _B0, _C0, _D0, _E0, _F0, _G0, _H0 = _NODES[0]
_W1, _A1, _B1, _C1, _D1, _E1, _F1, _G1, _H1 = _NODES[1]
_W2, _A2, _B2, _C2, _D2, _E2, _F2, _G2, _H2 = _NODES[2]


def hermite_work(f0, df0, f1, df1, g0, dg0, g1, dg1, h) -> float:
    """∫ f dg over one step of length h from end values and σ-derivatives: at each Gauss
    node w (f · dg/dσ) with f = H0 f0 + H1 h f0′ + H2 f1 + H3 h f1′ and dg/dσ = (H0′ g0 +
    H2′ g1)/h + H1′ g0′ + H3′ g1′ (:data:`_NODES`, written out: this runs once per
    step)."""
    if h == 0.0:
        return 0.0
    a, b = h * df0, h * df1
    total = 0.0
    total += _W0 * ((_A0 * f0 + _B0 * a + _C0 * f1 + _D0 * b)
                    * ((_E0 * g0 + _G0 * g1) / h + _F0 * dg0 + _H0 * dg1))
    total += _W1 * ((_A1 * f0 + _B1 * a + _C1 * f1 + _D1 * b)
                    * ((_E1 * g0 + _G1 * g1) / h + _F1 * dg0 + _H1 * dg1))
    total += _W2 * ((_A2 * f0 + _B2 * a + _C2 * f1 + _D2 * b)
                    * ((_E2 * g0 + _G2 * g1) / h + _F2 * dg0 + _H2 * dg1))
    return float(h * total)


def segment_work(a, b, sigma: float, metric, control_kind: str, c=None) -> float:
    """Work of the control from point a to point b, b at pseudo-arclength σ from a.

    Parameters
    ----------
    a, b : Point
    sigma : float
        Pseudo-arclength of b in the step from a (b.step for an accepted step).
    metric : ArcLengthMetric
    control_kind : {"kinematic", "load"}
    c : float, optional
        ⟨t_a, t_b⟩_W, if the caller has it.
    """
    c = metric.inner(a.tq, a.tl, b.tq, b.tl) if c is None else c
    c = c if c > 0 else 1.0  # cannot happen on an accepted step (|angle| < pi/2)
    la, dla = a.lam, a.tl
    lb, dlb = b.lam, b.tl / c
    pa, dpa = a.reaction, a.reaction_rate
    pb, dpb = b.reaction, b.reaction_rate / c
    if control_kind == "kinematic":
        return hermite_work(pa, dpa, pb, dpb, la, dla, lb, dlb, sigma)
    return hermite_work(la, dla, lb, dlb, pa, dpa, pb, dpb, sigma)


def trapezoid_work(lam, reaction, control_kind: str) -> float:
    """Trapezoid rule over the accepted points (a cross-check, O(h²))."""
    lam = np.asarray(lam, dtype=float)
    P = np.asarray(reaction, dtype=float)
    if control_kind == "kinematic":
        return float(np.sum(0.5 * (P[1:] + P[:-1]) * np.diff(lam)))
    return float(np.sum(0.5 * (lam[1:] + lam[:-1]) * np.diff(P)))


def relative_difference(a: float, b: float) -> float:
    """|a − b| / max(|a|, |b|) (0 if both vanish)."""
    scale = max(abs(a), abs(b))
    return 0.0 if scale == 0.0 else abs(a - b) / scale
