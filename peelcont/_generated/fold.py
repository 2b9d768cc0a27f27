# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/fold.py.
# source sha256 symbolic/fold.py: 822623dc4c26c28114f4077e6a74e0afde0685764dadd00ccce53846c06c6c73
# source sha256 symbolic/beam.py: 8b174f763443c257b968a52f922fd115ad7aa2e97aecf809c4338e4462de3629
# source sha256 symbolic/adhesion.py: c3a1e04fc5d8ceceabff8bd3936e39948cc7dabdc861e983b743b638e44276f7
# source sha256 symbolic/lennard_jones.py: f5549634a78e193b5d587c4ef415011250a06f4419597a23196b357e2eb9c4ee
# source sha256 symbolic/codegen.py: 35895f86e4f73eac856ae926bb9f191ee9b64142ea6c35e519b967099222cbec
# Edit symbolic/fold.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/fold.py (see its docstring)."""

import math

import numpy as np
from numba import njit

__all__ = ["beam_reissner_dtangent", "beam_rigid_dtangent", "adhesion_full_third", "adhesion_thick_third", "adhesion_flat_third", "adhesion_flat_thick_third", "adhesion_cos_third", "adhesion_cos_thick_third", "adhesion_moment_third", "adhesion_moment_thick_third", "dtangent_reissner_adhesion_full", "dtangent_reissner_adhesion_thick", "dtangent_reissner_adhesion_flat", "dtangent_reissner_adhesion_flat_thick", "dtangent_reissner_adhesion_cos", "dtangent_reissner_adhesion_cos_thick", "dtangent_reissner_adhesion_moment", "dtangent_reissner_adhesion_moment_thick", "dtangent_rigid_adhesion_full", "dtangent_rigid_adhesion_thick", "dtangent_rigid_adhesion_flat", "dtangent_rigid_adhesion_flat_thick", "dtangent_rigid_adhesion_cos", "dtangent_rigid_adhesion_cos_thick", "dtangent_rigid_adhesion_moment", "dtangent_rigid_adhesion_moment_thick"]


