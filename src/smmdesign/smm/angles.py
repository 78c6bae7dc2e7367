"""Angles mod 2π shared by the Generate implementations: the numpy forms (wrap into a
representative interval, wrapped difference) and their scalar compiled (numba) twins that the
closed-form and continuation kernels inline, so that every kernel wraps with the same IEEE steps.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_TWO_PI = 2.0 * math.pi


def wrap_angles(q: np.ndarray, low: np.ndarray) -> np.ndarray:
    """Map angles into [low, low + 2π) per joint (circular joints: low = -π)."""
    return low + np.mod(q - low, 2 * np.pi)


def angle_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a - b wrapped to [-π, π)."""
    return np.mod(a - b + np.pi, 2 * np.pi) - np.pi


@njit(cache=True, inline="always", error_model="numpy")
def adiff(a: float, b: float) -> float:
    """a - b wrapped to [-π, π)."""
    d = a - b
    if -math.pi <= d < math.pi:
        return d
    return (d + math.pi) % _TWO_PI - math.pi


@njit(cache=True, inline="always", error_model="numpy")
def gap_at(q: np.ndarray, i: int, bi: int, j: int, bj: int) -> float:  # pragma: no cover
    """Max-norm joint distance of q[i, bi] and q[j, bj], angles mod 2π, read as scalars (no
    array views); fast when no difference needs wrapping (then adiff(x, y) == x - y)."""
    g = 0.0
    for m in range(7):
        a = abs(q[i, bi, m] - q[j, bj, m])
        g = a if a > g else g
    if g < math.pi:  # every (non-NaN) difference is in range
        return g
    g = 0.0
    for m in range(7):
        dlt = abs(adiff(q[i, bi, m], q[j, bj, m]))
        if dlt > g:
            g = dlt
    return g
