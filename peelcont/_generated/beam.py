# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/beam.py.
# source sha256 symbolic/beam.py: a234d5b085cc0fbd4ffe433dbd53c80e513d10dec659c7aa5da44542eb2a211a
# source sha256 symbolic/codegen.py: bb25667efe0e419f3d1a7e33155cdc1113c2de2757ff0c6eeaa210ed1264aea9
# Edit symbolic/beam.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/beam.py (see its docstring)."""

import math

from numba import njit

__all__ = ["beam_reissner_energy", "beam_reissner_residual", "beam_reissner_tangent", "beam_reissner_residual_tangent", "beam_rigid_energy", "beam_rigid_residual", "beam_rigid_tangent", "beam_rigid_residual_tangent"]


@njit(cache=True, error_model="numpy")
def beam_reissner_energy(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2):
    """Energy (S2) of one shear-flexible (Reissner) element [nJ/m]."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.sin(x0)
    x2 = (1.0/(le))
    x3 = x2*(-uy1 + uy2)
    x4 = math.cos(x0)
    x5 = x2*(-ux1 + ux2) + 1.0
    return (0.5)*le*(EA*((x1*x3 + x4*x5 - 1.0)*(x1*x3 + x4*x5 - 1.0)) + EI*((-t1 + t2)*(-t1 + t2))/(le*le) + GA*((-x1*x5 + x3*x4)*(-x1*x5 + x3*x4)))


@njit(cache=True, error_model="numpy")
def beam_reissner_residual(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, r):
    """Residual ∂Π_e/∂q (6) of one shear-flexible (Reissner) element, written into r."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = math.sin(x0)
    x3 = (1.0/(le))
    x4 = -uy1 + uy2
    x5 = x3*x4
    x6 = x2*x5
    x7 = x3*(-ux1 + ux2) + 1.0
    x8 = EA*(x1*x7 + x6 - 1.0)
    x9 = 2.0*x3
    x10 = x8*x9
    x11 = -x7
    x12 = x1*x5 + x11*x2
    x13 = -2.0*GA*x12*x2*x3 + x1*x10
    x14 = (0.5)*le
    x15 = GA*x12
    x16 = x1*x15*x9 + x10*x2
    x17 = 2.0*t1 - 2.0*t2
    x18 = EI/(le*le)
    x19 = x15*(x1*x11 - x6) + x8*(x1*x3*x4 - x2*x7)
    r[0] = -x13*x14
    r[1] = -x14*x16
    r[2] = x14*(x17*x18 + x19)
    r[3] = x13*x14
    r[4] = x14*x16
    r[5] = x14*(-x17*x18 + x19)
    return


