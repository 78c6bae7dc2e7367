"""The Filter's borderline verdicts decided on the collision meshes (smm/mesh_verdict.py).

The capsule Filter (filter_compiled / filter_reference) runs first. Its rejections are then
re-decided per sample: self-collision on the SRDF's link pairs and the tool-capsule pairs, and
obstacles (half-spaces exactly on the mesh vertices, boxes with coal; an obstacle of another
type keeps its capsule verdict). A part pair whose capsules touch by less than the parts' slack
is decided on the meshes; each (sample, link) pose is built once and shared by its pairs.
Samples the capsules call free stay free (the capsules cover the meshes).
"""

from __future__ import annotations

import coal
import numpy as np

from smmdesign.robot.model import Robot
from smmdesign.smm.filter.clearance import MOVING_LINKS, Obstacle, capsule_pairs, capsules_in_base
from smmdesign.smm.hull_separation_kernel import hulls_apart
from smmdesign.smm.mesh_verdict import Parts, collide, hull_points, parts_of, per_part
from smmdesign.smm.segment_distance import segment_distance

_CHUNK = 4096  # samples re-decided per batch (bounded memory)
FilterVerdicts = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def self_touch(robot: Robot, parts: Parts, link_poses: np.ndarray) -> np.ndarray:
    """(n,) bool: the samples at link poses (n, 8, 4, 4) collide with themselves."""
    a, b = capsules_in_base(robot, link_poses)
    ci, cj = capsule_pairs(robot)
    r = robot.capsules.radius
    g = segment_distance(a[:, ci], b[:, ci], a[:, cj], b[:, cj]) - (r[ci] + r[cj])  # (n, K)
    pi, pj = parts.of_capsule[ci], parts.of_capsule[cj]
    pairs, inverse = np.unique(np.stack([pi, pj], axis=1), axis=0, return_inverse=True)
    gp = np.full((g.shape[0], len(pairs)), np.inf)
    for k in range(len(pairs)):
        gp[:, k] = g[:, inverse.ravel() == k].min(axis=1)
    band = parts.band(pairs[:, 0], pairs[:, 1])
    touch = (gp <= -band).any(axis=1)
    open_ = (gp <= 0.0) & ~touch[:, None]
    # Part pairs a plane separates are apart (hull_separation_kernel.py); coal decides the rest.
    s_i, k_i = np.nonzero(open_)
    p_i, q_i = pairs[k_i, 0], pairs[k_i, 1]
    v, ptr, radius = hull_points(parts)
    apart = hulls_apart(link_poses, parts.link, v, ptr, radius, link_poses, parts.link, v, ptr,
                        radius, s_i, p_i, s_i, q_i, np.zeros(s_i.size))
    tf: dict[tuple[int, int], coal.Transform3s] = {}
    for z in np.flatnonzero(~apart).tolist():
        s = int(s_i[z])
        if touch[s]:
            continue
        p, q = int(p_i[z]), int(q_i[z])
        for x in (p, q):
            if (s, x) not in tf:
                tf[(s, x)] = parts.transform(link_poses[s, parts.link[x]], x)
        touch[s] = collide(parts, p, tf[(s, p)], parts, q, tf[(s, q)])
    return touch


def obstacle_touch(robot: Robot, parts: Parts, link_poses: np.ndarray,
                    obstacles: list[Obstacle]) -> np.ndarray:
    """(n,) bool: the samples at link poses (n, 8, 4, 4) touch an obstacle."""
    from smmdesign.environment import Box, HalfSpace

    n = link_poses.shape[0]
    touch = np.zeros(n, dtype=bool)
    a, b = capsules_in_base(robot, link_poses)
    caps = robot.capsules
    n_parts = len(parts.geometry)
    for obstacle in obstacles:
        sel = np.isin(caps.link, getattr(obstacle, "links", MOVING_LINKS))
        if not sel.any():
            continue
        g = np.full((n, caps.link.shape[0]), np.inf)
        g[:, sel] = obstacle.capsule_clearance(a[:, sel], b[:, sel], caps.radius[sel])
        gp = per_part(g, parts.of_capsule, n_parts)  # (n, P)
        exact = isinstance(obstacle, HalfSpace | Box)
        band = np.where(parts.is_mesh & exact, parts.slack, 0.0)
        touch |= (gp <= -band).any(axis=1)
        open_ = (gp <= 0.0) & ~touch[:, None]
        if isinstance(obstacle, HalfSpace):  # lowest hull vertex of each open part, per sample
            for p in np.flatnonzero(open_.any(axis=0)):
                sel = np.flatnonzero(open_[:, p])
                pose = link_poses[sel, parts.link[p]]
                v = parts.vertices[p]
                assert v is not None
                up = np.einsum("sji,j->si", pose[:, :3, :3], obstacle.normal)  # R^T n
                low = (up @ v.T).min(axis=1) + pose[:, :3, 3] @ obstacle.normal
                touch[sel[low <= obstacle.offset]] = True
        elif isinstance(obstacle, Box):
            box = coal.Box(*(2.0 * obstacle.half_extents))
            box_tf = coal.Transform3s(np.ascontiguousarray(obstacle.rotation),
                                      np.ascontiguousarray(obstacle.center))
            req, res = coal.CollisionRequest(), coal.CollisionResult()
            for s in np.flatnonzero(open_.any(axis=1)):
                for p in np.flatnonzero(open_[s]):
                    res.clear()
                    tf = parts.transform(link_poses[s, parts.link[p]], int(p))
                    if coal.collide(parts.geometry[p], tf, box, box_tf, req, res) > 0:
                        touch[s] = True
                        break
    return touch


def mesh_filter(robot: Robot, q: np.ndarray, verdicts: FilterVerdicts,
                obstacles: list[Obstacle]) -> FilterVerdicts:  # the numpy reference's
    """The Filter's verdicts with its capsule rejections re-decided on the meshes (unchanged
    for a robot without collision meshes).

    Args:
        robot: The arm (with its tool).
        q: The samples (K, 7) [rad].
        verdicts: The capsule Filter's (pose error, within, self free, obstacle free, μ).
        obstacles: The obstacles, in the base frame.

    Returns:
        The verdicts with the self- and obstacle-free masks on the meshes.
    """
    parts = parts_of(robot)
    if parts is None:
        return verdicts
    err, within, self_free, obst_free, mu = verdicts
    self_free, obst_free = self_free.copy(), obst_free.copy()
    redo = np.flatnonzero(within & ~self_free)
    for sel in np.array_split(redo, -(-redo.size // _CHUNK)) if redo.size else ():
        self_free[sel] = ~self_touch(robot, parts, robot.link_poses(q[sel]))
    redo = np.flatnonzero(self_free & ~obst_free)
    for sel in np.array_split(redo, -(-redo.size // _CHUNK)) if redo.size else ():
        obst_free[sel] = ~obstacle_touch(robot, parts, robot.link_poses(q[sel]), obstacles)
    return err, within, self_free, obst_free, mu
