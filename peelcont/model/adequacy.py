"""Mesh adequacy: can the mesh resolve the cohesive process zone at the peel front?

A coarse mesh does not give a slightly wrong answer: it gives a different branch. Its
peel front sticks at nodes, the reaction ripples from element to element, and below a
threshold the strip snaps off early (E/E0 = 1/30 on 300 elements snaps at u = 48 nm
with W = 0.27 nJ/m; on 600 elements at 195.6 nm with W = 4.675 nJ/m). This module
estimates, from the scene alone, the length of the zone at the front over which the
Lennard-Jones traction acts, compares it with the element length, picks a mesh for an
accuracy target (``mesh.elements = "auto"``) and, after a run, recognises the ripples.

Lengths (docs/theory.md §3, §5; measured rule in docs/mesh.md):

* ``Δγ``: the work of adhesion per unit area of the flat film at its equilibrium gap
  ``r_eq = 15^(−1/6) r0``: ``V(r_eq) − V(r_eq + h)`` (both faces, S5) or ``V(r_eq)``
  (thick film, ``upper_face`` off) [N/m].
* ``l_pz = r0 √(EA / Δγ)``: the process-zone length. Its dependence on E is measured
  (the threshold element length of the early snap-off scales as E^0.5 between
  E/E0 = 1/30 and 1; docs/mesh.md); its dependence on h through EA is assumed, not
  measured.
* ``l_b = (EI r0² / Δγ)^(1/4)``: the bending length of the cohesive zone, which sets the
  smooth, second-order discretisation error of W once the zone is resolved:
  ``|ΔW/W| ≈ K (ℓ / l_b)²`` with ``K = ERROR_CONSTANT``, the largest value measured
  between E/E0 = 1/30 and 100; where ``l_b > RIGID_ONSET · L_c`` (rigid regime) also
  ``RIGID_ERROR_CONSTANT (ℓ / h)²``. Measured from E/E0 = 1/30 to 1e6 (docs/mesh.md).

A mesh is *adequate* when ``l_pz / ℓ >= MIN_ELEMENTS_PER_ZONE``. This module imports
only the standard library (numpy lazily, for the ripple test), so a scene can resolve
``"auto"`` without loading the engine.
"""

from __future__ import annotations

import logging
import math
from dataclasses import asdict, dataclass

log = logging.getLogger(__name__)

#: Elements per process zone l_pz below which a mesh is inadequate. Measured thresholds
#: of the early snap-off (docs/mesh.md): failures at 3.7 (E/E0 = 1/30), 3.1 (1/10) and
#: 2.5 (1) elements per zone, a 0.5 % error at 4.2, below 2e-4 from 4.7 on; 6 leaves
#: a margin.
MIN_ELEMENTS_PER_ZONE = 6.0
#: K of the smooth error |ΔW/W| ≈ K (ℓ / l_b)², the largest of the fits at
#: E/E0 = 1/30, 1 and 100 (docs/mesh.md).
ERROR_CONSTANT = 0.025
#: The rigid regime (l_b > RIGID_ONSET · L_c): the strip snaps off standing nearly
#: vertical, where the zone is set by the rotated section, not by elasticity; there
#: |ΔW/W| ≈ RIGID_ERROR_CONSTANT (ℓ / h)², measured at E/E0 = 1e4, 1e5 and 1e6 (0.54–0.59
#: on 100 and 200 elements, less on finer meshes; docs/mesh.md).
RIGID_ERROR_CONSTANT = 0.5
#: Where the rigid regime begins, as l_b / L_c. The gecko strip enters it at the cusp of
#: its snap-off fold (E/E0 ≈ 5665, docs/folds.md; l_b / L_c = 0.31 there): at 1e3
#: (0.20) the error of W is elastic, 1e-3 (ℓ / h)², at 1e4 (0.36) already rigid. The
#: onset is put below the cusp so that strips near it get the rigid, larger estimate.
RIGID_ONSET = 0.25
#: Default accuracy target of ``mesh.elements = "auto"``: relative error of W.
DEFAULT_TARGET_ERROR = 1e-3
#: Ripples smaller than this fraction of the peak reaction are not reported.
RIPPLE_AMPLITUDE = 1e-2
#: Reaction extrema closer together in λ than this many element lengths are ripples.
RIPPLE_SPACING = 3.0
#: The ripple rule decided when an extremum or minimum is detected (:func:`is_ripple`):
#: its previous turn lies within this many element lengths in λ. On the E/E0 = 0.1
#: strip (300 elements) a maximum and the next minimum are 0.45–0.57 element lengths
#: apart, successive maxima and successive eigenvalue minima 1.0 ± 0.05 (docs/mesh.md).
RIPPLE_CYCLE = 1.5
#: ... and its reaction differs from the previous turn's by at most this fraction of
#: the reaction (measured there: 0.37–0.46 %).
RIPPLE_STEP = 0.05
#: A reaction extremum whose reaction differs from the previous turn's by at most this
#: many times the reaction's rounding error is rounding, not a turn of the branch.
NOISE_TURN = 4.0
#: A near-singular minimum is a ripple only while shallow: its eigenvalue at least this
#: fraction of both neighbours', so that the parabola through the three stays above
#: 7/8 of it and cannot hide a pair of folds.
RIPPLE_DEPTH = 0.5


