# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/beam.py.
# source sha256 symbolic/beam.py: 04f79aeaa9fc0c5d93c78c8e7cc69849435e0bcd201223148c2ab4ebe81af527
# source sha256 symbolic/codegen.py: 0847aebf023d1bd8882c48e17fc4c5f59d6e9c9b604a3021ac60056be4353884
# Edit symbolic/beam.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/beam.py (see its docstring)."""

import math

from numba import njit

__all__ = ["beam_reissner_energy", "beam_reissner_residual", "beam_reissner_tangent", "beam_reissner_energy_residual_tangent", "beam_rigid_energy", "beam_rigid_residual", "beam_rigid_tangent", "beam_rigid_energy_residual_tangent"]


@njit(cache=True, error_model="numpy")
def beam_reissner_energy(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2):
    """Energy (S2) of one shear-flexible (Reissner) element [nJ/m]."""
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.sin(x0)
    x2 = xr0
    x3 = x2*(-uy1 + uy2)
    x4 = math.cos(x0)
    x5 = x2*(-ux1 + ux2) + 1.0
    return (0.5)*le*(EA*((x1*x3 + x4*x5 - 1.0)*(x1*x3 + x4*x5 - 1.0)) + EI*(xr0*xr0)*((-t1 + t2)*(-t1 + t2)) + GA*((-x1*x5 + x3*x4)*(-x1*x5 + x3*x4)))


@njit(cache=True, error_model="numpy")
def beam_reissner_residual(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, r):
    """Residual ∂Π_e/∂q (6) of one shear-flexible (Reissner) element, written into r."""
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = math.sin(x0)
    x3 = xr0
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
    x18 = EI*(xr0*xr0)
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
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (x1*x1)
    x3 = 2.0*(xr0*xr0)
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
    x14 = xr0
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
def beam_reissner_energy_residual_tangent(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, e, r, k):
    """Energy (into e, 1), residual (into r, 6) and tangent (into k, 36) of one shear-flexible (Reissner) element."""
    xr0 = (1.0/(le))
    x0 = (xr0*xr0)
    x1 = EI*x0
    x2 = (0.5)*t1 + (0.5)*t2
    x3 = math.sin(x2)
    x4 = xr0
    x5 = -uy1 + uy2
    x6 = x4*x5
    x7 = x3*x6
    x8 = math.cos(x2)
    x9 = x4*(-ux1 + ux2) + 1.0
    x10 = x8*x9
    x11 = x10 + x7 - 1.0
    x12 = x6*x8
    x13 = -x9
    x14 = x13*x3
    x15 = x12 + x14
    x16 = (0.5)*le
    x17 = EA*x11
    x18 = x4*x8
    x19 = x17*x18
    x20 = -2.0*GA*x15*x3*x4 + 2.0*x19
    x21 = x3*x4
    x22 = x17*x21
    x23 = GA*x15
    x24 = x18*x23
    x25 = 2.0*x22 + 2.0*x24
    x26 = 2.0*t1 - 2.0*t2
    x27 = x3*x9
    x28 = EA*(-x27 + x4*x5*x8)
    x29 = x13*x8
    x30 = GA*(x29 - x7)
    x31 = x11*x28 + x15*x30
    x32 = (x8*x8)
    x33 = 2.0*x0
    x34 = EA*x33
    x35 = (x3*x3)
    x36 = GA*x33
    x37 = x32*x34 + x35*x36
    x38 = x16*x37
    x39 = x3*x8
    x40 = x34*x39 - x36*x39
    x41 = x16*x40
    x42 = 2.0*x18
    x43 = (0.5)*x12
    x44 = -0.5*x27 + x43
    x45 = EA*x44
    x46 = 2.0*x21
    x47 = (0.5)*x7
    x48 = (0.5)*x29 - x47
    x49 = GA*x48
    x50 = x22 + x24
    x51 = -x42*x45 + x46*x49 + x50
    x52 = x16*x51
    x53 = -x16*x37
    x54 = -x16*x40
    x55 = x32*x36 + x34*x35
    x56 = x16*x55
    x57 = -GA*x15*x3*x4 + x19
    x58 = x42*x49 + x45*x46 + x57
    x59 = -x16*x58
    x60 = -x16*x55
    x61 = -x18*x28 + x21*x30 + x50
    x62 = x16*x61
    x63 = x18*x30 + x21*x28 + x57
    x64 = -x16*x63
    x65 = 2.0*x1
    x66 = x17*(-0.5*x10 - x47) + x23*(-0.5*x14 - x43) + x28*x44 + x30*x48
    x67 = x16*(x65 + x66)
    x68 = -x16*x61
    x69 = x16*x63
    x70 = x16*(-x65 + x66)
    x71 = -x16*x51
    x72 = x16*x58
    e[0] = x16*(EA*(x11*x11) + GA*(x15*x15) + x1*((-t1 + t2)*(-t1 + t2)))
    r[0] = -x16*x20
    r[1] = -x16*x25
    r[2] = x16*(x1*x26 + x31)
    r[3] = x16*x20
    r[4] = x16*x25
    r[5] = x16*(-x1*x26 + x31)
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
    xr0 = (1.0/(le))
    x0 = EI*(xr0*xr0)
    x1 = (0.5)*t1 + (0.5)*t2
    x2 = math.sin(x1)
    x3 = xr0
    x4 = x3*(-uy1 + uy2)
    x5 = math.cos(x1)
    x6 = x3*(-ux1 + ux2) + 1.0
    return (0.5)*le*(EA*((x2*x4 + x5*x6 - 1.0)*(x2*x4 + x5*x6 - 1.0)) + x0*((-t1 + t2)*(-t1 + t2)) + 1000.0*x0*((-x2*x6 + x4*x5)*(-x2*x6 + x4*x5)))