@njit(cache=True, error_model="numpy")
def beam_reissner_tangent(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, k):
    """Tangent ∂²Π_e/∂q² (6×6 row-major) of one shear-flexible (Reissner) element, into k."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (x1*x1)
    x3 = 2.0/(le*le)
    x4 = EA*x3
    x5 = math.sin(x0)
    x6 = (x5*x5)
    x7 = GA*x3
    x8 = x2*x4 + x6*x7
    x9 = (0.5)*le
    x10 = x8*x9
    x11 = x1*x5
    x12 = x11*x4 - x11*x7
    x13 = x12*x9
    x14 = (1.0/(le))
    x15 = x1*x14
    x16 = 2.0*x15
    x17 = -uy1 + uy2
    x18 = x14*x17
    x19 = x1*x18
    x20 = (0.5)*x19
    x21 = x14*(-ux1 + ux2) + 1.0
    x22 = x21*x5
    x23 = x20 - 0.5*x22
    x24 = EA*x23
    x25 = x14*x5
    x26 = 2.0*x25
    x27 = x18*x5
    x28 = (0.5)*x27
    x29 = -x21
    x30 = x1*x29
    x31 = -x28 + (0.5)*x30
    x32 = GA*x31
    x33 = x1*x21
    x34 = EA*(x27 + x33 - 1.0)
    x35 = x29*x5
    x36 = x19 + x35
    x37 = GA*x36
    x38 = x15*x37 + x25*x34
    x39 = -x16*x24 + x26*x32 + x38
    x40 = x39*x9
    x41 = -x8*x9
    x42 = -x12*x9
    x43 = x2*x7 + x4*x6
    x44 = x43*x9
    x45 = -GA*x14*x36*x5 + x15*x34
    x46 = x16*x32 + x24*x26 + x45
    x47 = -x46*x9
    x48 = -x43*x9
    x49 = GA*(-x27 + x30)
    x50 = EA*(x1*x14*x17 - x22)
    x51 = -x15*x50 + x25*x49 + x38
    x52 = x51*x9
    x53 = x15*x49 + x25*x50 + x45
    x54 = -x53*x9
    x55 = EI*x3
    x56 = x23*x50 + x31*x49 + x34*(-x28 - 0.5*x33) + x37*(-x20 - 0.5*x35)
    x57 = x9*(x55 + x56)
    x58 = -x51*x9
    x59 = x53*x9
    x60 = x9*(-x55 + x56)
    x61 = -x39*x9
    x62 = x46*x9
    k[0] = x10
    k[1] = x13
    k[2] = x40
    k[3] = x41
    k[4] = x42
    k[5] = x40
    k[6] = x13
    k[7] = x44
    k[8] = x47
    k[9] = x42
    k[10] = x48
    k[11] = x47
    k[12] = x52
    k[13] = x54
    k[14] = x57
    k[15] = x58
    k[16] = x59
    k[17] = x60
    k[18] = x41
    k[19] = x42
    k[20] = x61
    k[21] = x10
    k[22] = x13
    k[23] = x61
    k[24] = x42
    k[25] = x48
    k[26] = x62
    k[27] = x13
    k[28] = x44
    k[29] = x62
    k[30] = x52
    k[31] = x54
    k[32] = x60
    k[33] = x58
    k[34] = x59
    k[35] = x57
    return


@njit(cache=True, error_model="numpy")
def beam_reissner_residual_tangent(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, r, k):
    """Residual (into r, 6) and tangent (into k, 36) of one shear-flexible (Reissner) element."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.sin(x0)
    x2 = (1.0/(le))
    x3 = -uy1 + uy2
    x4 = x2*x3
    x5 = x1*x4
    x6 = math.cos(x0)
    x7 = x2*(-ux1 + ux2) + 1.0
    x8 = x6*x7
    x9 = x5 + x8 - 1.0
    x10 = EA*x9
    x11 = x2*x6
    x12 = x10*x11
    x13 = x4*x6
    x14 = -x7
    x15 = x1*x14
    x16 = x13 + x15
    x17 = -2.0*GA*x1*x16*x2 + 2.0*x12
    x18 = (0.5)*le
    x19 = x1*x2
    x20 = x10*x19
    x21 = GA*x16
    x22 = x11*x21
    x23 = 2.0*x20 + 2.0*x22
    x24 = 2.0*t1 - 2.0*t2
    x25 = (1.0/(le*le))
    x26 = EI*x25
    x27 = x1*x7
    x28 = EA*(x2*x3*x6 - x27)
    x29 = x14*x6
    x30 = GA*(x29 - x5)
    x31 = x16*x30 + x28*x9
    x32 = (x6*x6)
    x33 = 2.0*x25
    x34 = EA*x33
    x35 = (x1*x1)
    x36 = GA*x33
    x37 = x32*x34 + x35*x36
    x38 = x18*x37
    x39 = x1*x6
    x40 = x34*x39 - x36*x39
    x41 = x18*x40
    x42 = 2.0*x11
    x43 = (0.5)*x13
    x44 = -0.5*x27 + x43
    x45 = EA*x44
    x46 = 2.0*x19
    x47 = (0.5)*x5
    x48 = (0.5)*x29 - x47
    x49 = GA*x48
    x50 = x20 + x22
    x51 = -x42*x45 + x46*x49 + x50
    x52 = x18*x51
    x53 = -x18*x37
    x54 = -x18*x40
    x55 = x32*x36 + x34*x35
    x56 = x18*x55
    x57 = -GA*x1*x16*x2 + x12
    x58 = x42*x49 + x45*x46 + x57
    x59 = -x18*x58
    x60 = -x18*x55
    x61 = -x11*x28 + x19*x30 + x50
    x62 = x18*x61
    x63 = x11*x30 + x19*x28 + x57
    x64 = -x18*x63
    x65 = 2.0*x26
    x66 = x10*(-x47 - 0.5*x8) + x21*(-0.5*x15 - x43) + x28*x44 + x30*x48
    x67 = x18*(x65 + x66)
    x68 = -x18*x61
    x69 = x18*x63
    x70 = x18*(-x65 + x66)
    x71 = -x18*x51
    x72 = x18*x58
    r[0] = -x17*x18
    r[1] = -x18*x23
    r[2] = x18*(x24*x26 + x31)
    r[3] = x17*x18
    r[4] = x18*x23
    r[5] = x18*(-x24*x26 + x31)
    k[0] = x38
    k[1] = x41
    k[2] = x52
    k[3] = x53
    k[4] = x54
    k[5] = x52
    k[6] = x41
    k[7] = x56
    k[8] = x59
    k[9] = x54
    k[10] = x60
    k[11] = x59
    k[12] = x62
    k[13] = x64
    k[14] = x67
    k[15] = x68
    k[16] = x69
    k[17] = x70
    k[18] = x53
    k[19] = x54
    k[20] = x71
    k[21] = x38
    k[22] = x41
    k[23] = x71
    k[24] = x54
    k[25] = x60
    k[26] = x72
    k[27] = x41
    k[28] = x56
    k[29] = x72
    k[30] = x62
    k[31] = x64
    k[32] = x70
    k[33] = x68
    k[34] = x69
    k[35] = x67
    return


