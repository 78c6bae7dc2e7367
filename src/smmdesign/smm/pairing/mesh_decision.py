"""Arm–arm verdicts within the capsules' slack decided on the meshes (smm/mesh_verdict.py).

Rigid parts. For one target pair, the other arm's base, link 7 and tool are rigid: the same in
all its samples up to rounding (`dev`). The capsule test (target_pairs_kernel.touch_rigid) finds
the samples of this arm that surely clear those parts; each other sample is decided per part
pair: capsules apart (clearance - dev > 0) is apart, touching by more than the two parts' slack
is a contact, and in between coal decides on the meshes (the tool's capsules are its model:
slack 0). The
decision of a rigid part of this arm against a rigid part of the other (e.g. the two link 7s,
which the pepper task holds 12 cm apart for every design) is the same for every sample: it is
taken once per target pair. Every sample then either touches the other's rigid parts or is
apart from all of them, so the pair kernel can leave those capsule pairs out.

Moving parts. The pair kernel (arm_arm_kernel.pair_kernel) takes the parts' slack, at most
`smm.arm_arm_mesh_band`, as a band: a sample pair whose capsules touch only within it is
returned undecided, and is decided here on the meshes, each (sample, part) pose built once
per target pair. (Capsule pairs touching by more stay contacts: a cost bound, conservative.)
"""

from __future__ import annotations

import coal
import numpy as np

from smmdesign.robot.model import Robot
from smmdesign.smm.hull_separation_kernel import hulls_apart
from smmdesign.smm.mesh_verdict import Parts, collide, hull_points, parts_of
from smmdesign.smm.segment_distance import segment_distance

_ROUNDING = 1e-9  # [m] added to the rigid parts' deviation: rounding of the poses


def _deviation(poses: np.ndarray, extent: np.ndarray, rigid_links: tuple[int, ...]) -> float:
    """Largest displacement [m] of a point within `extent` (per link) of its link origin between
    the links' poses (m, 8, 4, 4) and those of sample 0, over the rigid links."""
    out = 0.0
    for link in rigid_links:
        rot = np.linalg.norm(poses[:, link, :3, :3] - poses[0, link, :3, :3], axis=(1, 2))
        pos = np.linalg.norm(poses[:, link, :3, 3] - poses[0, link, :3, 3], axis=1)
        out = max(out, float((rot * extent[link] + pos).max()))
    return out + _ROUNDING


def _extent(parts: Parts, a: np.ndarray, b: np.ndarray, pose7: np.ndarray) -> np.ndarray:
    """(8,) bound on the distance of each link's geometry from its link origin [m] (link 7's
    with the tool's capsules, given in the world at link-7 pose `pose7`)."""
    out = np.array([np.linalg.norm(v, axis=1).max() if v is not None else 0.0
                    for v in parts.vertices[:8]])
    ends = np.concatenate([a, b]) - pose7[:3, 3]
    out[7] = max(out[7], float(np.linalg.norm(ends, axis=1).max()))
    return out


