"""Symbolic derivations of peelcont's physics (theory.md S1–S7) and the kernel generator.

Nothing here is imported at run time: ``python -m symbolic`` prints the derivations as
numba kernels into ``peelcont/_generated/``; ``python -m symbolic --check`` verifies that
the committed kernels are what these derivations produce.
"""
