"""Generate and Filter: the sampled self-motion manifold of target poses (DESIGN.md §4).

The closed form is swept over a q7 grid and refined adaptively: an interval is bisected while two
consecutive samples of a branch are farther apart than `max_gap_rad` (max-norm over joints), or,
where a branch ends at a fold, while the branch is farther than that from the branch it meets.
Samples are then linked into curves (consecutive samples of a branch, plus joins of curve ends
within `max_gap_rad`: folds and branch exchanges), which gives arc-length weights and the
connected components (distinct self-motion manifolds).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from smmdesign.errors import SmmDesignError
from smmdesign.robot.model import Robot, manipulability_of
from smmdesign.smm.filter import (
    MOVING_LINKS,
    Obstacle,
    capsule_pairs,
    obstacle_clearance,
    self_collision_clearance,
)
from smmdesign.smm.ik import N_BRANCHES, ArmGeometry, angle_diff, ik_fixed_q7_margin

MAX_DEPTH = 30  # bisection levels below the grid step
BACKENDS = ("numba", "numpy")


def _ik_margin(geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray, backend: str
               ) -> tuple[np.ndarray, np.ndarray]:
    if backend == "numba":
        from smmdesign.smm.kernels import ik_kernel

        return ik_kernel(np.ascontiguousarray(flange), np.ascontiguousarray(q7),
                         *geom.kernel_args())
    return ik_fixed_q7_margin(geom, flange, q7)


def _ik(geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray, backend: str
        ) -> tuple[np.ndarray, np.ndarray]:
    q, margin = _ik_margin(geom, flange, q7, backend)
    return q, margin <= 0.0
_FLIP_S4, _FLIP_S6 = 4, 2  # branch index bits: b = 4*s4 + 2*s6 + s2


@dataclass(frozen=True)
class SMM:
    """Sampled self-motion manifolds of one or more target poses (K samples).

    Attributes:
        q: Configurations [rad], (K, 7); joints 1, 3, 5, 7 in [-π, π), others in their limit window.
        target: Index of the target pose of each sample, (K,).
        branch: Closed-form branch 0..7, (K,).
        component: Connected component (distinct SMM) per target, numbered from 0, (K,).
        within_limits, self_collision_free, obstacle_free: Filter stages, (K,) bool; a later
            stage is only evaluated where the earlier ones passed (False otherwise).
        feasible: Passed every stage, (K,) bool: the set U.
        mu: Manipulability sqrt(det(J Jᵀ)) of every sample within the joint limits; 0 for the
            others, which are not configurations of the robot, (K,).
        arc_weight: Joint-space arc length [rad] each sample stands for, (K,).
        n_targets: Number of target poses.
    """

    q: np.ndarray
    target: np.ndarray
    branch: np.ndarray
    component: np.ndarray
    within_limits: np.ndarray
    self_collision_free: np.ndarray
    obstacle_free: np.ndarray
    feasible: np.ndarray
    mu: np.ndarray
    arc_weight: np.ndarray
    n_targets: int

    def __len__(self) -> int:
        return int(self.q.shape[0])

    @property
    def stage(self) -> np.ndarray:
        """Filter stage that removed each sample: 0 kept, 1 limits, 2 self-collision, 3 obstacle."""
        out = np.zeros(len(self), dtype=np.int8)
        out[~self.obstacle_free] = 3
        out[~self.self_collision_free] = 2
        out[~self.within_limits] = 1
        return out

    def of_target(self, i: int) -> SMM:
        """The samples of target i as an SMM of one target."""
        sel = self.target == i
        return SMM(q=self.q[sel], target=np.zeros(int(sel.sum()), dtype=np.int64),
                   branch=self.branch[sel], component=self.component[sel],
                   within_limits=self.within_limits[sel],
                   self_collision_free=self.self_collision_free[sel],
                   obstacle_free=self.obstacle_free[sel], feasible=self.feasible[sel],
                   mu=self.mu[sel], arc_weight=self.arc_weight[sel], n_targets=1)


def _gap(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    return np.abs(angle_diff(qa, qb)).max(axis=-1)


def _fold_gap(q: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Per (sample, branch): distance to the nearer valid fold partner (flip s4 or s6), (n, 8)."""
    branches = np.arange(N_BRANCHES)
    out = np.full(valid.shape, np.inf)
    for flip in (_FLIP_S4, _FLIP_S6):
        partner = branches ^ flip
        g = np.where(valid[:, partner], _gap(q, q[:, partner]), np.inf)
        out = np.minimum(out, g)
    return out


