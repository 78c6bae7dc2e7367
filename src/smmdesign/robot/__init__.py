"""Robot model: 7-DOF arms from their URDF (loaded by PyBullet) and batched numpy kinematics,
each with its description (the arm-specific facts generic code asks for)."""

from smmdesign.robot.description import RobotDescription, ready_configuration
from smmdesign.robot.model import (
    N_JOINTS,
    Capsules,
    Robot,
    manipulability_of,
)
from smmdesign.robot.registry import (
    DEFAULT_ROBOT,
    MESH_ROBOTS,
    ROBOT_NAMES,
    ROBOTS,
    default_tool_offset,
    default_urdf,
    description_of,
    load_robot,
    load_xarm7,
    mesh_dir,
)
from smmdesign.robot.tool import Tool, ToolSettings, attach_tool, simple_cutter, xarm_gripper

__all__ = ["DEFAULT_ROBOT", "MESH_ROBOTS", "N_JOINTS", "ROBOTS", "ROBOT_NAMES", "Capsules",
           "Robot", "RobotDescription", "Tool", "ToolSettings", "attach_tool",
           "default_tool_offset", "default_urdf", "description_of", "load_robot", "load_xarm7",
           "manipulability_of", "mesh_dir", "ready_configuration", "simple_cutter",
           "xarm_gripper"]