@njit(cache=True, error_model="numpy")
def beam_reissner_dtangent(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, vx1, vy1, vt1, vx2, vy2, vt2, g):
    """∂(vᵀ K_e v)/∂q (6) of one shear-flexible (Reissner) element, into g."""
    xr0 = (1.0/(le))
    x0 = le*vt1
    x1 = (xr0*xr0)
    x2 = EA*x1
    x3 = (0.5)*t1 + (0.5)*t2
    x4 = math.sin(x3)
    x5 = math.cos(x3)
    x6 = -2.0*GA*x1*x4*x5 + 2.0*x2*x4*x5
    x7 = -x6
    x8 = vx1*x7
    x9 = vx2*x6
    x10 = le*vt2
    x11 = (x4*x4)
    x12 = (x5*x5)
    x13 = -EA*x1*x12 - GA*x1*x11 + GA*x1*x12 + x11*x2
    x14 = -x13
    x15 = vy1*x14
    x16 = vy2*x13
    x17 = xr0
    x18 = x17*x4
    x19 = -uy1 + uy2
    x20 = x17*x19
    x21 = x20*x5
    x22 = (0.5)*x21
    x23 = x17*(-ux1 + ux2) + 1.0
    x24 = x23*x4
    x25 = EA*(x22 - 0.5*x24)
    x26 = x18*x25
    x27 = x17*x5
    x28 = x20*x4
    x29 = (0.5)*x28
    x30 = -x23
    x31 = x30*x5
    x32 = -x29 + (0.5)*x31
    x33 = GA*x32
    x34 = x27*x33
    x35 = x30*x4
    x36 = -x22 - 0.5*x35
    x37 = GA*x36
    x38 = EA*(x17*x19*x5 - x24)
    x39 = (0.5)*x18
    x40 = -x28 + x31
    x41 = GA*x40
    x42 = (0.5)*x27
    x43 = x23*x5
    x44 = -x29 - 0.5*x43
    x45 = EA*x44
    x46 = x28 + x43 - 1.0
    x47 = EA*x46
    x48 = x21 + x35
    x49 = GA*x48
    x50 = -x39*x49 + x42*x47
    x51 = x18*x37 + x26 - x27*x45 + x34 + x38*x39 + x41*x42 + x50
    x52 = le*x51
    x53 = vt1*vt2
    x54 = (vt1*vt1)
    x55 = (0.5)*x52
    x56 = (vt2*vt2)
    x57 = vy1*x6
    x58 = vy2*x7
    x59 = vx1*x14
    x60 = vx2*x13
    x61 = x25*x27
    x62 = -0.5*EA*x17*x4*x46 - 0.5*GA*x17*x48*x5
    x63 = -GA*x17*x32*x4 - 0.5*GA*x17*x4*x40 + x18*x45 + x27*x37 + x38*x42 + x61 + x62
    x64 = -x63
    x65 = le*x64
    x66 = (0.5)*x65
    x67 = le*vx1
    x68 = le*vy1
    x69 = (0.5)*le
    x70 = x69*x7
    x71 = x6*x69
    x72 = vy2*x14
    x73 = (0.5)*x0
    x74 = 2.0*x27
    x75 = (0.25)*x28
    x76 = -0.25*x43 - x75
    x77 = EA*x76
    x78 = 2.0*x18
    x79 = (0.25)*x21
    x80 = -0.25*x35 - x79
    x81 = GA*x80
    x82 = 2.0*x26 + 2.0*x34 + x50 - x74*x77 + x78*x81
    x83 = vx1*x82
    x84 = -x82
    x85 = vx2*x73
    x86 = -2.0*GA*x17*x32*x4 + 2.0*x61 + x62 + x74*x81 + x77*x78
    x87 = -x86
    x88 = vy1*x73
    x89 = vy2*x73
    x90 = (0.5)*x10
    x91 = vx2*x90
    x92 = vy1*x90
    x93 = vy2*x90
    x94 = vx1*x55
    x95 = -x51
    x96 = 2.0*x25*x44 + 2.0*x33*x36 + x38*x76 + x41*x80 + x47*((0.25)*x24 - x79) + x49*(-0.25*x31 + x75)
    x97 = le*x53
    x98 = x69*x96
    x99 = le*vx2*x72 + vt1*x94 + vt2*x94 + (vx1*vx1)*x70 + (vx2*vx2)*x70 + (vy1*vy1)*x71 + (vy2*vy2)*x71 + x15*x67 + x16*x67 + x54*x98 + x56*x98 + x58*x68 + x60*x68 + x63*x89 + x63*x93 + x64*x88 + x64*x92 + x67*x9 + x73*x83 + x83*x90 + x84*x85 + x84*x91 + x85*x95 + x86*x89 + x86*x93 + x87*x88 + x87*x92 + x91*x95 + x96*x97
    x100 = vx1*x6
    x101 = vx2*x7
    x102 = vy1*x13
    x103 = x69*x95
    x104 = vy1*x7
    x105 = vy2*x6
    x106 = vx1*x13
    x107 = vx2*x14
    x108 = x63*x69
    g[0] = x0*x15 + x0*x16 + x0*x8 + x0*x9 + x10*x15 + x10*x16 + x10*x8 + x10*x9 + x52*x53 + x54*x55 + x55*x56
    g[1] = x0*x57 + x0*x58 + x0*x59 + x0*x60 + x10*x57 + x10*x58 + x10*x59 + x10*x60 + x53*x65 + x54*x66 + x56*x66
    g[2] = x99
    g[3] = x0*x100 + x0*x101 + x0*x102 + x0*x72 + x10*x100 + x10*x101 + x10*x102 + x10*x72 + x103*x54 + x103*x56 + x95*x97
    g[4] = x0*x104 + x0*x105 + x0*x106 + x0*x107 + x10*x104 + x10*x105 + x10*x106 + x10*x107 + x108*x54 + x108*x56 + x63*x97
    g[5] = x99
    return


