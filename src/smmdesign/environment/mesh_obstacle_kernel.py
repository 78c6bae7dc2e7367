"""Compiled capsule–mesh clearance: a bounding-volume hierarchy (BVH) of axis-aligned boxes over
the triangles, exact segment–triangle distances at its leaves, and a ray-parity inside test for
closed meshes.

The BVH is built once per mesh (`build_bvh`: median split of the triangle centroids along the
longest axis, at most `LEAF_SIZE` triangles per leaf). A capsule query descends it best-first
with a stack, pruning every node whose lower bound on the segment's distance (the larger of the
box-to-box distance of the segment's bounding box and the box distance of its midpoint minus its
half length) is not below the best distance found so far: the result is the exact minimum over
the triangles, as the brute force over all of them would find it.

The segment–triangle distance is exact: 0 where the segment crosses the triangle, else the
least of the segment's distances to the three edges and of its two end points' distances to the
triangle (where the minimum of two disjoint convex sets is attained).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.environment.segment_distance_kernel import segment_distance_scalar

LEAF_SIZE = 4  # triangles per BVH leaf at most
_RAY = (0.8164965809277261, 0.4714045207910317, 0.3333333333333333)  # unit, off every axis
_STACK = 128  # BVH depth bound: a median split of 2**60 triangles would need 60


@njit(cache=True, error_model="numpy")
def build_bvh(tri: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                        np.ndarray]:  # pragma: no cover
    """BVH of triangles tri (T, 3, 3) [m].

    Returns:
        lo, hi (N, 3): node boxes; child (N, 2): the two children of an inner node, or
        (first, count) into `order` of a leaf; leaf (N,) bool; order (T,): triangle indices
        in leaf order. Node 0 is the root.
    """
    n_tri = tri.shape[0]
    cen = np.empty((n_tri, 3))
    for t in range(n_tri):
        for k in range(3):
            cen[t, k] = (tri[t, 0, k] + tri[t, 1, k] + tri[t, 2, k]) / 3.0
    order = np.arange(n_tri)
    cap = max(1, 2 * n_tri)
    lo = np.empty((cap, 3))
    hi = np.empty((cap, 3))
    child = np.zeros((cap, 2), dtype=np.int64)
    leaf = np.zeros(cap, dtype=np.bool_)
    start = np.empty(cap, dtype=np.int64)
    count = np.empty(cap, dtype=np.int64)
    start[0], count[0] = 0, n_tri
    n_node = 1
    todo = [0]
    while len(todo) > 0:
        node = todo.pop()
        s, c = start[node], count[node]
        for k in range(3):
            lo[node, k], hi[node, k] = math.inf, -math.inf
        clo = np.full(3, math.inf)
        chi = np.full(3, -math.inf)
        for i in range(s, s + c):
            t = order[i]
            for k in range(3):
                for v in range(3):
                    lo[node, k] = min(lo[node, k], tri[t, v, k])
                    hi[node, k] = max(hi[node, k], tri[t, v, k])
                clo[k] = min(clo[k], cen[t, k])
                chi[k] = max(chi[k], cen[t, k])
        axis = int(np.argmax(chi - clo))
        if c <= LEAF_SIZE or chi[axis] - clo[axis] <= 0.0:
            leaf[node] = True
            child[node, 0], child[node, 1] = s, c
            continue
        part = order[s:s + c]
        keys = cen[part, axis]
        idx = np.argsort(keys, kind="mergesort")
        order[s:s + c] = part[idx]
        half = c // 2
        left, right = n_node, n_node + 1
        n_node += 2
        start[left], count[left] = s, half
        start[right], count[right] = s + half, c - half
        child[node, 0], child[node, 1] = left, right
        todo.append(right)
        todo.append(left)
    return (lo[:n_node].copy(), hi[:n_node].copy(), child[:n_node].copy(),
            leaf[:n_node].copy(), order)


@njit(cache=True, inline="always", error_model="numpy")
def _point_triangle(px: float, py: float, pz: float, tri: np.ndarray,
                    t: int) -> float:  # pragma: no cover
    """Distance from a point to triangle t (Ericson, Real-Time Collision Detection 5.1.5)."""
    ax, ay, az = tri[t, 0, 0], tri[t, 0, 1], tri[t, 0, 2]
    bx, by, bz = tri[t, 1, 0], tri[t, 1, 1], tri[t, 1, 2]
    cx, cy, cz = tri[t, 2, 0], tri[t, 2, 1], tri[t, 2, 2]
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    apx, apy, apz = px - ax, py - ay, pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        qx, qy, qz = ax, ay, az
    else:
        bpx, bpy, bpz = px - bx, py - by, pz - bz
        d3 = abx * bpx + aby * bpy + abz * bpz
        d4 = acx * bpx + acy * bpy + acz * bpz
        cpx, cpy, cpz = px - cx, py - cy, pz - cz
        d5 = abx * cpx + aby * cpy + abz * cpz
        d6 = acx * cpx + acy * cpy + acz * cpz
        vc = d1 * d4 - d3 * d2
        vb = d5 * d2 - d1 * d6
        va = d3 * d6 - d5 * d4
        if d3 >= 0.0 and d4 <= d3:
            qx, qy, qz = bx, by, bz
        elif d6 >= 0.0 and d5 <= d6:
            qx, qy, qz = cx, cy, cz
        elif vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
            v = d1 / (d1 - d3)
            qx, qy, qz = ax + v * abx, ay + v * aby, az + v * abz
        elif vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
            w = d2 / (d2 - d6)
            qx, qy, qz = ax + w * acx, ay + w * acy, az + w * acz
        elif va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
            w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
            qx, qy, qz = bx + w * (cx - bx), by + w * (cy - by), bz + w * (cz - bz)
        else:
            den = va + vb + vc
            if den <= 0.0:  # degenerate (zero-area) triangle: its edges decide
                return math.inf
            v, w = vb / den, vc / den
            qx = ax + abx * v + acx * w
            qy = ay + aby * v + acy * w
            qz = az + abz * v + acz * w
    dx, dy, dz = px - qx, py - qy, pz - qz
    return math.sqrt(dx * dx + dy * dy + dz * dz)


@njit(cache=True, inline="always", error_model="numpy")
def _crosses(ox: float, oy: float, oz: float, dx: float, dy: float, dz: float, tmax: float,
             tri: np.ndarray, t: int) -> bool:  # pragma: no cover
    """Whether o + s d, s in [0, tmax], meets triangle t (Möller–Trumbore, edges included)."""
    ax, ay, az = tri[t, 0, 0], tri[t, 0, 1], tri[t, 0, 2]
    e1x, e1y, e1z = tri[t, 1, 0] - ax, tri[t, 1, 1] - ay, tri[t, 1, 2] - az
    e2x, e2y, e2z = tri[t, 2, 0] - ax, tri[t, 2, 1] - ay, tri[t, 2, 2] - az
    px, py, pz = dy * e2z - dz * e2y, dz * e2x - dx * e2z, dx * e2y - dy * e2x
    det = e1x * px + e1y * py + e1z * pz
    if det == 0.0:  # parallel: a crossing in the plane also meets an edge (edge distance 0)
        return False
    inv = 1.0 / det
    sx, sy, sz = ox - ax, oy - ay, oz - az
    u = (sx * px + sy * py + sz * pz) * inv
    if u < 0.0 or u > 1.0:
        return False
    qx, qy, qz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    if v < 0.0 or u + v > 1.0:
        return False
    s = (e2x * qx + e2y * qy + e2z * qz) * inv
    return 0.0 <= s <= tmax


@njit(cache=True, inline="always", error_model="numpy")
def segment_triangle_distance(ax: float, ay: float, az: float, bx: float, by: float, bz: float,
                              tri: np.ndarray, t: int) -> float:  # pragma: no cover
    """Exact distance between segment a-b and triangle t of tri (T, 3, 3)."""
    if _crosses(ax, ay, az, bx - ax, by - ay, bz - az, 1.0, tri, t):
        return 0.0
    best = min(_point_triangle(ax, ay, az, tri, t), _point_triangle(bx, by, bz, tri, t))
    for e in range(3):
        f = (e + 1) % 3
        best = min(best, segment_distance_scalar(ax, ay, az, bx, by, bz, tri[t, e, 0],
                                                 tri[t, e, 1], tri[t, e, 2], tri[t, f, 0],
                                                 tri[t, f, 1], tri[t, f, 2]))
    return best


@njit(cache=True, inline="always", error_model="numpy")
def _box_bound(lo: np.ndarray, hi: np.ndarray, node: int, slo0: float, slo1: float, slo2: float,
               shi0: float, shi1: float, shi2: float, m0: float, m1: float, m2: float,
               half: float) -> float:  # pragma: no cover
    """Lower bound on the distance from a segment (bounding box slo..shi, midpoint m, half
    length `half`) to anything in the node's box."""
    g0 = max(lo[node, 0] - shi0, slo0 - hi[node, 0], 0.0)
    g1 = max(lo[node, 1] - shi1, slo1 - hi[node, 1], 0.0)
    g2 = max(lo[node, 2] - shi2, slo2 - hi[node, 2], 0.0)
    h0 = max(lo[node, 0] - m0, m0 - hi[node, 0], 0.0)
    h1 = max(lo[node, 1] - m1, m1 - hi[node, 1], 0.0)
    h2 = max(lo[node, 2] - m2, m2 - hi[node, 2], 0.0)
    return max(math.sqrt(g0 * g0 + g1 * g1 + g2 * g2),
               math.sqrt(h0 * h0 + h1 * h1 + h2 * h2) - half)


