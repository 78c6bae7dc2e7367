"""Robot model: 7-DOF arms from their URDF (loaded by PyBullet) and batched numpy kinematics."""

from smmdesign.robot.model import (
    MESH_ROBOTS,
    N_JOINTS,
    Capsules,
    Robot,
    default_urdf,
    manipulability_of,
    mesh_dir,
)
from smmdesign.robot.registry import ROBOT_NAMES, default_tool_offset, load_robot, load_xarm7
from smmdesign.robot.tool import Tool, ToolSettings, attach_tool, simple_cutter, xarm_gripper

__all__ = ["MESH_ROBOTS", "N_JOINTS", "ROBOT_NAMES", "Capsules", "Robot", "Tool",
           "ToolSettings", "attach_tool", "default_tool_offset", "default_urdf", "load_robot",
           "load_xarm7", "manipulability_of", "mesh_dir", "simple_cutter", "xarm_gripper"]