def _split_needed(qa: np.ndarray, va: np.ndarray, qb: np.ndarray, vb: np.ndarray,
                  max_gap: float) -> np.ndarray:
    both = va & vb
    steep = both & (_gap(qa, qb) > max_gap)
    end_a = va & ~vb & (_fold_gap(qa, va) > max_gap)
    end_b = vb & ~va & (_fold_gap(qb, vb) > max_gap)
    return (steep | end_a | end_b).any(axis=1)


def _island_q7(geom: ArmGeometry, flange: np.ndarray, grid: np.ndarray, margin: np.ndarray,
               backend: str) -> tuple[np.ndarray, np.ndarray]:
    """Find branch pieces shorter than the grid step: where a branch's existence margin has a
    small local minimum between grid points, minimise it (golden section); return (tid, q7)
    of the minima that lie inside the branch (margin <= 0)."""
    m, n0, _ = margin.shape
    prev, nxt = np.roll(margin, 1, axis=1), np.roll(margin, -1, axis=1)
    curv = prev - 2 * margin + nxt
    with np.errstate(invalid="ignore", divide="ignore"):
        predicted = margin - (nxt - prev) ** 2 / (8 * curv)
    cand = ((margin > 0) & np.isfinite(margin) & (margin <= prev) & (margin <= nxt)
            & ((margin < 1e-2) | ((curv > 0) & (predicted <= 0))))
    t, k, b = np.nonzero(cand)
    if t.size == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0)
    h = grid[1] - grid[0]
    lo, hi = grid[k] - h, grid[k] + h
    ratio = (np.sqrt(5.0) - 1) / 2
    rows = np.arange(t.size)

    def f(x: np.ndarray) -> np.ndarray:
        return _ik_margin(geom, flange[t], x, backend)[1][rows, b]

    c, d = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
    fc, fd = f(c), f(d)
    best_x, best_f = np.where(fc < fd, c, d), np.minimum(fc, fd)
    for _ in range(40):
        left = fc < fd  # minimum lies in [lo, d]
        lo, hi = np.where(left, lo, c), np.where(left, d, hi)
        new_c = np.where(left, hi - ratio * (hi - lo), d)
        new_d = np.where(left, c, lo + ratio * (hi - lo))
        x_new = np.where(left, new_c, new_d)
        fx = f(x_new)
        fc, fd = np.where(left, fx, fd), np.where(left, fc, fx)
        c, d = new_c, new_d
        better = fx < best_f
        best_x, best_f = np.where(better, x_new, best_x), np.where(better, fx, best_f)
    inside = best_f <= 0.0
    x = best_x
    x = np.mod(x[inside] + np.pi, 2 * np.pi) - np.pi
    found = np.unique(np.stack([t[inside].astype(float), x], axis=1), axis=0)
    return found[:, 0].astype(np.int64), found[:, 1]


class _Samples:
    """Growable sample store (amortised doubling) with views of the filled part."""

    def __init__(self, tid: np.ndarray, q7: np.ndarray, q: np.ndarray, valid: np.ndarray) -> None:
        self._n = tid.shape[0]
        cap = max(2 * self._n, 16)
        self._tid = np.empty(cap, dtype=tid.dtype)
        self._q7 = np.empty(cap)
        self._q = np.empty((cap,) + q.shape[1:])
        self._v = np.empty((cap,) + valid.shape[1:], dtype=bool)
        self._put(0, tid, q7, q, valid)

    def _put(self, at: int, tid: np.ndarray, q7: np.ndarray, q: np.ndarray,
             valid: np.ndarray) -> None:
        end = at + tid.shape[0]
        self._tid[at:end], self._q7[at:end], self._q[at:end], self._v[at:end] = tid, q7, q, valid

    def append(self, tid: np.ndarray, q7: np.ndarray, q: np.ndarray, valid: np.ndarray
               ) -> np.ndarray:
        """Append samples; return their indices."""
        start, need = self._n, self._n + tid.shape[0]
        if need > self._tid.shape[0]:
            cap = 2 * need
            self._tid = np.resize(self._tid, cap)
            self._q7 = np.resize(self._q7, cap)
            self._q = np.resize(self._q, (cap,) + self._q.shape[1:])
            self._v = np.resize(self._v, (cap,) + self._v.shape[1:])
        self._put(start, tid, q7, q, valid)
        self._n = need
        return np.arange(start, need)

    @property
    def tid(self) -> np.ndarray:
        return self._tid[:self._n]

    @property
    def q7(self) -> np.ndarray:
        return self._q7[:self._n]

    @property
    def q(self) -> np.ndarray:
        return self._q[:self._n]

    @property
    def valid(self) -> np.ndarray:
        return self._v[:self._n]


