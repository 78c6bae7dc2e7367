"""Freedom about the approach axis: a role's target counts as reached in any of k rotations
about its tool z axis (a cutter or gripper symmetric about it, or one that may approach from
another side).

A target T of a role with k samples stands for the k frames T·Rz(2πj/k), j = 0..k−1 (rotated in
the target frame). The arm's SMM is computed for all of them, stacked rotation-major (row
j·N + i is target i in rotation j), and then, per target i:

- reached: some rotation is reached (the feasible set U_i is the union over the rotations);
- M = max over the rotations of M(U_i,j) (= M of the union), MD = max over the rotations of
  MD(U_i,j): the best rotation is used, as a controller would pick it;
- with the arm–arm check, each arm may take its own rotation: a pair succeeds when some
  rotation pair (j0, j1) has a compatible (q0, q1); M_pair and MD_pair are the best over the
  rotation pairs (M_pair is then the best over U_0 × U_1 of the unions), and the compatible
  fraction is that of U_0 × U_1 over the unions.

With k = 1 for every role nothing here runs: StudyModel.evaluate is today's.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from smmdesign.metric.criteria import (
    best_configurations,
    manipulability_density,
    max_manipulability,
    reachable,
)
from smmdesign.metric.rotation_settings import FreeRotation  # noqa: F401  (re-exported)
from smmdesign.robot.model import Robot
from smmdesign.smm.compute import SMM
from smmdesign.smm.pairing.arm_arm import PairCompatibility, pair_compatibility


def rotated_targets(frames: np.ndarray, k: int) -> np.ndarray:
    """The k rotations of each target about its z axis, rotation-major.

    Args:
        frames: (N, 4, 4) target frames.
        k: Rotations Rz(2πj/k), j = 0..k−1.

    Returns:
        (k·N, 4, 4): row j·N + i is frames[i] · Rz(2πj/k); frames itself when k = 1.
    """
    frames = np.asarray(frames, dtype=float)
    if k == 1:
        return frames
    angle = 2.0 * np.pi * np.arange(k) / k
    rz = np.zeros((k, 4, 4))
    rz[:, 0, 0] = rz[:, 1, 1] = np.cos(angle)
    rz[:, 1, 0] = np.sin(angle)
    rz[:, 0, 1] = -rz[:, 1, 0]
    rz[:, 2, 2] = rz[:, 3, 3] = 1.0
    return np.einsum("iab,jbc->jiac", frames, rz).reshape(k * frames.shape[0], 4, 4)


def rotation_slice(smm: SMM, j: int, n: int) -> SMM:
    """The samples of rotation j of an SMM of k·N rotation-major targets, as an SMM of N."""
    sel = (smm.target >= j * n) & (smm.target < (j + 1) * n)
    parts = {}
    for f in dataclasses.fields(smm):  # every per-sample array sliced, the rest kept
        value = getattr(smm, f.name)
        per_sample = isinstance(value, np.ndarray) and value.shape[:1] == (len(smm),)
        parts[f.name] = value[sel] if per_sample else value
    parts["target"] = parts["target"] - j * n
    return dataclasses.replace(smm, **{**parts, "n_targets": n})


def best_over_rotations(values: np.ndarray, k: int) -> np.ndarray:
    """Max over the k rotations of per-target values (k·N, …) → (N, …)."""
    return values.reshape(k, -1, *values.shape[1:]).max(axis=0)


def best_rotation(m: np.ndarray, k: int) -> np.ndarray:
    """The rotation of the largest M of each target, (k·N,) → (N,) int (the lowest on ties)."""
    return np.argmax(m.reshape(k, -1), axis=0)


def pick_rotation(values: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """values (k·N, …) of rotation `rotation[i]` for each target i → (N, …)."""
    n = rotation.shape[0]
    return values[rotation * n + np.arange(n)]


def _feasible_length(smm: SMM, n: int) -> np.ndarray:
    """Arc length of each target's feasible set, (N,)."""
    return np.bincount(smm.target[smm.feasible], smm.arc_weight[smm.feasible], n)


def _feasible_count(smm: SMM, n: int) -> np.ndarray:
    return np.bincount(smm.target[smm.feasible], minlength=n).astype(float)


@dataclass(frozen=True)
class RotationPairing:
    """The arm–arm results over the rotation pairs (N target pairs).

    Attributes:
        compatibility: As one pair_compatibility gives them, over the rotations (module doc);
            md_arms and best_q are those of the best rotation pair (MD_pair, M_pair).
        best_rotation: (N, 2) the rotations (j0, j1) of best_q; −1 where no pair fits.
    """

    compatibility: PairCompatibility
    best_rotation: np.ndarray


