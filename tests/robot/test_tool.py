"""Tools with geometry: config parsing, and their capsules in the Filter against PyBullet."""

import numpy as np
import pytest

from smmdesign.environment import Box, HalfSpace
from smmdesign.errors import ConfigError
from smmdesign.robot import (
    ROBOTS,
    Tool,
    ToolSettings,
    attach_tool,
    load_xarm7,
    simple_cutter,
    xarm_gripper,
)
from smmdesign.robot.reference import PyBulletArm
from smmdesign.smm.filter.clearance import (
    MOVING_LINKS,
    obstacle_clearance,
    self_collision_clearance,
)

N = 2000
TIE = 1e-6  # clearances this close to contact may get either verdict


@pytest.fixture(scope="module")
def gripper_arm():
    return attach_tool(load_xarm7(), xarm_gripper())


def test_tool_self_collision_matches_pybullet(gripper_arm, filter_verdicts):
    robot = gripper_arm
    q = robot.random_configurations(N, np.random.default_rng(13))
    mine = self_collision_clearance(robot, robot.link_poses(q))
    _, _, fast, _, _ = filter_verdicts(robot, q)
    with PyBulletArm(robot) as ref:
        tool_only = np.array([ref.tool_self_clearance(x, distance=1.0) for x in q])
        pairs = robot.self_collision_pairs
        links = np.array([ref.self_clearance(x, pairs, distance=1.0) for x in q])
    theirs = np.minimum(tool_only, links)
    assert 0.02 < (tool_only <= 0).mean() < 0.3  # the tool itself causes collisions
    decided = np.abs(theirs) > TIE
    assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])
    assert np.array_equal((fast > 0)[decided], (theirs > 0)[decided])
    # PyBullet's capsule-capsule distances are exact: the numpy minimum agrees to 1e-9 m.
    assert np.abs(mine - theirs).max() < 1e-9


def test_tool_obstacle_clearance_matches_pybullet(gripper_arm, filter_verdicts):
    robot = gripper_arm
    q = robot.random_configurations(N, np.random.default_rng(17))
    box = Box(np.array([0.4, 0.0, 0.25]), np.array([0.1, 0.25, 0.1]))
    floor = HalfSpace(np.array([0.0, 0.0, 1.0]), 0.05)
    links = robot.link_poses(q)
    tool = robot.capsules.link.size - robot.tool.n_capsules
    mine_box = obstacle_clearance(robot, links, [box])
    mine_floor = obstacle_clearance(robot, links, [floor])
    _, _, self_cl, hs_cl, _ = filter_verdicts(robot, q, [floor])
    with PyBulletArm(robot) as ref:
        ref.add_box(box.center, box.half_extents)
        theirs_box = np.array([min(ref.obstacle_clearance(x, MOVING_LINKS, 1.0),
                                   ref.tool_obstacle_clearance(x, 1.0)) for x in q])
    with PyBulletArm(robot) as ref:
        ref.add_box(np.array([0.0, 0.0, 0.05 - 5.0]), np.array([20.0, 20.0, 5.0]))
        theirs_floor = np.array([min(ref.obstacle_clearance(x, MOVING_LINKS, 1.0),
                                     ref.tool_obstacle_clearance(x, 1.0)) for x in q])
    # The tool alone decides some verdicts (its capsules are the lowest/nearest).
    without_tool = attach_tool(load_xarm7(), None)
    bare = obstacle_clearance(without_tool, links, [floor])
    assert np.any((bare > TIE) & (theirs_floor < -TIE))
    assert tool > 0
    for mine, theirs in ((mine_box, theirs_box), (mine_floor, theirs_floor)):
        decided = np.abs(theirs) > TIE
        assert 0.02 < (theirs <= 0).mean() < 0.98
        assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])
        apart = theirs > TIE  # box distances: PyBullet's GJK, accurate to about 1e-6 m
        assert np.abs(mine - theirs)[apart].max() < 1e-6
    checked = self_cl > 0
    decided = np.abs(theirs_floor) > TIE
    assert np.array_equal((hs_cl > 0)[checked & decided], (theirs_floor > 0)[checked & decided])


def test_attach_tool_sets_tcp_and_hash(gripper_arm):
    bare = load_xarm7()
    assert np.allclose(gripper_arm.tool_offset, [0.0, 0.0, 0.172])
    assert gripper_arm.capsules.link.size == bare.capsules.link.size + 3
    assert gripper_arm.model_hash != bare.model_hash
    assert attach_tool(bare, None) is bare
    with pytest.raises(ConfigError, match="already carries"):
        attach_tool(gripper_arm, simple_cutter())


def test_tool_settings_from_config():
    default = ToolSettings.from_config({}, ROBOTS["xarm7"].tools)
    assert default.pepper.name == "xarm_gripper" and default.peduncle.name == "cutter"
    assert default.per_arm(1) == (default.peduncle, default.pepper)
    none = ToolSettings.from_config(None)
    assert none.pepper is None and none.peduncle is None
    custom = ToolSettings.from_config({"pepper": None, "peduncle": {
        "name": "stick", "tcp": [0, 0, 0.1],
        "capsules": [{"a": [0, 0, 0.01], "b": [0, 0, 0.09], "radius": 0.01}]}})
    assert custom.pepper is None and custom.peduncle.allowed_links == ((7,),)
    with pytest.raises(ConfigError, match="radius"):
        Tool.from_config({"capsules": [{"a": [0, 0, 0], "b": [0, 0, 1], "radius": -1}]})
    with pytest.raises(ConfigError, match="unknown keys"):
        ToolSettings.from_config({"arm0": None})
    with pytest.raises(ConfigError, match="allowed_links"):
        Tool.from_config({"capsules": [{"a": [0, 0, 0], "b": [0, 0, 1], "radius": 0.1,
                                        "allowed_links": [9]}]})
