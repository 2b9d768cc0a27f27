"""Choose the generated code a scene's effects call for (SPEC §5, §7).

Each combination of beam element (Reissner / shear-rigid) and adhesion kernel (four
effect combinations) has its own generated assembly loop in
:mod:`peelcont._generated.assembly`, calling its kernels by name; so a scene compiles
(or loads from numba's cache) only its own loop and the two kernels it uses.
"""

from __future__ import annotations

from peelcont._generated import assembly as _asm


def adhesion_stem(section_rotation: bool, upper_face: bool) -> str:
    """Name of the adhesion kernel of one effect combination (see symbolic/adhesion.py)."""
    from_flags = {(True, True): "adhesion_full", (True, False): "adhesion_thick",
                  (False, True): "adhesion_flat", (False, False): "adhesion_flat_thick"}
    return from_flags[(bool(section_rotation), bool(upper_face))]


def assembly_variant(shear: bool, section_rotation: bool, upper_face: bool):
    """(assemble, energies) loops of one beam element and adhesion combination."""
    tag = f"{'reissner' if shear else 'rigid'}_{adhesion_stem(section_rotation, upper_face)}"
    return getattr(_asm, f"assemble_{tag}"), getattr(_asm, f"energies_{tag}")
