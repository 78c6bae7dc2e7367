"""The MMC reactive controller (Haviland & Corke 2020)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from smmdesign.errors import ConfigError
from smmdesign.optimize import mmc
from smmdesign.optimize.mmc import (
    MMCSettings,
    mmc_reach,
    mmc_reach_many,
    pose_error,
    rotation_log,
    solve_mmc_qp,
    velocity_bounds,
)
from smmdesign.robot import load_xarm7
from smmdesign.robot.description import ready_configuration
from smmdesign.robot.hessian import manipulability_jacobian


@pytest.fixture(scope="module")
def robot():
    return load_xarm7()


@pytest.fixture(scope="module")
def reached(robot):
    """20 targets from random in-limit configurations, their results, and the final q."""
    q_true = robot.random_configurations(20, np.random.default_rng(11))
    targets = robot.fk(q_true)
    return targets, [mmc_reach(robot, t) for t in targets]


def _rotvec_to_matrix(v: np.ndarray) -> np.ndarray:
    theta = np.linalg.norm(v)
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / theta
    return np.eye(3) + math.sin(theta) * k + (1 - math.cos(theta)) * k @ k


def test_ready_pose_is_valid(robot):
    q0 = ready_configuration(robot)
    assert robot.within_limits(q0)
    assert robot.manipulability(q0) > 0.03


@pytest.mark.parametrize("theta", [1e-9, 0.3, 2.0, math.pi - 1e-4, math.pi - 1e-9, math.pi])
def test_rotation_log_inverts_exponential(theta):
    rng = np.random.default_rng(3)
    for _ in range(5):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        rot = _rotvec_to_matrix(theta * axis)
        vec = rotation_log(rot)
        assert abs(np.linalg.norm(vec) - theta) < 1e-7
        np.testing.assert_allclose(_rotvec_to_matrix(vec), rot, atol=1e-7)


def test_reaches_most_fk_targets_within_tolerance(robot, reached):
    targets, results = reached
    success = np.array([r.success for r in results])
    assert success.mean() >= 0.7
    for target, res in zip(targets, results, strict=True):
        err = pose_error(robot.fk(res.q), target)  # independent re-check of the final pose
        if res.success:
            assert np.linalg.norm(err[:3]) <= 1e-3 + 1e-12
            assert np.linalg.norm(err[3:]) <= math.radians(1.0) + 1e-12
            assert res.status == "arrived" and 0 < res.steps <= 300
        assert res.mu == pytest.approx(float(robot.manipulability(res.q)), abs=1e-12)


def test_never_leaves_joint_limits(robot, reached):
    _, results = reached
    q = np.array([r.q for r in results])
    margin = MMCSettings().safety - 1e-9  # the damper keeps every joint ≥ safety from a limit
    assert np.all(robot.within_limits(q, tol=-margin))


def test_joint_limits_hold_along_a_trajectory_that_pushes_a_limit(robot, monkeypatch):
    """Record every iterate of a reach whose target lies beyond joint 4's upper limit."""
    q_goal = ready_configuration(robot)
    q_goal[3] = robot.joint_limits[3, 1] + 0.3
    seen: list[np.ndarray] = []

    def spy(q, limits, settings):  # called once per step with the current iterate
        seen.append(np.array(q, copy=True))
        return velocity_bounds(q, limits, settings)

    monkeypatch.setattr(mmc, "velocity_bounds", spy)
    res = mmc_reach(robot, robot.fk(q_goal), MMCSettings(max_steps=120))
    assert len(seen) == res.steps
    iterates = np.array([*seen, res.q])
    assert np.all(robot.within_limits(iterates, tol=-(MMCSettings().safety - 1e-9)))
    dist = np.minimum(iterates - robot.joint_limits[:, 0], robot.joint_limits[:, 1] - iterates)
    assert dist.min() < 0.2  # the trajectory pressed against a limit: the damper was engaged


def test_unreachable_pose_fails_quickly_with_finite_values(robot):
    target = np.eye(4)
    target[:3, 3] = (2.0, 0.5, 0.4)  # 2 m away: beyond the xArm7's ~0.7 m reach
    res = mmc_reach(robot, target)
    assert not res.success
    assert res.status in ("stalled", "max_steps")
    assert res.steps < 300  # stopped by stall detection, not the cap
    assert np.all(np.isfinite(res.q)) and math.isfinite(res.mu)
    assert res.pos_err > 1.0


