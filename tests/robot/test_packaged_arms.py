"""The packaged arms (xarm7, panda, iiwa7) against PyBullet, and their self-motion manifolds."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pybullet_data
import pytest

from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.robot import ROBOT_NAMES, default_tool_offset, default_urdf, load_robot, load_xarm7
from smmdesign.robot.model import load_urdf_body
from smmdesign.robot.reference import PyBulletArm
from smmdesign.robot.registry import non_adjacent_pairs
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm import compute_smm_batch
from smmdesign.smm.filter.clearance import self_collision_clearance
from smmdesign.smm.generate import make_generator

# The link pairs MoveIt's SRDF of the xArm7 keeps enabled (0 = base), typed from MoveIt's
# official list: an independent reference for the packaged SRDF.
XARM7_PAIRS = ((0, 4), (0, 5), (0, 6), (0, 7), (1, 5), (1, 6), (1, 7), (2, 4), (2, 5), (2, 6),
               (2, 7))

N_KIN = 300  # configurations for FK and Jacobian
N_FILTER = 1500  # configurations per robot: enough that both verdicts occur (iiwa7: ~0.6 % collide)
N_SMM = 300  # generating configurations per robot
TIE = 1e-6  # clearances this close to contact [m] may get either verdict


@pytest.fixture(scope="module", params=ROBOT_NAMES)
def arm(request):
    return load_robot(request.param)


def _pybullet_kinematics(robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Link frames (n, 7, 4, 4) from getLinkState and the tool-point Jacobian (n, 6, 7) from
    calculateJacobian, one configuration at a time (every movable joint of the URDF is
    passed to calculateJacobian; those beyond the arm's 7 stay at 0)."""
    client = pb.connect(pb.DIRECT)
    try:
        body = load_urdf_body(client, robot.urdf_path)
        movable = [j for j in range(pb.getNumJoints(body, physicsClientId=client))
                   if pb.getJointInfo(body, j, physicsClientId=client)[2] != pb.JOINT_FIXED]
        local = robot.tool_offset  # in the link-7 (URDF link) frame
        zeros = [0.0] * len(movable)
        frames = np.tile(np.eye(4), (q.shape[0], 7, 1, 1))
        jac = np.zeros((q.shape[0], 6, 7))
        for k in range(q.shape[0]):
            full = np.zeros(len(movable))
            full[:7] = q[k]
            for j, value in zip(movable, full, strict=True):
                pb.resetJointState(body, j, float(value), physicsClientId=client)
            for j in range(7):
                st = pb.getLinkState(body, j, computeForwardKinematics=True,
                                     physicsClientId=client)
                frames[k, j, :3, :3] = np.reshape(pb.getMatrixFromQuaternion(st[5]), (3, 3))
                frames[k, j, :3, 3] = st[4]
            lin, ang = pb.calculateJacobian(body, 6, local.tolist(), full.tolist(), zeros, zeros,
                                            physicsClientId=client)
            jac[k] = np.vstack([np.asarray(lin)[:, :7], np.asarray(ang)[:, :7]])
    finally:
        pb.disconnect(client)
    return frames, jac


def test_fk_and_jacobian_match_pybullet(arm):
    q = arm.random_configurations(N_KIN, np.random.default_rng(11))
    frames, jac = _pybullet_kinematics(arm, q)
    mine = arm.link_poses(q)
    # PyBullet returns positions to ~3e-8 m and orientations to ~5e-7 (float32 internals);
    # its Jacobian is computed in double precision: 1e-9.
    assert np.abs(mine[:, 1:, :3, 3] - frames[:, :, :3, 3]).max() < 1e-6
    assert np.abs(mine[:, 1:, :3, :3] - frames[:, :, :3, :3]).max() < 1e-6
    assert np.abs(arm.jacobian(q) - jac).max() < 1e-9


def test_self_collision_verdicts_match_pybullet(arm, filter_verdicts):
    q = arm.random_configurations(N_FILTER, np.random.default_rng(5))
    mine = self_collision_clearance(arm, arm.link_poses(q))
    _, within, fast, _, _ = filter_verdicts(arm, q)
    with PyBulletArm(arm) as ref:
        theirs = np.array([ref.self_clearance(x, arm.self_collision_pairs, distance=1.0)
                           for x in q])
    assert np.all(within)
    assert 5 <= (theirs <= 0).sum() <= N_FILTER - 5  # both verdicts occur
    decided = np.abs(theirs) > TIE
    assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])
    assert np.array_equal((fast > 0)[decided], (theirs > 0)[decided])
    # PyBullet's capsule distances are exact: the numpy minimum agrees to 1e-9 m.
    assert np.abs(mine - theirs).max() < 1e-9