@njit(cache=True, error_model="numpy")
def beam_rigid_dtangent(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, vx1, vy1, vt1, vx2, vy2, vt2, g):
    """∂(vᵀ K_e v)/∂q (6) of one shear-rigid (penalty) element, into g."""
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = math.sin(x0)
    x3 = xr0
    x4 = EA*x3
    x5 = x2*x4
    x6 = x1*x5
    x7 = 198.0*x6
    x8 = vx1*x7
    x9 = vt1*x8
    x10 = vx2*x7
    x11 = vt1*x10
    x12 = vt2*x8
    x13 = vt2*x10
    x14 = le*vt1
    x15 = EA*(xr0*xr0)
    x16 = 99.0*(x2*x2)
    x17 = 99.0*(x1*x1)
    x18 = x15*x16 - x15*x17
    x19 = vy1*x18
    x20 = -x18
    x21 = vy2*x20
    x22 = le*vt2
    x23 = -uy1 + uy2
    x24 = x23*x3
    x25 = x1*x24
    x26 = (0.5)*x25
    x27 = x3*(-ux1 + ux2) + 1.0
    x28 = x2*x27
    x29 = x26 - 0.5*x28
    x30 = x29*x5
    x31 = EA*(x1*x23*x3 - x28)
    x32 = (0.5)*x3
    x33 = x2*x24
    x34 = (0.5)*x33
    x35 = x1*x27
    x36 = -x34 - 0.5*x35
    x37 = x1*x4
    x38 = -x27
    x39 = x1*x38
    x40 = -x33 + x39
    x41 = -x34 + (0.5)*x39
    x42 = 100.0*x37
    x43 = x2*x38
    x44 = -x26 - 0.5*x43
    x45 = x33 + x35 - 1.0
    x46 = EA*x45
    x47 = x1*x32
    x48 = x25 + x43
    x49 = x46*x47 - 50.0*x48*x5
    x50 = x2*x31*x32 + x30 - x36*x37 + 50.0*x37*x40 + x41*x42 + 100.0*x44*x5 + x49
    x51 = le*x50
    x52 = vt1*vt2
    x53 = (vt1*vt1)
    x54 = (0.5)*x51
    x55 = (vt2*vt2)
    x56 = vy1*x7
    x57 = vt1*x56
    x58 = vy2*x7
    x59 = vt1*x58
    x60 = vt2*x56
    x61 = vt2*x58
    x62 = vx1*x18
    x63 = vx2*x20
    x64 = x29*x37
    x65 = -50.0*EA*x1*x3*x48 - 0.5*EA*x2*x3*x45
    x66 = -50.0*EA*x2*x3*x40 - 100.0*EA*x2*x3*x41 + x31*x47 + x36*x5 + x42*x44 + x64 + x65
    x67 = -x66
    x68 = le*x67
    x69 = (0.5)*x68
    x70 = vx1*x4
    x71 = vy1*x70
    x72 = vy2*x70
    x73 = vx2*x4
    x74 = vy1*x73
    x75 = vy2*x73
    x76 = 99.0*x6
    x77 = (0.5)*x14
    x78 = (0.25)*x33
    x79 = -0.25*x35 - x78
    x80 = 2.0*x79
    x81 = 200.0*x41
    x82 = (0.25)*x25
    x83 = -0.25*x43 - x82
    x84 = 200.0*x83
    x85 = 2.0*x30 - x37*x80 + x37*x81 + x49 + x5*x84
    x86 = vx1*x85
    x87 = -x85
    x88 = vx2*x77
    x89 = -200.0*EA*x2*x3*x41 + x37*x84 + x5*x80 + 2.0*x64 + x65
    x90 = -x89
    x91 = vy1*x77
    x92 = vy2*x77
    x93 = (0.5)*x22
    x94 = vx2*x93
    x95 = vy1*x93
    x96 = vy2*x93
    x97 = vx1*x54
    x98 = -x50
    x99 = 100.0*EA
    x100 = le*(2.0*EA*x29*x36 + EA*x44*x81 + x31*x79 + x40*x83*x99 + x46*((0.25)*x28 - x82) + x48*x99*(-0.25*x39 + x78))
    x101 = (0.5)*x100
    x102 = vt1*x97 + vt2*x97 + (vx1*vx1)*x76 - vx1*x10 + (vx2*vx2)*x76 - (vy1*vy1)*x76 - (vy2*vy2)*x76 + vy2*x56 + x100*x52 + x101*x53 + x101*x55 + x16*x71 - x16*x72 - x16*x74 + x16*x75 - x17*x71 + x17*x72 + x17*x74 - x17*x75 + x66*x92 + x66*x96 + x67*x91 + x67*x95 + x77*x86 + x86*x93 + x87*x88 + x87*x94 + x88*x98 + x89*x92 + x89*x96 + x90*x91 + x90*x95 + x94*x98
    x103 = vy1*x20
    x104 = vy2*x18
    x105 = le*x98
    x106 = (0.5)*x105
    x107 = vx1*x20
    x108 = vx2*x18
    x109 = le*x66
    x110 = (0.5)*x109
    g[0] = -x11 + x12 - x13 + x14*x19 + x14*x21 + x19*x22 + x21*x22 + x51*x52 + x53*x54 + x54*x55 + x9
    g[1] = x14*x62 + x14*x63 + x22*x62 + x22*x63 + x52*x68 + x53*x69 + x55*x69 - x57 + x59 - x60 + x61
    g[2] = x102
    g[3] = x103*x14 + x103*x22 + x104*x14 + x104*x22 + x105*x52 + x106*x53 + x106*x55 + x11 - x12 + x13 - x9
    g[4] = x107*x14 + x107*x22 + x108*x14 + x108*x22 + x109*x52 + x110*x53 + x110*x55 + x57 - x59 + x60 - x61
    g[5] = x102
    return