@njit(cache=True, error_model="numpy")
def _segment_mesh_distance(ax: float, ay: float, az: float, bx: float, by: float, bz: float,
                           stop: float, tri: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                           child: np.ndarray, leaf: np.ndarray, order: np.ndarray,
                           stack: np.ndarray) -> float:  # pragma: no cover
    """Least distance from segment a-b to the triangles. With a finite `stop` only whether it
    is <= stop is decided: nodes farther than `stop` are skipped (inf when none is nearer) and
    the search ends at the first triangle within it (then a value <= stop)."""
    slo0, shi0 = min(ax, bx), max(ax, bx)
    slo1, shi1 = min(ay, by), max(ay, by)
    slo2, shi2 = min(az, bz), max(az, bz)
    m0, m1, m2 = 0.5 * (ax + bx), 0.5 * (ay + by), 0.5 * (az + bz)
    half = 0.5 * math.sqrt((bx - ax) ** 2 + (by - ay) ** 2 + (bz - az) ** 2)
    best = math.inf
    cut = stop if stop >= 0.0 else math.inf  # bounds beyond it cannot decide anything
    stack[0] = 0
    top = 1
    while top > 0:
        top -= 1
        node = stack[top]
        bound = _box_bound(lo, hi, node, slo0, slo1, slo2, shi0, shi1, shi2, m0, m1, m2, half)
        if bound >= best or bound > cut:
            continue
        if leaf[node]:
            for i in range(child[node, 0], child[node, 0] + child[node, 1]):
                best = min(best, segment_triangle_distance(ax, ay, az, bx, by, bz, tri,
                                                           order[i]))
            if best <= stop:
                return best
            continue
        left, right = child[node, 0], child[node, 1]
        dl = _box_bound(lo, hi, left, slo0, slo1, slo2, shi0, shi1, shi2, m0, m1, m2, half)
        dr = _box_bound(lo, hi, right, slo0, slo1, slo2, shi0, shi1, shi2, m0, m1, m2, half)
        if dl < dr:  # the nearer child on top of the stack: visited first
            left, right = right, left
        stack[top] = left
        stack[top + 1] = right
        top += 2
    return best