@njit(cache=True, error_model="numpy")
def beam_rigid_energy(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2):
    """Energy (S2) of one shear-rigid (penalty) element [nJ/m]."""
    x0 = EI/(le*le)
    x1 = (0.5)*t1 + (0.5)*t2
    x2 = math.sin(x1)
    x3 = (1.0/(le))
    x4 = x3*(-uy1 + uy2)
    x5 = math.cos(x1)
    x6 = x3*(-ux1 + ux2) + 1.0
    return (0.5)*le*(EA*((x2*x4 + x5*x6 - 1.0)*(x2*x4 + x5*x6 - 1.0)) + x0*((-t1 + t2)*(-t1 + t2)) + 1000.0*x0*((-x2*x6 + x4*x5)*(-x2*x6 + x4*x5)))


@njit(cache=True, error_model="numpy")
def beam_rigid_residual(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, r):
    """Residual ∂Π_e/∂q (6) of one shear-rigid (penalty) element, written into r."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (1.0/(le))
    x3 = math.sin(x0)
    x4 = -uy1 + uy2
    x5 = x2*x4
    x6 = x3*x5
    x7 = x2*(-ux1 + ux2) + 1.0
    x8 = EA*(x1*x7 + x6 - 1.0)
    x9 = 2.0*x2*x8
    x10 = (1.0/(le*le*le))
    x11 = -x7
    x12 = x1*x5 + x11*x3
    x13 = -2000.0*EI*x10*x12*x3 + x1*x9
    x14 = (0.5)*le
    x15 = 2000.0*EI*x1*x10*x12 + x3*x9
    x16 = 2.0*t1 - 2.0*t2
    x17 = EI/(le*le)
    x18 = 1000.0*x12*x17*(x1*x11 - x6) + x8*(x1*x2*x4 - x3*x7)
    r[0] = -x13*x14
    r[1] = -x14*x15
    r[2] = x14*(x16*x17 + x18)
    r[3] = x13*x14
    r[4] = x14*x15
    r[5] = x14*(-x16*x17 + x18)
    return


@njit(cache=True, error_model="numpy")
def beam_rigid_tangent(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, k):
    """Tangent ∂²Π_e/∂q² (6×6 row-major) of one shear-rigid (penalty) element, into k."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (x1*x1)
    x3 = (1.0/(le*le))
    x4 = 2.0*x3
    x5 = EA*x4
    x6 = math.sin(x0)
    x7 = (x6*x6)
    x8 = 2000.0*EI
    x9 = x8/(le*le*le*le)
    x10 = x2*x5 + x7*x9
    x11 = (0.5)*le
    x12 = x10*x11
    x13 = x1*x6
    x14 = x13*x5 - x13*x9
    x15 = x11*x14
    x16 = (1.0/(le))
    x17 = -uy1 + uy2
    x18 = x16*x17
    x19 = x1*x18
    x20 = (0.5)*x19
    x21 = x16*(-ux1 + ux2) + 1.0
    x22 = x21*x6
    x23 = x20 - 0.5*x22
    x24 = 2.0*EA*x16*x23
    x25 = x18*x6
    x26 = (0.5)*x25
    x27 = -x21
    x28 = x1*x27
    x29 = -x26 + (0.5)*x28
    x30 = x29*x8
    x31 = (1.0/(le*le*le))
    x32 = x31*x6
    x33 = x1*x21
    x34 = EA*(x25 + x33 - 1.0)
    x35 = x16*x34
    x36 = x1*x31
    x37 = x27*x6
    x38 = x19 + x37
    x39 = 1000.0*EI
    x40 = x38*x39
    x41 = x35*x6 + x36*x40
    x42 = -x1*x24 + x30*x32 + x41
    x43 = x11*x42
    x44 = -x10*x11
    x45 = -x11*x14
    x46 = x2*x9 + x5*x7
    x47 = x11*x46
    x48 = -1000.0*EI*x31*x38*x6 + x1*x35
    x49 = x24*x6 + x30*x36 + x48
    x50 = -x11*x49
    x51 = -x11*x46
    x52 = EA*(x1*x16*x17 - x22)
    x53 = x16*x52
    x54 = x39*(-x25 + x28)
    x55 = -x1*x53 + x32*x54 + x41
    x56 = x11*x55
    x57 = x36*x54 + x48 + x53*x6
    x58 = -x11*x57
    x59 = EI*x4
    x60 = x23*x52 + x29*x3*x54 + x3*x40*(-x20 - 0.5*x37) + x34*(-x26 - 0.5*x33)
    x61 = x11*(x59 + x60)
    x62 = -x11*x55
    x63 = x11*x57
    x64 = x11*(-x59 + x60)
    x65 = -x11*x42
    x66 = x11*x49
    k[0] = x12
    k[1] = x15
    k[2] = x43
    k[3] = x44
    k[4] = x45
    k[5] = x43
    k[6] = x15
    k[7] = x47
    k[8] = x50
    k[9] = x45
    k[10] = x51
    k[11] = x50
    k[12] = x56
    k[13] = x58
    k[14] = x61
    k[15] = x62
    k[16] = x63
    k[17] = x64
    k[18] = x44
    k[19] = x45
    k[20] = x65
    k[21] = x12
    k[22] = x15
    k[23] = x65
    k[24] = x45
    k[25] = x51
    k[26] = x66
    k[27] = x15
    k[28] = x47
    k[29] = x66
    k[30] = x56
    k[31] = x58
    k[32] = x64
    k[33] = x62
    k[34] = x63
    k[35] = x61
    return