@njit(cache=True, error_model="numpy")
def adhesion_full_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_full."""
    if abs(math.cos(th)) * h < 0.1 * rM:
        sr0 = (1.0/(rM))
        s0 = (r0*r0*r0*r0*r0*r0)
        s1 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s2 = s0*s1
        s3 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s4 = math.cos(th)
        s5 = (s4*s4)
        s6 = (h*h)
        s7 = s5*s6
        s8 = s0*s7
        s9 = s3*s8
        s10 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s11 = (h*h*h*h)
        s12 = (s4*s4*s4*s4)
        s13 = s11*s12
        s14 = s0*s13
        s15 = s10*s14
        s16 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s17 = (h*h*h*h*h*h)
        s18 = (s4*s4*s4*s4*s4*s4)
        s19 = s17*s18
        s20 = s0*s19
        s21 = s16*s20
        s22 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s23 = (h*h*h*h*h*h*h*h)
        s24 = (s4*s4*s4*s4*s4*s4*s4*s4)
        s25 = s23*s24
        s26 = s0*s25
        s27 = s22*s26
        s28 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s29 = (h*h*h*h*h*h*h*h*h*h)
        s30 = (s4*s4*s4*s4*s4*s4*s4*s4*s4*s4)
        s31 = s29*s30
        s32 = s0*s31
        s33 = s28*s32
        s34 = (h*h*h*h*h*h*h*h*h*h*h*h)
        s35 = (s4*s4*s4*s4*s4*s4*s4*s4*s4*s4*s4*s4)
        s36 = s34*s35
        s37 = s0*s36
        s38 = (sr0*sr0*sr0)
        s39 = (sr0*sr0*sr0*sr0*sr0*sr0)
        s40 = s0*s39
        s41 = s40 - 2.0
        s42 = s41*s7
        s43 = (sr0*sr0*sr0*sr0*sr0)
        s44 = 11.0*s40 - 5.0
        s45 = s13*s44
        s46 = 143.0*s40 - 20.0
        s47 = s19*s46
        s48 = 286.0*s40 - 15.0
        s49 = s25*s48
        s50 = 221.0*s40 - 5.0
        s51 = s31*s50
        s52 = 646.0*s40 - 7.0
        s53 = s36*s52
        s54 = hamaker/math.pi
        s55 = h*s54
        s56 = s43*s55
        s57 = (sr0*sr0)
        s58 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s59 = (sr0*sr0*sr0*sr0)
        s60 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s61 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s62 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s63 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s64 = (sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0)
        s65 = math.sin(th)
        s66 = s4*s65
        s67 = s0*s65
        s68 = (s4*s4*s4)
        s69 = s11*s68
        s70 = (s4*s4*s4*s4*s4)
        s71 = s17*s70
        s72 = (s4*s4*s4*s4*s4*s4*s4)
        s73 = s23*s72
        s74 = (s4*s4*s4*s4*s4*s4*s4*s4*s4)
        s75 = s29*s74
        s76 = (s4*s4*s4*s4*s4*s4*s4*s4*s4*s4*s4)
        s77 = s34*s76
        s78 = s41*s66
        s79 = (s65*s65)
        s80 = 7680.0*s41
        s81 = s44*s57
        s82 = s46*s59
        s83 = s39*s48
        s84 = s50*s60
        s85 = s52*s61
        s86 = s7*s79
        s87 = s13*s79
        s88 = s19*s79
        s89 = s25*s79
        s90 = s31*s79
        s91 = (h*h*h)*s54
        s92 = (1.0850694444444445e-05)*s43*s91
        s93 = s6*s81
        s94 = (s65*s65*s65)
        return (-5.0*s39*s55*((8.6625)*s14*s61 + (11.171875)*s20*s58 + (10.799479166666666)*s26*s62 + (8.546484375)*s32*s64 + (5.83544921875)*s37*s63 + (0.046875)*s39*s47 + s41 + (1.25)*s42*s57 + (0.35)*s45*s59 + (0.028645833333333332)*s49*s60 + (0.035546875)*s51*s61 + (0.009765625)*s53*s58 + (4.25)*s60*s8) + s56*(-0.28125*s1*s47 - 0.35546875*s10*s51 - 109.725*s15 - 0.1171875*s16*s53 - 6.0*s2 - 174.28125*s21 - 200.34895833333334*s27 - 0.22916666666666666*s3*s49 - 183.87890625*s33 - 142.8896484375*s37*(sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0*sr0) - 2.5*s38*s42 - 1.4*s43*s45 - 41.5*s9), s56*(-8.5*s0*s6*s60*s66 - 0.28125*s39*s46*s65*s71 - 1.4*s44*s59*s65*s69 - 0.22916666666666666*s48*s60*s65*s73 - 0.35546875*s50*s61*s65*s75 - 0.1171875*s52*s58*s65*s77 - 2.5*s57*s6*s78 - 67.03125*s58*s67*s71 - 34.65*s61*s67*s69 - 86.39583333333333*s62*s67*s73 - 70.025390625*s63*s67*s77 - 85.46484375*s64*s67*s75), -5.425347222222222e-05*s39*s91*(-288.0*s11*s18*s82 - 2304.0*s12*s6*s81 - 160.0*s17*s24*s83 - 180.0*s23*s30*s84 - 45.0*s29*s35*s85 - s5*s80 + s79*s80 + 6912.0*s81*s86 + 1440.0*s82*s87 + 1120.0*s83*s88 + 1620.0*s84*s89 + 495.0*s85*s90) + s92*(46080.0*s0*s1*s5 + 247104.0*s0*s10*s11*s18 + 152064.0*s0*s12*s3*s6 + 274560.0*s0*s16*s17*s24 + 238680.0*s0*s22*s23*s30 + 174420.0*s0*s28*s29*s35 + 960.0*s1*s17*s24*s48 - 6720.0*s1*s48*s88 + 450.0*s10*s29*s35*s52 - 4950.0*s10*s52*s90 + 1152.0*s11*s18*s43*s46 + 4608.0*s12*s38*s44*s6 - 1235520.0*s15*s79 - 46080.0*s2*s79 - 1921920.0*s21*s79 + 1440.0*s23*s3*s30*s50 - 2148120.0*s27*s79 - 12960.0*s3*s50*s89 - 1918620.0*s33*s79 - 13824.0*s38*s44*s86 - 5760.0*s43*s46*s87 - 456192.0*s79*s9), s92*(4608.0*s11*s65*s70*s82 + 3520.0*s17*s65*s72*s83 + 5040.0*s23*s65*s74*s84 + 1530.0*s29*s65*s76*s85 - 13824.0*s4*s93*s94 + 23040.0*s65*s68*s93 - 5760.0*s69*s82*s94 - 6720.0*s71*s83*s94 - 12960.0*s73*s84*s94 - 4950.0*s75*s85*s94 + 30720.0*s78))
    x0 = 2.0*rM
    x1 = math.cos(th)
    xr0 = (1.0/(x1))
    x2 = h*x1
    x3 = -x0 + x2
    xr1 = (1.0/(x3))
    x4 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x5 = (r0*r0*r0*r0*r0*r0)
    x6 = 768.0*x5
    x7 = x0 + x2
    xr3 = (1.0/(x7))
    x8 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x9 = 64.0*x5
    x10 = x9*(xr1*xr1*xr1*xr1*xr1*xr1)
    x11 = x10 - 5.0
    x12 = x11*(xr1*xr1*xr1*xr1*xr1)
    x13 = (xr3*xr3*xr3*xr3*xr3*xr3)
    x14 = x13*x9
    x15 = x14 - 5.0
    x16 = x15*(xr3*xr3*xr3*xr3*xr3)
    x17 = xr0
    x18 = hamaker/math.pi
    x19 = x17*x18
    x20 = (1.6)*x19
    x21 = (xr3*xr3*xr3*xr3)
    x22 = (xr1*xr1*xr1*xr1)
    x23 = math.sin(th)
    x24 = (xr0*xr0)
    x25 = x18*x23*x24
    x26 = h*x23
    x27 = x26*x5
    x28 = 384.0*x27
    x29 = 4.0*x23
    x30 = h*x29
    x31 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x32 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x33 = x10 - 15.0
    x34 = 6.0*x22
    x35 = x14 - 15.0
    x36 = 6.0*x21
    x37 = (x23*x23)
    x38 = h*x37
    x39 = 4.0*x17*x38
    x40 = 2.0*x24*x37 + 1.0
    x41 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x42 = 192.0*x5
    x43 = -x3
    xr2 = (1.0/(x43))
    x44 = (xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2)
    x45 = (xr3*xr3*xr3)
    x46 = 16.0*x5
    x47 = x13*x46 - 15.0
    x48 = x45*x47
    x49 = x46*(xr2*xr2*xr2*xr2*xr2*xr2) - 15.0
    x50 = x49*(xr2*xr2*xr2)
    x51 = (xr1*xr1*xr1)
    x52 = (xr1*xr1)
    x53 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x54 = x1*x6
    x55 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x56 = x38*x5
    x57 = 8064.0*x56
    x58 = (xr3*xr3)
    x59 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x60 = (xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)
    x61 = -15.0*x1
    x62 = xr1
    x63 = 45.0*x38
    x64 = 576.0*x56
    x65 = x1*x10 + x53*x64 + x61 - x62*x63
    x66 = xr3
    x67 = x1*x14 + x59*x64 + x61 - x63*x66
    x68 = 2.0*h
    x69 = (0.022222222222222223)*x19
    x70 = -x33*x51 + x35*x45
    x71 = -x47*x58 + x49*(xr2*xr2)
    x72 = (x23*x23*x23)
    x73 = 4.0*x72
    x74 = 3.0*x26
    x75 = x22*x74
    x76 = x21*x74
    x77 = 96.0*x27
    x78 = x23*x68
    x79 = 15.0*x23
    x80 = x2*x23
    x81 = 90.0*x80
    x82 = (h*h)*x72
    x83 = 45.0*x82
    x84 = 1536.0*x5*x80
    x85 = 4032.0*x5*x82
    return (-x20*(-8.0*x12 - 8.0*x16 - x4*x6 - x6*x8), -x20*(-x12*x30 + x16*x30 - x28*x4 + x28*x8) - 1.6*x25*(-x11*x22 + x15*x21), x69*(-x39*(-x31*x6 - x32*x6 - x33*x34 - x35*x36) + x40*(x41*x42 - x42*x44 + 4.0*x48 - 4.0*x50) - x68*(-x34*x65 - x36*x67 + x45*(90.0*h*x37*x58 - x54*x59 - x57*x60) - x51*(-90.0*x38*x52 + x53*x54 + x55*x57))), (0.022222222222222223)*x25*(-x39*x70 + x40*x71 - x68*(x45*x67 - x51*x65)) + x69*(-h*x24*x70*x73 - 8.0*x26*x70 - x39*(-x28*x31 + x28*x32 - x33*x75 + x35*x76) + x40*(-x41*x77 - x44*x77 - x48*x78 - x50*x78) - x68*(x45*(-x14*x23 - x58*x83 + x59*x84 + x60*x85 - x66*x81 + x79) - x51*(-x10*x23 - x52*x83 + x53*x84 + x55*x85 - x62*x81 + x79) - x65*x75 + x67*x76) + x71*(x17*x29 + x73*(xr0*xr0*xr0))))


@njit(cache=True, error_model="numpy")
def adhesion_thick_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_thick."""
    x0 = (r0*r0*r0*r0*r0*r0)
    x1 = math.cos(th)
    xr0 = (1.0/(x1))
    x2 = h*x1
    x3 = -2.0*rM + x2
    xr1 = (1.0/(x3))
    x4 = xr0
    x5 = hamaker/math.pi
    x6 = x4*x5
    x7 = x0*x6*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x8 = x0*(xr1*xr1*xr1*xr1*xr1*xr1)
    x9 = (12.8)*x8 - 1.0
    x10 = x6*x9*(xr1*xr1*xr1*xr1*xr1)
    x11 = math.sin(th)
    x12 = h*x11
    x13 = (xr0*xr0)
    x14 = x11*x13*x5
    x15 = (x11*x11)
    x16 = 2.0*x13*x15 + 1.0
    x17 = 16.0*x8 - 15.0
    x18 = xr1
    x19 = h*x15
    x20 = x18*x19
    x21 = 64.0*x8
    x22 = x21 - 15.0
    x23 = 4.0*x4
    x24 = x22*x23
    x25 = x0*(xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x26 = x1*x21 - 15.0*x1 + 576.0*x19*x25 - 45.0*x20
    x27 = h*x18
    x28 = 2.0*x27
    x29 = x16*x17 + x20*x24 + x26*x28
    x30 = x29*x6*(xr1*xr1*xr1)
    x31 = x0*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x32 = x19*x31
    x33 = x16*x25
    x34 = (xr1*xr1)
    x35 = x19*x34
    x36 = 8.0*x22
    x37 = x26*x34
    x38 = (0.022222222222222223)*x34
    x39 = x38*x6
    x40 = (x11*x11*x11)
    x41 = (h*h)
    x42 = x40*x41
    x43 = x31*x42
    x44 = 4.0*x40
    x45 = x34*x42
    x46 = x11*x2
    return (64.0*x10 + (1228.8)*x7, 32.0*x10*x12 + (614.4)*x12*x7 + 8.0*x14*x9*(xr1*xr1*xr1*xr1), (0.08888888888888889)*x30 + x39*(4.0*h*x37 + x28*(768.0*x1*x25 + 8064.0*x32 - 90.0*x35) + 3072.0*x32*x4 + 192.0*x33 + x35*x36*x4), (0.044444444444444446)*x12*x30 + x14*x29*x38 + x39*(x11*x27*x36 + 2.0*x11*x37*x41 + 96.0*x12*x33 + x13*x22*x27*x44 + x17*(x11*x23 + x44*(xr0*xr0*xr0)) + x24*x45 + x28*(-x11*x21 + 15.0*x11 - 90.0*x18*x46 + 1536.0*x25*x46 + 4032.0*x43 - 45.0*x45) + 1536.0*x4*x43))


@njit(cache=True, error_model="numpy")
def adhesion_flat_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_flat."""
    x0 = 2.0*rM
    x1 = h - x0
    xr0 = (1.0/(x1))
    x2 = (r0*r0*r0*r0*r0*r0)
    x3 = 768.0*x2
    x4 = h + x0
    xr1 = (1.0/(x4))
    x5 = 64.0*x2
    return ((1.6)*hamaker*(x3*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) + x3*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) + 8.0*(xr0*xr0*xr0*xr0*xr0)*(x5*(xr0*xr0*xr0*xr0*xr0*xr0) - 5.0) + 8.0*(xr1*xr1*xr1*xr1*xr1)*(x5*(xr1*xr1*xr1*xr1*xr1*xr1) - 5.0))/math.pi, 0.0, 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_flat_thick_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_flat_thick."""
    x0 = (r0*r0*r0*r0*r0*r0)
    x1 = h - 2.0*rM
    xr0 = (1.0/(x1))
    x2 = hamaker/math.pi
    return ((1228.8)*x0*x2*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) + 64.0*x2*(xr0*xr0*xr0*xr0*xr0)*((12.8)*x0*(xr0*xr0*xr0*xr0*xr0*xr0) - 1.0), 0.0, 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def adhesion_cos_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_cos."""
    x0 = math.cos(th)
    xr0 = (1.0/(x0))
    x1 = xr0
    x2 = 2.0*rM
    x3 = h - x2
    xr2 = (1.0/(x3))
    x4 = (r0*r0*r0*r0*r0*r0)
    x5 = 768.0*x4
    x6 = h + x2
    xr3 = (1.0/(x6))
    x7 = 64.0*x4
    x8 = x7*(xr2*xr2*xr2*xr2*xr2*xr2) - 5.0
    x9 = (xr3*xr3*xr3*xr3*xr3*xr3)
    x10 = x7*x9 - 5.0
    x11 = hamaker/math.pi
    x12 = (1.6)*x11
    x13 = (xr0*xr0)
    x14 = math.sin(th)
    x15 = x13*x14
    x16 = 2.0*x13*(x14*x14) + 1.0
    x17 = -x3
    xr1 = (1.0/(x17))
    x18 = 16.0*x4
    x19 = x18*x9 - 15.0
    x20 = x18*(xr1*xr1*xr1*xr1*xr1*xr1) - 15.0
    x21 = (0.022222222222222223)*x1*x11
    x22 = x19*(xr3*xr3) - x20*(xr1*xr1)
    return (-x1*x12*(-8.0*x10*(xr3*xr3*xr3*xr3*xr3) - x5*(xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2*xr2) - x5*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3) - 8.0*x8*(xr2*xr2*xr2*xr2*xr2)), -x12*x15*(x10*(xr3*xr3*xr3*xr3) - x8*(xr2*xr2*xr2*xr2)), -x16*x21*(-4.0*x19*(xr3*xr3*xr3) + 4.0*x20*(xr1*xr1*xr1) + 192.0*x4*(xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1) - 192.0*x4*(xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3*xr3)), -0.022222222222222223*x11*x15*x16*x22 - x21*x22*(4.0*x1*x14 + 4.0*(x14*x14*x14)*(xr0*xr0*xr0)))


@njit(cache=True, error_model="numpy")
def adhesion_cos_thick_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_cos_thick."""
    x0 = h - 2.0*rM
    xr0 = (1.0/(x0))
    x1 = (r0*r0*r0*r0*r0*r0)
    x2 = math.cos(th)
    xr1 = (1.0/(x2))
    x3 = xr1
    x4 = hamaker/math.pi
    x5 = x3*x4
    x6 = x1*x5
    x7 = x1*(xr0*xr0*xr0*xr0*xr0*xr0)
    x8 = (12.8)*x7 - 1.0
    x9 = (xr1*xr1)
    x10 = math.sin(th)
    x11 = x10*x4*x9
    x12 = 2.0*(x10*x10)*x9 + 1.0
    x13 = 16.0*x7 - 15.0
    x14 = x13*x5
    x15 = (0.022222222222222223)*(xr0*xr0)
    return (64.0*x5*x8*(xr0*xr0*xr0*xr0*xr0) + (1228.8)*x6*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0), 8.0*x11*x8*(xr0*xr0*xr0*xr0), (0.08888888888888889)*x12*x14*(xr0*xr0*xr0) + (4.266666666666667)*x12*x6*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0), x11*x12*x13*x15 + x14*x15*(4.0*(x10*x10*x10)*(xr1*xr1*xr1) + 4.0*x10*x3))