def _nearest_sample(robot, q0: np.ndarray, smm) -> np.ndarray:
    """Per generating configuration (n, 7): the max-norm joint distance [rad] to the nearest
    sample of its own pose's SMM (circular joints modulo 2π)."""
    d = smm.q - q0[smm.target]
    d = np.where(robot.circular, (d + np.pi) % (2 * np.pi) - np.pi, d)
    best = np.full(q0.shape[0], np.inf)
    np.minimum.at(best, smm.target, np.abs(d).max(axis=1))
    return best


def _check_smm(arm, n: int, seed: int, fk_stride: int = 1) -> float:
    """Method auto (closed form for the xArm7, continuation for the others) on the poses of n
    random in-limit configurations: every fk_stride-th sample's FK is its pose to 1e-9 (m and
    rotation-matrix entries; stride 1: every sample), and each generating configuration lies
    within 0.03 rad (max-norm; 1.5 times the 0.02 rad sample spacing) of some sample of its
    pose's SMM. Returns the worst distance."""
    q0 = arm.random_configurations(n, np.random.default_rng(seed))
    poses = arm.fk(q0)
    expected = "closed_form" if arm.name == "xarm7" else "continuation"
    assert make_generator(arm).name == expected
    best = np.zeros(n)
    for start in range(0, n, 100):  # batches of 100 poses: bounded memory
        sel = slice(start, start + 100)
        smm = compute_smm_batch(arm, poses[sel])
        assert np.all(np.bincount(smm.target, minlength=poses[sel].shape[0]) > 0)
        for k in range(0, len(smm), 50_000):
            part = slice(k, k + 50_000, fk_stride)
            fk = arm.fk(smm.q[part])
            want = poses[sel][smm.target[part]]
            assert np.abs(fk[:, :3, 3] - want[:, :3, 3]).max() < 1e-9
            assert np.abs(fk[:, :3, :3] - want[:, :3, :3]).max() < 1e-9
        best[sel] = _nearest_sample(arm, q0[sel], smm)
    assert best.max() < 0.03, best.max()
    return float(best.max())


def test_smm_reproduces_poses_and_finds_the_generating_configuration(arm):
    _check_smm(arm, 30, seed=7)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["panda", "iiwa7"])
def test_smm_finds_300_generating_configurations(name):
    """The completeness proof per arm on 300 poses; the FK check on every 10th sample (every sample
    of 30 poses: the test above). The xArm7's: tests/smm/closed_form/test_closed_form.py (500
    configurations, within 0.02 rad) and tests/smm/continuation/test_continuation.py (300
    poses, traced samples reproduce them)."""
    _check_smm(load_robot(name), N_SMM, seed=2026, fk_stride=10)


def test_named_robots_and_their_defaults():
    xarm = load_robot("xarm7")
    assert xarm.name == "xarm7" and np.array_equal(xarm.tool_offset, [0.0, 0.0, 0.172])
    assert xarm.self_collision_pairs == XARM7_PAIRS  # MoveIt's SRDF for the xArm7
    assert xarm.circular.tolist() == [True, False, True, False, True, False, True]
    old = load_xarm7(tool_offset=(0.0, 0.0, 0.172))
    for field in ("joint_limits", "parent_to_joint", "tool_offset"):
        assert np.array_equal(getattr(old, field), getattr(xarm, field))
    assert old.model_hash == xarm.model_hash
    assert np.array_equal(load_xarm7().tool_offset, np.zeros(3))  # as before load_robot
    for name in ("panda", "iiwa7"):
        robot = load_robot(name)
        assert robot.name == name and not robot.circular.any()  # ranges < 2π
        assert np.array_equal(robot.tool_offset, default_tool_offset(name))
        pairs = robot.self_collision_pairs
        assert pairs and all(j > i + 1 for i, j in pairs)  # no adjacent pair is checked
    assert load_robot("panda", (0.0, 0.0, 0.1)).model_hash != load_robot("panda").model_hash