def _potential(r: float, hamaker: float, r0: float) -> float:
    """V(r) of (S5) [GPa·nm] (the same polynomial as symbolic/lennard_jones.py)."""
    q = r0 / r
    return hamaker / (2 * math.pi * r0**2) * (-q**8 / 360.0 + q**2 / 6.0)


def work_of_adhesion(hamaker: float, r0: float, h: float, upper_face: bool = True) -> float:
    """Δγ [N/m]: energy per unit area to lift the flat film from its equilibrium gap."""
    r_eq = 15.0 ** (-1.0 / 6.0) * r0
    top = _potential(r_eq + h, hamaker, r0) if upper_face else 0.0
    return _potential(r_eq, hamaker, r0) - top


@dataclass(frozen=True)
class MeshAdequacy:
    """The mesh check of one scene (see the module docstring).

    Attributes
    ----------
    process_zone : float
        l_pz [nm].
    bending_length : float
        l_b [nm].
    element_length : float
        ℓ = L / elements [nm].
    elements_per_zone : float
        l_pz / ℓ.
    adequate : bool
        ``elements_per_zone >= MIN_ELEMENTS_PER_ZONE``.
    elements : int
        The mesh's element count.
    elements_needed : int
        The fewest elements that resolve the zone.
    elements_for_target : int
        The elements ``"auto"`` picks for ``target_error``.
    target_error : float
    estimated_error : float
        The rule's |ΔW/W| on this mesh (meaningful where adequate).
    """

    process_zone: float
    bending_length: float
    element_length: float
    elements_per_zone: float
    adequate: bool
    elements: int
    elements_needed: int
    elements_for_target: int
    target_error: float
    estimated_error: float

    def message(self) -> str:
        """One line saying what is wrong and how many elements would do."""
        return (f"mesh too coarse for the peel front: the cohesive process zone is about "
                f"{self.process_zone:.3g} nm, {self.elements_per_zone:.2g} elements of "
                f"{self.element_length:.3g} nm (at least {MIN_ELEMENTS_PER_ZONE:g} needed); "
                f"the strip may snap off early. Use mesh.elements >= {self.elements_needed} "
                f"(or mesh.elements = \"auto\": {self.elements_for_target} for "
                f"{self.target_error:g} in W)")

    def as_dict(self) -> dict:
        return asdict(self)


def _lengths(scene):
    g, a = scene.geometry, scene.adhesion
    dg = work_of_adhesion(a.hamaker, a.r0, g.height, a.upper_face)
    l_pz = a.r0 * math.sqrt(scene.EA / dg)
    l_b = (scene.EI * a.r0**2 / dg) ** 0.25
    return l_pz, l_b