def _sample(geom: ArmGeometry, flange: np.ndarray, step_deg: float, max_gap: float,
            backend: str = "numpy") -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Adaptive q7 sweep over all targets: (tid, q7, q (S,8,7), valid (S,8)) in (tid, q7) order."""
    m = flange.shape[0]
    n0 = max(4, int(round(360.0 / step_deg)))
    grid = -np.pi + 2 * np.pi * np.arange(n0) / n0
    tid = np.repeat(np.arange(m), n0)
    q7 = np.tile(grid, m)
    q, margin = _ik_margin(geom, flange[tid], q7, backend)
    it, iq7 = _island_q7(geom, flange, grid, margin.reshape(m, n0, N_BRANCHES), backend)
    valid = margin <= 0.0
    if it.size:
        iq, iv = _ik(geom, flange[it], iq7, backend)
        tid, q7 = np.r_[tid, it], np.r_[q7, iq7]
        q, valid = np.concatenate([q, iq]), np.concatenate([valid, iv])
        order = np.lexsort((q7, tid))
        tid, q7, q, valid = tid[order], q7[order], q[order], valid[order]
    # Intervals (left, right) as sample indices; the last one of each target wraps around.
    s = tid.shape[0]
    left = np.arange(s)
    right = left + 1
    last = np.r_[tid[1:] != tid[:-1], True]
    first = np.flatnonzero(np.r_[True, tid[1:] != tid[:-1]])
    right[last] = first
    width = np.mod(q7[right] - q7[left], 2 * np.pi)
    width[width == 0] = 2 * np.pi  # a target with a single sample
    buf = _Samples(tid, q7, q, valid)
    min_width = 2 * np.pi / n0 / 2.0**MAX_DEPTH
    for _ in range(MAX_DEPTH + 8):
        if backend == "numba":
            from smmdesign.smm.kernels import split_kernel

            split = split_kernel(buf.q, buf.valid, left, right, max_gap)
        else:
            split = _split_needed(buf.q[left], buf.valid[left], buf.q[right], buf.valid[right],
                                  max_gap)
        split &= width > min_width
        if not split.any():
            break
        left, right, width = left[split], right[split], width[split] / 2
        mid_q7 = buf.q7[left] + width
        mid_q7 = np.where(mid_q7 >= np.pi, mid_q7 - 2 * np.pi, mid_q7)
        mid_tid = buf.tid[left]
        mq, mv = _ik(geom, flange[mid_tid], mid_q7, backend)
        mid = buf.append(mid_tid, mid_q7, mq, mv)
        left, right = np.concatenate([left, mid]), np.concatenate([mid, right])
        width = np.concatenate([width, width])
    all_tid, all_q7, all_q, all_v = buf.tid, buf.q7, buf.q, buf.valid
    order = np.lexsort((all_q7, all_tid))
    return all_tid[order], all_q7[order], all_q[order], all_v[order]


def _link(tid: np.ndarray, q: np.ndarray, valid: np.ndarray, max_gap: float
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Curves through the valid (sample, branch) nodes: thinned nodes, components, arc weights.

    Consecutive samples of a branch within max_gap are linked; along each curve only the nodes
    needed to keep the spacing ≤ max_gap are kept; curve ends are then joined to the nearest
    other end within max_gap (folds, branch exchanges).
    """
    from smmdesign.smm.kernels import edge_kernel, thin_kernel

    s = tid.shape[0]
    nxt = np.arange(1, s + 1)
    last = np.r_[tid[1:] != tid[:-1], True]
    first_of = np.flatnonzero(np.r_[True, tid[1:] != tid[:-1]])
    nxt[last] = first_of  # cyclic within each target
    prv = np.empty(s, dtype=np.int64)
    prv[nxt] = np.arange(s)
    linked, _ = edge_kernel(q, valid, nxt, max_gap)
    keep, sa, sb, sbr, el = thin_kernel(q, valid, nxt, prv, linked, max_gap)
    node = np.full((s, N_BRANCHES), -1)
    n_nodes = int(keep.sum())
    node[keep] = np.arange(n_nodes)
    node_sample, node_branch = np.nonzero(keep)
    ea, eb = node[sa, sbr], node[sb, sbr]
    degree = np.bincount(np.r_[ea, eb], minlength=n_nodes)
    ends = np.flatnonzero(degree < 2)
    if ends.size > 1:
        et = tid[node_sample[ends]]  # ends are in sample order, hence sorted by target
        eq = q[node_sample[ends], node_branch[ends]]
        nearest = _nearest_end(et, eq, max_gap, "numba")
        ok = nearest >= 0
        pairs = np.unique(np.sort(np.stack([ends[ok], ends[nearest[ok]]], 1), axis=1), axis=0)
        pq = q[node_sample[pairs], node_branch[pairs]]  # (J, 2, 7)
        jl = np.linalg.norm(angle_diff(pq[:, 0], pq[:, 1]), axis=-1)
        ea, eb, el = np.r_[ea, pairs[:, 0]], np.r_[eb, pairs[:, 1]], np.r_[el, jl]
    weight = 0.5 * (np.bincount(ea, el, n_nodes) + np.bincount(eb, el, n_nodes))
    graph = coo_matrix((np.ones(ea.size), (ea, eb)), shape=(n_nodes, n_nodes))
    _, label = connected_components(graph, directed=False)
    return node_sample, node_branch, label, weight


