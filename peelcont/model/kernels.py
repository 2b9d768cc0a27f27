"""Choose the generated kernels a scene's effects call for (SPEC §5, §7).

The assembly receives the chosen kernels as arguments, so numba compiles only those: a
scene with ``section_rotation = false`` never compiles the rotated adhesion kernel.
The shear-rigid element has no GA argument; a wrapper gives it the common signature.
"""

from __future__ import annotations

from numba import njit

from peelcont._generated import adhesion as _adh
from peelcont._generated import beam as _beam


@njit(cache=True, error_model="numpy")
def rigid_residual_tangent(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2, r, k):
    """Shear-rigid element with the Reissner element's signature (GA unused)."""
    _beam.beam_rigid_residual_tangent(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2, r, k)


@njit(cache=True, error_model="numpy")
def rigid_energy(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2):
    """Shear-rigid element energy with the Reissner element's signature (GA unused)."""
    return _beam.beam_rigid_energy(le, EA, EI, ux1, uy1, t1, ux2, uy2, t2)


def beam_kernels(shear: bool):
    """(residual_tangent, energy) of the Reissner (``shear``) or shear-rigid element."""
    if shear:
        return _beam.beam_reissner_residual_tangent, _beam.beam_reissner_energy
    return rigid_residual_tangent, rigid_energy


def adhesion_stem(section_rotation: bool, upper_face: bool) -> str:
    from_flags = {(True, True): "adhesion_full", (True, False): "adhesion_thick",
                  (False, True): "adhesion_flat", (False, False): "adhesion_flat_thick"}
    return from_flags[(bool(section_rotation), bool(upper_face))]


def adhesion_kernels(section_rotation: bool, upper_face: bool):
    """(all-in-one, energy) adhesion kernels of one effect combination."""
    stem = adhesion_stem(section_rotation, upper_face)
    return getattr(_adh, stem), getattr(_adh, f"{stem}_energy")
