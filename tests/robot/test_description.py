"""Each arm's description (robot.description): the packaged arms' facts, a user URDF's
defaults, and generic code reading them (the controller's start, the tools, the Generate
choice, the renders' defaults)."""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.optimize.mmc import MMCSettings, mmc_reach, start_configuration
from smmdesign.robot import (
    DEFAULT_ROBOT,
    MESH_ROBOTS,
    ROBOT_NAMES,
    ROBOTS,
    RobotDescription,
    attach_tool,
    default_urdf,
    description_of,
    load_robot,
    mesh_dir,
    ready_configuration,
)
from smmdesign.robot.reference import PyBulletArm
from smmdesign.robot.settings import RobotSettings
from smmdesign.robot.srdf import read_disabled_pairs
from smmdesign.smm.closed_form.ik import ArmGeometry
from smmdesign.smm.filter.clearance import self_collision_clearance
from smmdesign.smm.generate import (
    ClosedFormGenerator,
    ContinuationGenerator,
    closed_form_applies,
    make_generator,
)

# Ready configurations typed from their sources (robot.registry's docstring), independent of
# the registry's table: the former MMC start of the xArm7, Franka's MoveIt `ready` pose and
# Drake's manipulation-station iiwa default.
READY = {"xarm7": (0.0, -0.3, 0.0, 0.9, 0.0, 1.2, 0.0),
         "panda": (0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398),
         "iiwa7": (0.0, 0.1, 0.0, -1.2, 0.0, 1.6, 0.0)}
N_RANDOM = 200  # random configurations per arm near the ready one, Filter vs PyBullet
TIE = 1e-6  # clearances this close to contact [m] may get either verdict


@pytest.fixture(scope="module", params=ROBOT_NAMES)
def arm(request):
    return load_robot(request.param)


def _urdf_limits(path: Path) -> np.ndarray:
    """(7, 2) limits of the first 7 revolute joints, read from the URDF text itself (by
    pattern: pybullet_data's panda.urdf is not well-formed XML)."""
    text = Path(path).read_text()
    joints = re.findall(r'<joint\b[^>]*type="revolute"[^>]*>(.*?)</joint>', text, flags=re.S)
    limits = []
    for body in joints[:7]:
        tag = re.search(r"<limit\b[^>]*>", body).group(0)
        limits.append([float(re.search(rf'{k}="([^"]+)"', tag).group(1))
                       for k in ("lower", "upper")])
    return np.array(limits)


def test_packaged_ready_configurations_are_valid(arm):
    desc = arm.description
    assert desc is ROBOTS[arm.name] or desc == ROBOTS[arm.name]
    q = np.array(desc.ready_q)
    assert np.allclose(q, READY[arm.name], atol=1e-6)
    assert np.array_equal(ready_configuration(arm), q)
    assert arm.within_limits(q)
    assert np.all(np.isfinite(_urdf_limits(desc.urdf)))
    assert np.all((q >= _urdf_limits(desc.urdf)[:, 0]) & (q <= _urdf_limits(desc.urdf)[:, 1]))
    mine = float(self_collision_clearance(arm, arm.link_poses(q)[None])[0])
    with PyBulletArm(arm) as ref:
        theirs = ref.self_clearance(q, arm.self_collision_pairs, distance=1.0)
    # free of self-collision by 2 mm at least (the capsules lie >= 2 mm outside the meshes)
    assert mine > 0.002 and theirs > 0.002
    assert abs(mine - theirs) < 1e-4
    assert float(arm.manipulability(q)) > 0.03  # a controller start away from singularities


def test_filter_agrees_with_pybullet_near_the_ready_configuration(arm):
    """Self-collision verdicts of the Filter and PyBullet on random configurations around the
    ready one (up to ±1.5 rad per joint, clipped to the limits)."""
    rng = np.random.default_rng(7)
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    q = np.clip(np.array(arm.description.ready_q) + rng.uniform(-1.5, 1.5, (N_RANDOM, 7)),
                lo, hi)
    mine = self_collision_clearance(arm, arm.link_poses(q))
    with PyBulletArm(arm) as ref:
        theirs = np.array([ref.self_clearance(x, arm.self_collision_pairs, distance=1.0)
                           for x in q])
    decided = np.abs(theirs) > TIE
    assert decided.sum() > N_RANDOM // 2
    assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])


def test_packaged_pairs_tools_meshes_and_closed_form(arm):
    desc = arm.description
    names = arm.link_names
    disabled = read_disabled_pairs(desc.srdf)  # the SRDF's own list, read here
    assert arm.self_collision_pairs == tuple(
        (i, j) for i, j in itertools.combinations(range(8), 2)
        if frozenset((names[i], names[j])) not in disabled)
    assert arm.self_collision_pairs and all(j > i + 1 for i, j in arm.self_collision_pairs)
    assert np.array_equal(arm.tool_offset, desc.tool_offset)
    # Whether the closed form applies agrees with the structure check of the closed form.
    try:
        ArmGeometry.from_robot(arm)
        structure = True
    except RobotModelError:
        structure = False
    assert desc.closed_form is structure and closed_form_applies(arm) is structure
    generator = make_generator(arm, "auto")
    assert isinstance(generator, ClosedFormGenerator if structure else ContinuationGenerator)
    if arm.name == "xarm7":
        tools = desc.default_tools()
        assert tools is not None
        assert (tools.pepper.name, tools.peduncle.name) == ("xarm_gripper", "cutter")
        assert np.allclose(tools.pepper.tcp, desc.tool_offset)
        assert np.allclose(tools.peduncle.tcp, desc.tool_offset)
        assert sorted(p.name for p in mesh_dir(arm.name).glob("*.stl"))[:2] == [
            "end_tool.stl", "link1.stl"]
        # The ready configuration stays free of self-collision with the gripper on.
        gripped = attach_tool(arm, tools.pepper)
        q = np.array(desc.ready_q)
        assert self_collision_clearance(gripped, gripped.link_poses(q)[None])[0] > 0.0
        with PyBulletArm(gripped) as ref:
            assert ref.tool_self_clearance(q, distance=1.0) > 0.0
    else:
        assert desc.tools is None and desc.default_tools() is None and desc.meshes is None
        assert arm.name not in MESH_ROBOTS
        with pytest.raises(RobotModelError, match="no packaged meshes"):
            mesh_dir(arm.name)


