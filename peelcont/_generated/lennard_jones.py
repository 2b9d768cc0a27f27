# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/lennard_jones.py.
# source sha256 symbolic/lennard_jones.py: f5549634a78e193b5d587c4ef415011250a06f4419597a23196b357e2eb9c4ee
# source sha256 symbolic/codegen.py: 35895f86e4f73eac856ae926bb9f191ee9b64142ea6c35e519b967099222cbec
# Edit symbolic/lennard_jones.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/lennard_jones.py (see its docstring)."""

import math

from numba import njit

__all__ = ["lj_body_force", "lj_energy_density", "lj_first_moment", "lj_potential"]


@njit(cache=True, error_model="numpy")
def lj_body_force(r, hamaker, r0):
    """B(r) of (S3) [GPa/nm]."""
    xr0 = (1.0/(r))
    x0 = (r0*r0*r0*r0)
    xr1 = (1.0/(x0))
    return (0.5)*hamaker*xr1*((0.2)*(r0*r0*r0*r0*r0*r0*r0*r0*r0*r0)*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) - x0*(xr0*xr0*xr0*xr0))/math.pi


@njit(cache=True, error_model="numpy")
def lj_energy_density(r, hamaker, r0):
    """T(r) of (S4) [GPa]."""
    xr0 = (1.0/(r))
    x0 = (r0*r0*r0)
    xr1 = (1.0/(x0))
    return (0.5)*hamaker*xr1*((0.022222222222222223)*(r0*r0*r0*r0*r0*r0*r0*r0*r0)*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) - 0.3333333333333333*x0*(xr0*xr0*xr0))/math.pi


@njit(cache=True, error_model="numpy")
def lj_first_moment(r, hamaker, r0):
    """T*(r) of theory §5 [GPa]."""
    xr0 = (1.0/(r))
    xr1 = (1.0/(r0))
    return (0.5)*hamaker*(xr1*xr1*xr1)*((0.025)*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) - 0.5*(r0*r0)*(xr0*xr0))/math.pi


@njit(cache=True, error_model="numpy")
def lj_potential(r, hamaker, r0):
    """V(r) of (S5) [GPa·nm]."""
    xr0 = (1.0/(r))
    x0 = (r0*r0)
    xr1 = (1.0/(x0))
    return (0.5)*hamaker*xr1*(-0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)*(xr0*xr0*xr0*xr0*xr0*xr0*xr0*xr0) + (0.16666666666666666)*x0*(xr0*xr0))/math.pi
