"""Mesh verdicts: borderline capsule verdicts decided on the collision meshes (coal).

An arm's collision geometry is made of parts: its links 0..7, each the collision mesh of its
description (robot/collision_meshes.py), and its tool's capsules (which are the tool's model).
The capsules of a link cover its mesh (robot/capsule_fit.py), so capsules apart ⇒ meshes apart.
A link's slack s_L is how far its capsules reach beyond its mesh: the largest distance from a
point of its capsule union's surface to the mesh (measured on samples, an over-estimate by at
most the mesh sampling). Two parts whose capsules touch by less than s_p + s_q (clearance g in
(-(s_p + s_q), 0]) are decided on the meshes (coal BVH collision, triangle against triangle, as
FCL does in MoveIt); g <= -(s_p + s_q) stays a collision (exact for a half-space: the capsule's
deepest point is within s_L of the mesh; for two convex meshes a point s_p and s_q inside both
capsule unions lies in both meshes), g > 0 stays free. Parts without a mesh (tool capsules)
have s = 0: their capsule verdict stands.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import coal
import numpy as np

from smmdesign.robot.capsule_fit import surface_samples, union_depth
from smmdesign.robot.collision_meshes import MeshSource
from smmdesign.robot.model import Robot
from smmdesign.robot.self_collision import bvh_model

SLACK_SPACING = 0.006  # [m] capsule-surface and mesh sampling of the slack (over-estimate)
_ON_SURFACE = -1e-7  # [m] union depth of a capsule sample that still counts as on the surface


@dataclass(frozen=True, eq=False)
class LinkMeshes:
    """The collision meshes of links 0..7 with their capsules' slack.

    Attributes:
        models: Per link, the coal BVH of its triangles (link frame).
        vertices: Per link, (V, 3) the vertices of its mesh's convex hull in the link frame [m]
            (where a linear function, e.g. the height, is smallest over the mesh).
        slack: (8,) how far each link's capsules reach beyond its mesh [m].
    """

    models: tuple[coal.BVHModelOBBRSS, ...]
    vertices: tuple[np.ndarray, ...]
    slack: np.ndarray


@dataclass(frozen=True, eq=False)
class Parts:
    """The parts of one arm (links with meshes, then tool capsules) and their geometry.

    Attributes:
        of_capsule: (C,) part index of each of the robot's capsules.
        link: (P,) link each part moves with.
        geometry: Per part, its coal geometry (BVH mesh or capsule).
        local: (P, 4, 4) the geometry's frame in its link's frame.
        slack: (P,) the part's slack [m] (0 for a tool capsule).
        vertices: Per part, its mesh's hull vertices in the link frame (None for a capsule).
        is_mesh: (P,) bool, the part is a link mesh.
    """

    of_capsule: np.ndarray
    link: np.ndarray
    geometry: tuple[coal.CollisionGeometry, ...]
    local: np.ndarray
    slack: np.ndarray
    vertices: tuple[np.ndarray | None, ...]
    is_mesh: np.ndarray

    def band(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Slack of part pairs (p, q): s_p + s_q [m]."""
        return self.slack[p] + self.slack[q]

    def transform(self, pose: np.ndarray, p: int) -> coal.Transform3s:
        """coal transform of part p's geometry with its link at `pose` (4, 4)."""
        m = pose @ self.local[p]
        return coal.Transform3s(np.ascontiguousarray(m[:3, :3]), np.ascontiguousarray(m[:3, 3]))