@njit(cache=True, error_model="numpy")
def adhesion_moment_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_moment."""
    x0 = 2.0*rM
    x1 = math.cos(th)
    x2 = h*x1
    x3 = -x0 + x2
    xr0 = (1.0/(x3))
    x4 = (xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x5 = (r0*r0*r0*r0*r0*r0)
    x6 = 768.0*x5
    x7 = x0 + x2
    xr1 = (1.0/(x7))
    x8 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x9 = (xr0*xr0*xr0*xr0*xr0)
    x10 = 64.0*x5
    x11 = x10*(xr0*xr0*xr0*xr0*xr0*xr0)
    x12 = x11 - 5.0
    x13 = x10*(xr1*xr1*xr1*xr1*xr1*xr1)
    x14 = (xr1*xr1*xr1*xr1*xr1)*(x13 - 5.0)
    x15 = hamaker/math.pi
    x16 = (1.6)*x15
    x17 = math.sin(th)
    x18 = h*x17
    x19 = (xr0*xr0*xr0)
    x20 = (xr0*xr0)
    x21 = (x17*x17)
    x22 = h*x21
    x23 = (xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x24 = x1*x6
    x25 = (xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x26 = x22*x5
    x27 = 8064.0*x26
    x28 = (xr1*xr1*xr1)
    x29 = (xr1*xr1)
    x30 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x31 = (xr1*xr1*xr1*xr1*xr1*xr1*xr1*xr1)
    x32 = (xr0*xr0*xr0*xr0)
    x33 = -15.0*x1
    x34 = xr0
    x35 = 45.0*x22
    x36 = 576.0*x26
    x37 = x1*x11 + x23*x36 + x33 - x34*x35
    x38 = xr1
    x39 = (xr1*xr1*xr1*xr1)*(x1*x13 + x30*x36 + x33 - x35*x38)
    x40 = (0.044444444444444446)*h*x15
    x41 = 15.0*x17
    x42 = x17*x2
    x43 = 90.0*x42
    x44 = (h*h)*(x17*x17*x17)
    x45 = 45.0*x44
    x46 = 1536.0*x42*x5
    x47 = 4032.0*x44*x5
    return (x16*(8.0*x12*x9 + 8.0*x14 + x4*x6 + x6*x8), x16*(4.0*h*x12*x17*x9 + 384.0*h*x17*x4*x5 - 4.0*x14*x18 - 384.0*x18*x5*x8), x40*(x19*(-90.0*x20*x22 + x23*x24 + x25*x27) - x28*(90.0*h*x21*x29 - x24*x30 - x27*x31) + 6.0*x32*x37 + 6.0*x39), x40*(3.0*h*x17*x32*x37 - 3.0*x18*x39 + x19*(-x11*x17 - x20*x45 + x23*x46 + x25*x47 - x34*x43 + x41) - x28*(-x13*x17 - x29*x45 + x30*x46 + x31*x47 - x38*x43 + x41)))


@njit(cache=True, error_model="numpy")
def adhesion_moment_thick_third(rM, th, hamaker, r0, h):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for adhesion_moment_thick."""
    x0 = (r0*r0*r0*r0*r0*r0)
    x1 = math.cos(th)
    x2 = h*x1
    x3 = -2.0*rM + x2
    xr0 = (1.0/(x3))
    x4 = hamaker/math.pi
    x5 = x0*x4*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x6 = x0*(xr0*xr0*xr0*xr0*xr0*xr0)
    x7 = x4*(xr0*xr0*xr0*xr0*xr0)*((12.8)*x6 - 1.0)
    x8 = math.sin(th)
    x9 = h*x8
    x10 = (xr0*xr0)
    x11 = h*(x8*x8)
    x12 = x0*(xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x13 = x0*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0)
    x14 = h*x4
    x15 = (0.044444444444444446)*x14*(xr0*xr0*xr0)
    x16 = xr0
    x17 = 64.0*x6
    x18 = (xr0*xr0*xr0*xr0)*(x1*x17 - 15.0*x1 + 576.0*x11*x12 - 45.0*x11*x16)
    x19 = (h*h)
    x20 = x2*x8
    x21 = x19*(x8*x8*x8)
    return ((1228.8)*x5 + 64.0*x7, (614.4)*x5*x9 + 32.0*x7*x9, (0.26666666666666666)*x14*x18 + x15*(768.0*x1*x12 - 90.0*x10*x11 + 8064.0*x11*x13), x15*(-45.0*x10*x21 + 1536.0*x12*x20 + 4032.0*x13*x21 - 90.0*x16*x20 - x17*x8 + 15.0*x8) + (0.13333333333333333)*x18*x19*x4*x8)


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_full(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_full
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_full_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_flat(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_flat
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_flat_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_flat_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_flat_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_flat_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_cos(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_cos
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_cos_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_cos_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_cos_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_cos_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_moment(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_moment
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_moment_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_reissner_adhesion_moment_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the reissner beam with adhesion_moment_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_reissner_dtangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_moment_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_full(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_full
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_full_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_flat(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_flat
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_flat_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_flat_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_flat_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_flat_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_cos(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_cos
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_cos_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_cos_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_cos_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_cos_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_moment(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_moment
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_moment_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok


@njit(cache=True, error_model="numpy")
def dtangent_rigid_adhesion_moment_thick(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the rigid beam with adhesion_moment_thick
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rigid_dtangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5], ge)
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = adhesion_moment_thick_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok
