"""The arms the package knows by name, and any 7-revolute-joint URDF: `load_robot`.

Named robots (packaged URDF with capsule collisions, MoveIt-style SRDF of the self-collision
pairs, and a default tool point in the flange = link-7 frame, each the TCP of the arm's
standard gripper):

- `xarm7`: UFACTORY xArm7 with the xArm Gripper, TCP (0, 0, 0.172) m (robot/tool.py gives
  the source).
- `panda`: Franka Emika Panda with the Franka Hand. pybullet_data's panda.urdf puts the flange
  (`panda_joint8`) 0.107 m along z of link 7, and Franka's documented hand TCP (the default
  `F_T_EE` of libfranka) is 0.1034 m beyond the flange: (0, 0, 0.2104) m in the link-7 frame.
  The hand's -45° rotation about z (`panda_hand_joint`) is not modelled: a tool offset is a
  point, the tool frame keeps link 7's orientation. (pybullet_data's own `panda_grasptarget`
  is 0.105 m beyond the hand, 1.6 mm farther than Franka's TCP.)
- `iiwa7`: KUKA LBR iiwa with a Robotiq 2F-85 on the flange. The flange (`iiwa_link_ee` of
  the iiwa_description URDFs, e.g. Drake's) is 0.045 m along z of link 7, and the 2F-85's
  TCP (fingertip centre, closed) is 0.174 m from its coupling face (the value of Robotiq's
  UR preset, used widely): (0, 0, 0.219) m. A media flange or adapter plate between flange and
  gripper is not included (add its thickness to tool_offset).

A user URDF (any path) needs 7 revolute joints first in the chain, local-z axes and capsule
collision shapes (robot/model.py). Its self-collision pairs come from `<urdf stem>.srdf`
beside it when that file exists, else every pair of links that are not adjacent in the chain
(MoveIt's setup assistant would also drop pairs that never collide; with no SRDF we check them
all, which costs time, not correctness). Its default tool offset is (0, 0, 0): the flange.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from smmdesign.errors import RobotModelError
from smmdesign.robot.model import N_JOINTS, Robot, read_robot


@dataclass(frozen=True)
class RobotDescription:
    """A packaged arm: URDF and SRDF file names in smmdesign/robot/, default tool point [m]."""

    urdf: str
    srdf: str
    tool_offset: tuple[float, float, float]

    @property
    def path(self) -> Path:
        """The packaged URDF file."""
        return packaged_file(self.urdf)


ROBOTS: dict[str, RobotDescription] = {
    "xarm7": RobotDescription("xarm7.urdf", "xarm7.srdf", (0.0, 0.0, 0.172)),
    "panda": RobotDescription("panda.urdf", "panda.srdf", (0.0, 0.0, 0.107 + 0.1034)),
    "iiwa7": RobotDescription("iiwa7.urdf", "iiwa7.srdf", (0.0, 0.0, 0.045 + 0.174)),
}
ROBOT_NAMES = tuple(ROBOTS)


def packaged_file(name: str) -> Path:
    """Path of a file shipped in smmdesign/robot/ (e.g. 'panda.urdf')."""
    return Path(str(resources.files("smmdesign.robot") / name))


def default_tool_offset(name: str) -> tuple[float, float, float]:
    """The named robot's default tool point in its link-7 frame [m] (module docstring)."""
    if name not in ROBOTS:
        raise RobotModelError(f"unknown robot name {name!r}; allowed: {', '.join(ROBOT_NAMES)}")
    return ROBOTS[name].tool_offset


def non_adjacent_pairs(n_links: int = N_JOINTS + 1) -> tuple[tuple[int, int], ...]:
    """Every link pair (i, j), i + 1 < j, of a serial chain of n_links (base = 0)."""
    return tuple((i, j) for i in range(n_links) for j in range(i + 2, n_links))


def _srdf_pairs(srdf: Path) -> Callable[[tuple[str, ...], tuple[str, ...]],
                                        tuple[tuple[int, int], ...]]:
    """The SRDF's enabled link pairs as a function of the link names, errors as
    RobotModelError naming the file."""
    from smmdesign.robot.srdf import enabled_link_pairs

    def pairs_of(link_names: tuple[str, ...], others: tuple[str, ...]
                 ) -> tuple[tuple[int, int], ...]:
        try:
            pairs = enabled_link_pairs(link_names, srdf, others)
        except RobotModelError:
            raise
        except Exception as exc:  # a parse error of the XML, an unreadable file
            raise RobotModelError(f"robot SRDF {str(srdf)!r} cannot be read: {exc}") from exc
        return tuple(sorted((min(int(i), int(j)), max(int(i), int(j))) for i, j in pairs))

    return pairs_of


def load_robot(name_or_urdf: str | Path,
               tool_offset: tuple[float, float, float] | np.ndarray | None = None) -> Robot:
    """A 7-DOF arm by name (`xarm7`, `panda`, `iiwa7`) or from a URDF path.

    Args:
        name_or_urdf: A name of ROBOT_NAMES, or the path of a URDF (7 revolute joints first,
            local-z axes, capsule collisions); `<stem>.srdf` beside it gives the
            self-collision pairs if present, else every non-adjacent link pair is checked.
        tool_offset: Tool point in the flange (link 7) frame [m], a finite 3-vector; None =
            the named robot's standard gripper TCP (module docstring), (0, 0, 0) for a URDF.

    Returns:
        The robot model, its FK checked against PyBullet's at load time. Whether the xArm7
        closed form applies is decided by smm.generate.make_generator, not here.

    Raises:
        RobotModelError: Unknown name, missing or malformed URDF / SRDF, not 7 revolute
            joints, non-z axes, non-capsule collision shapes, a bad tool_offset.
    """
    if isinstance(name_or_urdf, str) and name_or_urdf in ROBOTS:
        desc = ROBOTS[name_or_urdf]
        name = name_or_urdf
        urdf, srdf = packaged_file(desc.urdf), packaged_file(desc.srdf)
        default = desc.tool_offset
    else:
        urdf = Path(name_or_urdf)
        looks_like_name = isinstance(name_or_urdf, str) and urdf.suffix == "" and len(
            urdf.parts) == 1
        if looks_like_name and not urdf.exists():
            raise RobotModelError(f"unknown robot name {name_or_urdf!r}; allowed: "
                                  f"{', '.join(ROBOT_NAMES)}, or the path of a URDF file")
        name = urdf.stem
        srdf = urdf.with_suffix(".srdf")
        default = (0.0, 0.0, 0.0)
    offset = default if tool_offset is None else tool_offset
    if srdf.is_file():
        return read_robot(urdf, np.asarray(offset, dtype=float), name, _srdf_pairs(srdf),
                          srdf.read_bytes())
    if name in ROBOTS and urdf == packaged_file(ROBOTS[name].urdf):
        raise RobotModelError(f"the packaged SRDF {str(srdf)!r} of robot {name!r} is missing")
    return read_robot(urdf, np.asarray(offset, dtype=float), name,
                      lambda _names, _others: non_adjacent_pairs(), b"no srdf")


def load_xarm7(urdf_path: str | Path | None = None,
               tool_offset: tuple[float, float, float] | np.ndarray | None = (0.0, 0.0, 0.0)
               ) -> Robot:
    """Backwards-compatible `load_robot(urdf_path or "xarm7", tool_offset)`.

    Args:
        urdf_path: URDF file; the package's xArm7 when None.
        tool_offset: Tool point in the flange frame [m], a 3-vector (default: the flange
            itself, as before load_robot); None = the robot's default.
    """
    return load_robot(urdf_path if urdf_path is not None else "xarm7", tool_offset)
