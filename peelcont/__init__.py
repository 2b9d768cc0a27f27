"""peelcont: arc-length continuation and stability of thin films peeled by van der Waals adhesion.

Units throughout (SPEC §2): nm, GPa, N/m (force per width), nN (moment per width),
nJ/m (energy per width), J/m² (energy per area), GPa·nm³ (Hamaker constant).

Importing the package compiles nothing: numba kernels compile on first call.
"""

__version__ = "0.1.0"