@njit(cache=True, error_model="numpy")
def beam_rigid_residual(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, r):
    """Residual ∂Π_e/∂q (6) of one shear-rigid (penalty) element, written into r."""
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = xr0
    x3 = math.sin(x0)
    x4 = -uy1 + uy2
    x5 = x2*x4
    x6 = x3*x5
    x7 = x2*(-ux1 + ux2) + 1.0
    x8 = EA*(x1*x7 + x6 - 1.0)
    x9 = 2.0*x2*x8
    x10 = (xr0*xr0*xr0)
    x11 = -x7
    x12 = x1*x5 + x11*x3
    x13 = -2000.0*EI*x10*x12*x3 + x1*x9
    x14 = (0.5)*le
    x15 = 2000.0*EI*x1*x10*x12 + x3*x9
    x16 = 2.0*t1 - 2.0*t2
    x17 = EI*(xr0*xr0)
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
    xr0 = (1.0/(le))
    x0 = (0.5)*t1 + (0.5)*t2
    x1 = math.cos(x0)
    x2 = (x1*x1)
    x3 = (xr0*xr0)
    x4 = 2.0*x3
    x5 = EA*x4
    x6 = math.sin(x0)
    x7 = (x6*x6)
    x8 = 2000.0*EI
    x9 = x8*(xr0*xr0*xr0*xr0)
    x10 = x2*x5 + x7*x9
    x11 = (0.5)*le
    x12 = x10*x11
    x13 = x1*x6
    x14 = x13*x5 - x13*x9
    x15 = x11*x14
    x16 = xr0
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
    x31 = (xr0*xr0*xr0)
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
def beam_rigid_energy_residual_tangent(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, e, r, k):
    """Energy (into e, 1), residual (into r, 6) and tangent (into k, 36) of one shear-rigid (penalty) element."""
    xr0 = (1.0/(le))
    x0 = (xr0*xr0)
    x1 = EI*x0
    x2 = (0.5)*t1 + (0.5)*t2
    x3 = math.sin(x2)
    x4 = xr0
    x5 = -uy1 + uy2
    x6 = x4*x5
    x7 = x3*x6
    x8 = math.cos(x2)
    x9 = x4*(-ux1 + ux2) + 1.0
    x10 = x8*x9
    x11 = x10 + x7 - 1.0
    x12 = x6*x8
    x13 = -x9
    x14 = x13*x3
    x15 = x12 + x14
    x16 = 1000.0*x1
    x17 = (0.5)*le
    x18 = EA*x11
    x19 = x18*x4
    x20 = x19*x8
    x21 = (xr0*xr0*xr0)
    x22 = -2000.0*EI*x15*x21*x3 + 2.0*x20
    x23 = x19*x3
    x24 = 2000.0*EI
    x25 = x15*x21
    x26 = 2.0*x23 + x24*x25*x8
    x27 = 2.0*t1 - 2.0*t2
    x28 = x3*x9
    x29 = EA*(-x28 + x4*x5*x8)
    x30 = x13*x8
    x31 = x30 - x7
    x32 = x16*x31
    x33 = x11*x29 + x15*x32
    x34 = (x8*x8)
    x35 = 2.0*EA
    x36 = x0*x35
    x37 = (x3*x3)
    x38 = x24*(xr0*xr0*xr0*xr0)
    x39 = x34*x36 + x37*x38
    x40 = x17*x39
    x41 = x3*x8
    x42 = x36*x41 - x38*x41
    x43 = x17*x42
    x44 = (0.5)*x12
    x45 = -0.5*x28 + x44
    x46 = x35*x4*x45
    x47 = x21*x3
    x48 = (0.5)*x7
    x49 = (0.5)*x30 - x48
    x50 = x24*x49
    x51 = 1000.0*EI
    x52 = x23 + x25*x51*x8
    x53 = -x46*x8 + x47*x50 + x52
    x54 = x17*x53
    x55 = -x17*x39
    x56 = -x17*x42
    x57 = x34*x38 + x36*x37
    x58 = x17*x57
    x59 = x21*x8
    x60 = -1000.0*EI*x15*x21*x3 + x20
    x61 = x3*x46 + x50*x59 + x60
    x62 = -x17*x61
    x63 = -x17*x57
    x64 = x29*x4
    x65 = x31*x51
    x66 = x47*x65 + x52 - x64*x8
    x67 = x17*x66
    x68 = x3*x64 + x59*x65 + x60
    x69 = -x17*x68
    x70 = 2.0*x1
    x71 = x15*x16*(-0.5*x14 - x44) + x18*(-0.5*x10 - x48) + x29*x45 + x32*x49
    x72 = x17*(x70 + x71)
    x73 = -x17*x66
    x74 = x17*x68
    x75 = x17*(-x70 + x71)
    x76 = -x17*x53
    x77 = x17*x61
    e[0] = x17*(EA*(x11*x11) + x1*((-t1 + t2)*(-t1 + t2)) + (x15*x15)*x16)
    r[0] = -x17*x22
    r[1] = -x17*x26
    r[2] = x17*(x1*x27 + x33)
    r[3] = x17*x22
    r[4] = x17*x26
    r[5] = x17*(-x1*x27 + x33)
    k[0] = x40
    k[1] = x43
    k[2] = x54
    k[3] = x55
    k[4] = x56
    k[5] = x54
    k[6] = x43
    k[7] = x58
    k[8] = x62
    k[9] = x56
    k[10] = x63
    k[11] = x62
    k[12] = x67
    k[13] = x69
    k[14] = x72
    k[15] = x73
    k[16] = x74
    k[17] = x75
    k[18] = x55
    k[19] = x56
    k[20] = x76
    k[21] = x40
    k[22] = x43
    k[23] = x76
    k[24] = x56
    k[25] = x63
    k[26] = x77
    k[27] = x43
    k[28] = x58
    k[29] = x77
    k[30] = x67
    k[31] = x69
    k[32] = x75
    k[33] = x73
    k[34] = x74
    k[35] = x72
    return
