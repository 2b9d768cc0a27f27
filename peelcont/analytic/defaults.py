"""Default adhesion parameters of the reference problem (theory §3), in theory §2 units.

Pure data: the analytic models take these as keyword defaults so that a bare call
reproduces the docs/theory.md §6 table.
"""

#: Hamaker constant A_H0 = 1e-19 J, in GPa·nm³.
HAMAKER = 0.1

#: Lennard-Jones equilibrium distance r0, in nm (not the bending radius R0).
LJ_DISTANCE = 0.4
