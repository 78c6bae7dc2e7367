"""Arm–arm collision between the two arms' feasible sets.

For target pair i, U_P (arm 0's feasible samples for P_i) and U_C (arm 1's for C_i) are put in
the world frame through the base poses; sample pair (q0, q1) is compatible (c_ij = 1) when no
capsule of arm 0 (links and tool) touches any capsule of arm 1 (clearance > 0, as in the
Filter). With arc weights w0_i, w1_j (unit weights for a set of zero total length, as MD does):

- pair_feasible: some c_ij = 1;
- compatible fraction: Σ c_ij w0_i w1_j / (Σ w0_i Σ w1_j);
- M_pair = max over compatible pairs of min(μ0_i, μ1_j), 0 when none;
- MD_arm0 = Σ c_ij w0_i w1_j μ0_i / Σ c_ij w0_i w1_j, MD_arm1 likewise with μ1_j, and
  MD_pair = min(MD_arm0, MD_arm1), 0 when none. When every pair is compatible MD_arm0 is
  MD(U_P) and MD_arm1 is MD(U_C): then the paper's values are returned as they are.

Exact over the sampled sets (arm_arm_kernel.py: bounding-volume trees over the samples;
target_pairs_kernel.py: capsule ends, the near-rigid test and the loop over target pairs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smmdesign.robot.model import Robot
from smmdesign.smm.compute import SMM

# Links that move little within one target's SMM, tested first against the other arm's samples:
# base and flange (and tool) are fixed, link 6 turns only with q7 about the flange's axis.
RIGID_LINKS = (0, 6, 7)
MESH_RIGID_LINKS = (0, 7)  # rigid within one target's SMM: the mesh decisions' rigid parts


@dataclass(frozen=True)
class PairCompatibility:
    """Arm–arm results per target pair (N pairs).

    Attributes:
        pair_feasible: (N,) bool, a compatible (q0, q1) exists.
        compatible_fraction: (N,) weighted fraction of U_P × U_C that is compatible (0 when a
            set is empty).
        m_pair: (N,) M_pair.
        md_pair: (N,) MD_pair.
        md_arms: (N, 2) MD_arm0, MD_arm1 (0 where no compatible pair).
        best_q: (N, 2, 7) the compatible pair with the best min(μ0, μ1); NaN where none.
        node_pairs: (N,) node pairs the traversal visited (work done).
    """

    pair_feasible: np.ndarray
    compatible_fraction: np.ndarray
    m_pair: np.ndarray
    md_pair: np.ndarray
    md_arms: np.ndarray
    best_q: np.ndarray
    node_pairs: np.ndarray


def capsules_in_world(robot: Robot, base_in_world: np.ndarray,
                      q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Capsule ends of the arm (links and tool) in the world, (n, 7) -> (n, C, 3) twice [m]."""
    from smmdesign.smm.pairing.target_pairs_kernel import capsule_ends

    return capsule_ends(np.ascontiguousarray(q, dtype=float),
                        *_capsule_frame(robot, base_in_world))


def _capsule_frame(robot: Robot, base_in_world: np.ndarray) -> tuple[np.ndarray, ...]:
    """The arm's arguments of capsule_ends after q: joint transforms, base pose, capsules."""
    caps = robot.capsules
    return (robot.parent_to_joint, np.asarray(base_in_world, dtype=float),
            caps.link.astype(np.int64), caps.a, caps.b)


def feasible_by_target(smm: SMM) -> tuple[np.ndarray, np.ndarray]:
    """The feasible samples grouped by target, each group in SMM order: indices (K,) and
    offsets (n_targets + 1,), target i's samples being indices[offsets[i]:offsets[i + 1]]."""
    idx = np.flatnonzero(smm.feasible)
    target = smm.target[idx]
    if np.any(target[1:] < target[:-1]):  # SMMs come sorted by target; others are sorted here
        idx = idx[np.argsort(target, kind="stable")]
        target = smm.target[idx]
    return idx, np.searchsorted(target, np.arange(smm.n_targets + 1))


def _weights(w: np.ndarray) -> np.ndarray:
    return w if w.sum() > 0 else np.ones_like(w)


