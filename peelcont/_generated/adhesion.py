# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/adhesion.py.
# source sha256 symbolic/adhesion.py: c3a1e04fc5d8ceceabff8bd3936e39948cc7dabdc861e983b743b638e44276f7
# source sha256 symbolic/lennard_jones.py: f5549634a78e193b5d587c4ef415011250a06f4419597a23196b357e2eb9c4ee
# source sha256 symbolic/codegen.py: 35895f86e4f73eac856ae926bb9f191ee9b64142ea6c35e519b967099222cbec
# Edit symbolic/adhesion.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/adhesion.py (see its docstring)."""

import math

from numba import njit

__all__ = ["adhesion_switch", "adhesion_full_energy", "adhesion_full_gradient", "adhesion_full_hessian", "adhesion_full", "adhesion_full_block", "adhesion_thick_energy", "adhesion_thick_gradient", "adhesion_thick_hessian", "adhesion_thick", "adhesion_thick_block", "adhesion_flat_energy", "adhesion_flat_gradient", "adhesion_flat_hessian", "adhesion_flat", "adhesion_flat_block", "adhesion_flat_thick_energy", "adhesion_flat_thick_gradient", "adhesion_flat_thick_hessian", "adhesion_flat_thick", "adhesion_flat_thick_block", "adhesion_cos_energy", "adhesion_cos_gradient", "adhesion_cos_hessian", "adhesion_cos", "adhesion_cos_block", "adhesion_cos_thick_energy", "adhesion_cos_thick_gradient", "adhesion_cos_thick_hessian", "adhesion_cos_thick", "adhesion_cos_thick_block", "adhesion_moment_energy", "adhesion_moment_gradient", "adhesion_moment_hessian", "adhesion_moment", "adhesion_moment_block", "adhesion_moment_thick_energy", "adhesion_moment_thick_gradient", "adhesion_moment_thick_hessian", "adhesion_moment_thick", "adhesion_moment_thick_block"]


@njit(cache=True, error_model="numpy")
def adhesion_switch(sg, on, off):
    """(S, S', S'') of the cutoff's switch on [on, off] (see switch())."""
    x0 = -on + sg
    x1 = off - on
    xr0 = (1.0/(x1))
    x2 = 84.0*xr0
    x3 = (xr0*xr0*xr0)
    x4 = (x0*x0*x0)
    x5 = (x0*x0)
    x6 = (xr0*xr0)
    x7 = -x0*x2 - 20.0*x3*x4 + 70.0*x5*x6 + 35.0
    x8 = (xr0*xr0*xr0*xr0)
    x9 = (x0*x0*x0*x0)*x8
    x10 = 60.0*x3
    x11 = -2.0*on + 2.0*sg
    x12 = -x10*x5 + 70.0*x11*x6 - x2
    x13 = x7*x8
    return (-x7*x9 + 1.0, -x12*x9 - 4.0*x13*x4, -8.0*x12*x4*x8 - 12.0*x13*x5 - x9*(-x10*x11 + 140.0*x6))


@njit(cache=True, error_model="numpy")
def adhesion_full_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with section_rotation=on, upper_face=on."""
    if abs(math.cos(th)) * h < 0.1 * rM:
        sr0 = (1.0/(rM))
        s0 = math.cos(th)
        s1 = (r0*r0*r0*r0*r0*r0)*(sr0*sr0*sr0*sr0*sr0*sr0)
        s2 = (1.0/(math.pi))
        s3 = hamaker*s2
        s4 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s5 = (r0*r0*r0)
        sr1 = (1.0/(s5))
        return -4.0690104166666664e-05*(h*h*h*h*h*h*h*h*h*h*h*h*h)*(s0*s0*s0*s0*s0*s0*s0*s0*s0*s0*s0*s0)*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)*(7.0 - 646.0*s1) - 0.0001953125*(h*h*h*h*h*h*h*h*h*h*h)*(s0*s0*s0*s0*s0*s0*s0*s0*s0*s0)*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)*(5.0 - 221.0*s1) - 0.00021701388888888888*(h*h*h*h*h*h*h*h*h)*(s0*s0*s0*s0*s0*s0*s0*s0)*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)*(15.0 - 286.0*s1) - 0.0005208333333333333*(h*h*h*h*h*h*h)*(s0*s0*s0*s0*s0*s0)*s3*s4*(20.0 - 143.0*s1) - 0.00625*(h*h*h*h*h)*(s0*s0*s0*s0)*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0)*(5.0 - 11.0*s1) - 0.041666666666666664*(h*h*h)*(s0*s0)*s3*(sr0*sr0*sr0*sr0*sr0)*(2.0 - s1) + (0.5)*h*hamaker*s2*sr1*((0.022222222222222223)*(r0*r0*r0*r0*r0*r0*r0*r0*r0)*s4 - 0.3333333333333333*s5*(sr0*sr0*sr0))
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = (r0*r0)
    xr1 = (1.0/(x1))
    x2 = (0.5)*h*x0
    x3 = rM - x2
    xr2 = (1.0/(x3))
    x4 = (0.002777777777777778)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = (1.0/(math.pi))
    x6 = xr1
    x7 = rM + x2
    xr3 = (1.0/(x7))
    return xr0*(-0.5*hamaker*x5*x6*((0.16666666666666666)*x1*(xr2*xr2) - x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) + (0.5)*hamaker*x5*x6*((0.16666666666666666)*x1*(xr3*xr3) - x4*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)))


@njit(cache=True, error_model="numpy")
def adhesion_full_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with section_rotation=on, upper_face=on."""
    if abs(math.cos(th)) * h < 0.1 * rM:
        sr0 = (1.0/(rM))
        s0 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s1 = (r0*r0*r0*r0*r0*r0)
        s2 = hamaker/math.pi
        s3 = s1*s2
        s4 = (h*h*h)
        s5 = math.cos(th)
        s6 = s4*(s5*s5)
        s7 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s8 = (h*h*h*h*h)
        s9 = (s5*s5*s5*s5)*s8
        s10 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s11 = (h*h*h*h*h*h*h)
        s12 = s11*(s5*s5*s5*s5*s5*s5)
        s13 = (h*h*h*h*h*h*h*h*h)
        s14 = s13*(s5*s5*s5*s5*s5*s5*s5*s5)
        s15 = (h*h*h*h*h*h*h*h*h*h*h)
        s16 = s15*(s5*s5*s5*s5*s5*s5*s5*s5*s5*s5)
        s17 = (h*h*h*h*h*h*h*h*h*h*h*h*h)
        s18 = s17*(s5*s5*s5*s5*s5*s5*s5*s5*s5*s5*s5*s5)
        s19 = (r0*r0*r0)
        sr1 = (1.0/(s19))
        s20 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s21 = (sr0*sr0*sr0*sr0*sr0*sr0)
        s22 = s1*s21
        s23 = s2*(2.0 - s22)
        s24 = s2*(5.0 - 11.0*s22)
        s25 = s2*(20.0 - 143.0*s22)
        s26 = s2*(15.0 - 286.0*s22)
        s27 = s2*(5.0 - 221.0*s22)
        s28 = s2*(7.0 - 646.0*s22)
        s29 = math.sin(th)
        return ((0.5)*h*s2*sr1*(-0.2*(r0*r0*r0*r0*r0*r0*r0*r0*r0)*s20 + s19*(sr0*sr0*sr0*sr0)) + (0.002387152777777778)*s0*s14*s26 - 0.25*s0*s3*s6 - 0.446875*s10*s12*s3 + (0.0006103515625)*s10*s18*s28 + (0.0046875)*s12*s20*s25 - 0.3723958333333333*s14*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.0025390625)*s16*s27*s7 - 0.258984375*s16*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.15771484375*s18*s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.20833333333333334)*s21*s23*s6 + (0.04375)*s24*s9*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.4125*s3*s7*s9, (0.003125)*s11*s25*s29*(s5*s5*s5*s5*s5)*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.001736111111111111)*s13*s26*s29*(s5*s5*s5*s5*s5*s5*s5)*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.001953125)*s15*s27*s29*(s5*s5*s5*s5*s5*s5*s5*s5*s5)*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.00048828125)*s17*s28*s29*(s5*s5*s5*s5*s5*s5*s5*s5*s5*s5*s5)*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (0.08333333333333333)*s23*s29*s4*s5*(sr0*sr0*sr0*sr0*sr0) + (0.025)*s24*s29*(s5*s5*s5)*s8*(sr0*sr0*sr0*sr0*sr0*sr0*sr0))
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = (0.5)*h*x0
    x3 = rM - x2
    xr2 = (1.0/(x3))
    x4 = (xr2*xr2*xr2)
    x5 = (r0*r0)
    xr3 = (1.0/(x5))
    x6 = (0.3333333333333333)*x5
    x7 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x8 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x9 = (0.022222222222222223)*x8
    x10 = (1.0/(math.pi))
    x11 = xr3
    x12 = (0.5)*hamaker*x10*x11
    x13 = rM + x2
    xr1 = (1.0/(x13))
    x14 = (xr1*xr1*xr1)
    x15 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x16 = math.sin(th)
    x17 = (0.002777777777777778)*x8
    x18 = h*x16
    x19 = (0.011111111111111112)*x18*x8
    return (x1*((0.5)*hamaker*x10*x11*(-x14*x6 + x15*x9) - x12*(-x4*x6 + x7*x9)), x1*((0.5)*hamaker*x10*x11*((0.16666666666666666)*h*x14*x16*x5 - x15*x19) - x12*(-0.16666666666666666*x18*x4*x5 + x19*x7)) + x16*(xr0*xr0)*((0.5)*hamaker*x10*x11*(-x17*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x5*(xr1*xr1)) - x12*(-x17*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) + (0.16666666666666666)*x5*(xr2*xr2))))