def test_panda_tool_offset_is_flange_plus_hand_tcp():
    """pybullet_data's panda_link8 (the flange) is 0.107 m along z of panda_link7; the default
    tool point is that plus Franka's hand TCP, 0.1034 m."""
    client = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(pybullet_data.getDataPath() + "/franka_panda/panda.urdf",
                           useFixedBase=True, physicsClientId=client)
        q = np.array([0.3, -0.4, 0.5, -1.6, 0.7, 1.8, -0.9])
        for j in range(7):
            pb.resetJointState(body, j, q[j], physicsClientId=client)
        st7, st8 = (pb.getLinkState(body, j, computeForwardKinematics=True,
                                    physicsClientId=client) for j in (6, 7))
    finally:
        pb.disconnect(client)
    rot7 = np.reshape(pb.getMatrixFromQuaternion(st7[5]), (3, 3))
    flange_in_7 = rot7.T @ (np.asarray(st8[4]) - np.asarray(st7[4]))
    assert np.abs(flange_in_7 - [0.0, 0.0, 0.107]).max() < 1e-6
    assert default_tool_offset("panda") == pytest.approx((0.0, 0.0, 0.107 + 0.1034), abs=1e-12)


def _xarm_copy(tmp_path, text: str | None = None, name: str = "arm.urdf"):
    path = tmp_path / name
    path.write_text(default_urdf().read_text() if text is None else text)
    return path


def test_user_urdf_pairs_from_its_srdf_or_all_non_adjacent(tmp_path):
    path = _xarm_copy(tmp_path)
    robot = load_robot(path)
    assert robot.name == "arm" and np.array_equal(robot.tool_offset, np.zeros(3))
    assert robot.self_collision_pairs == non_adjacent_pairs() and len(non_adjacent_pairs()) == 21
    srdf = default_urdf().with_suffix(".srdf")
    (tmp_path / "arm.srdf").write_text(srdf.read_text())
    with_srdf = load_robot(path)
    assert with_srdf.self_collision_pairs == XARM7_PAIRS
    assert with_srdf.model_hash != robot.model_hash  # the hash covers the SRDF


def test_bad_robot_inputs_are_refused(tmp_path):
    with pytest.raises(RobotModelError, match="unknown robot name 'ur5'.*xarm7, panda, iiwa7"):
        load_robot("ur5")
    with pytest.raises(RobotModelError, match="does not exist"):
        load_robot(tmp_path / "missing.urdf")
    text = default_urdf().read_text()
    joint7 = text.index('<joint name="joint7" type="revolute">')
    six = text[:joint7] + text[joint7:].replace('type="revolute"', 'type="fixed"', 1)
    with pytest.raises(RobotModelError, match="found 6 revolute joints"):
        load_robot(_xarm_copy(tmp_path, six, "six.urdf"))
    path = _xarm_copy(tmp_path)
    (tmp_path / "arm.srdf").write_text("<robot><disable_collisions link1='link1' ")
    with pytest.raises(RobotModelError, match="arm.srdf"):
        load_robot(path)


def test_robot_settings(tmp_path):
    default = RobotSettings.from_config({})
    assert default.name == "xarm7" and default.tool_offset == (0.0, 0.0, 0.172)
    panda = RobotSettings.from_config({"name": "panda", "tool_offset": None, "tools": None})
    assert panda.tool_offset == default_tool_offset("panda") and panda.tools is None
    assert panda.load().name == "panda"
    path = _xarm_copy(tmp_path)
    user = RobotSettings.from_config({"name": "panda", "urdf": str(path),  # urdf overrides
                                      "tools": None})
    assert user.tool_offset == (0.0, 0.0, 0.0) and user.load().name == "arm"
    with pytest.raises(ConfigError, match="'robot.name': got 'ur5'"):
        RobotSettings.from_config({"name": "ur5"})
    with pytest.raises(ConfigError, match="'robot.tools.pepper'.*robot.name = 'iiwa7'"):
        RobotSettings.from_config({"name": "iiwa7", "tools": {"pepper": "default",
                                                               "peduncle": None}})
    custom = {"tcp": [0.0, 0.0, 0.2], "capsules": [{"a": [0, 0, 0.05], "b": [0, 0, 0.15],
                                                     "radius": 0.03}]}
    ok = RobotSettings.from_config({"name": "panda", "tools": {"pepper": custom,
                                                               "peduncle": None}})
    assert ok.tools is not None and ok.tools.pepper is not None
