"""Fixed start vectors of the block iteration: deterministic, without special structure.

A block inverse iteration whose guess has fewer rows than the block, or a rank-deficient
one, is completed with these vectors; being fixed, they keep every call reproducible bit
for bit, and being pseudo-random they are never orthogonal to a smooth mode.
"""

from __future__ import annotations

import functools

import numpy as np

#: Knuth's MMIX linear congruential generator (:func:`fixed_vectors`).
_LCG_A = np.uint64(6364136223846793005)
_LCG_C = np.uint64(1442695040888963407)
_SEED = np.uint64(0x9E3779B97F4A7C15)


@functools.lru_cache(maxsize=8)
def _lcg_powers(n):
    """(a^i, c (1 + a + … + a^{i−1})) mod 2⁶⁴ for i = 1..n: x_i = a^i x_0 + that."""
    a = np.full(n, _LCG_A, dtype=np.uint64)
    powers = np.cumprod(a, dtype=np.uint64)
    sums = np.empty(n, dtype=np.uint64)
    sums[0] = 1
    sums[1:] = powers[:-1]
    sums = np.cumsum(sums, dtype=np.uint64) * _LCG_C
    powers.flags.writeable = False
    sums.flags.writeable = False
    return powers, sums


def fixed_vectors(n, first, count):
    """Rows ``first .. first + count − 1`` of a fixed family of unit vectors.

    Deterministic and without special structure (never orthogonal to a smooth mode):
    entries uniform in [−½, ½) from a 64-bit linear congruential generator (Knuth's
    MMIX constants) seeded by the row number, x_i = a x_{i−1} + c mod 2⁶⁴, evaluated for
    all i at once from the powers of a (the same integers as the sequential recurrence).
    The warm path asks for the same few at every point: they are cached.
    """
    return _fixed_vectors(int(n), int(first), int(count)).copy()


@functools.lru_cache(maxsize=32)
def _fixed_vectors(n, first, count):
    powers, sums = _lcg_powers(n)
    out = np.empty((count, n))
    with np.errstate(over="ignore"):
        for r in range(count):
            seed = _SEED * np.uint64(first + r + 1)
            x = powers * seed + sums
            out[r] = (x >> np.uint64(11)).astype(float) * 2.0 ** -53 - 0.5
    out /= np.sqrt(np.einsum("ij,ij->i", out, out))[:, None]
    out.flags.writeable = False
    return out