@njit(cache=True, error_model="numpy")
def adhesion_full_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with section_rotation=on, upper_face=on."""
    if abs(math.cos(th)) * h < 0.1 * rM:
        sr0 = (1.0/(rM))
        s0 = (r0*r0*r0*r0*r0*r0)
        s1 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s2 = (1.0/(math.pi))
        s3 = hamaker*s2
        s4 = s1*s3
        s5 = (h*h*h)
        s6 = math.cos(th)
        s7 = (s6*s6)
        s8 = s5*s7
        s9 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s10 = s3*s9
        s11 = (h*h*h*h*h)
        s12 = (s6*s6*s6*s6)
        s13 = s11*s12
        s14 = s3*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s15 = (h*h*h*h*h*h*h)
        s16 = (s6*s6*s6*s6*s6*s6)
        s17 = s15*s16
        s18 = (h*h*h*h*h*h*h*h*h)
        s19 = (s6*s6*s6*s6*s6*s6*s6*s6)
        s20 = s18*s19
        s21 = s0*s3
        s22 = (h*h*h*h*h*h*h*h*h*h*h)
        s23 = (s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s24 = s22*s23
        s25 = (s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s26 = (h*h*h*h*h*h*h*h*h*h*h*h*h)
        s27 = s21*s26
        s28 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s29 = s28*s3
        s30 = (sr0*sr0*sr0*sr0*sr0*sr0)
        s31 = s0*s30
        s32 = 2.0 - s31
        s33 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s34 = s3*s33
        s35 = 5.0 - 11.0*s31
        s36 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s37 = s3*s36
        s38 = 20.0 - 143.0*s31
        s39 = 15.0 - 286.0*s31
        s40 = 5.0 - 221.0*s31
        s41 = 7.0 - 646.0*s31
        s42 = s26*s41
        s43 = (r0*r0*r0)
        sr1 = (1.0/(s43))
        s44 = (sr0*sr0*sr0*sr0*sr0)
        s45 = (0.5)*s3
        s46 = math.sin(th)
        s47 = s46*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s48 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s49 = s11*(s6*s6*s6)
        s50 = s21*s46
        s51 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s52 = s15*(s6*s6*s6*s6*s6)
        s53 = s18*(s6*s6*s6*s6*s6*s6*s6)
        s54 = s22*(s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s55 = (s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s56 = s32*s5
        s57 = s3*s46
        s58 = (s46*s46)
        return (h*s45*sr1*(2.0*(r0*r0*r0*r0*r0*r0*r0*r0*r0)*s36 - 4.0*s43*s44) + (8.6625)*s0*s10*s13 + (11.171875)*s0*s14*s17 + (4.25)*s0*s4*s8 - 0.035546875*s10*s24*s40 - 0.35*s13*s34*s35 - 0.009765625*s14*s25*s42 - 0.046875*s17*s37*s38 + (10.799479166666666)*s20*s21*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.028645833333333332*s20*s39*s4 + (8.546484375)*s21*s24*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (5.83544921875)*s25*s27*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 1.25*s29*s32*s8, s0*s45*s47*s5*s6 + (1.892578125)*s27*s46*s55*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.019097222222222224*s3*s39*s47*s53 - 0.4166666666666667*s30*s56*s57*s6 - 0.175*s35*s49*s57*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.028125*s38*s52*s57*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 0.025390625*s40*s48*s54*s57 - 0.00732421875*s42*s51*s55*s57 + (1.65)*s48*s49*s50 + (2.68125)*s50*s51*s52 + (2.9791666666666665)*s50*s53*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (2.58984375)*s50*s54*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0), (0.001953125)*hamaker*s1*s2*s22*s23*s40 + (0.025)*hamaker*s11*s12*s2*s28*s35 + (0.003125)*hamaker*s15*s16*s2*s33*s38 + (0.001736111111111111)*hamaker*s18*s19*s2*s36*s39 + (0.00048828125)*hamaker*s2*s25*s26*s41*s9 + (0.08333333333333333)*hamaker*s2*s32*s44*s5*s7 - 0.00537109375*s10*s23*s42*s58 - 0.075*s11*s29*s35*s58*s7 - 0.015625*s12*s15*s34*s38*s58 - 0.012152777777777778*s16*s18*s37*s39*s58 - 0.017578125*s19*s22*s4*s40*s58 - 0.08333333333333333*s3*s44*s56*s58)
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = (r0*r0)
    xr2 = (1.0/(x2))
    x3 = (0.5)*h
    x4 = x0*x3
    x5 = rM - x4
    xr3 = (1.0/(x5))
    x6 = (xr3*xr3*xr3*xr3)
    x7 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x8 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x9 = (0.2)*x8
    x10 = (1.0/(math.pi))
    x11 = xr2
    x12 = (0.5)*hamaker*x10*x11
    x13 = rM + x4
    xr1 = (1.0/(x13))
    x14 = (xr1*xr1*xr1*xr1)
    x15 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x16 = (xr3*xr3*xr3)
    x17 = (0.3333333333333333)*x2
    x18 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x19 = (0.022222222222222223)*x8
    x20 = (xr1*xr1*xr1)
    x21 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x22 = math.sin(th)
    x23 = x22*(xr0*xr0)
    x24 = h*x22
    x25 = (0.1)*x24
    x26 = x7*x8
    x27 = x15*x8
    x28 = (0.002777777777777778)*x8
    x29 = (0.5)*hamaker*x10*x11*((0.16666666666666666)*x2*(xr1*xr1) - x28*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x12*((0.16666666666666666)*x2*(xr3*xr3) - x28*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))
    x30 = (x22*x22)
    x31 = (0.16666666666666666)*x2
    x32 = (0.011111111111111112)*x8
    x33 = x21*x32
    x34 = h*x0
    x35 = (h*h)
    x36 = (0.05)*x30*x35
    return (x1*((0.5)*hamaker*x10*x11*(x14*x2 - x15*x9) - x12*(x2*x6 - x7*x9)), x1*((0.5)*hamaker*x10*x11*(-x14*x2*x22*x3 + x25*x27) - x12*((0.5)*h*x2*x22*x6 - x25*x26)) + x23*((0.5)*hamaker*x10*x11*(-x17*x20 + x19*x21) - x12*(-x16*x17 + x18*x19)), x1*x29 + x1*((0.5)*hamaker*x10*x11*((0.16666666666666666)*h*x0*x2*x20 + (0.25)*x14*x2*x30*x35 - x27*x36 - x33*x34) - x12*((0.011111111111111112)*h*x0*x18*x8 - x16*x31*x34 + (0.25)*x2*x30*x35*x6 - x26*x36)) + 2.0*x23*((0.5)*hamaker*x10*x11*((0.16666666666666666)*h*x2*x20*x22 - x24*x33) - x12*(-x16*x24*x31 + x18*x24*x32)) + 2.0*x29*x30*(xr0*xr0*xr0))


@njit(cache=True, error_model="numpy")
def adhesion_full(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with section_rotation=on, upper_face=on."""
    if abs(math.cos(th)) * h < 0.1 * rM:
        sr0 = (1.0/(rM))
        s0 = (sr0*sr0*sr0*sr0*sr0)
        s1 = (r0*r0*r0*r0*r0*r0)
        s2 = (sr0*sr0*sr0*sr0*sr0*sr0)
        s3 = s1*s2
        s4 = 2.0 - s3
        s5 = (h*h*h)
        s6 = math.cos(th)
        s7 = (s6*s6)
        s8 = (1.0/(math.pi))
        s9 = hamaker*s8
        s10 = s7*s9
        s11 = s10*s5
        s12 = s11*s4
        s13 = (s6*s6*s6*s6)
        s14 = (h*h*h*h*h)
        s15 = s14*s9
        s16 = s13*s15
        s17 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s18 = 5.0 - 11.0*s3
        s19 = s17*s18
        s20 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s21 = 20.0 - 143.0*s3
        s22 = (s6*s6*s6*s6*s6*s6)
        s23 = (h*h*h*h*h*h*h)
        s24 = s23*s9
        s25 = s22*s24
        s26 = s21*s25
        s27 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s28 = 15.0 - 286.0*s3
        s29 = (s6*s6*s6*s6*s6*s6*s6*s6)
        s30 = (h*h*h*h*h*h*h*h*h)
        s31 = s30*s9
        s32 = s29*s31
        s33 = s28*s32
        s34 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s35 = 5.0 - 221.0*s3
        s36 = (s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s37 = (h*h*h*h*h*h*h*h*h*h*h)
        s38 = s37*s9
        s39 = s36*s38
        s40 = s35*s39
        s41 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s42 = 7.0 - 646.0*s3
        s43 = (s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)
        s44 = (h*h*h*h*h*h*h*h*h*h*h*h*h)
        s45 = s44*s9
        s46 = s43*s45
        s47 = s42*s46
        s48 = (r0*r0*r0)
        sr1 = (1.0/(s48))
        s49 = sr1
        s50 = (r0*r0*r0*r0*r0*r0*r0*r0*r0)
        s51 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s52 = s1*s11
        s53 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s54 = s1*s16
        s55 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s56 = s1*s25
        s57 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s58 = s1*s32
        s59 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s60 = s1*s39
        s61 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s62 = s1*s46
        s63 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s64 = (0.5)*s9
        s65 = h*s49*s64
        s66 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s67 = s16*s18
        s68 = s4*s5*s9
        s69 = (0.08333333333333333)*s0*s68
        s70 = math.sin(th)
        s71 = s6*s70
        s72 = s15*(s6*s6*s6)*s70
        s73 = s24*(s6*s6*s6*s6*s6)*s70
        s74 = s20*s21
        s75 = s31*(s6*s6*s6*s6*s6*s6*s6)*s70
        s76 = s27*s28
        s77 = s38*(s6*s6*s6*s6*s6*s6*s6*s6*s6)*s70
        s78 = s34*s35
        s79 = s45*(s6*s6*s6*s6*s6*s6*s6*s6*s6*s6*s6)*s70
        s80 = s41*s42
        s81 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s82 = (s70*s70)
        return ((0.5)*h*hamaker*s49*s8*((0.022222222222222223)*s20*s50 - 0.3333333333333333*s48*(sr0*sr0*sr0)) - 0.041666666666666664*s0*s12 - 0.00625*s16*s19 - 0.0005208333333333333*s20*s26 - 0.00021701388888888888*s27*s33 - 0.0001953125*s34*s40 - 4.0690104166666664e-05*s41*s47, (0.20833333333333334)*s12*s2 + (0.0046875)*s26*s63 + (0.002387152777777778)*s33*s51 + (0.0025390625)*s40*s53 + (0.0006103515625)*s47*s55 - 0.25*s51*s52 - 0.4125*s53*s54 - 0.446875*s55*s56 - 0.3723958333333333*s57*s58 - 0.258984375*s59*s60 - 0.15771484375*s61*s62 + s65*(s48*(sr0*sr0*sr0*sr0) - 0.2*s50*s63) + (0.04375)*s66*s67, (0.025)*s19*s72 + s69*s71 + (0.003125)*s73*s74 + (0.001736111111111111)*s75*s76 + (0.001953125)*s77*s78 + (0.00048828125)*s79*s80, -1.25*s12*s17 - 0.35*s20*s67 - 0.046875*s26*s27 - 0.028645833333333332*s33*s34 + (4.25)*s34*s52 - 0.035546875*s40*s41 + (8.6625)*s41*s54 - 0.009765625*s47*s81 + (11.171875)*s56*s81 + (10.799479166666666)*s58*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (8.546484375)*s60*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + (5.83544921875)*s62*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) + s65*(-4.0*s0*s48 + 2.0*s27*s50), s1*s5*s51*s64*s71 + (1.65)*s1*s53*s72 + (2.68125)*s1*s55*s73 + (2.9791666666666665)*s1*s57*s75 + (2.58984375)*s1*s59*s77 + (1.892578125)*s1*s61*s79 - 0.175*s18*s66*s72 - 0.4166666666666667*s2*s68*s71 - 0.028125*s21*s63*s73 - 0.019097222222222224*s28*s51*s75 - 0.025390625*s35*s53*s77 - 0.00732421875*s42*s55*s79, (0.08333333333333333)*hamaker*s0*s4*s5*s7*s8 + (0.025)*hamaker*s13*s14*s17*s18*s8 + (0.003125)*hamaker*s20*s21*s22*s23*s8 + (0.001736111111111111)*hamaker*s27*s28*s29*s30*s8 + (0.001953125)*hamaker*s34*s35*s36*s37*s8 + (0.00048828125)*hamaker*s41*s42*s43*s44*s8 - 0.075*s10*s14*s19*s82 - 0.015625*s13*s24*s74*s82 - 0.012152777777777778*s22*s31*s76*s82 - 0.017578125*s29*s38*s78*s82 - 0.00537109375*s36*s45*s80*s82 - s69*s82)
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = (r0*r0)
    xr2 = (1.0/(x2))
    x3 = (0.5)*h
    x4 = x0*x3
    x5 = rM - x4
    xr3 = (1.0/(x5))
    x6 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x7 = (0.002777777777777778)*x6
    x8 = (1.0/(math.pi))
    x9 = xr2
    x10 = (0.5)*hamaker*x8*x9
    x11 = rM + x4
    xr1 = (1.0/(x11))
    x12 = (0.5)*hamaker*x8*x9*((0.16666666666666666)*x2*(xr1*xr1) - x7*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x10*((0.16666666666666666)*x2*(xr3*xr3) - x7*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))
    x13 = x1*x12
    x14 = (xr3*xr3*xr3)
    x15 = (0.3333333333333333)*x2
    x16 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x17 = (0.022222222222222223)*x6
    x18 = (xr1*xr1*xr1)
    x19 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x20 = (0.5)*hamaker*x8*x9*(-x15*x18 + x17*x19) - x10*(-x14*x15 + x16*x17)
    x21 = math.sin(th)
    x22 = x21*(xr0*xr0)
    x23 = (0.16666666666666666)*x2
    x24 = h*x21
    x25 = x24*x6
    x26 = (0.011111111111111112)*x25
    x27 = (0.5)*hamaker*x8*x9*((0.16666666666666666)*h*x18*x2*x21 - x19*x26) - x10*(-x14*x23*x24 + x16*x26)
    x28 = (xr3*xr3*xr3*xr3)
    x29 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x30 = (0.2)*x6
    x31 = (xr1*xr1*xr1*xr1)
    x32 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x33 = (0.1)*x25
    x34 = (x21*x21)
    x35 = h*x0
    x36 = (h*h)
    x37 = (0.05)*x34*x36*x6
    return (x13, x1*x20, x1*x27 + x12*x22, x1*((0.5)*hamaker*x8*x9*(x2*x31 - x30*x32) - x10*(x2*x28 - x29*x30)), x1*((0.5)*hamaker*x8*x9*(-x2*x21*x3*x31 + x32*x33) - x10*((0.5)*h*x2*x21*x28 - x29*x33)) + x20*x22, x1*((0.5)*hamaker*x8*x9*((0.16666666666666666)*h*x0*x18*x2 - 0.011111111111111112*x19*x35*x6 + (0.25)*x2*x31*x34*x36 - x32*x37) - x10*((0.011111111111111112)*h*x0*x16*x6 - x14*x23*x35 + (0.25)*x2*x28*x34*x36 - x29*x37)) + 2.0*x12*x34*(xr0*xr0*xr0) + x13 + 2.0*x22*x27)


