"""Separation of two parts' convex hulls: a proof that their meshes are apart, without coal.

A part is a point set with a radius: a link mesh's hull vertices (radius 0; the mesh lies in
their convex hull) or a tool capsule's two ends (its radius). Two parts are apart when the
origin lies outside the Minkowski difference of their hulls grown by the two radii. The
kernel looks for a separating plane by Frank–Wolfe on the difference's minimum-norm point
(Gilbert's method with a line search): at each step x, a point of the difference hull,
min over the difference of x·y / |x| is a lower bound on the hulls' distance, and the parts
are proven apart once it exceeds the radii (by SEPARATION_TOL). |x| is an upper bound: once it
is at most the radii (the hulls touch) or after MAX_STEPS the pair is left undecided, for the
exact mesh test. A proof is a separating plane, so "apart" never depends on convergence.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

SEPARATION_TOL = 1e-9  # [m] the lower bound must exceed the radii by this (rounding)
MAX_STEPS = 16


@njit(cache=True, error_model="numpy")
def _support(pose: np.ndarray, verts: np.ndarray, lo: int, hi: int, d0: float, d1: float,
             d2: float, sign: float) -> tuple[float, float, float, float]:
    """The point of verts[lo:hi] (link frame) at `pose` with the largest sign * d·p: its
    world coordinates and d·p, from dot products in the link frame (d turned by pose^T)."""
    l0 = sign * (pose[0, 0] * d0 + pose[1, 0] * d1 + pose[2, 0] * d2)
    l1 = sign * (pose[0, 1] * d0 + pose[1, 1] * d1 + pose[2, 1] * d2)
    l2 = sign * (pose[0, 2] * d0 + pose[1, 2] * d1 + pose[2, 2] * d2)
    best, arg = -math.inf, lo
    for v in range(lo, hi):
        e = l0 * verts[v, 0] + l1 * verts[v, 1] + l2 * verts[v, 2]
        if e > best:
            best, arg = e, v
    v0, v1, v2 = verts[arg, 0], verts[arg, 1], verts[arg, 2]
    w0 = pose[0, 0] * v0 + pose[0, 1] * v1 + pose[0, 2] * v2 + pose[0, 3]
    w1 = pose[1, 0] * v0 + pose[1, 1] * v1 + pose[1, 2] * v2 + pose[1, 3]
    w2 = pose[2, 0] * v0 + pose[2, 1] * v1 + pose[2, 2] * v2 + pose[2, 3]
    return w0, w1, w2, d0 * w0 + d1 * w1 + d2 * w2


@njit(cache=True, error_model="numpy")
def _centre(pose: np.ndarray, centre: np.ndarray, p: int) -> tuple[float, float, float]:
    c = centre[p]
    return (pose[0, 0] * c[0] + pose[0, 1] * c[1] + pose[0, 2] * c[2] + pose[0, 3],
            pose[1, 0] * c[0] + pose[1, 1] * c[1] + pose[1, 2] * c[2] + pose[1, 3],
            pose[2, 0] * c[0] + pose[2, 1] * c[1] + pose[2, 2] * c[2] + pose[2, 3])


@njit(cache=True, error_model="numpy")
def hulls_apart(poses0: np.ndarray, link0: np.ndarray, verts0: np.ndarray, ptr0: np.ndarray,
                radius0: np.ndarray, poses1: np.ndarray, link1: np.ndarray,
                verts1: np.ndarray, ptr1: np.ndarray, radius1: np.ndarray, k0: np.ndarray,
                p0: np.ndarray, k1: np.ndarray, p1: np.ndarray, margin: np.ndarray
                ) -> np.ndarray:  # pragma: no cover
    """Which items (sample k0 of arm 0, part p0; sample k1 of arm 1, part p1) are proven apart.

    Args:
        poses0: (n, L, 4, 4) world link poses of arm 0's samples; link0 (P,) each part's link;
            verts0 (V, 3) the parts' points in their link frames, part p's rows
            ptr0[p]:ptr0[p + 1]; radius0 (P,) [m]. Same for arm 1.
        k0, p0, k1, p1: (K,) the items; margin (K,) [m] each one's margin.

    Returns:
        (K,) bool: True where a separating plane was found with the parts more than their
        margin apart.
    """
    n_item = k0.shape[0]
    out = np.zeros(n_item, dtype=np.bool_)
    centre0 = np.zeros((ptr0.shape[0] - 1, 3))
    for p in range(ptr0.shape[0] - 1):
        for v in range(ptr0[p], ptr0[p + 1]):
            centre0[p] += verts0[v] / (ptr0[p + 1] - ptr0[p])
    centre1 = np.zeros((ptr1.shape[0] - 1, 3))
    for p in range(ptr1.shape[0] - 1):
        for v in range(ptr1[p], ptr1[p + 1]):
            centre1[p] += verts1[v] / (ptr1[p + 1] - ptr1[p])
    for it in range(n_item):
        pa, pb = p0[it], p1[it]
        pose0, pose1 = poses0[k0[it], link0[pa]], poses1[k1[it], link1[pb]]
        reach = radius0[pa] + radius1[pb] + margin[it] + SEPARATION_TOL
        # x: a point of hull(arm 1's part) - hull(arm 0's part), its centroids' difference.
        c0, c1, c2 = _centre(pose1, centre1, pb)
        e0, e1, e2 = _centre(pose0, centre0, pa)
        x0, x1, x2 = c0 - e0, c1 - e1, c2 - e2
        for _ in range(MAX_STEPS):
            norm = math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
            if norm <= reach:  # the grown hulls may touch: undecided
                break
            # Support of the difference in direction -x: min over arm 1, max over arm 0.
            a0, a1, a2, lo = _support(pose1, verts1, ptr1[pb], ptr1[pb + 1], x0, x1, x2, -1.0)
            b0, b1, b2, hi = _support(pose0, verts0, ptr0[pa], ptr0[pa + 1], x0, x1, x2, 1.0)
            if (lo - hi) / norm > reach:  # the plane normal to x separates them
                out[it] = True
                break
            e0, e1, e2 = a0 - b0 - x0, a1 - b1 - x1, a2 - b2 - x2
            ee = e0 * e0 + e1 * e1 + e2 * e2
            if ee <= 0.0:
                break
            g = -(x0 * e0 + x1 * e1 + x2 * e2) / ee
            if g <= 0.0:  # no descent: x is the minimum-norm point to rounding
                break
            g = min(g, 1.0)
            x0 += g * e0
            x1 += g * e1
            x2 += g * e2
    return out
