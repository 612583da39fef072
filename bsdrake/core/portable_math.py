"""Arithmetic whose last bit does not depend on the CPU it runs on.

Results are compared byte for byte (docs/ga.md), across worker counts and
across machines.  Some numpy routines are not portable to the last bit:
`np.linalg.norm` and `@` on vectors go through OpenBLAS, whose kernel
(chosen per CPU) may fuse multiply-adds, and `np.arctan2` uses SVML on
AVX-512 CPUs.  The first changed a committed table in its 16th digit on
another machine of the same kind; the second differs from libm in about
7% of random inputs here.  Everything that reaches a fitness, a decision
of the direction selector or a results file uses these instead:
element-wise IEEE operations, `math.fsum`, and `math`'s scalar libm calls,
none of which follow numpy's or OpenBLAS's choice of kernel.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np


def norm2(v) -> float:
    """Length of a 2-vector."""
    x, y = (float(c) for c in np.asarray(v, dtype=float).reshape(2))
    return math.hypot(x, y)


def row_dot2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product of (n, 2) arrays (or an (n, 2) array and a 2-vector)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]


def row_norm2(a: np.ndarray) -> np.ndarray:
    """Row-wise length of an (n, 2) array."""
    return np.sqrt(row_dot2(a, a))


def mean(values: Iterable[float]) -> float:
    """The correctly rounded mean (order- and CPU-independent)."""
    values = [float(v) for v in values]
    return math.fsum(values) / len(values)


def atan2(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Element-wise atan2 through libm, not numpy's SIMD kernels."""
    y, x = np.broadcast_arrays(np.asarray(y, dtype=float), np.asarray(x, dtype=float))
    return np.array(
        [math.atan2(a, b) for a, b in zip(y.ravel(), x.ravel(), strict=True)], dtype=float
    ).reshape(y.shape)