def _nearest_end(end_tid: np.ndarray, end_q: np.ndarray, max_gap: float, backend: str
                 ) -> np.ndarray:
    """Nearest other curve end of the same target within max_gap (index into ends) or -1."""
    if backend == "numba":
        from smmdesign.smm.kernels import nearest_end_kernel

        return nearest_end_kernel(end_tid, np.ascontiguousarray(end_q), max_gap)
    d = np.abs(angle_diff(end_q[:, None], end_q[None, :])).max(-1)
    same = end_tid[:, None] == end_tid[None, :]
    d = np.where(same & ~np.eye(end_tid.size, dtype=bool), d, np.inf)
    nearest = d.argmin(axis=1)
    return np.where(d[np.arange(end_tid.size), nearest] <= max_gap, nearest, -1)


def _renumber_per_target(target: np.ndarray, label: np.ndarray) -> np.ndarray:
    """Component labels numbered 0.. within each target, in order of first appearance."""
    if label.size == 0:
        return label
    _, first = np.unique(label, return_index=True)
    order = np.argsort(first)
    ranks = np.empty_like(order)
    ranks[order] = np.arange(order.size)
    glob = ranks[np.unique(label, return_inverse=True)[1]]
    comp_target = target[first[order]]
    start = np.r_[0, np.flatnonzero(np.diff(comp_target)) + 1]
    base = np.zeros(order.size, dtype=np.int64)
    base[start] = start
    base = np.maximum.accumulate(base)
    return glob - base[glob]


