"""The distance between two segments as one scalar function for the compiled kernels.

The same steps as `smm.segment_distance.segment_distance` (the numpy reference); the Filter, the
arm–arm kernels and the mesh obstacles' segment–edge distances inline it, so the same IEEE
operations give the same verdicts everywhere. It sits in the environment layer, the lowest one
that needs it.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def segment_distance_scalar(p1x: float, p1y: float, p1z: float, q1x: float, q1y: float, q1z: float,
              p2x: float, p2y: float, p2z: float, q2x: float, q2y: float,
              q2z: float) -> float:  # pragma: no cover
    """Distance between segments p1-q1 and p2-q2 (the steps of geometry.segment_distance)."""
    eps = 1e-14
    d1x, d1y, d1z = q1x - p1x, q1y - p1y, q1z - p1z
    d2x, d2y, d2z = q2x - p2x, q2y - p2y, q2z - p2z
    rx, ry, rz = p1x - p2x, p1y - p2y, p1z - p2z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    c = d1x * rx + d1y * ry + d1z * rz
    b = d1x * d2x + d1y * d2y + d1z * d2z
    a_safe = a if a > eps else 1.0
    e_safe = e if e > eps else 1.0
    denom = a * e - b * b
    if denom > eps * max(a * e, eps):
        s = min(1.0, max(0.0, (b * f - c * e) / denom))
    else:
        s = 0.0
    t = (b * s + f) / e_safe
    if t < 0.0:
        s = min(1.0, max(0.0, -c / a_safe))
    elif t > 1.0:
        s = min(1.0, max(0.0, (b - c) / a_safe))
    t = min(1.0, max(0.0, t))
    if a <= eps:
        t = min(1.0, max(0.0, f / e_safe))
        s = 0.0
    if e <= eps:
        if a > eps:
            s = min(1.0, max(0.0, -c / a_safe))
        t = 0.0
    dx = (rx + d1x * s) - d2x * t
    dy = (ry + d1y * s) - d2y * t
    dz = (rz + d1z * s) - d2z * t
    return math.sqrt(dx * dx + dy * dy + dz * dz)