def capsule_surface(segs: np.ndarray, radii: np.ndarray, spacing: float) -> np.ndarray:
    """Points of the surface of a capsule union (K, 2, 3), (K,) [m], about `spacing` apart:
    spheres along each segment, kept where they are on the union's boundary."""
    out = []
    for (a, b), r in zip(segs, radii, strict=True):
        n_dir = max(int(np.ceil(4.0 * np.pi * r * r / spacing**2)), 32)
        k = np.arange(n_dir) + 0.5  # Fibonacci sphere
        z = 1.0 - 2.0 * k / n_dir
        phi = np.pi * (1.0 + 5**0.5) * k
        u = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], 1)
        n_t = max(int(np.ceil(np.linalg.norm(b - a) / spacing)), 1) + 1
        centres = a + np.linspace(0.0, 1.0, n_t)[:, None] * (b - a)
        out.append((centres[:, None] + r * u[None]).reshape(-1, 3))
    pts = np.concatenate(out)
    return pts[union_depth(pts, segs, radii) >= _ON_SURFACE]


def link_slack(triangles: np.ndarray, segs: np.ndarray, radii: np.ndarray,
               spacing: float = SLACK_SPACING) -> float:
    """How far a link's capsule union reaches beyond its mesh [m]: the largest distance of a
    capsule-surface sample to the nearest mesh-surface sample (both `spacing` apart, so an
    over-estimate by at most `spacing`)."""
    from scipy.spatial import cKDTree

    if len(radii) == 0:
        return 0.0
    mesh = surface_samples(triangles, spacing, unique=False)
    tree = cKDTree(mesh, balanced_tree=False, compact_nodes=False)
    dist, _ = tree.query(capsule_surface(segs, radii, spacing))
    return float(dist.max())


def link_meshes(robot: Robot) -> LinkMeshes | None:
    """The robot's link meshes and slack (computed once per mesh source and capsule set), or
    None when its description has no collision meshes."""
    desc = robot.description
    if desc is None or desc.collision_meshes is None:
        return None
    caps = robot.capsules
    n_link = caps.link.shape[0] - (robot.tool.n_capsules if robot.tool is not None else 0)
    key = (caps.link[:n_link].astype(np.int64).tobytes(), caps.a[:n_link].tobytes(),
           caps.b[:n_link].tobytes(), caps.radius[:n_link].tobytes())
    return _cached_link_meshes(desc.collision_meshes, key)


@functools.lru_cache(maxsize=8)
def _cached_link_meshes(source: MeshSource, key: tuple[bytes, bytes, bytes, bytes]) -> LinkMeshes:
    link = np.frombuffer(key[0], dtype=np.int64)
    a, b = np.frombuffer(key[1]).reshape(-1, 3), np.frombuffer(key[2]).reshape(-1, 3)
    radius = np.frombuffer(key[3])
    tris = source.link_triangles()
    slack = np.array([link_slack(t, np.stack([a[link == i], b[link == i]], axis=1),
                                 radius[link == i]) for i, t in enumerate(tris)])
    return LinkMeshes(tuple(bvh_model(t) for t in tris), tuple(hull_vertices(t) for t in tris),
                      slack)


def hull_vertices(triangles: np.ndarray) -> np.ndarray:
    """(V, 3) vertices of the convex hull of a triangle soup (T, 3, 3) [m], in farthest-point
    order from the first: every vertex is within `prefix_radius(v, k)` of the first k."""
    from scipy.spatial import ConvexHull

    pts = triangles.reshape(-1, 3)
    v = pts[ConvexHull(pts).vertices]
    order = [0]
    dist = np.linalg.norm(v - v[0], axis=1)
    for _ in range(len(v) - 1):
        k = int(np.argmax(dist))
        order.append(k)
        dist = np.minimum(dist, np.linalg.norm(v - v[k], axis=1))
    return np.ascontiguousarray(v[order])


def prefix_radius(vertices: np.ndarray, k: int) -> float:
    """Largest distance [m] of a vertex (V, 3) to the nearest of the first k."""
    head = vertices[:k]
    return float(np.linalg.norm(vertices[:, None] - head[None], axis=-1).min(axis=1).max())