@njit(cache=True, error_model="numpy")
def _inside(px: float, py: float, pz: float, tri: np.ndarray, lo: np.ndarray, hi: np.ndarray,
            child: np.ndarray, leaf: np.ndarray, order: np.ndarray,
            stack: np.ndarray) -> bool:  # pragma: no cover
    """Whether a point lies inside a closed mesh: odd number of crossings of a ray from it."""
    dx, dy, dz = _RAY
    far = 0.0
    for k in range(3):  # a ray length that leaves the root box
        far += (hi[0, k] - lo[0, k]) + abs(px - lo[0, k]) + abs(hi[0, k] - px)
    hits = 0
    stack[0] = 0
    top = 1
    while top > 0:
        top -= 1
        node = stack[top]
        t0, t1 = 0.0, far  # slab test of the ray against the node's box
        o = (px, py, pz)
        d = (dx, dy, dz)
        miss = False
        for k in range(3):
            inv = 1.0 / d[k]
            ta, tb = (lo[node, k] - o[k]) * inv, (hi[node, k] - o[k]) * inv
            t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
            if t0 > t1:
                miss = True
        if miss:
            continue
        if leaf[node]:
            for i in range(child[node, 0], child[node, 0] + child[node, 1]):
                if _crosses(px, py, pz, dx, dy, dz, far, tri, order[i]):
                    hits += 1
            continue
        stack[top] = child[node, 0]
        stack[top + 1] = child[node, 1]
        top += 2
    return hits % 2 == 1


