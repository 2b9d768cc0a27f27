"""Choose the generated code a scene's effects call for (docs/theory.md §5, §7).

Each combination of beam element (Reissner / shear-rigid) and adhesion kernel (eight
effect combinations: the 1/cos θ factor, the rotated fibre heights that carry the
adhesion moment, the upper face) has its own generated assembly loop in
:mod:`peelcont._generated.assembly`, calling its kernels by name; so a scene compiles
(or loads from numba's cache) only its own loop and the kernels it uses.
"""

from __future__ import annotations

from peelcont._generated import assembly as _asm

#: (cos_factor, moment, upper_face) → kernel stem (symbolic/adhesion.py ``EFFECTS``)
_STEMS = {
    (True, True, True): "adhesion_full",
    (True, True, False): "adhesion_thick",
    (False, False, True): "adhesion_flat",
    (False, False, False): "adhesion_flat_thick",
    (True, False, True): "adhesion_cos",
    (True, False, False): "adhesion_cos_thick",
    (False, True, True): "adhesion_moment",
    (False, True, False): "adhesion_moment_thick",
}


def adhesion_stem(section_rotation: bool, upper_face: bool, *, cos_factor=None,
                  moment=None) -> str:
    """Name of the adhesion kernel of one effect combination (see symbolic/adhesion.py);
    ``cos_factor`` and ``moment`` default to ``section_rotation``."""
    cos_factor = section_rotation if cos_factor is None else cos_factor
    moment = section_rotation if moment is None else moment
    return _STEMS[(bool(cos_factor), bool(moment), bool(upper_face))]


def assembly_variant(shear: bool, section_rotation: bool, upper_face: bool, *,
                     cos_factor=None, moment=None):
    """(assemble, energies) loops of one beam element and adhesion combination."""
    stem = adhesion_stem(section_rotation, upper_face, cos_factor=cos_factor, moment=moment)
    tag = f"{'reissner' if shear else 'rigid'}_{stem}"
    return getattr(_asm, f"assemble_{tag}"), getattr(_asm, f"energies_{tag}")
