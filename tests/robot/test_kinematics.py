"""Numpy kinematics against PyBullet on random configurations (tolerances stated per test)."""

import numpy as np
import pytest

from smmdesign.errors import RobotModelError
from smmdesign.robot import load_xarm7
from smmdesign.robot.reference import PyBulletArm

N = 500


@pytest.mark.parametrize("fixture", ["robot", "robot_tool"])
def test_link_poses_and_jacobian_match_pybullet(fixture, request, rng):
    robot = request.getfixturevalue(fixture)
    q = robot.random_configurations(N, rng)
    mine = robot.link_poses(q)
    jac = robot.jacobian(q)
    with PyBulletArm(robot) as ref:
        for i in range(N):
            frames = ref.link_poses(q[i])
            # PyBullet returns positions to ~3e-8 and orientations to ~5e-7 (float32 internals).
            assert np.abs(mine[i, 1:, :3, 3] - frames[:, :3, 3]).max() < 1e-6
            assert np.abs(mine[i, 1:, :3, :3] - frames[:, :3, :3]).max() < 1e-6
            assert np.abs(jac[i] - ref.jacobian(q[i])).max() < 1e-9


def test_tool_offset_moves_tool_point(robot, robot_tool, rng):
    q = robot.random_configurations(50, rng)
    flange = robot.fk(q)
    tool = robot_tool.fk(q)
    expected = flange[:, :3, 3] + flange[:, :3, :3] @ np.array([0.01, -0.02, 0.12])
    assert np.allclose(tool[:, :3, 3], expected, atol=1e-14)
    assert np.allclose(tool[:, :3, :3], flange[:, :3, :3], atol=0)


def test_jacobian_matches_finite_differences(robot_tool, rng):
    q = robot_tool.random_configurations(200, rng)
    jac = robot_tool.jacobian(q)
    h = 1e-6
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = h
        tp, tm = robot_tool.fk(q + dq), robot_tool.fk(q - dq)
        lin = (tp[:, :3, 3] - tm[:, :3, 3]) / (2 * h)
        drot = (tp[:, :3, :3] - tm[:, :3, :3]) / (2 * h) @ np.swapaxes(robot_tool.fk(q)[:, :3, :3],
                                                                        1, 2)
        ang = np.stack([drot[:, 2, 1], drot[:, 0, 2], drot[:, 1, 0]], axis=1)
        assert np.abs(jac[:, :3, j] - lin).max() < 1e-8
        assert np.abs(jac[:, 3:, j] - ang).max() < 1e-8


def test_manipulability_is_yoshikawa_and_zero_at_singularity(robot, rng):
    q = robot.random_configurations(100, rng)
    jac = robot.jacobian(q)
    expected = np.sqrt(np.linalg.det(jac @ np.swapaxes(jac, 1, 2)))
    assert np.allclose(robot.manipulability(q), expected, rtol=1e-12)
    # q2 = 0 aligns axes 1 and 3; q4 = 0 is near a stretched elbow: finite, non-negative.
    sing = np.zeros((3, 7))
    sing[1, 3] = np.arctan2(0.0525, 0.3425)
    mu = robot.manipulability(sing)
    assert np.all(np.isfinite(mu)) and np.all(mu >= 0) and mu[0] < 1e-6


def test_batched_shapes(robot):
    q = np.zeros((2, 3, 7))
    assert robot.fk(q).shape == (2, 3, 4, 4)
    assert robot.jacobian(q).shape == (2, 3, 6, 7)
    assert robot.manipulability(q).shape == (2, 3)
    assert robot.link_poses(q).shape == (2, 3, 8, 4, 4)
    assert robot.joint_limits.shape == (7, 2)


def test_bad_robot_inputs(tmp_path):
    with pytest.raises(RobotModelError, match="tool_offset"):
        load_xarm7(tool_offset=(0.0, 0.1))
    with pytest.raises(RobotModelError, match="does not exist"):
        load_xarm7(tmp_path / "missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("hello")
    with pytest.raises(RobotModelError, match="not a URDF"):
        load_xarm7(bad)


def test_urdf_without_the_xarm7_structure_loads_and_takes_continuation(tmp_path):
    """The closed-form structure is checked where it is needed (make_generator), not at load."""
    from smmdesign.robot import default_urdf
    from smmdesign.smm.generate import ContinuationGenerator, make_generator

    joint6 = '<origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0 0"/>'
    text = default_urdf().read_text()
    assert text.count(joint6) == 1
    bent = tmp_path / "bent.urdf"
    bent.write_text(text.replace(joint6, joint6.replace('xyz="0.0 0.0 0.0"', 'xyz="0.0 0.01 0.0"')))
    robot = load_xarm7(bent)
    assert isinstance(make_generator(robot), ContinuationGenerator)
    with pytest.raises(RobotModelError, match="axes 5 and 6 intersect"):
        make_generator(robot, method="closed_form")