def default_backend() -> str:
    """'numba' when numba imports (compiled fast path), else 'numpy' (reference path)."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is in environment.txt
        return "numpy"
    return "numba"


def compute_smm_batch(robot: Robot, poses_in_base: np.ndarray, step_deg: float = 0.5,
                      max_gap_rad: float = 0.02, obstacles: Sequence[Obstacle] = (),
                      geometry: ArmGeometry | None = None, backend: str | None = None) -> SMM:
    """Sampled, filtered SMMs of many tool poses (targets) in the robot's base frame.

    Args:
        robot: The arm.
        poses_in_base: Tool target poses, (M, 4, 4).
        step_deg: Initial q7 grid step [deg] (0 < step ≤ 90).
        max_gap_rad: Largest joint-space spacing of consecutive samples [rad] (max-norm).
        obstacles: Obstacles in the base frame, checked against the moving links.
        geometry: Precomputed closed-form constants (derived from `robot` when None).
        backend: 'numba' (compiled) or 'numpy' (reference); default_backend() when None.

    Returns:
        The SMM samples of all targets, ordered by (target, branch, q7).
    """
    poses = np.asarray(poses_in_base, dtype=float).reshape(-1, 4, 4)
    if not 0.0 < step_deg <= 90.0:
        raise SmmDesignError(f"step_deg must lie in (0, 90] degrees, got {step_deg!r}")
    if not 0.0 < max_gap_rad <= 1.0:
        raise SmmDesignError(f"max_gap_rad must lie in (0, 1] rad, got {max_gap_rad!r}")
    backend = backend if backend is not None else default_backend()
    if backend not in BACKENDS:
        raise SmmDesignError(f"backend must be one of {BACKENDS}, got {backend!r}")
    geom = geometry if geometry is not None else ArmGeometry.from_robot(robot)
    m = poses.shape[0]
    flange = poses.copy()
    flange[:, :3, 3] -= poses[:, :3, :3] @ robot.tool_offset
    finite = np.isfinite(flange).all(axis=(1, 2))
    flange[~finite] = np.eye(4)
    flange[~finite, 0, 3] = 1e3  # unreachable placeholder: no samples
    tid, _, q, valid = _sample(geom, flange, step_deg, max_gap_rad, backend)
    node_sample, node_branch, label, weight = _link(tid, q, valid, max_gap_rad)
    order = np.lexsort((node_sample, node_branch, tid[node_sample]))
    node_sample, node_branch = node_sample[order], node_branch[order]
    label, weight = label[order], weight[order]
    qk = np.ascontiguousarray(q[node_sample, node_branch])
    target = tid[node_sample]
    stages = _filter(robot, qk, target, flange, list(obstacles), backend)
    # Guard: every sample within limits reproduces its pose (drops numerically degenerate roots).
    good = stages[0] <= 1e-9
    _, within, self_free, obst_free, mu = stages
    if not good.all():
        qk, target, node_branch, label, weight, within, self_free, obst_free, mu = (
            x[good] for x in (qk, target, node_branch, label, weight, within, self_free,
                              obst_free, mu))
    return SMM(q=qk, target=target.astype(np.int64), branch=node_branch.astype(np.int8),
               component=_renumber_per_target(target, label), within_limits=within,
               self_collision_free=self_free, obstacle_free=obst_free, feasible=obst_free.copy(),
               mu=mu, arc_weight=weight, n_targets=m)


def _filter(robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
            obstacles: list[Obstacle], backend: str
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Pose error, stage masks (limits, self-collision, obstacles) and μ of samples q (K, 7)."""
    k = q.shape[0]
    self_free = np.zeros(k, dtype=bool)
    obst_free = np.zeros(k, dtype=bool)
    if backend == "numba":
        from smmdesign.environment import HalfSpace
        from smmdesign.smm.kernels import filter_kernel

        halfspaces = [o for o in obstacles if isinstance(o, HalfSpace)]
        others = [o for o in obstacles if not isinstance(o, HalfSpace)]
        caps = robot.capsules
        pi, pj = capsule_pairs(robot)
        hs_n = np.array([h.normal for h in halfspaces]).reshape(-1, 3)
        hs_d = np.array([h.offset for h in halfspaces], dtype=float)
        err, within, self_cl, hs_cl, mu = filter_kernel(
            q, target, flange, robot.parent_to_joint, robot.tool_offset, robot.joint_limits,
            caps.link, caps.a, caps.b, caps.radius, pi, pj,
            np.isin(caps.link, MOVING_LINKS), hs_n, hs_d)
        self_free[within] = self_cl[within] > 0.0
        obst_free[self_free] = hs_cl[self_free] > 0.0 if halfspaces else True
        if others and obst_free.any():
            sel = np.flatnonzero(obst_free)
            links = robot.link_poses(q[sel])
            obst_free[sel] = obstacle_clearance(robot, links, others) > 0.0
        return err, within, self_free, obst_free, mu
    within = robot.within_limits(q)
    links = robot.link_poses(q[within])
    err, mu = np.zeros(k), np.zeros(k)
    if links.shape[0]:
        err[within] = np.abs(links[:, 7, :3, :] - flange[target[within], :3, :]).max(axis=(1, 2))
        mu[within] = manipulability_of(robot.jacobian_from_links(links))
    self_free[within] = self_collision_clearance(robot, links) > 0.0
    obst_free[self_free] = obstacle_clearance(robot, links[self_free[within]], obstacles) > 0.0
    return err, within, self_free, obst_free, mu


def compute_smm(robot: Robot, pose_in_base: np.ndarray, step_deg: float = 0.5,
                max_gap_rad: float = 0.02, obstacles: Sequence[Obstacle] = ()) -> SMM:
    """Sampled, filtered SMM of one tool pose (4, 4) in the base frame; see compute_smm_batch."""
    pose = np.asarray(pose_in_base, dtype=float)
    if pose.shape != (4, 4):
        raise SmmDesignError(f"pose_in_base must be a (4, 4) matrix, got shape {pose.shape}")
    return compute_smm_batch(robot, pose[None], step_deg, max_gap_rad, obstacles)