@njit(cache=True, error_model="numpy")
def adhesion_full_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with section_rotation=on, upper_face=on, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        xr0 = (1.0/(c))
        x0 = xr0
        x1 = (r0*r0)
        xr1 = (1.0/(x1))
        x2 = (0.5)*h
        x3 = c*x2
        x4 = rM - x3
        xr3 = (1.0/(x4))
        x5 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x6 = (0.002777777777777778)*x5
        x7 = (1.0/(math.pi))
        x8 = xr1
        x9 = (0.5)*hamaker*x7*x8
        x10 = rM + x3
        xr2 = (1.0/(x10))
        x11 = (0.5)*hamaker*x7*x8*((0.16666666666666666)*x1*(xr2*xr2) - x6*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x9*((0.16666666666666666)*x1*(xr3*xr3) - x6*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))
        x12 = x0*x11
        x13 = (xr3*xr3*xr3)
        x14 = (0.3333333333333333)*x1
        x15 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
        x16 = (0.022222222222222223)*x5
        x17 = (xr2*xr2*xr2)
        x18 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x19 = (0.5)*hamaker*x7*x8*(-x14*x17 + x16*x18) - x9*(-x13*x14 + x15*x16)
        x20 = s*(xr0*xr0)
        x21 = (0.16666666666666666)*x1
        x22 = h*s
        x23 = x22*x5
        x24 = (0.011111111111111112)*x23
        x25 = (0.5)*hamaker*x7*x8*((0.16666666666666666)*h*s*x1*x17 - x18*x24) - x9*(-x13*x21*x22 + x15*x24)
        x26 = (xr3*xr3*xr3*xr3)
        x27 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
        x28 = (0.2)*x5
        x29 = (xr2*xr2*xr2*xr2)
        x30 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x31 = (0.1)*x23
        x32 = (s*s)
        x33 = c*h
        x34 = (0.011111111111111112)*x33*x5
        x35 = (h*h)
        x36 = x32*x35
        x37 = (0.05)*x36*x5
        wk[4, j] = x12
        wk[5, j] = x0*x19
        wk[6, j] = x0*x25 + x11*x20
        wk[7, j] = x0*((0.5)*hamaker*x7*x8*(x1*x29 - x28*x30) - x9*(x1*x26 - x27*x28))
        wk[8, j] = x0*((0.5)*hamaker*x7*x8*(-s*x1*x2*x29 + x30*x31) - x9*((0.5)*h*s*x1*x26 - x27*x31)) + x19*x20
        wk[9, j] = x0*((0.5)*hamaker*x7*x8*((0.16666666666666666)*c*h*x1*x17 + (0.25)*x1*x29*x32*x35 - x18*x34 - x30*x37) - x9*((0.25)*x1*x26*x36 - x13*x21*x33 + x15*x34 - x27*x37)) + 2.0*x11*x32*(xr0*xr0*xr0) + x12 + 2.0*x20*x25