def pair_compatibility(robots: tuple[Robot, Robot], bases_in_world: np.ndarray,
                       smms: tuple[SMM, SMM], paper_md: np.ndarray,
                       paper_m: np.ndarray, best_only: bool = False,
                       mesh_band: float = 0.0) -> PairCompatibility:
    """Arm–arm compatibility of the feasible sets of every target pair.

    Args:
        robots: Arm 0 and arm 1 (each with its tool), as used for their SMMs.
        bases_in_world: (2, 4, 4) base poses.
        smms: Arm 0's SMM of the P targets and arm 1's of the C targets (same N).
        paper_md: (N, 2) MD(U_P), MD(U_C) (returned unchanged when every pair is compatible).
        paper_m: (N, 2) M(U_P), M(U_C) (likewise).
        best_only: Only pair_feasible, M_pair and best_q are needed (a branch-and-bound
            search in μ order); compatible_fraction, md_pair and md_arms are then all NaN.
        mesh_band: > 0: decide the contacts on the collision meshes (mesh_decision.py):
            those with the other arm's rigid parts (base, link 7, tool) within their slack,
            the others within their slack but at most mesh_band [m]; 0: the capsules alone.

    Returns:
        The per-pair results.
    """
    if mesh_band > 0.0:
        return _with_meshes(robots, bases_in_world, smms, paper_md, paper_m, best_only,
                            mesh_band)
    from smmdesign.smm.pairing.target_pairs_kernel import all_pairs_kernel

    (order0, start0), (order1, start1) = (feasible_by_target(s) for s in smms)
    rigid = [np.isin(r.capsules.link, RIGID_LINKS) for r in robots]
    arm_args = []
    for k in range(2):
        fixed, base, link, cap_a, cap_b = _capsule_frame(robots[k], bases_in_world[k])
        arm_args += [fixed, np.ascontiguousarray(base), link, cap_a, cap_b,
                     robots[k].capsules.radius, rigid[k]]
    out, best_ij, visited = all_pairs_kernel(
        *(np.ascontiguousarray(x.q, dtype=float) for x in smms), order0, start0, order1, start1,
        *(np.ascontiguousarray(x.arc_weight, dtype=float) for x in smms),
        *(np.ascontiguousarray(x.mu, dtype=float) for x in smms), *arm_args, best_only)
    feasible = out[:, 0] > 0.0
    best_q = np.full((out.shape[0], 2, 7), np.nan)
    best_q[feasible, 0] = smms[0].q[best_ij[feasible, 0]]
    best_q[feasible, 1] = smms[1].q[best_ij[feasible, 1]]
    m_pair, frac, md_arms = out[:, 2].copy(), out[:, 1].copy(), out[:, 3:5].copy()
    if best_only:
        frac[:] = np.nan
        md_arms[:] = np.nan
        return PairCompatibility(feasible, frac, m_pair, np.full(frac.shape, np.nan), md_arms,
                                 best_q, visited)
    every = feasible & np.isnan(md_arms[:, 0])  # every pair compatible: the paper's values
    md_arms[every] = paper_md[every]
    m_pair[every] = paper_m[every].min(axis=1)
    return PairCompatibility(feasible, frac, m_pair, md_arms.min(axis=1), md_arms, best_q,
                             visited)


