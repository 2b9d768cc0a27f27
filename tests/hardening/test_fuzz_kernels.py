"""The generated kernels over the physical domain: finite values and tangents that agree
with central finite differences of the lower-order kernel.

Domain (issue 17): lower-face gaps down to 0.6 r0, section and node rotations up to
±179°, element stretch 0.5 to 2 in any direction. The kernels of peelcont/_generated are
called directly, read-only. The thick-film adhesion kernel (upper face off) has no
finite value for a vertical section (a vertical half-space, docs/theory.md §5), so its
rotations stay within ±70°.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from peelcont._generated import adhesion as gen_adhesion
from peelcont._generated import beam as gen_beam
from tests.hardening.strategies import examples

MAX_ROT = math.radians(179.0)
STEMS = {"adhesion_full": MAX_ROT, "adhesion_flat": MAX_ROT,
         "adhesion_flat_thick": MAX_ROT, "adhesion_thick": math.radians(70.0)}
ROTATED = ("adhesion_full", "adhesion_thick")


@settings(max_examples=examples(60))
@given(stem=st.sampled_from(sorted(STEMS)),
       hamaker=st.floats(0.01, 1.0), r0=st.floats(0.2, 0.8), h=st.floats(0.5, 20.0),
       gap_ratio=st.floats(0.6, 50.0), angle=st.floats(-1.0, 1.0))
def test_adhesion_kernels_are_finite_and_fd_consistent(stem, hamaker, r0, h, gap_ratio,
                                                       angle):
    th = angle * STEMS[stem]
    c = abs(math.cos(th)) if stem in ROTATED else 1.0
    rM = gap_ratio * r0 + 0.5 * h * c  # the lower face at gap_ratio r0
    energy = getattr(gen_adhesion, f"{stem}_energy")
    gradient = getattr(gen_adhesion, f"{stem}_gradient")
    hessian = getattr(gen_adhesion, f"{stem}_hessian")
    w = energy(rM, th, hamaker, r0, h)
    g = np.array(gradient(rM, th, hamaker, r0, h), dtype=float)
    H = np.array(hessian(rM, th, hamaker, r0, h), dtype=float)
    assert math.isfinite(w) and np.all(np.isfinite(g)) and np.all(np.isfinite(H))
    # central differences, steps small against the gap and the angle
    # (dt so that a rotation moves the faces by a small part of the gap)
    dr = 1e-5 * gap_ratio * r0
    dt = 1e-5 * min(1.0, gap_ratio * r0 / (0.5 * h))
    fd_g = [(energy(rM + dr, th, hamaker, r0, h) - energy(rM - dr, th, hamaker, r0, h)) / (2 * dr),
            (energy(rM, th + dt, hamaker, r0, h) - energy(rM, th - dt, hamaker, r0, h)) / (2 * dt)]
    # natural scales: a unit of r_M is a gap, a radian moves the faces by h/2
    gap = gap_ratio * r0
    scale_g = np.array([abs(g[0]) + abs(w) / gap, abs(g[1]) + abs(g[0]) * h + abs(w)])
    assert np.all(np.abs(g - fd_g) <= 1e-6 * scale_g), (g, fd_g)
    gp = np.array(gradient(rM + dr, th, hamaker, r0, h)) - np.array(gradient(rM - dr, th, hamaker, r0, h))
    gt = np.array(gradient(rM, th + dt, hamaker, r0, h)) - np.array(gradient(rM, th - dt, hamaker, r0, h))
    # the Hessian's storage: (W_rr, W_rt, W_tt)
    fd_H = np.array([gp[0] / (2 * dr), 0.5 * (gp[1] / (2 * dr) + gt[0] / (2 * dt)),
                     gt[1] / (2 * dt)])
    scale_H = np.array([abs(H[0]) + scale_g[0] / gap,
                        abs(H[1]) + scale_g[1] / gap + abs(H[0]) * h,
                        abs(H[2]) + scale_g[1] + abs(H[1]) * h])
    assert np.all(np.abs(H - fd_H) <= 1e-5 * scale_H), (H, fd_H)


def _beam_args(kind, le, EA, GA, EI, stretch, phi, t1, t2, ux1, uy1):
    ux2 = ux1 + le * (stretch * math.cos(phi) - 1.0)
    uy2 = uy1 + le * stretch * math.sin(phi)
    q = [ux1, uy1, t1, ux2, uy2, t2]
    stiff = (EA, GA, EI) if kind == "reissner" else (EA, EI)
    return (le, *stiff), q


@settings(max_examples=examples(60))
@given(kind=st.sampled_from(["reissner", "rigid"]),
       le=st.floats(0.1, 10.0), EA=st.floats(0.01, 1e3), GA=st.floats(0.01, 1e3),
       EI=st.floats(1e-3, 1e4), stretch=st.floats(0.5, 2.0),
       phi=st.floats(-MAX_ROT, MAX_ROT), t1=st.floats(-MAX_ROT, MAX_ROT),
       t2=st.floats(-MAX_ROT, MAX_ROT), ux1=st.floats(-50, 50), uy1=st.floats(-50, 50))
def test_beam_kernels_are_finite_and_fd_consistent(kind, le, EA, GA, EI, stretch, phi, t1,
                                                   t2, ux1, uy1):
    head, q = _beam_args(kind, le, EA, GA, EI, stretch, phi, t1, t2, ux1, uy1)
    energy = getattr(gen_beam, f"beam_{kind}_energy")
    residual = getattr(gen_beam, f"beam_{kind}_residual")
    tangent = getattr(gen_beam, f"beam_{kind}_tangent")

    def r_of(x):
        r = np.zeros(6)
        residual(*head, *x, r)
        return r

    r = r_of(q)
    k = np.zeros(36)  # row-major 6×6, as the kernel writes it
    tangent(*head, *q, k)
    k = k.reshape(6, 6)
    e = energy(*head, *q)
    assert math.isfinite(e) and np.all(np.isfinite(r)) and np.all(np.isfinite(k))
    steps = [1e-6 * le, 1e-6 * le, 1e-6, 1e-6 * le, 1e-6 * le, 1e-6]
    fd_r, fd_k = np.zeros(6), np.zeros((6, 6))
    for j, d in enumerate(steps):
        xp, xm = list(q), list(q)
        xp[j] += d
        xm[j] -= d
        fd_r[j] = (energy(*head, *xp) - energy(*head, *xm)) / (2 * d)
        fd_k[:, j] = (r_of(xp) - r_of(xm)) / (2 * d)
    # force and stiffness scales of the element: the residual of a unit strain, a
    # thousandth of it as a floor (at the undeformed state r is 0 and FD rounding is not)
    stiff = max(EA, GA if kind == "reissner" else 0.0, EI / le**2)
    scale_r = np.max(np.abs(r)) + abs(e) / le + 1e-3 * stiff
    assert np.all(np.abs(r - fd_r) <= 1e-6 * scale_r), (r, fd_r)
    scale_k = np.max(np.abs(k)) + scale_r / le
    assert np.all(np.abs(k - fd_k) <= 1e-5 * scale_k), (k, fd_k)
    assert np.allclose(k, k.T, rtol=1e-10, atol=1e-12 * scale_k)  # a potential's Hessian
