"""Generated numba kernels. Do not edit: regenerate with ``python -m symbolic``."""
