"""Samples at the joint limits: where a traced curve crosses a limit, the crossing is a sample."""

import dataclasses

import numpy as np
import pytest
from scipy.spatial import cKDTree

from smmdesign.errors import ConfigError
from smmdesign.robot import load_robot, load_xarm7
from smmdesign.smm import compute_smm_batch
from smmdesign.smm.angles import angle_diff, wrap_angles
from smmdesign.smm.continuation.limit_kernel import LIMIT_MARGIN, bounded_joints
from smmdesign.smm.continuation.tracer import trace_smm
from smmdesign.smm.generate import wrap_low_of

TWO_PI = 2 * np.pi
MAX_GAP = 0.02
ARC = 0.01  # [rad] length of the constructed in-limit arcs, half max_gap


@pytest.fixture(scope="module")
def panda():
    return load_robot("panda")


def _curve_lengths(res) -> dict[tuple[int, int], float]:
    """Sum of the arc weights of each (target, curve)."""
    out: dict[tuple[int, int], float] = {}
    for t, c, w in zip(res.target, res.curve, res.arc_weight, strict=True):
        out[(int(t), int(c))] = out.get((int(t), int(c)), 0.0) + float(w)
    return out


def _null_vector(arm, q: np.ndarray) -> np.ndarray:
    """Unit null vector of the tool Jacobian at q (7,)."""
    return np.linalg.svd(arm.jacobian(q))[2][-1]


def test_bounded_joints_follow_the_wrap_convention(panda):
    """Joints with ranges ≥ 2π never leave their limits (the xArm7's 1, 3, 5, 7); all of the
    Panda's are bounded; a joint whose limits hold [-π, π) exactly is not."""
    assert bounded_joints(load_xarm7().joint_limits).tolist() == [False, True] * 3 + [False]
    assert bounded_joints(panda.joint_limits).all()
    limits = np.tile([-np.pi, np.pi], (7, 1))
    limits[2] = [0.5, 0.5 + TWO_PI - 1e-6]
    assert bounded_joints(limits).tolist() == [False, False, True] + [False] * 4
    with pytest.raises(ConfigError, match="joint_limits"):
        trace_smm(panda.parent_to_joint, np.eye(4)[None], MAX_GAP, joint_limits=np.zeros((7, 3)))


@pytest.mark.parametrize("seed", range(8))
def test_a_short_in_limit_arc_gets_its_two_ends(panda, seed):
    """A copy of the Panda whose joint m is limited to a window around a known configuration
    q* so narrow that the in-limit arc through q* is ARC = 0.01 rad long (half max_gap; even
    seeds put the window 2π up, so the limits are crossed as wrapped angles): the Filter keeps
    at least two samples within ARC of q*, one at each end of the window (LIMIT_MARGIN inside,
    within 1e-9 rad), their tool poses equal the target to 1e-9, their arc weights sum to ARC
    (1e-4 rad), and each curve's weights sum to the length of the same curve traced without
    limits (1e-9 rad)."""
    rng = np.random.default_rng(100 + seed)
    q_star = panda.random_configurations(1, rng)[0]
    t = _null_vector(panda, q_star)
    m = int(np.argmax(np.abs(t)))
    half = 0.5 * ARC * abs(t[m])  # |Δq_m| = |t_m| s along the arc
    centre = q_star[m] + (TWO_PI if seed % 2 == 0 else 0.0)
    limits = panda.joint_limits.copy()
    limits[m] = [centre - half, centre + half]
    arm = dataclasses.replace(panda, joint_limits=limits)
    q_star_wrapped = wrap_angles(q_star, wrap_low_of(limits))
    assert arm.within_limits(q_star_wrapped)

    pose = panda.fk(q_star)
    smm = compute_smm_batch(arm, pose[None], max_gap_rad=MAX_GAP, method="continuation")
    inside = smm.q[smm.within_limits]
    near = np.abs(angle_diff(inside, q_star)).max(axis=1) <= ARC
    assert near.sum() >= 2
    at_lo = np.abs(inside[near, m] - (limits[m, 0] + LIMIT_MARGIN)) <= 1e-12
    at_hi = np.abs(inside[near, m] - (limits[m, 1] - LIMIT_MARGIN)) <= 1e-12
    assert at_lo.any() and at_hi.any()
    assert np.abs(arm.fk(inside[near]) - pose).max() <= 1e-9
    # The in-limit samples stand for the in-limit arc: ARC up to its bow (second order).
    assert abs(smm.arc_weight[smm.within_limits][near].sum() - ARC) <= 1e-4

    flange = panda.link_poses(q_star)[7][None]
    plain = trace_smm(panda.parent_to_joint, flange, MAX_GAP)
    limited = trace_smm(panda.parent_to_joint, flange, MAX_GAP, joint_limits=limits)
    assert len(limited.q) >= len(plain.q) + 2
    assert np.abs(panda.link_poses(limited.q)[:, 7] - flange).max() <= 1e-9
    a, b = _curve_lengths(plain), _curve_lengths(limited)
    assert a.keys() == b.keys()
    assert max(abs(a[k] - b[k]) for k in a) <= 1e-9


