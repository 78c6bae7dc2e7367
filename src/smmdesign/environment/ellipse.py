"""Distance from points to an ellipse curve, vectorized.

Follows D. Eberly, "Distance from a point to an ellipse, an ellipsoid, or a hyperellipsoid"
(2013): reflect the point into the first quadrant, where the nearest point is unique, and treat
points on the axes in closed form. Off the axes the nearest point (e0 cos t, e1 sin t) solves
g(t) = (e0^2 - e1^2) cos t sin t - y0 e0 sin t + y1 e1 cos t = 0 with a single root in
[0, pi/2] (g > 0 left of it); we solve it by Newton's method safeguarded with bisection,
started from a few fixed-point steps of the evolute iteration.
"""

from __future__ import annotations

import numpy as np

_MAX_ITER = 100  # safeguarded Newton on a bounded smooth function: usually < 8 iterations
_T_TOL = 1e-14  # [rad] angle step at which the iteration stops (distance error ~ e0 * tol^2)


def ellipse_distance(u: np.ndarray, v: np.ndarray, semi_u: float, semi_v: float) -> np.ndarray:
    """Unsigned distance [m] from points (u, v) to the curve (u/semi_u)^2 + (v/semi_v)^2 = 1.

    Args:
        u: First coordinates, (...) [m].
        v: Second coordinates, same shape [m].
        semi_u: Semi-axis along u [m], > 0.
        semi_v: Semi-axis along v [m], > 0.

    Returns:
        (...) the distance to the nearest point of the curve, inside or outside [m].
    """
    y0, y1 = np.abs(np.asarray(u, dtype=float)), np.abs(np.asarray(v, dtype=float))
    e0, e1 = float(semi_u), float(semi_v)
    if e0 < e1:  # the algorithm wants e0 >= e1 (major axis first)
        y0, y1, e0, e1 = y1, y0, e1, e0
    y0, y1 = np.broadcast_arrays(y0, y1)
    general = _off_axes(y0, y1, e0, e1)
    # y0 = 0 (on the minor axis): the nearest point is the minor vertex.
    on_minor = np.abs(y1 - e1)
    # y1 = 0 (on the major axis): inside the evolute the nearest point is off the axis.
    denom0 = e0 * e0 - e1 * e1
    numer0 = e0 * y0
    inside_evolute = numer0 < denom0
    xde0 = np.where(inside_evolute, numer0 / (denom0 if denom0 > 0 else 1.0), 1.0)
    x0 = e0 * xde0
    x1 = e1 * np.sqrt(np.maximum(1.0 - xde0 * xde0, 0.0))
    on_major = np.where(inside_evolute, np.hypot(x0 - y0, x1), np.abs(y0 - e0))
    return np.where(y1 > 0, np.where(y0 > 0, general, on_minor), on_major)


def _off_axes(y0: np.ndarray, y1: np.ndarray, e0: float, e1: float) -> np.ndarray:
    """Distance for y0 > 0, y1 > 0 (other entries give finite values that the caller drops)."""
    y0 = np.where(y0 > 0, y0, 1.0)
    y1 = np.where(y1 > 0, y1, 1.0)
    c2 = e0 * e0 - e1 * e1
    lo = np.zeros(y0.shape)
    hi = np.full(y0.shape, 0.5 * np.pi)
    t = _initial_angle(y0, y1, e0, e1)
    done = np.zeros(y0.shape, dtype=bool)
    for _ in range(_MAX_ITER):
        c, s = np.cos(t), np.sin(t)
        g = c2 * c * s - y0 * e0 * s + y1 * e1 * c
        dg = c2 * (c * c - s * s) - y0 * e0 * c - y1 * e1 * s
        lo = np.where(g > 0, t, lo)
        hi = np.where(g < 0, t, hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = g / dg
        newton = t - step
        ok = (newton >= lo) & (newton <= hi)  # False for NaN too
        t_new = np.where(ok, newton, 0.5 * (lo + hi))
        # Converged: a Newton step (or the bracket) at the tolerance, or an exact root.
        done |= (g == 0) | (ok & (np.abs(step) <= _T_TOL)) | (hi - lo <= _T_TOL)
        t = np.where(done, t, t_new)
        if done.all():
            break
    return np.hypot(e0 * np.cos(t) - y0, e1 * np.sin(t) - y1)


def _initial_angle(y0: np.ndarray, y1: np.ndarray, e0: float, e1: float) -> np.ndarray:
    """Starting angle in [0, pi/2] from three fixed-point steps of the evolute iteration."""
    tx = np.full(y0.shape, np.sqrt(0.5))
    ty = tx.copy()
    c2 = e0 * e0 - e1 * e1
    for _ in range(3):
        ex, ey = c2 * tx**3 / e0, -c2 * ty**3 / e1  # centre of curvature at the current point
        rx, ry = e0 * tx - ex, e1 * ty - ey
        qx, qy = y0 - ex, y1 - ey
        scale = np.hypot(rx, ry) / np.maximum(np.hypot(qx, qy), 1e-300)
        tx = np.clip((qx * scale + ex) / e0, 0.0, 1.0)
        ty = np.clip((qy * scale + ey) / e1, 0.0, 1.0)
        norm = np.maximum(np.hypot(tx, ty), 1e-300)
        tx, ty = tx / norm, ty / norm
    return np.arctan2(ty, tx)
