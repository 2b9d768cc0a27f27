"""Products with a banded K and the dot products of the block iteration.

The dot products are reassociated so that they vectorize, in an order fixed by the
length of the vectors: the same inputs give the same bits.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, error_model="numpy")
def matvec_rows(ab, X, out):
    """out[i] ← K X[i] for the rows of X, K in lower banded storage (kd + 1, n); one pass
    per diagonal and direction, so that each loop vectorizes."""
    kd = ab.shape[0] - 1
    n = ab.shape[1]
    d = ab[0]
    for r in range(X.shape[0]):
        x = X[r]
        o = out[r]
        for j in range(n):
            o[j] = d[j] * x[j]
        for i in range(1, min(kd, n - 1) + 1):
            a = ab[i]
            for j in range(n - i):
                o[j + i] += a[j] * x[j]
            for j in range(n - i):
                o[j] += a[j] * x[j + i]



@njit(cache=True, error_model="numpy")
def _matvec5(ab, x, out):
    """out ← K x for K of half-bandwidth 5 (n > 10) in lower banded storage: one pass
    over the interior rows, each the sum of its eleven terms (vectorized along x)."""
    n = x.size
    d, c1, c2, c3, c4, c5 = ab[0], ab[1], ab[2], ab[3], ab[4], ab[5]
    for i in range(n - 10):  # row j = i + 5
        j = i + 5
        out[j] = (d[j] * x[j] + (c1[i + 4] * x[i + 4] + c1[j] * x[j + 1])
                  + (c2[i + 3] * x[i + 3] + c2[j] * x[j + 2])
                  + (c3[i + 2] * x[i + 2] + c3[j] * x[j + 3])
                  + (c4[i + 1] * x[i + 1] + c4[j] * x[j + 4])
                  + (c5[i] * x[i] + c5[j] * x[j + 5]))
    for e in range(10):  # the first and last five rows
        j = e if e < 5 else n - 10 + e
        s = ab[0, j] * x[j]
        for i in range(1, 6):
            if j >= i:
                s += ab[i, j - i] * x[j - i]
            if j + i < n:
                s += ab[i, j] * x[j + i]
        out[j] = s


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _dot(a, b):
    """a · b (reassociated: vectorized, in an order fixed by the length)."""
    s = 0.0
    for t in range(a.size):
        s += a[t] * b[t]
    return s


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _dots(a, b, c, d):
    """(a · c, a · d, b · c, b · d) in one pass (reassociated, as :func:`_dot`)."""
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    for t in range(a.size):
        at = a[t]
        bt = b[t]
        ct = c[t]
        dt = d[t]
        s1 += at * ct
        s2 += at * dt
        s3 += bt * ct
        s4 += bt * dt
    return s1, s2, s3, s4


@njit(cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _residual_sq(y, ky, theta):
    """‖ky − θ y‖₂² (reassociated, as :func:`_dot`)."""
    s = 0.0
    for t in range(y.size):
        r = ky[t] - theta * y[t]
        s += r * r
    return s
