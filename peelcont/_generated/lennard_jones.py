# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/lennard_jones.py.
# source sha256 symbolic/lennard_jones.py: a85898c86eba2c02c58ef2c4c38ebf6fcddde0f6a89f5b23607dbb052e1138ce
# source sha256 symbolic/codegen.py: bb25667efe0e419f3d1a7e33155cdc1113c2de2757ff0c6eeaa210ed1264aea9
# Edit symbolic/lennard_jones.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/lennard_jones.py (see its docstring)."""

import math

from numba import njit

__all__ = ["lj_body_force", "lj_energy_density", "lj_first_moment", "lj_potential"]


@njit(cache=True, error_model="numpy")
def lj_body_force(r, hamaker, r0):
    """B(r) of (S3) [GPa/nm]."""
    x0 = (r0*r0*r0*r0)
    return (0.5)*hamaker*(-x0/(r*r*r*r) + (0.2)*(r0*r0*r0*r0*r0*r0*r0*r0*r0*r0)/(r*r*r*r*r*r*r*r*r*r))/(math.pi*x0)


@njit(cache=True, error_model="numpy")
def lj_energy_density(r, hamaker, r0):
    """T(r) of (S4) [GPa]."""
    x0 = (r0*r0*r0)
    return (0.5)*hamaker*(-0.3333333333333333*x0/(r*r*r) + (0.022222222222222223)*(r0*r0*r0*r0*r0*r0*r0*r0*r0)/(r*r*r*r*r*r*r*r*r))/(math.pi*x0)


@njit(cache=True, error_model="numpy")
def lj_first_moment(r, hamaker, r0):
    """T*(r) of SPEC §5 [GPa]."""
    return (0.5)*hamaker*(-0.5*(r0*r0)/(r*r) + (0.025)*(r0*r0*r0*r0*r0*r0*r0*r0)/(r*r*r*r*r*r*r*r))/(math.pi*(r0*r0*r0))


@njit(cache=True, error_model="numpy")
def lj_potential(r, hamaker, r0):
    """V(r) of (S5) [GPa·nm]."""
    x0 = (r0*r0)
    return (0.5)*hamaker*((0.16666666666666666)*x0/(r*r) - 0.002777777777777778*(r0*r0*r0*r0*r0*r0*r0*r0)/(r*r*r*r*r*r*r*r))/(math.pi*x0)