def parts_of(robot: Robot) -> Parts | None:
    """The robot's parts (link meshes, then its tool's capsules), or None without meshes
    (built once per mesh set and tool)."""
    meshes = link_meshes(robot)
    if meshes is None:
        return None
    caps = robot.capsules
    n_tool = robot.tool.n_capsules if robot.tool is not None else 0
    n_link = caps.link.shape[0] - n_tool
    tool = (caps.a[n_link:].tobytes(), caps.b[n_link:].tobytes(), caps.radius[n_link:].tobytes(),
            caps.link[:n_link].astype(np.int64).tobytes())
    return _parts(meshes, tool)


@functools.lru_cache(maxsize=16)
def _parts(meshes: LinkMeshes, tool: tuple[bytes, bytes, bytes, bytes]) -> Parts:
    tool_a, tool_b = np.frombuffer(tool[0]).reshape(-1, 3), np.frombuffer(tool[1]).reshape(-1, 3)
    tool_r, link_of = np.frombuffer(tool[2]), np.frombuffer(tool[3], dtype=np.int64)
    n_tool = tool_r.size
    of_capsule = np.concatenate([link_of, 8 + np.arange(n_tool)]).astype(np.int64)
    geometry: list[coal.CollisionGeometry] = list(meshes.models)
    local = np.tile(np.eye(4), (8 + n_tool, 1, 1))
    for t in range(n_tool):
        a, b = tool_a[t], tool_b[t]
        axis = b - a
        length = float(np.linalg.norm(axis))
        z = axis / length if length > 0 else np.array([0.0, 0.0, 1.0])
        x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        local[8 + t, :3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
        local[8 + t, :3, 3] = 0.5 * (a + b)
        geometry.append(coal.Capsule(float(tool_r[t]), length))
    link = np.concatenate([np.arange(8), np.full(n_tool, 7)]).astype(np.int64)
    slack = np.concatenate([meshes.slack, np.zeros(n_tool)])
    vertices = tuple(meshes.vertices) + (None,) * n_tool
    return Parts(of_capsule, link, tuple(geometry), local, slack, vertices,
                 np.arange(8 + n_tool) < 8)


@functools.lru_cache(maxsize=16)
def hull_points(parts: Parts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each part as points in its link frame with a radius: a mesh's hull vertices (radius 0),
    a tool capsule's two ends (its radius). Returns the points (V, 3), each part's row offsets
    (P + 1,) and the radii (P,) [m]."""
    points, radius = [], []
    for p, v in enumerate(parts.vertices):
        if v is not None:
            points.append(np.asarray(v, dtype=float))
            radius.append(0.0)
            continue
        cap = parts.geometry[p]
        half = parts.local[p, :3, 2] * float(cap.halfLength)
        centre = parts.local[p, :3, 3]
        points.append(np.stack([centre - half, centre + half]))
        radius.append(float(cap.radius))
    ptr = np.concatenate([[0], np.cumsum([len(x) for x in points])]).astype(np.int64)
    return np.ascontiguousarray(np.concatenate(points)), ptr, np.array(radius)


def collide(parts_p: Parts, p: int, tf_p: coal.Transform3s, parts_q: Parts, q: int,
            tf_q: coal.Transform3s, margin: float = 0.0) -> bool:
    """Whether part p (at tf_p) and part q (at tf_q) intersect, or come within `margin` [m]."""
    req = coal.CollisionRequest()
    if margin > 0.0:
        req.security_margin = margin
    res = coal.CollisionResult()
    return coal.collide(parts_p.geometry[p], tf_p, parts_q.geometry[q], tf_q, req, res) > 0


def per_part(values: np.ndarray, of_capsule: np.ndarray, n_parts: int) -> np.ndarray:
    """min over each part's capsules of values (..., C) -> (..., n_parts) (+inf where none)."""
    out = np.full(values.shape[:-1] + (n_parts,), np.inf)
    for p in np.unique(of_capsule):
        out[..., p] = values[..., of_capsule == p].min(axis=-1)
    return out