def touch_rigid_meshes(parts: tuple[Parts, Parts], poses: tuple[np.ndarray, np.ndarray],
                       ends: tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]],
                       radii: tuple[np.ndarray, np.ndarray], apart: np.ndarray,
                       rigid_links: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Samples of arm 0 that touch arm 1's rigid parts in every sample of arm 1, on the meshes
    (part pairs a plane separates by more than the margin are apart; coal decides the rest).

    Args:
        parts: The two arms' parts.
        poses: World link poses of both arms' samples, (n, 8, 4, 4) and (m, 8, 4, 4).
        ends: Capsule ends in the world, ((n, C, 3) twice) and ((m, C', 3) twice) [m].
        radii: Capsule radii (C,), (C',) [m].
        apart: (n,) bool, the capsule test's samples apart from arm 1's rigid parts.
        rigid_links: The links that are rigid for a target pair (base, link 7).

    Returns:
        dead (n,) bool: the sample touches arm 1's rigid parts; apart (n,) bool: it clears
        every one of them (= not dead).
    """
    p0, p1 = parts
    (a0, b0), (a1, b1) = ends
    r0, r1 = radii
    n = a0.shape[0]
    dead = np.zeros(n, dtype=bool)
    todo = np.flatnonzero(~apart)
    if todo.size == 0:
        return dead, apart.copy()
    rigid1 = np.flatnonzero(np.isin(p1.link[p1.of_capsule], rigid_links))  # capsules of arm 1
    dev = _deviation(poses[1], _extent(p1, a1[0], b1[0], poses[1][0, 7]), rigid_links)
    # Clearances of this arm's capsules to arm 1's rigid ones at its sample 0, per part pair.
    g = (segment_distance(a0[todo][:, :, None], b0[todo][:, :, None], a1[0, rigid1][None, None],
                          b1[0, rigid1][None, None]) - (r0[:, None] + r1[rigid1][None]))
    part0, part1 = p0.of_capsule, p1.of_capsule[rigid1]
    u0, u1 = np.unique(part0), np.unique(part1)
    gp = np.full((todo.size, u0.size, u1.size), np.inf)
    for x, p in enumerate(u0):
        for y, q in enumerate(u1):
            gp[:, x, y] = g[:, part0 == p][:, :, part1 == q].min(axis=(1, 2))
    band = p0.slack[u0][:, None] + p1.slack[u1][None, :]
    sure = (gp + dev <= -band).any(axis=(1, 2))
    open_ = (gp - dev <= 0.0) & ~sure[:, None, None]
    rigid0 = np.isin(p0.link[u0], rigid_links)
    own_dev = _deviation(poses[0][todo], _extent(p0, a0[todo[0]], b0[todo[0]],
                                                 poses[0][todo[0], 7]), rigid_links)
    # Every open part pair, as (sample, part of arm 0, part of arm 1): a rigid part of this arm
    # against a rigid one of the other is the same for every sample (its sample todo[0]).
    s_i, x_i, y_i = np.nonzero(open_)
    same = rigid0[x_i]
    k_i = np.where(same, todo[0], todo[s_i])
    margin = np.where(same, dev + own_dev, dev)
    (v0, vp0, pr0), (v1, vp1, pr1) = hull_points(p0), hull_points(p1)
    pa, pb = u0[x_i], u1[y_i]
    apart_i = hulls_apart(poses[0], p0.link, v0, vp0, pr0, poses[1], p1.link, v1, vp1, pr1,
                          k_i, pa, np.zeros_like(k_i), pb, margin)
    cache: dict[tuple[int, int], bool] = {}
    hit = sure.copy()
    for z in np.flatnonzero(~apart_i).tolist():
        s = int(s_i[z])
        if hit[s]:
            continue
        p, q, k = int(pa[z]), int(pb[z]), int(k_i[z])
        if same[z] and (p, q) in cache:
            hit[s] = cache[(p, q)]
            continue
        touch = collide(p0, p, p0.transform(poses[0][k, p0.link[p]], p),
                        p1, q, p1.transform(poses[1][0, p1.link[q]], q), float(margin[z]))
        if same[z]:
            cache[(p, q)] = touch
        hit[s] = touch
    dead[todo] = hit
    return dead, ~dead


class TargetMeshes:
    """The two arms' samples of one target pair, their world link poses and part transforms.

    Attributes:
        parts: The two arms' parts.
        poses: World link poses of each arm's samples, (n, 8, 4, 4) and (m, 8, 4, 4).
    """

    def __init__(self, parts: tuple[Parts, Parts], poses: tuple[np.ndarray, np.ndarray],
                 rigid_links: tuple[int, ...]) -> None:
        self.parts = parts
        self.poses = poses
        self.rigid_links = rigid_links
        self._tf: tuple[dict[tuple[int, int], coal.Transform3s], ...] = ({}, {})

    def transform(self, arm: int, k: int, p: int) -> coal.Transform3s:
        """Part p of arm `arm` at its sample k (built once)."""
        key = (k, p)
        tf = self._tf[arm].get(key)
        if tf is None:
            parts = self.parts[arm]
            tf = self._tf[arm][key] = parts.transform(self.poses[arm][k, parts.link[p]], p)
        return tf

    def rigid(self, ends: tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]],
              radii: tuple[np.ndarray, np.ndarray], apart: tuple[np.ndarray, np.ndarray]
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """touch_rigid_meshes both ways: dead0, apart0, dead1, apart1."""
        p, q, links = self.parts, self.poses, self.rigid_links
        dead0, apart0 = touch_rigid_meshes(p, q, ends, radii, apart[0], links)
        dead1, apart1 = touch_rigid_meshes((p[1], p[0]), (q[1], q[0]), (ends[1], ends[0]),
                                           (radii[1], radii[0]), apart[1], links)
        return dead0, apart0, dead1, apart1

    def compatible(self, i0: np.ndarray, i1: np.ndarray, ptr: np.ndarray,
                   open_caps: np.ndarray) -> np.ndarray:
        """(U,) bool: sample pairs (i0[u], i1[u]) whose meshes are apart on every part pair of
        their open capsule pairs (open_caps[ptr[u]:ptr[u + 1]], p = c * C1 + d: the pair
        kernel's capsule pairs touching within their band). Part pairs whose hulls a plane
        separates (hull_separation_kernel.py) are apart; coal decides the others."""
        parts0, parts1 = self.parts
        n1 = parts1.of_capsule.size
        u = np.repeat(np.arange(i0.size), np.diff(ptr))
        n_p0, n_p1 = parts0.link.size, parts1.link.size
        key = np.unique((u * n_p0 + parts0.of_capsule[open_caps // n1]) * n_p1
                        + parts1.of_capsule[open_caps % n1])
        u, p, q = key // (n_p0 * n_p1), key // n_p1 % n_p0, key % n_p1
        k0, k1 = i0[u], i1[u]
        (v0, vp0, r0), (v1, vp1, r1) = hull_points(parts0), hull_points(parts1)
        apart = hulls_apart(self.poses[0], parts0.link, v0, vp0, r0, self.poses[1], parts1.link,
                            v1, vp1, r1, k0, p, k1, q, np.zeros(k0.size))
        ok = np.ones(i0.size, dtype=bool)
        for x in np.flatnonzero(~apart).tolist():
            w = int(u[x])
            if ok[w]:
                pa, pb = int(p[x]), int(q[x])
                ok[w] = not collide(parts0, pa, self.transform(0, int(k0[x]), pa), parts1, pb,
                                    self.transform(1, int(k1[x]), pb))
        return ok


class PairMeshes:
    """The mesh decisions of one arm pair (robots with tools, bases in the world).

    Attributes:
        parts: The two arms' parts.
        band: (C0, C1) [m] the pair kernel's band: each capsule pair's slack (its parts'),
            at most `band_max`.
    """

    def __init__(self, robots: tuple[Robot, Robot], bases_in_world: np.ndarray,
                 parts: tuple[Parts, Parts], rigid_links: tuple[int, ...],
                 band_max: float) -> None:
        self.robots = robots
        self.bases = bases_in_world
        self.parts = parts
        self.rigid_links = rigid_links
        self.band = np.minimum(parts[0].slack[parts[0].of_capsule][:, None]
                               + parts[1].slack[parts[1].of_capsule][None, :], band_max)

    @classmethod
    def of(cls, robots: tuple[Robot, Robot], bases_in_world: np.ndarray,
           rigid_links: tuple[int, ...], band_max: float) -> PairMeshes | None:
        """The arm pair's mesh decisions, or None when an arm has no collision meshes."""
        p0, p1 = parts_of(robots[0]), parts_of(robots[1])
        if p0 is None or p1 is None:
            return None
        return cls(robots, bases_in_world, (p0, p1), rigid_links, band_max)

    def target(self, q0: np.ndarray, q1: np.ndarray) -> TargetMeshes:
        """The samples (n, 7), (m, 7) of one target pair."""
        poses = (self.bases[0] @ self.robots[0].link_poses(q0),
                 self.bases[1] @ self.robots[1].link_poses(q1))
        return TargetMeshes(self.parts, poses, self.rigid_links)
