"""The derivative of the tangent along a vector, g = d/dε [K(u + ε v) v], of a peeling
problem (generated from the sympy energies: symbolic/fold.py).

It is the third derivative of Π contracted twice with v, ``g_i = Π_ijk v_j v_k``: the
gradient of the fold test function σ of the minimally augmented system is ``−g``
(docs/folds.md). One pass over the elements and quadrature points, like the assembly.
"""

from __future__ import annotations

import numpy as np

from peelcont._generated import fold as _gen
from peelcont.model.kernels import adhesion_stem


def dtangent_variant(scene):
    """The generated loop of the scene's beam element and adhesion effects."""
    a = scene.adhesion
    beam = "reissner" if scene.beam.shear else "rigid"
    # the separate effect switches, where the scene has them
    kw = {k: getattr(a, k) for k in ("cos_factor", "moment") if hasattr(a, k)}
    stem = adhesion_stem(a.section_rotation, a.upper_face, **kw)
    return getattr(_gen, f"dtangent_{beam}_{stem}")


def tangent_derivative(problem, q, lam, v, *, stiffness=None):
    """g over all nodal DOFs at (q, λ) along the free-DOF vector ``v``.

    ``v`` is extended by zeros at the prescribed DOFs (the driven DOF included: the
    null vector of K_qq does not move it). ``stiffness`` overrides (EA, GA_s, EI), e.g.
    zeros for the adhesion alone. Returns ``(g, finite)``.
    """
    fn = dtangent_variant(problem.scene)
    u = problem.full_displacement(q, lam)
    vf = np.zeros(problem.mesh.n_dofs)
    vf[problem.free_dofs] = v
    g = np.empty(problem.mesh.n_dofs)
    ok = fn(problem.mesh.element_length, problem.y0, u, vf, *(stiffness or problem.stiffness),
            problem.mesh.gauss_xi, problem.mesh.gauss_w, *problem.adhesion_params,
            problem.cutoff, g)
    return g, bool(ok and np.all(np.isfinite(g)))