def test_user_urdf_defaults(tmp_path):
    urdf = tmp_path / "myarm.urdf"
    shutil.copy(default_urdf(), urdf)
    robot = load_robot(urdf)
    desc = robot.description
    assert (desc.name, desc.urdf, desc.srdf, desc.tools, desc.meshes, desc.closed_form) == (
        "myarm", urdf, None, None, None, None)
    assert desc.tool_offset == (0.0, 0.0, 0.0) and np.array_equal(robot.tool_offset, np.zeros(3))
    limits = _urdf_limits(urdf)
    assert np.allclose(desc.ready_q, limits.mean(axis=1), atol=1e-12)  # mid-range
    assert robot.within_limits(np.array(desc.ready_q))
    # No SRDF: every non-adjacent pair; the closed form decided by the structure (a copy of
    # the packaged arm has it).
    assert len(robot.self_collision_pairs) == 21 and closed_form_applies(robot)
    # An SRDF beside it is found and read.
    shutil.copy(ROBOTS["xarm7"].srdf, tmp_path / "myarm.srdf")
    with_srdf = load_robot(urdf)
    assert with_srdf.description.srdf == tmp_path / "myarm.srdf"
    assert with_srdf.self_collision_pairs == load_robot("xarm7").self_collision_pairs
    # A user URDF has no default tool models: `default` tools are refused, naming the field.
    with pytest.raises(ConfigError, match=r"'robot.tools.pepper'.*no default tool models"):
        RobotSettings.from_config({"urdf": str(urdf), "tools": {"pepper": "default"}})
    ok = RobotSettings.from_config({"urdf": str(urdf), "tools": None})
    assert ok.tools is None and ok.description.ready_q is None  # resolved by load only
    assert ok.load().description.ready_q == desc.ready_q


def test_description_of_panda_without_loading_and_bad_values():
    assert description_of("panda") is ROBOTS["panda"]
    with pytest.raises(RobotModelError, match="unknown robot name 'ur5'"):
        description_of("ur5")
    with pytest.raises(RobotModelError, match="ready_q must be 7 finite angles"):
        RobotDescription("arm", Path("arm.urdf"), None, (0.0, 0.0, 0.0), (0.0,) * 6)
    with pytest.raises(RobotModelError, match="tool_offset"):
        RobotDescription("arm", Path("arm.urdf"), None, (0.0, math.nan, 0.0))
    outside = dataclasses.replace(ROBOTS["panda"], ready_q=(0.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0))
    with pytest.raises(RobotModelError, match="ready_q .* outside the joint limits"):
        outside.resolved(load_robot("panda").joint_limits)  # the Panda's q4 ≤ 0


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_mmc_starts_at_the_arms_ready_configuration(name):
    robot = load_robot(name)
    ready = np.array(READY[name])
    start = start_configuration(robot, MMCSettings())
    assert np.allclose(start, ready, atol=1e-6)
    assert np.array_equal(start, np.array(robot.description.ready_q))
    # Through the public controller: a target at the ready pose is reached at step 0, there.
    res = mmc_reach(robot, robot.fk(start), MMCSettings(max_steps=1))
    assert res.success and res.steps == 0 and np.array_equal(res.q, start)
    # An explicit start overrides the description; one outside the limits is refused.
    q_other = tuple(float(v) for v in 0.5 * (robot.joint_limits[:, 0] + robot.joint_limits[:, 1]))
    assert np.array_equal(start_configuration(robot, MMCSettings(q_start=q_other)), q_other)
    with pytest.raises(ConfigError, match="q_start"):
        start_configuration(robot, MMCSettings(q_start=(0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0)))
    # Without a description: the mid-range of the limits.
    bare = dataclasses.replace(robot, description=None)
    assert np.array_equal(start_configuration(bare, MMCSettings()), np.array(q_other))


def test_xarm7_facts_are_todays_values():
    """The default arm's description reproduces the former constants bit for bit."""
    from smmdesign.render.manifold import legacy_circular
    from smmdesign.render.scene import DEFAULT_TOOL_OFFSET

    xarm = load_robot("xarm7")
    assert DEFAULT_ROBOT == "xarm7" and RobotSettings().name == "xarm7"
    assert xarm.description.ready_q == (0.0, -0.3, 0.0, 0.9, 0.0, 1.2, 0.0)
    assert DEFAULT_TOOL_OFFSET == (0.0, 0.0, 0.172)
    assert legacy_circular().tolist() == [True, False, True, False, True, False, True]
    tools = RobotSettings.from_config({"tools": {}}).tools
    assert tools is not None and tools.pepper.name == "xarm_gripper"
    for name in ("panda", "iiwa7"):
        with pytest.raises(ConfigError, match=f"robot.name = '{name}' has no default tool"):
            RobotSettings.from_config({"name": name, "tools": {}})
    # A robot without a description: the closed form is decided by its structure.
    assert closed_form_applies(dataclasses.replace(xarm, description=None))
    assert not closed_form_applies(dataclasses.replace(load_robot("panda"), description=None))