def _dls_ik(arm, poses: np.ndarray, starts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Independent IK: damped least squares (numpy, the Robot's tool FK and Jacobian) from
    starts (n, 7) towards poses (n, 4, 4); returns (q, converged to 1e-10 pose-matrix error)."""
    q = starts.copy()
    for it in range(300):
        f = arm.fk(q)
        e = np.concatenate([poses[:, :3, 3] - f[:, :3, 3],
                            0.5 * np.cross(f[:, :3, :3], poses[:, :3, :3], axis=1).sum(axis=2)],
                           axis=1)
        lam2 = 0.05**2 if it < 200 else 1e-12
        jac = arm.jacobian(q)
        y = np.linalg.solve(jac @ np.swapaxes(jac, 1, 2) + lam2 * np.eye(6), e[..., None])
        dq = (np.swapaxes(jac, 1, 2) @ y)[..., 0]
        big = np.abs(dq).max(axis=1, keepdims=True)
        q += dq * np.minimum(1.0, 0.3 / np.maximum(big, 1e-300))
    return q, np.abs(arm.fk(q) - poses).max(axis=(1, 2)) <= 1e-10


@pytest.mark.slow  # 200 poses
def test_every_in_limit_ik_solution_has_an_in_limit_sample_near(panda):
    """200 random Panda poses (FK of in-limit configurations): every in-limit IK solution
    found by an independent damped least-squares IK from 48 random starts per pose (and the
    generating configuration) has an in-limit sample of the SMM within 0.05 rad (max-norm,
    mod 2π); in fact within 0.6 max_gap: half an edge (≤ max_gap) plus the curve's bow off
    its chord, which holds only where in-limit arcs end in samples (without the limit samples
    the worst of these solutions is 0.017 rad from one, with them 0.0095)."""
    rng = np.random.default_rng(19)
    n, starts_per = 200, 48
    q0 = panda.random_configurations(n, rng)
    poses = panda.fk(q0)
    smm = compute_smm_batch(panda, poses, max_gap_rad=MAX_GAP, method="continuation")
    starts = panda.random_configurations(n * starts_per, rng)
    target = np.repeat(np.arange(n), starts_per)
    q_ik, ok = _dls_ik(panda, poses[target], starts)
    q_ik = wrap_angles(q_ik, wrap_low_of(panda.joint_limits))
    keep = ok & panda.within_limits(q_ik)
    sol = np.concatenate([q_ik[keep], q0])
    sol_target = np.concatenate([target[keep], np.arange(n)])
    assert keep.sum() >= 2 * n  # the check is not vacuous
    inside = smm.within_limits
    box = np.r_[np.full(7, TWO_PI), 1e9]
    tree = cKDTree(np.c_[np.mod(smm.q[inside], TWO_PI), 10.0 * smm.target[inside]], boxsize=box)
    dist = tree.query(np.c_[np.mod(sol, TWO_PI), 10.0 * sol_target], p=np.inf)[0]
    assert dist.max() <= 0.05, (np.sort(dist)[-5:], sol_target[np.argsort(dist)[-5:]])
    assert dist.max() <= 0.6 * MAX_GAP, np.sort(dist)[-5:]