@njit(cache=True, error_model="numpy")
def capsule_mesh_clearance(a: np.ndarray, b: np.ndarray, radius: np.ndarray, tri: np.ndarray,
                           lo: np.ndarray, hi: np.ndarray, child: np.ndarray, leaf: np.ndarray,
                           order: np.ndarray, closed: bool,
                           verdict: bool) -> np.ndarray:  # pragma: no cover
    """Signed clearance [m] of capsules a-b (M, 3), radii (M,), from a mesh with its BVH.

    Apart: the exact distance minus the radius. Touching the surface: <= 0. With `closed` (a
    watertight mesh, a solid) a capsule wholly inside gets -(distance + radius). With `verdict`
    a search stops at the first triangle the capsule touches (the sign is exact, the value then
    only <= 0).
    """
    m = a.shape[0]
    out = np.empty(m)
    stack = np.empty(_STACK, dtype=np.int64)
    for i in range(m):
        stop = radius[i] if verdict else -1.0
        d = _segment_mesh_distance(a[i, 0], a[i, 1], a[i, 2], b[i, 0], b[i, 1], b[i, 2], stop,
                                   tri, lo, hi, child, leaf, order, stack)
        c = d - radius[i]
        if c > 0.0 and closed and _inside(a[i, 0], a[i, 1], a[i, 2], tri, lo, hi, child, leaf,
                                          order, stack):
            c = -(d + radius[i])
        out[i] = c
    return out


@njit(cache=True, error_model="numpy")
def capsules_free_of_mesh(frames: np.ndarray, cap_link: np.ndarray, cap_a: np.ndarray,
                          cap_b: np.ndarray, cap_r: np.ndarray, check: np.ndarray,
                          to_mesh: np.ndarray, tri: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                          child: np.ndarray, leaf: np.ndarray, order: np.ndarray,
                          closed: bool) -> np.ndarray:  # pragma: no cover
    """Per sample, whether no checked capsule touches the mesh (the verdicts of
    capsule_mesh_clearance > 0, sample by sample, ending at its first touching capsule).

    Args:
        frames: Link poses (n, L, 4, 4) in the current frame; capsule c rides on link
            cap_link[c], its ends cap_a, cap_b (C, 3) in that link's frame, radius cap_r.
        check: (C,) which capsules are checked.
        to_mesh: The current frame in the mesh frame (4, 4).
    """
    n = frames.shape[0]
    free = np.ones(n, dtype=np.bool_)
    stack = np.empty(_STACK, dtype=np.int64)
    ends = np.empty((2, 3))
    for k in range(n):
        for c in range(cap_link.shape[0]):
            if not check[c]:
                continue
            f = frames[k, cap_link[c]]
            for e in range(2):
                p = cap_a[c] if e == 0 else cap_b[c]
                for r in range(3):
                    w = f[r, 0] * p[0] + f[r, 1] * p[1] + f[r, 2] * p[2] + f[r, 3]
                    ends[e, r] = w
                x0, x1, x2 = ends[e, 0], ends[e, 1], ends[e, 2]
                for r in range(3):
                    ends[e, r] = (to_mesh[r, 0] * x0 + to_mesh[r, 1] * x1 + to_mesh[r, 2] * x2
                                  + to_mesh[r, 3])
            rad = cap_r[c]
            d = _segment_mesh_distance(ends[0, 0], ends[0, 1], ends[0, 2], ends[1, 0],
                                       ends[1, 1], ends[1, 2], rad, tri, lo, hi, child, leaf,
                                       order, stack)
            if d <= rad or (closed and _inside(ends[0, 0], ends[0, 1], ends[0, 2], tri, lo, hi,
                                               child, leaf, order, stack)):
                free[k] = False
                break
    return free
