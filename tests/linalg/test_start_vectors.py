"""The fixed start vectors of the block iteration against the plain generator."""

import numpy as np

from peelcont.linalg.start_vectors import fixed_vectors


def test_fixed_vectors_are_the_sequential_generator():
    """The vectorized recurrence against the plain 64-bit LCG, step by step."""
    n, first = 40, 2
    x = (0x9E3779B97F4A7C15 * (first + 1)) % 2**64
    ref = []
    for _ in range(n):
        x = (x * 6364136223846793005 + 1442695040888963407) % 2**64
        ref.append((x >> 11) * 2.0 ** -53 - 0.5)
    ref = np.array(ref)
    np.testing.assert_allclose(fixed_vectors(n, first, 1)[0], ref / np.linalg.norm(ref),
                               rtol=1e-15, atol=0)


def test_fixed_vectors_are_deterministic_unit_and_distinct():
    a = fixed_vectors(500, 0, 3)
    assert np.array_equal(a, fixed_vectors(500, 0, 3))
    assert np.array_equal(a[1:], fixed_vectors(500, 1, 2))
    np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1.0, rtol=1e-14)
    G = a @ a.T
    assert np.abs(G - np.diag(np.diag(G))).max() < 0.2  # far from parallel

