"""Robot model: the xArm7 URDF loaded by PyBullet and batched numpy kinematics."""

from smmdesign.robot.model import (
    CIRCULAR_JOINTS,
    N_JOINTS,
    Capsules,
    Robot,
    default_urdf,
    load_xarm7,
    manipulability_of,
)

__all__ = ["CIRCULAR_JOINTS", "N_JOINTS", "Capsules", "Robot", "default_urdf", "load_xarm7",
           "manipulability_of"]
