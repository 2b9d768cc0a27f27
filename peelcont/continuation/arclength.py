"""The scaled arc-length metric of the pseudo-arclength method.

    ⟨a, b⟩_W = Σ_i w_i² a_qi b_qi + w_λ² a_λ b_λ,      ds² = ⟨dx, dx⟩_W,

with w_i from ``problem.norm_weights()`` and w_λ = ``lambda_weight``. Why scale: the
unknowns mix displacements [nm] and rotations [rad]; an unscaled norm would treat a
rotation of 1 rad like a displacement of 1 nm and let either dominate the step by
accident of units. Multiplying rotations by a length (the strip height, say) makes every
component a length, so a step of "1" means the same geometric change everywhere. λ gets
its own weight because it is one number against n, and because for a load control it
is not a length at all.

The pseudo-arclength constraint of a step of length h from (q0, λ0) with unit tangent
t0 = (t_q, t_λ) is ``⟨t0, x − x0⟩_W = h``; its gradient, the border row of the bordered
system, is ``(W² t_q, w_λ² t_λ)`` (:meth:`ArcLengthMetric.border`), and with it (c, d) the
constraint's residual is ``Σ c_i (q_i − q0_i) + d (λ − λ0) − h`` (:func:`border_dot`, the
corrector's sum at every Newton iteration).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


#: The sums of the metric's kernels are reassociated (and may contract to fused
#: multiply-adds): the compiler then vectorizes them, where a sum in strict order waits
#: for each addition before the next. The order is fixed by the length of the vectors
#: (and the machine's vector width), so the same inputs give the same bits.
_SUMS = {"reassoc", "contract"}


@njit(cache=True, fastmath=_SUMS)
def weighted_dot(w2, a, b):
    """Σ w2_i a_i b_i without temporaries (the metric is evaluated several times per
    Newton iteration; numpy's version allocates a temporary and pays its dispatch at
    every call)."""
    s = 0.0
    for i in range(a.size):
        s += w2[i] * a[i] * b[i]
    return s


@njit(cache=True, fastmath=_SUMS)
def border_dot(c, q, q0):
    """Σ c_i (q_i − q0_i) without the temporary q − q0 (the constraint of a step)."""
    s = 0.0
    for i in range(q.size):
        s += c[i] * (q[i] - q0[i])
    return s


@njit(cache=True, fastmath=_SUMS)
def _step_sums(w2, aq, atq, bq, btq, h, btl, dl, wl2):
    """The W-sums of a step a → b of length h (see :meth:`ArcLengthMetric.step_sums`),
    each the sum :func:`weighted_dot` makes of the temporaries it replaces:
    ⟨t_a, t_b⟩, ‖x_b − (x_a + h t_a)‖² and, with h_b = ⟨t_b, x_b − x_a⟩_W (``dl`` =
    λ_b − λ_a, ``btl``, ``wl2`` for its λ part), ‖(x_b − x_a) − h_b t_b‖², q parts only."""
    cosine = 0.0
    distance = 0.0
    along = 0.0
    for i in range(aq.size):
        cosine += w2[i] * atq[i] * btq[i]
        d = bq[i] - (aq[i] + h * atq[i])
        distance += w2[i] * d * d
        along += w2[i] * btq[i] * (bq[i] - aq[i])
    hb = along + wl2 * btl * dl
    across = 0.0
    if hb > 0:
        for i in range(aq.size):
            r = (bq[i] - aq[i]) - hb * btq[i]
            across += w2[i] * r * r
    return cosine, distance, hb, across


@njit(cache=True, fastmath=_SUMS)
def _unit_along(w2, wl2, x, y, bq, bl, g, out):
    """out = x / ‖(x, y)‖_W; returns (y / ‖(x, y)‖_W, Σ bq_i out_i + bl y / ‖(x, y)‖_W,
    Σ g_i out_i (0 for an empty g)): the unit tangent and its products with a border
    row and a gradient, in two passes."""
    s = 0.0
    for i in range(x.size):
        s += w2[i] * x[i] * x[i]
    nrm = np.sqrt(s + wl2 * y * y)
    along = 0.0
    rate = 0.0
    if g.size:
        for i in range(x.size):
            v = x[i] / nrm
            out[i] = v
            along += bq[i] * v
            rate += g[i] * v
    else:
        for i in range(x.size):
            v = x[i] / nrm
            out[i] = v
            along += bq[i] * v
    yn = y / nrm
    return yn, along + bl * yn, rate


@njit(cache=True)
def max_abs_or_nan(x):
    """max |x_i|, or nan if an entry is not finite (0 for an empty x)."""
    m = 0.0
    for i in range(x.size):
        v = x[i]
        if not np.isfinite(v):
            return np.nan
        v = abs(v)
        if v > m:
            m = v
    return m


_NONE = np.empty(0)


class ArcLengthMetric:
    """The weighted inner product and norm on (q, λ)."""

    def __init__(self, weights, lambda_weight: float):
        w = np.asarray(weights, dtype=float).reshape(-1)
        if not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError("problem.norm_weights() must be positive and finite")
        self.weights = w
        self.w2 = w * w
        self.lambda_weight = float(lambda_weight)
        self.wl2 = self.lambda_weight ** 2

    def inner(self, aq, al, bq, bl) -> float:
        return float(weighted_dot(self.w2, aq, bq) + self.wl2 * al * bl)

    def norm(self, q, lam) -> float:
        return math.sqrt(float(weighted_dot(self.w2, q, q) + self.wl2 * lam * lam))

    def step_sums(self, a, b, h: float):
        """(⟨t_a, t_b⟩_W, ‖x_b − x_p‖_W, h_b, ‖r_b‖_W) of the step a → b of length h, in
        one pass: x_p = x_a + h t_a is the tangent predictor, h_b = ⟨t_b, x_b − x_a⟩_W
        and r_b = (x_b − x_a) − h_b t_b the backward predictor's miss (nan unless
        h_b > 0). The same numbers as :meth:`inner` and :meth:`norm` of the
        temporaries, to the rounding of their reassociated sums."""
        dl = b.lam - a.lam
        cq, dq, hb, rq = _step_sums(self.w2, a.q, a.tq, b.q, b.tq, float(h), float(b.tl),
                                    float(dl), self.wl2)
        dlp = b.lam - (a.lam + h * a.tl)
        cosine = float(cq + self.wl2 * a.tl * b.tl)
        distance = math.sqrt(float(dq + self.wl2 * dlp * dlp))
        hb = float(hb)
        if not hb > 0:
            return cosine, distance, hb, math.nan
        rl = dl - hb * b.tl
        return cosine, distance, hb, math.sqrt(float(rq + self.wl2 * rl * rl))

    def unit_along(self, x, y, bq, bl, g=None):
        """:meth:`normalize` (x, y) to (t_q, t_λ), with ⟨(bq, bl), t⟩ and ⟨g, t_q⟩
        (Euclidean: a border row and ``g`` are gradients; 0 without g):
        (t_q, t_λ, along, ⟨g, t_q⟩)."""
        out = np.empty_like(x)
        tl, along, rate = _unit_along(self.w2, self.wl2, x, float(y), bq, float(bl),
                                      _NONE if g is None else g, out)
        return out, float(tl), float(along), float(rate)

    def border(self, tq, tl):
        """Gradient of ⟨t, x⟩_W: the row (W² t_q, w_λ² t_λ) of the bordered system."""
        return self.w2 * tq, self.wl2 * tl

    def normalize(self, tq, tl):
        """(t_q, t_λ) scaled to unit W-norm."""
        nrm = self.norm(tq, tl)
        return tq / nrm, tl / nrm
