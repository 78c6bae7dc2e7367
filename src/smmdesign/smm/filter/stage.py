"""The Filter stage applied to Generate's samples: pose error, stage masks (limits,
self-collision, obstacles) and μ, compiled (filter_kernel.py) or by the numpy reference
(clearance.py and robot/model.py). The backend (smm/backend.py) picks one of the two."""

from __future__ import annotations

import functools

import numpy as np

from smmdesign.robot.model import Robot, manipulability_of
from smmdesign.smm.filter.clearance import (
    MOVING_LINKS,
    Obstacle,
    capsule_pairs,
    obstacle_clearance,
    self_collision_clearance,
)
from smmdesign.smm.filter.lanes import _HULL_PREFIX
from smmdesign.smm.mesh_verdict import Parts

FilterVerdicts = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]
KernelParts = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]
_NUMPY_CHUNK = 8192  # samples per batch of the numpy Filter (~50 MB of temporaries)


@functools.lru_cache(maxsize=16)
def kernel_parts(n_capsules: int, parts: Parts | None = None) -> KernelParts:
    """The filter kernel's part arrays: cap_part (C,), part_slack (P,), hull (P, V, 3) (in
    farthest-point order), hull_n (P,) and hull_r (P,): every hull vertex lies within hull_r of
    the first _HULL_PREFIX; without parts one part of slack 0 (the capsules' verdicts)."""
    from smmdesign.smm.mesh_verdict import prefix_radius

    if parts is None:
        return (np.zeros(n_capsules, dtype=np.int64), np.zeros(1), np.zeros((1, 1, 3)),
                np.zeros(1, dtype=np.int64), np.zeros(1))
    verts = [v if v is not None else np.zeros((0, 3)) for v in parts.vertices]
    hull = np.zeros((len(verts), max(len(v) for v in verts), 3))
    for p, v in enumerate(verts):
        hull[p, :len(v)] = v
    radius = np.array([prefix_radius(v, _HULL_PREFIX) if len(v) else 0.0 for v in verts])
    return (parts.of_capsule.astype(np.int64), parts.slack.astype(float), hull,
            np.array([len(v) for v in verts], dtype=np.int64), radius)


def filter_compiled(robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
                    obstacles: list[Obstacle], mesh_decisions: bool = False) -> FilterVerdicts:
    """Pose error [m], within limits, self-collision free, obstacle free and μ of samples q
    (K, 7) [rad] of targets `target` (K,) with flange poses `flange` (M, 4, 4): the compiled
    kernel, half-spaces inside it, other obstacles by the numpy reference after it. With
    `mesh_decisions` (and meshes), the kernel decides the half-spaces within the slack on
    the meshes, and mesh_decision.py the self-collision and other obstacles' rejections."""
    from smmdesign.environment import HalfSpace
    from smmdesign.environment.mesh_obstacle import MeshObstacle
    from smmdesign.smm.filter.filter_kernel import filter_kernel
    from smmdesign.smm.filter.mesh_decision import obstacle_touch, self_touch
    from smmdesign.smm.filter.mesh_obstacle_stage import mesh_obstacle_free
    from smmdesign.smm.mesh_verdict import parts_of

    k = q.shape[0]
    self_free = np.zeros(k, dtype=bool)
    obst_free = np.zeros(k, dtype=bool)
    halfspaces = [o for o in obstacles if isinstance(o, HalfSpace)]
    meshes = [o for o in obstacles if isinstance(o, MeshObstacle)]
    others = [o for o in obstacles if not isinstance(o, HalfSpace | MeshObstacle)]
    caps = robot.capsules
    pi, pj = capsule_pairs(robot)
    parts = parts_of(robot) if mesh_decisions else None
    hs_n = np.array([h.normal for h in halfspaces]).reshape(-1, 3)
    hs_d = np.array([h.offset for h in halfspaces], dtype=float)
    out = (np.empty(k), np.empty(k, dtype=bool), np.full(k, np.nan), np.full(k, np.nan),
           np.empty(k))  # numpy's allocation: huge pages (filter_kernel's `out`)
    err, within, self_cl, hs_cl, mu = filter_kernel(
        q, target, flange, robot.parent_to_joint, robot.tool_offset, robot.joint_limits,
        caps.link, caps.a, caps.b, caps.radius, pi, pj,
        np.isin(caps.link, MOVING_LINKS), hs_n, hs_d, *kernel_parts(caps.link.size, parts), out)
    self_free[within] = self_cl[within] > 0.0
    obst_free[self_free] = hs_cl[self_free] > 0.0 if halfspaces else True
    rescued = np.zeros(k, dtype=bool)
    if parts is not None:  # self-collision rejections on the meshes; all obstacles for those
        redo = np.flatnonzero(within & ~self_free)
        for sel in np.array_split(redo, -(-redo.size // _NUMPY_CHUNK)) if redo.size else ():
            links = robot.link_poses(q[sel])
            ok = ~self_touch(robot, parts, links)
            self_free[sel[ok]] = rescued[sel[ok]] = True
            obst_free[sel[ok]] = ~obstacle_touch(robot, parts, links[ok], obstacles)
    pending = obst_free & ~rescued
    if (others or meshes) and pending.any():
        sel = np.flatnonzero(pending)
        links = robot.link_poses(q[sel])
        free = np.ones(sel.size, dtype=bool)
        if meshes:  # compiled, sample by sample (mesh_obstacle_stage.py)
            free = mesh_obstacle_free(robot, links, meshes)
        if others:
            idx = np.flatnonzero(free)
            clear = obstacle_clearance(robot, links[idx], others, verdict=True) > 0.0
            if parts is not None and not clear.all():
                clear[~clear] = ~obstacle_touch(robot, parts, links[idx[~clear]], others)
            free[idx] = clear
        obst_free[sel] = free
    return err, within, self_free, obst_free, mu


def filter_reference(robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
                     obstacles: list[Obstacle], mesh_decisions: bool = False) -> FilterVerdicts:
    """As filter_compiled, by the numpy reference, in chunks of bounded memory (the mesh
    decisions by mesh_decision.mesh_filter)."""
    k = q.shape[0]
    self_free = np.zeros(k, dtype=bool)
    obst_free = np.zeros(k, dtype=bool)
    within = robot.within_limits(q)
    err, mu = np.zeros(k), np.zeros(k)
    inside = np.flatnonzero(within)
    for start in range(0, inside.size, _NUMPY_CHUNK):  # bounded memory: ~6 kB per sample
        sel = inside[start:start + _NUMPY_CHUNK]
        links = robot.link_poses(q[sel])
        err[sel] = np.abs(links[:, 7, :3, :] - flange[target[sel], :3, :]).max(axis=(1, 2))
        mu[sel] = manipulability_of(robot.jacobian_from_links(links))
        free = self_collision_clearance(robot, links) > 0.0
        self_free[sel] = free
        obst_free[sel[free]] = obstacle_clearance(robot, links[free], obstacles,
                                                  verdict=True) > 0.0
    verdicts = err, within, self_free, obst_free, mu
    if mesh_decisions:
        from smmdesign.smm.filter.mesh_decision import mesh_filter

        verdicts = mesh_filter(robot, q, verdicts, obstacles)
    return verdicts