def _on_node(n: int, length: float, adhesive_length: float) -> int:
    """The smallest element count >= n (within n/10) that puts L_c on a node."""
    for m in range(n, n + max(n // 10, 4) + 1):
        x = adhesive_length * m / length
        if abs(x - round(x)) < 1e-9:
            return m
    return n


def elements_for(scene, target_error: float | None = None) -> int:
    """The element count of ``mesh.elements = "auto"``: the process zone resolved
    (``MIN_ELEMENTS_PER_ZONE``) and the rule's error ``<= target_error``, rounded up to put
    the end of the adhesive part on a node."""
    if target_error is None:
        target_error = scene.mesh.target_error
    l_pz, l_b = _lengths(scene)
    le = min(l_pz / MIN_ELEMENTS_PER_ZONE, l_b * math.sqrt(target_error / ERROR_CONSTANT))
    if _rigid(scene, l_b):
        le = min(le, scene.geometry.height * math.sqrt(target_error / RIGID_ERROR_CONSTANT))
    n = max(2, math.ceil(scene.geometry.length / le - 1e-9))
    return _on_node(n, scene.geometry.length, scene.geometry.adhesive_length)


def check_mesh(scene) -> MeshAdequacy:
    """:class:`MeshAdequacy` of the scene's mesh."""
    l_pz, l_b = _lengths(scene)
    n = scene.elements
    le = scene.geometry.length / n
    needed = math.ceil(MIN_ELEMENTS_PER_ZONE * scene.geometry.length / l_pz - 1e-9)
    return MeshAdequacy(
        process_zone=l_pz, bending_length=l_b, element_length=le,
        elements_per_zone=l_pz / le, adequate=l_pz / le >= MIN_ELEMENTS_PER_ZONE,
        elements=n, elements_needed=max(needed, 2), elements_for_target=elements_for(scene),
        target_error=scene.mesh.target_error,
        estimated_error=_error(scene, le, l_b))


def _error(scene, le, l_b):
    """The rule's estimate of |ΔW/W| on elements of length ``le``."""
    err = ERROR_CONSTANT * (le / l_b) ** 2
    if _rigid(scene, l_b):
        err = max(err, RIGID_ERROR_CONSTANT * (le / scene.geometry.height) ** 2)
    return err


def _rigid(scene, l_b) -> bool:
    """Whether the scene's strip is in the rigid regime (:data:`RIGID_ONSET`)."""
    return l_b > RIGID_ONSET * scene.geometry.adhesive_length


def warn_if_inadequate(scene) -> MeshAdequacy:
    """:func:`check_mesh`, logging its message as a warning when the mesh is inadequate
    (the CLI shows it on stderr). Scenes whose adhesion cannot act (no adhesive length)
    are not checked."""
    result = check_mesh(scene)
    if not result.adequate and scene.geometry.adhesive_length > 0:
        log.warning("%s", result.message())
    return result


def is_ripple(detection, element_length: float, noise: float = 0.0) -> bool:
    """The ripple rule of a detection (:class:`peelcont.continuation.events.Detection`):
    a reaction extremum or near-singular minimum that repeats the previous turn of its
    quantity about one element later (:data:`RIPPLE_CYCLE`) and barely differs from it
    (:data:`RIPPLE_STEP`, or for a minimum :data:`RIPPLE_DEPTH`): the peel front crossing
    the next element. A reaction extremum that differs from the previous turn by no more
    than :data:`NOISE_TURN` times ``noise`` (the reaction's rounding error there) is
    rounding, at any spacing. A maximum that comes within one ripple of the largest
    reaction so far may be the peak, and is never a ripple."""
    d = detection
    if d.kind == "near-singular":
        return bool(abs(d.lam - d.previous_lam) <= RIPPLE_CYCLE * element_length
                    and d.value > 0 and all(d.value >= RIPPLE_DEPTH * v for v in d.neighbours))
    jump = abs(d.value - d.previous_value)
    if d.kind == "reaction-max" and not d.value + jump < d.reaction_max:
        return False  # (also: no previous turn)
    if jump <= NOISE_TURN * noise:
        return True
    return bool(abs(d.lam - d.previous_lam) <= RIPPLE_CYCLE * element_length
                and jump <= RIPPLE_STEP * abs(d.value))


@dataclass(frozen=True)
class Ripples:
    """Reaction extrema along the stable, rising part of a branch.

    Attributes
    ----------
    extrema : int
        Local maxima and minima of the reaction before the snap-off (or the end).
    median_spacing : float
        Median λ-distance between consecutive extrema.
    amplitude : float
        Median |ΔP| between consecutive extrema, in the reaction's unit.
    mesh_ripples : bool
        At least 3 extrema, spaced less than ``RIPPLE_SPACING`` element lengths apart,
        of amplitude at least ``RIPPLE_AMPLITUDE`` of the peak reaction: the front
        hopping from node to node.
    counted_extrema, counted_minima : int
        Reaction extrema and near-singular minima that the run classified as ripples
        when it detected them (:func:`is_ripple`) and counted without locating them
        (``continuation.locate_ripples = false``).
    max_amplitude : float
        Largest |ΔP| between consecutive extrema that are at most ``RIPPLE_CYCLE``
        element lengths apart: the ripples' peak-to-peak amplitude, in the reaction's
        unit (nan where there are none).
    """

    extrema: int
    median_spacing: float
    amplitude: float
    mesh_ripples: bool
    counted_extrema: int = 0
    counted_minima: int = 0
    max_amplitude: float = math.nan

    def message(self, element_length: float) -> str:
        return (f"mesh ripples: the reaction has {self.extrema} extrema before the "
                f"snap-off, {self.median_spacing:.3g} apart in λ (element length "
                f"{element_length:.3g} nm), amplitude {self.amplitude:.3g}: the mesh does "
                f"not resolve the peel front; refine it (see docs/mesh.md)")

    def as_dict(self) -> dict:
        """The fields, with a missing spacing or amplitude as None (JSON has no NaN)."""
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                for k, v in asdict(self).items()}


def reaction_ripples(branch, element_length: float) -> Ripples:
    """Count the reaction's extrema on the branch up to its snap-off point (or its
    end), where λ still rises, and decide whether they are mesh ripples."""
    import numpy as np

    counters = getattr(branch, "counters", None)
    counted = (int(getattr(counters, "ripple_extrema", 0)),
               int(getattr(counters, "ripple_minima", 0)))
    lam, P = np.asarray(branch.lam, float), np.asarray(branch.reaction, float)
    so = getattr(branch, "snap_off", None)
    end = so.index + 1 if so is not None else lam.size
    lam, P = lam[:end], P[:end]
    if lam.size < 3:  # (a branch that failed at its start has no points at all)
        return Ripples(0, math.nan, math.nan, False, *counted)
    rising = np.concatenate([[True], np.diff(lam) > 0])
    lam, P = lam[rising], P[rising]
    if lam.size < 3:
        return Ripples(0, math.nan, math.nan, False, *counted)
    d = np.diff(P)
    nz = np.flatnonzero(d != 0)
    turns = np.flatnonzero(np.sign(d[nz[1:]]) != np.sign(d[nz[:-1]]))
    idx = nz[turns + 1]  # the point where the reaction turns
    n = int(idx.size)
    if n < 2:
        return Ripples(n, math.nan, math.nan, False, *counted)
    gaps, jumps = np.diff(lam[idx]), np.abs(np.diff(P[idx]))
    spacing = float(np.median(gaps))
    amplitude = float(np.median(jumps))
    close = jumps[gaps <= RIPPLE_CYCLE * element_length]
    peak = float(np.max(np.abs(P)))
    return Ripples(n, spacing, amplitude,
                   bool(n >= 3 and spacing <= RIPPLE_SPACING * element_length
                        and amplitude >= RIPPLE_AMPLITUDE * peak), *counted,
                   float(np.max(close)) if close.size else math.nan)


def run_report(branch, scene, log_warnings: bool = True) -> dict:
    """The mesh check and the ripple test of a traced branch, as one dict for the run's
    summary; logs the ripples as a warning (``log_warnings``)."""
    check = check_mesh(scene)
    ripples = reaction_ripples(branch, check.element_length)
    if log_warnings and ripples.mesh_ripples:
        log.warning("%s", ripples.message(check.element_length))
    return {**check.as_dict(), "ripples": ripples.as_dict()}