def pair_over_rotations(robots: tuple[Robot, Robot], bases_in_world: np.ndarray,
                        smms: tuple[SMM, SMM], ks: tuple[int, int],
                        md: Sequence[np.ndarray], m: Sequence[np.ndarray],
                        mesh_band: float = 0.0) -> RotationPairing:
    """Arm–arm compatibility when each arm's targets have ks[arm] rotations.

    Args:
        robots: Arm 0 and arm 1 (each with its tool).
        bases_in_world: (2, 4, 4) base poses.
        smms: Each arm's SMM of its k·N rotation-major targets.
        ks: The rotations of each arm's role.
        md: Per-arm MD of every rotated target: (k0·N,) and (k1·N,).
        m: Per-arm M of every rotated target, likewise.
        mesh_band: As pair_compatibility's (`smm.arm_arm_mesh_band`), for every rotation pair.

    Returns:
        The results per target pair, every rotation pair (j0, j1) checked by pair_compatibility.
    """
    n = smms[0].n_targets // ks[0]
    parts = [[rotation_slice(s, j, n) for j in range(k)] for s, k in zip(smms, ks, strict=True)]
    # Weights of each rotation's feasible set in the union: arc length, or sample counts
    # where the whole union has zero length (as pair_compatibility weighs one set).
    weights = []
    for arm in range(2):
        length = np.stack([_feasible_length(s, n) for s in parts[arm]])  # (k, N)
        count = np.stack([_feasible_count(s, n) for s in parts[arm]])
        weights.append(np.where(length.sum(axis=0) > 0, length, count))
    feasible = np.zeros(n, dtype=bool)
    compat, m_pair, md_pair = np.zeros(n), np.zeros(n), np.zeros(n)
    md_arms, best_q = np.zeros((n, 2)), np.full((n, 2, 7), np.nan)
    best_rot, visited = np.full((n, 2), -1, dtype=np.int64), np.zeros(n, dtype=np.int64)
    for j0, s0 in enumerate(parts[0]):
        for j1, s1 in enumerate(parts[1]):
            rows = (j0 * n + np.arange(n), j1 * n + np.arange(n))
            pc = pair_compatibility(robots, bases_in_world, (s0, s1),
                                    np.stack([md[0][rows[0]], md[1][rows[1]]], axis=1),
                                    np.stack([m[0][rows[0]], m[1][rows[1]]], axis=1),
                                    mesh_band=mesh_band)
            feasible |= pc.pair_feasible
            compat += pc.compatible_fraction * weights[0][j0] * weights[1][j1]
            better_m = (pc.pair_feasible & (best_rot[:, 0] < 0)) | (pc.m_pair > m_pair)
            m_pair = np.where(better_m, pc.m_pair, m_pair)
            best_q[better_m] = pc.best_q[better_m]
            best_rot[better_m] = (j0, j1)
            better_md = pc.md_pair > md_pair
            md_pair = np.where(better_md, pc.md_pair, md_pair)
            md_arms[better_md] = pc.md_arms[better_md]
            visited += pc.node_pairs
    total = weights[0].sum(axis=0) * weights[1].sum(axis=0)
    fraction = np.where(total > 0, compat / np.where(total > 0, total, 1.0), 0.0)
    return RotationPairing(PairCompatibility(feasible, fraction, m_pair, md_pair, md_arms,
                                             best_q, visited), best_rot)


@dataclass(frozen=True)
class RotatedCriteria:
    """One arm's criteria of N targets with k rotations each.

    Attributes:
        md, m: (k·N,) MD and M of every rotated target (rotation-major).
        target_md, target_m: (N,) the best over the rotations.
        reachable: (N,) bool, some rotation reached.
        best_q: (N, 7) the highest-μ feasible configuration over the rotations; NaN rows where
            none.
        rotation: (N,) the rotation of best_q (of the largest M; 0 where none is reached).
    """

    md: np.ndarray
    m: np.ndarray
    target_md: np.ndarray
    target_m: np.ndarray
    reachable: np.ndarray
    best_q: np.ndarray
    rotation: np.ndarray


def criteria_over_rotations(smm: SMM, k: int) -> RotatedCriteria:
    """M, MD, reachability and the best configuration of each target over its k rotations
    (with k = 1 exactly the criteria of metric.criteria)."""
    md, m = manipulability_density(smm), max_manipulability(smm)
    reach, best = reachable(smm), best_configurations(smm)
    n = smm.n_targets // k
    if k == 1:
        return RotatedCriteria(md, m, md, m, reach, best, np.zeros(n, dtype=np.int64))
    rotation = best_rotation(m, k)
    return RotatedCriteria(md, m, best_over_rotations(md, k), best_over_rotations(m, k),
                           best_over_rotations(reach, k), pick_rotation(best, rotation),
                           rotation)