@njit(cache=True, error_model="numpy")
def beam_rigid_residual_tangent(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, r, k):
    """Residual (into r, 6) and tangent (into k, 36) of one shear-rigid (penalty) element."""
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (1.0/(le))
    x3 = math.sin(x0)
    x4 = -uy1 + uy2
    x5 = x2*x4
    x6 = x3*x5
    x7 = x2*(-ux1 + ux2) + 1.0
    x8 = x1*x7
    x9 = x6 + x8 - 1.0
    x10 = EA*x9
    x11 = x10*x2
    x12 = x1*x11
    x13 = (1.0/(le*le*le))
    x14 = x1*x5
    x15 = -x7
    x16 = x15*x3
    x17 = x14 + x16
    x18 = -2000.0*EI*x13*x17*x3 + 2.0*x12
    x19 = (0.5)*le
    x20 = x11*x3
    x21 = 2000.0*EI
    x22 = x13*x17
    x23 = x1*x21*x22 + 2.0*x20
    x24 = 2.0*t1 - 2.0*t2
    x25 = (1.0/(le*le))
    x26 = EI*x25
    x27 = x3*x7
    x28 = EA*(x1*x2*x4 - x27)
    x29 = x1*x15
    x30 = 1000.0*x29 - 1000.0*x6
    x31 = x26*x30
    x32 = x17*x31 + x28*x9
    x33 = (x1*x1)
    x34 = 2.0*EA
    x35 = x25*x34
    x36 = (x3*x3)
    x37 = x21/(le*le*le*le)
    x38 = x33*x35 + x36*x37
    x39 = x19*x38
    x40 = x1*x3
    x41 = x35*x40 - x37*x40
    x42 = x19*x41
    x43 = (0.5)*x14
    x44 = -0.5*x27 + x43
    x45 = x2*x34*x44
    x46 = x13*x3
    x47 = (0.5)*x6
    x48 = (0.5)*x29 - x47
    x49 = x21*x48
    x50 = EI*x1
    x51 = x20 + 1000.0*x22*x50
    x52 = -x1*x45 + x46*x49 + x51
    x53 = x19*x52
    x54 = -x19*x38
    x55 = -x19*x41
    x56 = x33*x37 + x35*x36
    x57 = x19*x56
    x58 = -1000.0*EI*x13*x17*x3 + x12
    x59 = x1*x13*x49 + x3*x45 + x58
    x60 = -x19*x59
    x61 = -x19*x56
    x62 = x2*x28
    x63 = EI*x30*x46 - x1*x62 + x51
    x64 = x19*x63
    x65 = x13*x30*x50 + x3*x62 + x58
    x66 = -x19*x65
    x67 = 2.0*x26
    x68 = x10*(-x47 - 0.5*x8) + 1000.0*x17*x26*(-0.5*x16 - x43) + x28*x44 + x31*x48
    x69 = x19*(x67 + x68)
    x70 = -x19*x63
    x71 = x19*x65
    x72 = x19*(-x67 + x68)
    x73 = -x19*x52
    x74 = x19*x59
    r[0] = -x18*x19
    r[1] = -x19*x23
    r[2] = x19*(x24*x26 + x32)
    r[3] = x18*x19
    r[4] = x19*x23
    r[5] = x19*(-x24*x26 + x32)
    k[0] = x39
    k[1] = x42
    k[2] = x53
    k[3] = x54
    k[4] = x55
    k[5] = x53
    k[6] = x42
    k[7] = x57
    k[8] = x60
    k[9] = x55
    k[10] = x61
    k[11] = x60
    k[12] = x64
    k[13] = x66
    k[14] = x69
    k[15] = x70
    k[16] = x71
    k[17] = x72
    k[18] = x54
    k[19] = x55
    k[20] = x73
    k[21] = x39
    k[22] = x42
    k[23] = x73
    k[24] = x55
    k[25] = x61
    k[26] = x74
    k[27] = x42
    k[28] = x57
    k[29] = x74
    k[30] = x64
    k[31] = x66
    k[32] = x72
    k[33] = x70
    k[34] = x71
    k[35] = x69
    return