def _with_meshes(robots: tuple[Robot, Robot], bases_in_world: np.ndarray,
                 smms: tuple[SMM, SMM], paper_md: np.ndarray, paper_m: np.ndarray,
                 best_only: bool, mesh_band: float) -> PairCompatibility:
    """pair_compatibility with the contacts decided on the meshes (mesh_band > 0)."""
    from smmdesign.smm.pairing.arm_arm_kernel import pair_kernel
    from smmdesign.smm.pairing.mesh_decision import PairMeshes
    from smmdesign.smm.pairing.target_pairs_kernel import (
        capsule_ends,
        pair_values,
        touch_rigid,
    )

    n = smms[0].n_targets
    feasible = np.zeros(n, dtype=bool)
    frac, m_pair, md_pair = np.zeros(n), np.zeros(n), np.zeros(n)
    md_arms = np.zeros((n, 2))
    best_q = np.full((n, 2, 7), np.nan)
    visited = np.zeros(n, dtype=np.int64)
    (order0, start0), (order1, start1) = (feasible_by_target(s) for s in smms)
    both = (np.diff(start0) > 0) & (np.diff(start1) > 0)
    r0, r1 = robots[0].capsules.radius, robots[1].capsules.radius
    frame0, frame1 = (_capsule_frame(r, b) for r, b in zip(robots, bases_in_world, strict=True))
    rigid_links = MESH_RIGID_LINKS  # the mesh decisions take link 6 as moving (q7 turns it)
    meshes = PairMeshes.of(robots, bases_in_world, rigid_links, mesh_band)
    rigid = [np.isin(r.capsules.link, rigid_links) for r in robots]
    band = meshes.band
    for i in np.flatnonzero(both):
        idx0, idx1 = order0[start0[i]:start0[i + 1]], order1[start1[i]:start1[i + 1]]
        a0, b0 = capsule_ends(smms[0].q[idx0], *frame0)
        a1, b1 = capsule_ends(smms[1].q[idx1], *frame1)
        w0, w1 = _weights(smms[0].arc_weight[idx0]), _weights(smms[1].arc_weight[idx1])
        mu0, mu1 = smms[0].mu[idx0], smms[1].mu[idx1]
        # Samples touching the other arm's near-rigid parts (RIGID_LINKS) in all its samples.
        dead0, apart0 = touch_rigid(a0, b0, r0, a1, b1, r1, rigid[1])
        dead1, apart1 = touch_rigid(a1, b1, r1, a0, b0, r0, rigid[0])
        target = meshes.target(smms[0].q[idx0], smms[1].q[idx1])
        dead0, apart0, dead1, apart1 = target.rigid(((a0, b0), (a1, b1)), (r0, r1),
                                                    (apart0, apart1))
        live0, live1 = ~dead0, ~dead1
        if not (live0.any() and live1.any()):
            continue
        # Capsule pairs with a rigid part that every live sample is known to clear.
        skip = np.zeros((r0.size, r1.size), dtype=bool)
        if apart0[live0].all():
            skip[:, rigid[1]] = True
        if apart1[live1].all():
            skip[rigid[0], :] = True
        s, t = np.zeros(idx0.size), np.zeros(idx1.size)
        s_count, t_count = np.zeros(idx0.size), np.zeros(idx1.size)
        (s[live0], t[live1], s_count[live0], t_count[live1], best, bi, bj, visited[i], und,
         open_caps) = pair_kernel(a0[live0], b0[live0], r0, w0[live0], mu0[live0], a1[live1],
                                  b1[live1], r1, w1[live1], mu1[live1], skip, best_only, band)
        if und.shape[0] > 1:  # sample pairs within the band: meshes
            u0, u1 = np.flatnonzero(live0)[und[:-1, 0]], np.flatnonzero(live1)[und[:-1, 1]]
            ok = target.compatible(u0, u1, und[:, 2], open_caps)
            u0, u1, und = u0[ok], u1[ok], und[:-1][ok]
            np.add.at(s, u0, w1[u1])
            np.add.at(t, u1, w0[u0])
            np.add.at(s_count, u0, 1.0)
            np.add.at(t_count, u1, 1.0)
            v = np.minimum(mu0[u0], mu1[u1])
            if v.size and v.max() > best:
                k = int(np.argmax(v))
                best, bi, bj = float(v[k]), int(und[k, 0]), int(und[k, 1])
        if bi < 0:
            continue
        bi, bj = np.flatnonzero(live0)[bi], np.flatnonzero(live1)[bj]
        feasible[i] = True
        best_q[i, 0], best_q[i, 1] = smms[0].q[idx0[bi]], smms[1].q[idx1[bj]]
        if best_only:
            frac[i] = md_pair[i] = np.nan
            md_arms[i] = np.nan
            m_pair[i] = best
            continue
        frac[i], md0, md1, every = pair_values(s, t, s_count, t_count, w0, w1, mu0, mu1)
        md_arms[i] = paper_md[i] if every else (md0, md1)
        md_pair[i] = md_arms[i].min()
        m_pair[i] = paper_m[i].min() if every else best
    if best_only:
        frac[:], md_pair[:], md_arms[:] = np.nan, np.nan, np.nan
    return PairCompatibility(feasible, frac, m_pair, md_pair, md_arms, best_q, visited)