def test_qp_solution_satisfies_equality_and_bounds(robot):
    rng = np.random.default_rng(5)
    settings = MMCSettings()
    for q in robot.random_configurations(10, rng):
        jac = robot.jacobian(q)
        jm = manipulability_jacobian(robot, q)
        nu = rng.normal(size=6)
        lo, hi = velocity_bounds(q, robot.joint_limits, settings)
        x = solve_mmc_qp(jac, jm, nu, float(np.linalg.norm(nu)), lo, hi, settings.lam)
        assert x is not None and x.shape == (13,)
        np.testing.assert_allclose(jac @ x[:7] + x[7:], nu, rtol=0, atol=1e-8)
        assert np.all(x[:7] >= lo - 1e-9) and np.all(x[:7] <= hi + 1e-9)


def test_qp_with_slack_free_optimum_matches_closed_form():
    """Without active bounds the KKT system gives the solution; compare with it."""
    rng = np.random.default_rng(8)
    jac, jm, nu = rng.normal(size=(6, 7)), 0.1 * rng.normal(size=7), rng.normal(size=6)
    e, lam = 0.5, 0.01
    x = solve_mmc_qp(jac, jm, nu, e, np.full(7, -1e6), np.full(7, 1e6), lam)
    p = np.diag(np.r_[np.full(7, lam), np.full(6, 1 / e)])
    a = np.hstack([jac, np.eye(6)])
    kkt = np.block([[p, a.T], [a, np.zeros((6, 6))]])
    ref = np.linalg.solve(kkt, np.r_[np.r_[jm, np.zeros(6)], nu])[:13]
    np.testing.assert_allclose(x, ref, atol=1e-8)


def test_damper_bounds():
    limits = np.array([[-1.0, 1.0]] * 7)
    s = MMCSettings()
    q = np.array([0.0, -0.95, 0.95, -0.5, 0.5, -0.1 - 0.9, 0.0])  # joint 5 at the influence edge
    lo, hi = velocity_bounds(q, limits, s)
    span = s.influence - s.safety
    assert lo[0] == -s.qd_max and hi[0] == s.qd_max
    assert lo[1] == pytest.approx(-(0.05 - s.safety) / span) and hi[1] == s.qd_max
    assert hi[2] == pytest.approx((0.05 - s.safety) / span) and lo[2] == -s.qd_max
    assert lo[3] == pytest.approx(-(0.5 - s.safety) / span)


def test_reach_many_matches_single(robot, reached):
    targets, results = reached
    success, q, mu = mmc_reach_many(robot, targets[:3])
    assert success.shape == (3,) and q.shape == (3, 7) and mu.shape == (3,)
    for i in range(3):
        assert success[i] == results[i].success
        np.testing.assert_allclose(q[i], results[i].q, atol=1e-12)


@pytest.mark.parametrize("field,value", [
    ("lam", 0.0), ("gain", -1.0), ("dt", float("nan")), ("max_steps", 0), ("pos_tol", 0.0),
    ("ang_tol_deg", 200.0), ("safety", 1.0), ("damper_gain", 30.0), ("qd_max", 0.0),
    ("q_start", (0.0, 1.0)), ("stall_steps", -1),
])
def test_settings_validation_names_the_field(field, value):
    with pytest.raises(ConfigError, match=field):
        dataclasses.replace(MMCSettings(), **{field: value})


def test_start_outside_limits_and_bad_pose_raise(robot):
    bad = MMCSettings(q_start=(0.0, 3.0, 0.0, 0.9, 0.0, 1.2, 0.0))
    with pytest.raises(ConfigError, match="q_start"):
        mmc_reach(robot, np.eye(4), bad)
    with pytest.raises(ConfigError, match="pose_in_base"):
        mmc_reach(robot, np.eye(3))
    with pytest.raises(ConfigError, match="poses_in_base"):
        mmc_reach_many(robot, np.eye(4))