@njit(cache=True, error_model="numpy")
def adhesion_thick_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with section_rotation=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    xr1 = (1.0/(x1))
    x2 = -0.5*h*x1 + rM
    xr2 = (1.0/(x2))
    return -0.5*hamaker*xr0*xr1*(-0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) + (0.16666666666666666)*x0*(xr2*xr2))/math.pi


@njit(cache=True, error_model="numpy")
def adhesion_thick_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with section_rotation=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    xr1 = (1.0/(x1))
    x2 = -0.5*h*x1 + rM
    xr2 = (1.0/(x2))
    x3 = x0*(xr2*xr2*xr2)
    x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x6 = (0.5)*hamaker*xr0/math.pi
    x7 = x6*xr1
    x8 = math.sin(th)
    x9 = h*x8
    return (-x7*(-0.3333333333333333*x3 + (0.022222222222222223)*x5), -x6*x8*(xr1*xr1)*((0.16666666666666666)*x0*(xr2*xr2) - 0.002777777777777778*x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x7*(-0.16666666666666666*x3*x9 + (0.011111111111111112)*x5*x9))


@njit(cache=True, error_model="numpy")
def adhesion_thick_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with section_rotation=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    xr1 = (1.0/(x1))
    x2 = -0.5*h*x1 + rM
    xr2 = (1.0/(x2))
    x3 = (xr2*xr2*xr2*xr2)
    x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x6 = hamaker*xr0/math.pi
    x7 = (0.5)*x6
    x8 = x7*xr1
    x9 = x0*(xr2*xr2*xr2)
    x10 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x11 = x10*x4
    x12 = math.sin(th)
    x13 = x12*(xr1*xr1)
    x14 = h*x12
    x15 = (0.16666666666666666)*x0*(xr2*xr2) - 0.002777777777777778*x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x16 = (x12*x12)
    x17 = (0.16666666666666666)*x9
    x18 = (h*h)
    return (-x8*(x0*x3 - 0.2*x5), -x13*x7*((0.022222222222222223)*x11 - 0.3333333333333333*x9) - x8*((0.5)*h*x0*x12*x3 - 0.1*x14*x5), -x13*x6*((0.011111111111111112)*x11*x14 - x14*x17) - x15*x16*x6*(xr1*xr1*xr1) - x15*x8 - x8*((0.011111111111111112)*h*x1*x10*x4 - h*x1*x17 + (0.25)*x0*x16*x18*x3 - 0.05*x16*x18*x5))


@njit(cache=True, error_model="numpy")
def adhesion_thick(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with section_rotation=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    xr1 = (1.0/(x1))
    x2 = -0.5*h*x1 + rM
    xr2 = (1.0/(x2))
    x3 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = hamaker*xr0/math.pi
    x5 = x4*((0.16666666666666666)*x0*(xr2*xr2) - 0.002777777777777778*x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
    x6 = (0.5)*xr1
    x7 = x5*x6
    x8 = (xr2*xr2*xr2)
    x9 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x10 = x3*x9
    x11 = -0.3333333333333333*x0*x8 + (0.022222222222222223)*x10
    x12 = x4*x6
    x13 = math.sin(th)
    x14 = x13*(xr1*xr1)
    x15 = h*x13
    x16 = (0.16666666666666666)*x0*x8
    x17 = (0.011111111111111112)*x10*x15 - x15*x16
    x18 = (xr2*xr2*xr2*xr2)
    x19 = x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x20 = x14*x4
    x21 = (x13*x13)
    x22 = (h*h)
    return (-x7, -x11*x12, -x12*x17 - 0.5*x14*x5, -x12*(x0*x18 - 0.2*x19), -0.5*x11*x20 - x12*((0.5)*h*x0*x13*x18 - 0.1*x15*x19), -x12*(-h*x1*x16 + (0.011111111111111112)*h*x1*x3*x9 + (0.25)*x0*x18*x21*x22 - 0.05*x19*x21*x22) - x17*x20 - x21*x5*(xr1*xr1*xr1) - x7)


@njit(cache=True, error_model="numpy")
def adhesion_thick_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with section_rotation=on, upper_face=off, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        xr0 = (1.0/(c))
        x0 = (r0*r0)
        xr1 = (1.0/(x0))
        x1 = -0.5*c*h + rM
        xr2 = (1.0/(x1))
        x2 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x3 = hamaker*xr1/math.pi
        x4 = x3*((0.16666666666666666)*x0*(xr2*xr2) - 0.002777777777777778*x2*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
        x5 = (0.5)*xr0
        x6 = x4*x5
        x7 = (xr2*xr2*xr2)
        x8 = x2*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x9 = -0.3333333333333333*x0*x7 + (0.022222222222222223)*x8
        x10 = x3*x5
        x11 = s*(xr0*xr0)
        x12 = h*s
        x13 = (0.16666666666666666)*x0*x7
        x14 = (0.011111111111111112)*x8
        x15 = -x12*x13 + x12*x14
        x16 = (xr2*xr2*xr2*xr2)
        x17 = x2*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x18 = x11*x3
        x19 = (s*s)
        x20 = c*h
        x21 = (h*h)*x19
        wk[4, j] = -x6
        wk[5, j] = -x10*x9
        wk[6, j] = -x10*x15 - 0.5*x11*x4
        wk[7, j] = -x10*(x0*x16 - 0.2*x17)
        wk[8, j] = -x10*((0.5)*h*s*x0*x16 - 0.1*x12*x17) - 0.5*x18*x9
        wk[9, j] = -x10*((0.25)*x0*x16*x21 - x13*x20 + x14*x20 - 0.05*x17*x21) - x15*x18 - x19*x4*(xr0*xr0*xr0) - x6


@njit(cache=True, error_model="numpy")
def adhesion_flat_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with section_rotation=off, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h
    x2 = rM - x1
    xr1 = (1.0/(x2))
    x3 = (0.002777777777777778)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (1.0/(math.pi))
    x5 = xr0
    x6 = rM + x1
    xr2 = (1.0/(x6))
    return -0.5*hamaker*x4*x5*((0.16666666666666666)*x0*(xr1*xr1) - x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) + (0.5)*hamaker*x4*x5*((0.16666666666666666)*x0*(xr2*xr2) - x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))


@njit(cache=True, error_model="numpy")
def adhesion_flat_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with section_rotation=off, upper_face=on."""
    x0 = (0.5)*h
    x1 = rM - x0
    xr0 = (1.0/(x1))
    x2 = (r0*r0)
    xr1 = (1.0/(x2))
    x3 = (0.3333333333333333)*x2
    x4 = (0.022222222222222223)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = (1.0/(math.pi))
    x6 = xr1
    x7 = rM + x0
    xr2 = (1.0/(x7))
    return (-0.5*hamaker*x5*x6*(-x3*(xr0*xr0*xr0) + x4*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)) + (0.5)*hamaker*x5*x6*(-x3*(xr2*xr2*xr2) + x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)), 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with section_rotation=off, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h
    x2 = rM - x1
    xr1 = (1.0/(x2))
    x3 = (0.2)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (1.0/(math.pi))
    x5 = xr0
    x6 = rM + x1
    xr2 = (1.0/(x6))
    return (-0.5*hamaker*x4*x5*(x0*(xr1*xr1*xr1*xr1) - x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) + (0.5)*hamaker*x4*x5*(x0*(xr2*xr2*xr2*xr2) - x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)), 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with section_rotation=off, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h
    x2 = rM - x1
    xr1 = (1.0/(x2))
    x3 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (0.002777777777777778)*x3
    x5 = (1.0/(math.pi))
    x6 = xr0
    x7 = (0.5)*hamaker*x5*x6
    x8 = rM + x1
    xr2 = (1.0/(x8))
    x9 = (0.3333333333333333)*x0
    x10 = (0.022222222222222223)*x3
    x11 = (0.2)*x3
    return ((0.5)*hamaker*x5*x6*((0.16666666666666666)*x0*(xr2*xr2) - x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x7*((0.16666666666666666)*x0*(xr1*xr1) - x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), (0.5)*hamaker*x5*x6*(x10*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) - x9*(xr2*xr2*xr2)) - x7*(x10*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) - x9*(xr1*xr1*xr1)), 0.0, (0.5)*hamaker*x5*x6*(x0*(xr2*xr2*xr2*xr2) - x11*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x7*(x0*(xr1*xr1*xr1*xr1) - x11*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with section_rotation=off, upper_face=on, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        x0 = (r0*r0)
        xr0 = (1.0/(x0))
        x1 = (0.5)*h
        x2 = rM - x1
        xr1 = (1.0/(x2))
        x3 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x4 = (0.002777777777777778)*x3
        x5 = (1.0/(math.pi))
        x6 = xr0
        x7 = (0.5)*hamaker*x5*x6
        x8 = rM + x1
        xr2 = (1.0/(x8))
        x9 = (0.3333333333333333)*x0
        x10 = (0.022222222222222223)*x3
        x11 = (0.2)*x3
        wk[4, j] = (0.5)*hamaker*x5*x6*((0.16666666666666666)*x0*(xr2*xr2) - x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x7*((0.16666666666666666)*x0*(xr1*xr1) - x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[5, j] = (0.5)*hamaker*x5*x6*(x10*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) - x9*(xr2*xr2*xr2)) - x7*(x10*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) - x9*(xr1*xr1*xr1))
        wk[6, j] = 0.0
        wk[7, j] = (0.5)*hamaker*x5*x6*(x0*(xr2*xr2*xr2*xr2) - x11*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x7*(x0*(xr1*xr1*xr1*xr1) - x11*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[8, j] = 0.0
        wk[9, j] = 0.0


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with section_rotation=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    return -0.5*hamaker*xr0*(-0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x0*(xr1*xr1))/math.pi


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with section_rotation=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    return (-0.5*hamaker*xr0*((0.022222222222222223)*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) - 0.3333333333333333*x0*(xr1*xr1*xr1))/math.pi, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with section_rotation=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    return (-0.5*hamaker*xr0*(-0.2*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + x0*(xr1*xr1*xr1*xr1))/math.pi, 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with section_rotation=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    x2 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x3 = (0.5)*hamaker*xr0/math.pi
    return (-x3*((0.16666666666666666)*x0*(xr1*xr1) - 0.002777777777777778*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), -x3*(-0.3333333333333333*x0*(xr1*xr1*xr1) + (0.022222222222222223)*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), 0.0, -x3*(x0*(xr1*xr1*xr1*xr1) - 0.2*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with section_rotation=off, upper_face=off, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        x0 = (r0*r0)
        xr0 = (1.0/(x0))
        x1 = -0.5*h + rM
        xr1 = (1.0/(x1))
        x2 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x3 = (0.5)*hamaker*xr0/math.pi
        wk[4, j] = -x3*((0.16666666666666666)*x0*(xr1*xr1) - 0.002777777777777778*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[5, j] = -x3*(-0.3333333333333333*x0*(xr1*xr1*xr1) + (0.022222222222222223)*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[6, j] = 0.0
        wk[7, j] = -x3*(x0*(xr1*xr1*xr1*xr1) - 0.2*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[8, j] = 0.0
        wk[9, j] = 0.0


@njit(cache=True, error_model="numpy")
def adhesion_cos_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with cos_factor=on, moment=off, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h
    x2 = rM - x1
    xr1 = (1.0/(x2))
    x3 = (0.002777777777777778)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (1.0/(math.pi))
    x5 = xr0
    x6 = rM + x1
    xr2 = (1.0/(x6))
    return (-0.5*hamaker*x4*x5*((0.16666666666666666)*x0*(xr1*xr1) - x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) + (0.5)*hamaker*x4*x5*((0.16666666666666666)*x0*(xr2*xr2) - x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)))/math.cos(th)


@njit(cache=True, error_model="numpy")
def adhesion_cos_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with cos_factor=on, moment=off, upper_face=on."""
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h
    x2 = rM - x1
    xr2 = (1.0/(x2))
    x3 = (r0*r0)
    xr3 = (1.0/(x3))
    x4 = (0.3333333333333333)*x3
    x5 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x6 = (0.022222222222222223)*x5
    x7 = (1.0/(math.pi))
    x8 = xr3
    x9 = (0.5)*hamaker*x7*x8
    x10 = rM + x1
    xr1 = (1.0/(x10))
    x11 = (0.002777777777777778)*x5
    return (xr0*((0.5)*hamaker*x7*x8*(-x4*(xr1*xr1*xr1) + x6*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*(-x4*(xr2*xr2*xr2) + x6*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))), (xr0*xr0)*((0.5)*hamaker*x7*x8*(-x11*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x3*(xr1*xr1)) - x9*(-x11*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) + (0.16666666666666666)*x3*(xr2*xr2)))*math.sin(th))


@njit(cache=True, error_model="numpy")
def adhesion_cos_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with cos_factor=on, moment=off, upper_face=on."""
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = (r0*r0)
    xr2 = (1.0/(x2))
    x3 = (0.5)*h
    x4 = rM - x3
    xr3 = (1.0/(x4))
    x5 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x6 = (0.2)*x5
    x7 = (1.0/(math.pi))
    x8 = xr2
    x9 = (0.5)*hamaker*x7*x8
    x10 = rM + x3
    xr1 = (1.0/(x10))
    x11 = math.sin(th)
    x12 = (0.3333333333333333)*x2
    x13 = (0.022222222222222223)*x5
    x14 = (0.002777777777777778)*x5
    x15 = (0.5)*hamaker*x7*x8*(-x14*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x2*(xr1*xr1)) - x9*(-x14*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3) + (0.16666666666666666)*x2*(xr3*xr3))
    return (x1*((0.5)*hamaker*x7*x8*(x2*(xr1*xr1*xr1*xr1) - x6*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*(x2*(xr3*xr3*xr3*xr3) - x6*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))), x11*(xr0*xr0)*((0.5)*hamaker*x7*x8*(-x12*(xr1*xr1*xr1) + x13*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*(-x12*(xr3*xr3*xr3) + x13*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))), x1*x15 + 2.0*(x11*x11)*x15*(xr0*xr0*xr0))


@njit(cache=True, error_model="numpy")
def adhesion_cos(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with cos_factor=on, moment=off, upper_face=on."""
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = (r0*r0)
    xr2 = (1.0/(x2))
    x3 = (0.5)*h
    x4 = rM - x3
    xr3 = (1.0/(x4))
    x5 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x6 = (0.002777777777777778)*x5
    x7 = (1.0/(math.pi))
    x8 = xr2
    x9 = (0.5)*hamaker*x7*x8
    x10 = rM + x3
    xr1 = (1.0/(x10))
    x11 = (0.5)*hamaker*x7*x8*((0.16666666666666666)*x2*(xr1*xr1) - x6*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*((0.16666666666666666)*x2*(xr3*xr3) - x6*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))
    x12 = x1*x11
    x13 = (0.3333333333333333)*x2
    x14 = (0.022222222222222223)*x5
    x15 = (0.5)*hamaker*x7*x8*(-x13*(xr1*xr1*xr1) + x14*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*(-x13*(xr3*xr3*xr3) + x14*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3))
    x16 = math.sin(th)
    x17 = x16*(xr0*xr0)
    x18 = (0.2)*x5
    return (x12, x1*x15, x11*x17, x1*((0.5)*hamaker*x7*x8*(-x18*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + x2*(xr1*xr1*xr1*xr1)) - x9*(-x18*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3) + x2*(xr3*xr3*xr3*xr3))), x15*x17, 2.0*x11*(x16*x16)*(xr0*xr0*xr0) + x12)


@njit(cache=True, error_model="numpy")
def adhesion_cos_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with cos_factor=on, moment=off, upper_face=on, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        xr0 = (1.0/(c))
        x0 = xr0
        x1 = (r0*r0)
        xr1 = (1.0/(x1))
        x2 = (0.5)*h
        x3 = rM - x2
        xr2 = (1.0/(x3))
        x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x5 = (0.002777777777777778)*x4
        x6 = (1.0/(math.pi))
        x7 = xr1
        x8 = (0.5)*hamaker*x6*x7
        x9 = rM + x2
        xr3 = (1.0/(x9))
        x10 = (0.5)*hamaker*x6*x7*((0.16666666666666666)*x1*(xr3*xr3) - x5*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)) - x8*((0.16666666666666666)*x1*(xr2*xr2) - x5*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
        x11 = x0*x10
        x12 = (0.3333333333333333)*x1
        x13 = (0.022222222222222223)*x4
        x14 = (0.5)*hamaker*x6*x7*(-x12*(xr3*xr3*xr3) + x13*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)) - x8*(-x12*(xr2*xr2*xr2) + x13*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
        x15 = s*(xr0*xr0)
        x16 = (0.2)*x4
        wk[4, j] = x11
        wk[5, j] = x0*x14
        wk[6, j] = x10*x15
        wk[7, j] = x0*((0.5)*hamaker*x6*x7*(x1*(xr3*xr3*xr3*xr3) - x16*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)) - x8*(x1*(xr2*xr2*xr2*xr2) - x16*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)))
        wk[8, j] = x14*x15
        wk[9, j] = 2.0*(s*s)*x10*(xr0*xr0*xr0) + x11


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with cos_factor=on, moment=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    return -0.5*hamaker*xr0*(-0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x0*(xr1*xr1))/(math.pi*math.cos(th))


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with cos_factor=on, moment=off, upper_face=off."""
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = (r0*r0)
    xr1 = (1.0/(x1))
    x2 = -0.5*h + rM
    xr2 = (1.0/(x2))
    x3 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (0.5)*hamaker*xr1/math.pi
    return (-x4*xr0*(-0.3333333333333333*x1*(xr2*xr2*xr2) + (0.022222222222222223)*x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)), -x4*(xr0*xr0)*((0.16666666666666666)*x1*(xr2*xr2) - 0.002777777777777778*x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))*math.sin(th))


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with cos_factor=on, moment=off, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h + rM
    xr1 = (1.0/(x1))
    x2 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x3 = math.cos(th)
    xr2 = (1.0/(x3))
    x4 = hamaker*xr0/math.pi
    x5 = (0.5)*x4
    x6 = x5*xr2
    x7 = math.sin(th)
    x8 = (0.16666666666666666)*x0*(xr1*xr1) - 0.002777777777777778*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    return (-x6*(x0*(xr1*xr1*xr1*xr1) - 0.2*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), -x5*x7*(xr2*xr2)*(-0.3333333333333333*x0*(xr1*xr1*xr1) + (0.022222222222222223)*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), -x4*(x7*x7)*x8*(xr2*xr2*xr2) - x6*x8)


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with cos_factor=on, moment=off, upper_face=off."""
    x0 = (1.0/(math.pi))
    x1 = (r0*r0)
    xr0 = (1.0/(x1))
    x2 = xr0
    x3 = -0.5*h + rM
    xr1 = (1.0/(x3))
    x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = hamaker*x0*x2*((0.16666666666666666)*x1*(xr1*xr1) - 0.002777777777777778*x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
    x6 = math.cos(th)
    xr2 = (1.0/(x6))
    x7 = (0.5)*xr2
    x8 = x5*x7
    x9 = -0.3333333333333333*x1*(xr1*xr1*xr1) + (0.022222222222222223)*x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x10 = hamaker*x0*x2*x7
    x11 = math.sin(th)
    x12 = (0.5)*x11*(xr2*xr2)
    return (-x8, -x10*x9, -x12*x5, -x10*(x1*(xr1*xr1*xr1*xr1) - 0.2*x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), -hamaker*x0*x12*x2*x9, -(x11*x11)*x5*(xr2*xr2*xr2) - x8)


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with cos_factor=on, moment=off, upper_face=off, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        xr0 = (1.0/(c))
        x0 = (1.0/(math.pi))
        x1 = (r0*r0)
        xr1 = (1.0/(x1))
        x2 = xr1
        x3 = -0.5*h + rM
        xr2 = (1.0/(x3))
        x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x5 = hamaker*x0*x2*((0.16666666666666666)*x1*(xr2*xr2) - 0.002777777777777778*x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
        x6 = (0.5)*xr0
        x7 = x5*x6
        x8 = -0.3333333333333333*x1*(xr2*xr2*xr2) + (0.022222222222222223)*x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x9 = hamaker*x0*x2*x6
        x10 = (0.5)*s*(xr0*xr0)
        wk[4, j] = -x7
        wk[5, j] = -x8*x9
        wk[6, j] = -x10*x5
        wk[7, j] = -x9*(x1*(xr2*xr2*xr2*xr2) - 0.2*x4*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))
        wk[8, j] = -hamaker*x0*x10*x2*x8
        wk[9, j] = -(s*s)*x5*(xr0*xr0*xr0) - x7


@njit(cache=True, error_model="numpy")
def adhesion_moment_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with cos_factor=off, moment=on, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = (0.5)*h*math.cos(th)
    x2 = rM - x1
    xr1 = (1.0/(x2))
    x3 = (0.002777777777777778)*(r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (1.0/(math.pi))
    x5 = xr0
    x6 = rM + x1
    xr2 = (1.0/(x6))
    return -0.5*hamaker*x4*x5*((0.16666666666666666)*x0*(xr1*xr1) - x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) + (0.5)*hamaker*x4*x5*((0.16666666666666666)*x0*(xr2*xr2) - x3*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2))


@njit(cache=True, error_model="numpy")
def adhesion_moment_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with cos_factor=off, moment=on, upper_face=on."""
    x0 = (0.5)*h*math.cos(th)
    x1 = rM - x0
    xr0 = (1.0/(x1))
    x2 = (xr0*xr0*xr0)
    x3 = (r0*r0)
    xr2 = (1.0/(x3))
    x4 = (0.3333333333333333)*x3
    x5 = (xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x6 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x7 = (0.022222222222222223)*x6
    x8 = (1.0/(math.pi))
    x9 = xr2
    x10 = (0.5)*hamaker*x8*x9
    x11 = rM + x0
    xr1 = (1.0/(x11))
    x12 = (xr1*xr1*xr1)
    x13 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x14 = math.sin(th)
    x15 = h*x14
    x16 = (0.011111111111111112)*x15*x6
    return ((0.5)*hamaker*x8*x9*(-x12*x4 + x13*x7) - x10*(-x2*x4 + x5*x7), (0.5)*hamaker*x8*x9*((0.16666666666666666)*h*x12*x14*x3 - x13*x16) - x10*(-0.16666666666666666*x15*x2*x3 + x16*x5))


@njit(cache=True, error_model="numpy")
def adhesion_moment_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with cos_factor=off, moment=on, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    x2 = (0.5)*h
    x3 = x1*x2
    x4 = rM - x3
    xr2 = (1.0/(x4))
    x5 = (xr2*xr2*xr2*xr2)
    x6 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x7 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x8 = (0.2)*x7
    x9 = (1.0/(math.pi))
    x10 = xr0
    x11 = (0.5)*hamaker*x10*x9
    x12 = rM + x3
    xr1 = (1.0/(x12))
    x13 = (xr1*xr1*xr1*xr1)
    x14 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x15 = math.sin(th)
    x16 = (0.1)*h*x15
    x17 = x6*x7
    x18 = x14*x7
    x19 = h*x1
    x20 = (h*h)
    x21 = (x15*x15)
    x22 = (0.05)*x20*x21
    return ((0.5)*hamaker*x10*x9*(x0*x13 - x14*x8) - x11*(x0*x5 - x6*x8), (0.5)*hamaker*x10*x9*(-x0*x13*x15*x2 + x16*x18) - x11*((0.5)*h*x0*x15*x5 - x16*x17), (0.5)*hamaker*x10*x9*((0.16666666666666666)*h*x0*x1*(xr1*xr1*xr1) + (0.25)*x0*x13*x20*x21 - x18*x22 - 0.011111111111111112*x19*x7*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x11*((0.011111111111111112)*h*x1*x7*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) - 0.16666666666666666*x0*x19*(xr2*xr2*xr2) + (0.25)*x0*x20*x21*x5 - x17*x22))


@njit(cache=True, error_model="numpy")
def adhesion_moment(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with cos_factor=off, moment=on, upper_face=on."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    x2 = (0.5)*h
    x3 = x1*x2
    x4 = rM - x3
    xr2 = (1.0/(x4))
    x5 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x6 = (0.002777777777777778)*x5
    x7 = (1.0/(math.pi))
    x8 = xr0
    x9 = (0.5)*hamaker*x7*x8
    x10 = rM + x3
    xr1 = (1.0/(x10))
    x11 = (xr2*xr2*xr2)
    x12 = (0.3333333333333333)*x0
    x13 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x14 = (0.022222222222222223)*x5
    x15 = (xr1*xr1*xr1)
    x16 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x17 = (0.16666666666666666)*x0
    x18 = math.sin(th)
    x19 = h*x18
    x20 = x19*x5
    x21 = (0.011111111111111112)*x20
    x22 = (xr2*xr2*xr2*xr2)
    x23 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x24 = (0.2)*x5
    x25 = (xr1*xr1*xr1*xr1)
    x26 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x27 = (0.1)*x20
    x28 = h*x1
    x29 = (h*h)
    x30 = (x18*x18)
    x31 = (0.05)*x29*x30*x5
    return ((0.5)*hamaker*x7*x8*((0.16666666666666666)*x0*(xr1*xr1) - x6*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)) - x9*((0.16666666666666666)*x0*(xr2*xr2) - x6*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)), (0.5)*hamaker*x7*x8*(-x12*x15 + x14*x16) - x9*(-x11*x12 + x13*x14), (0.5)*hamaker*x7*x8*((0.16666666666666666)*h*x0*x15*x18 - x16*x21) - x9*(-x11*x17*x19 + x13*x21), (0.5)*hamaker*x7*x8*(x0*x25 - x24*x26) - x9*(x0*x22 - x23*x24), (0.5)*hamaker*x7*x8*(-x0*x18*x2*x25 + x26*x27) - x9*((0.5)*h*x0*x18*x22 - x23*x27), (0.5)*hamaker*x7*x8*((0.16666666666666666)*h*x0*x1*x15 + (0.25)*x0*x25*x29*x30 - 0.011111111111111112*x16*x28*x5 - x26*x31) - x9*((0.011111111111111112)*h*x1*x13*x5 + (0.25)*x0*x22*x29*x30 - x11*x17*x28 - x23*x31))


@njit(cache=True, error_model="numpy")
def adhesion_moment_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with cos_factor=off, moment=on, upper_face=on, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        x0 = (r0*r0)
        xr0 = (1.0/(x0))
        x1 = (0.5)*h
        x2 = c*x1
        x3 = rM - x2
        xr1 = (1.0/(x3))
        x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x5 = (0.002777777777777778)*x4
        x6 = (1.0/(math.pi))
        x7 = xr0
        x8 = (0.5)*hamaker*x6*x7
        x9 = rM + x2
        xr2 = (1.0/(x9))
        x10 = (xr1*xr1*xr1)
        x11 = (0.3333333333333333)*x0
        x12 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
        x13 = (0.022222222222222223)*x4
        x14 = (xr2*xr2*xr2)
        x15 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x16 = (0.16666666666666666)*x0
        x17 = h*s
        x18 = x17*x4
        x19 = (0.011111111111111112)*x18
        x20 = (xr1*xr1*xr1*xr1)
        x21 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
        x22 = (0.2)*x4
        x23 = (xr2*xr2*xr2*xr2)
        x24 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
        x25 = (0.1)*x18
        x26 = c*h
        x27 = (0.011111111111111112)*x26*x4
        x28 = (s*s)
        x29 = (h*h)
        x30 = x28*x29
        x31 = (0.05)*x30*x4
        wk[4, j] = (0.5)*hamaker*x6*x7*((0.16666666666666666)*x0*(xr2*xr2) - x5*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)) - x8*((0.16666666666666666)*x0*(xr1*xr1) - x5*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[5, j] = (0.5)*hamaker*x6*x7*(-x11*x14 + x13*x15) - x8*(-x10*x11 + x12*x13)
        wk[6, j] = (0.5)*hamaker*x6*x7*((0.16666666666666666)*h*s*x0*x14 - x15*x19) - x8*(-x10*x16*x17 + x12*x19)
        wk[7, j] = (0.5)*hamaker*x6*x7*(x0*x23 - x22*x24) - x8*(x0*x20 - x21*x22)
        wk[8, j] = (0.5)*hamaker*x6*x7*(-s*x0*x1*x23 + x24*x25) - x8*((0.5)*h*s*x0*x20 - x21*x25)
        wk[9, j] = (0.5)*hamaker*x6*x7*((0.16666666666666666)*c*h*x0*x14 + (0.25)*x0*x23*x28*x29 - x15*x27 - x24*x31) - x8*((0.25)*x0*x20*x30 - x10*x16*x26 + x12*x27 - x21*x31)


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick_energy(rM, th, hamaker, r0, h):
    """W [GPa·nm] of (S6) with cos_factor=off, moment=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h*math.cos(th) + rM
    xr1 = (1.0/(x1))
    return -0.5*hamaker*xr0*(-0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.16666666666666666)*x0*(xr1*xr1))/math.pi


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick_gradient(rM, th, hamaker, r0, h):
    """(∂W/∂r_M, ∂W/∂θ) of (S6) with cos_factor=off, moment=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = -0.5*h*math.cos(th) + rM
    xr1 = (1.0/(x1))
    x2 = x0*(xr1*xr1*xr1)
    x3 = (r0*r0*r0*r0*r0*r0*r0*r0)*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x4 = (0.5)*hamaker*xr0/math.pi
    x5 = h*math.sin(th)
    return (-x4*(-0.3333333333333333*x2 + (0.022222222222222223)*x3), -x4*(-0.16666666666666666*x2*x5 + (0.011111111111111112)*x3*x5))


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick_hessian(rM, th, hamaker, r0, h):
    """(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²) of (S6) with cos_factor=off, moment=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    x2 = -0.5*h*x1 + rM
    xr1 = (1.0/(x2))
    x3 = (xr1*xr1*xr1*xr1)
    x4 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x5 = x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x6 = (0.5)*hamaker*xr0/math.pi
    x7 = math.sin(th)
    x8 = (h*h)
    x9 = (x7*x7)
    return (-x6*(x0*x3 - 0.2*x5), -x6*((0.5)*h*x0*x3*x7 - 0.1*h*x5*x7), -x6*(-0.16666666666666666*h*x0*x1*(xr1*xr1*xr1) + (0.011111111111111112)*h*x1*x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + (0.25)*x0*x3*x8*x9 - 0.05*x5*x8*x9))


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick(rM, th, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6) with cos_factor=off, moment=on, upper_face=off."""
    x0 = (r0*r0)
    xr0 = (1.0/(x0))
    x1 = math.cos(th)
    x2 = -0.5*h*x1 + rM
    xr1 = (1.0/(x2))
    x3 = (r0*r0*r0*r0*r0*r0*r0*r0)
    x4 = (0.5)*hamaker*xr0/math.pi
    x5 = (xr1*xr1*xr1)
    x6 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x7 = x3*x6
    x8 = math.sin(th)
    x9 = h*x8
    x10 = (0.16666666666666666)*x0*x5
    x11 = (xr1*xr1*xr1*xr1)
    x12 = x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x13 = (h*h)
    x14 = (x8*x8)
    return (-x4*((0.16666666666666666)*x0*(xr1*xr1) - 0.002777777777777778*x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)), -x4*(-0.3333333333333333*x0*x5 + (0.022222222222222223)*x7), -x4*(-x10*x9 + (0.011111111111111112)*x7*x9), -x4*(x0*x11 - 0.2*x12), -x4*((0.5)*h*x0*x11*x8 - 0.1*x12*x9), -x4*(-h*x1*x10 + (0.011111111111111112)*h*x1*x3*x6 + (0.25)*x0*x11*x13*x14 - 0.05*x12*x13*x14))


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick_block(wk, m, hamaker, r0, h):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with cos_factor=off, moment=on, upper_face=off, for columns j < m of wk (see the module docstring)."""
    for j in range(m):
        rM = wk[0, j]
        c = wk[2, j]
        s = wk[3, j]
        x0 = (r0*r0)
        xr0 = (1.0/(x0))
        x1 = -0.5*c*h + rM
        xr1 = (1.0/(x1))
        x2 = (r0*r0*r0*r0*r0*r0*r0*r0)
        x3 = (0.5)*hamaker*xr0/math.pi
        x4 = (xr1*xr1*xr1)
        x5 = x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
        x6 = h*s
        x7 = (0.16666666666666666)*x0*x4
        x8 = (0.011111111111111112)*x5
        x9 = (xr1*xr1*xr1*xr1)
        x10 = x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
        x11 = c*h
        x12 = (h*h)*(s*s)
        wk[4, j] = -x3*((0.16666666666666666)*x0*(xr1*xr1) - 0.002777777777777778*x2*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1))
        wk[5, j] = -x3*(-0.3333333333333333*x0*x4 + (0.022222222222222223)*x5)
        wk[6, j] = -x3*(-x6*x7 + x6*x8)
        wk[7, j] = -x3*(x0*x9 - 0.2*x10)
        wk[8, j] = -x3*((0.5)*h*s*x0*x9 - 0.1*x10*x6)
        wk[9, j] = -x3*((0.25)*x0*x12*x9 - 0.05*x10*x12 - x11*x7 + x11*x8)