def test_qp_failure_is_reported_not_raised(robot, monkeypatch):
    monkeypatch.setattr(mmc, "solve_mmc_qp", lambda *args, **kwargs: None)
    res = mmc_reach(robot, robot.fk(ready_configuration(robot) + 0.2))
    assert not res.success and res.status == "qp_failed" and res.steps == 0


def test_batched_reaches_equal_one_at_a_time():
    from smmdesign.optimize.mmc import MMCSettings, mmc_reach, mmc_reach_many
    from smmdesign.robot import load_xarm7

    robot = load_xarm7(tool_offset=(0.0, 0.0, 0.172))
    rng = np.random.default_rng(21)
    poses = robot.fk(robot.random_configurations(8, rng))
    poses[3, 0, 3] += 2.0  # unreachable: stalls
    settings = MMCSettings(gain=2.0)
    ok, q, mu = mmc_reach_many(robot, poses, settings)
    for i in range(8):
        one = mmc_reach(robot, poses[i], settings)
        assert one.success == ok[i]
        assert np.allclose(one.q, q[i], atol=1e-9) and one.mu == pytest.approx(mu[i], abs=1e-12)
    assert not ok[3] and ok.sum() >= 4


# ---- error definitions ---------------------------------------------------------------------

def _random_poses(n: int, seed: int) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    poses = np.tile(np.eye(4), (n, 1, 1))
    poses[:, :3, :3] = Rotation.random(n, random_state=seed).as_matrix()
    poses[:, :3, 3] = rng.uniform(-0.5, 0.5, (n, 3))
    return poses


def test_error_definitions_match_an_independent_computation():
    """l2_angle_axis against scipy's rotation vector; l1_rpy against Haviland & Corke's example
    formula, e = Σ|ᵉt| + Σ|ᵉrpy · π/180|, with scipy's ZYX Euler angles (tolerance 1e-12)."""
    from scipy.spatial.transform import Rotation

    tools, targets = _random_poses(50, 1), _random_poses(50, 2)
    err = np.stack([pose_error(a, b) for a, b in zip(tools, targets, strict=True)])
    rotvec = Rotation.from_matrix(targets[:, :3, :3] @ np.swapaxes(tools[:, :3, :3], 1, 2))
    ref_l2 = np.linalg.norm(np.hstack([targets[:, :3, 3] - tools[:, :3, 3],
                                       rotvec.as_rotvec()]), axis=1)
    np.testing.assert_allclose(mmc.spatial_error(tools, targets, err, "l2_angle_axis"), ref_l2,
                               atol=1e-12)
    e_tep = np.linalg.inv(tools) @ targets  # end-effector-frame error eTep = Te⁻¹ Tep
    yaw_pitch_roll = Rotation.from_matrix(e_tep[:, :3, :3]).as_euler("ZYX")
    ref_l1 = (np.abs(e_tep[:, :3, 3]).sum(axis=1)
              + np.abs(yaw_pitch_roll[:, ::-1] * np.pi / 180).sum(axis=1))
    np.testing.assert_allclose(mmc.spatial_error(tools, targets, err, "l1_rpy"), ref_l1,
                               atol=1e-12)
    one = mmc.spatial_error(tools[0], targets[0], err[0], "l1_rpy")
    assert float(one) == pytest.approx(ref_l1[0], abs=1e-12)
    np.testing.assert_allclose(mmc.rpy_zyx(e_tep[:, :3, :3]), yaw_pitch_roll[:, ::-1],
                               atol=1e-12)
    with pytest.raises(ConfigError, match="error"):
        MMCSettings(error="l1_deg")


def test_error_definition_changes_the_path_not_the_arrival_test(robot, reached):
    targets, results = reached
    l1 = MMCSettings(error="l1_rpy")
    ok, q, _ = mmc_reach_many(robot, targets[:6], l1)
    for k in range(6):
        err = pose_error(robot.fk(q[k]), targets[k])
        if ok[k]:  # arrival still means pos_tol and ang_tol_deg
            assert np.linalg.norm(err[:3]) <= 1e-3 + 1e-12
            assert np.linalg.norm(err[3:]) <= math.radians(1.0) + 1e-12
    assert ok.any()
    default_q = np.array([r.q for r in results[:6]])
    assert not np.allclose(q, default_q)  # the slack weight 1/e differs: other paths
