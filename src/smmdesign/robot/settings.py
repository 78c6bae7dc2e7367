"""Typed settings of the config section `robot`: which arm, with which tool point."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from smmdesign.errors import ConfigError
from smmdesign.robot.model import Robot
from smmdesign.robot.registry import ROBOT_NAMES, ROBOTS, default_tool_offset, load_robot
from smmdesign.robot.tool import ToolSettings


@dataclass(frozen=True)
class RobotSettings:
    """The arm both mounts carry.

    Attributes:
        name: A packaged arm, one of ROBOT_NAMES ('xarm7', 'panda', 'iiwa7'); ignored when
            `urdf` is set.
        urdf: URDF path (overrides `name`), or None for the packaged arm `name`.
        tool_offset: Tool point in the flange (link 7) frame [m], a finite 3-vector; None
            (config `null`) is resolved at construction to the arm's default (robot.registry:
            its standard gripper's TCP for a named arm, (0, 0, 0) for a URDF). Of the bare arm:
            tools with geometry bring their own TCP.
        tools: The tools with collision geometry of the two arms (None: point tools at
            tool_offset, the paper's model). The default tools (robot.tool.xarm_gripper,
            simple_cutter) are xArm geometry and refused on other arms; tools given as
            capsules work on any arm.
    """

    urdf: str | None = None
    tool_offset: tuple[float, float, float] = None  # type: ignore[assignment]  # None: default
    tools: ToolSettings | None = None
    name: str = "xarm7"

    def __post_init__(self) -> None:
        if self.urdf is not None and not isinstance(self.urdf, str):
            raise ConfigError(f"config field 'robot.urdf': got {self.urdf!r}; expected a path "
                              "or null")
        if self.name not in ROBOT_NAMES:
            raise ConfigError(f"config field 'robot.name': got {self.name!r}; expected one of "
                              f"{', '.join(ROBOT_NAMES)}")
        if self.tool_offset is None:
            default = (0.0, 0.0, 0.0) if self.urdf is not None else default_tool_offset(self.name)
            object.__setattr__(self, "tool_offset", default)
        offset = tuple(self.tool_offset)
        if len(offset) != 3 or not all(isinstance(v, int | float) and math.isfinite(v)
                                       for v in offset):
            raise ConfigError(f"config field 'robot.tool_offset': got {self.tool_offset!r}; "
                              "expected a finite 3-vector [m] or null")
        object.__setattr__(self, "tool_offset", tuple(float(v) for v in offset))

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> RobotSettings:
        """From the validated config section `robot`.

        Raises:
            ConfigError: Naming the field; in particular `robot.tools` with a default (xArm)
                tool on an arm other than the xArm7.
        """
        name = section.get("name", cls.name)
        urdf = section.get("urdf")
        raw_tools = section.get("tools")
        tools = ToolSettings.from_config(raw_tools)
        if raw_tools is not None and (urdf is not None or name != "xarm7"):
            defaulted = [key for key in ("pepper", "peduncle")
                         if raw_tools.get(key, "default") == "default"]
            if defaulted:
                arm = f"robot.urdf = {urdf!r}" if urdf is not None else f"robot.name = {name!r}"
                raise ConfigError(
                    f"config field 'robot.tools.{defaulted[0]}': the default tools model the "
                    f"xArm Gripper and a cutter on the xArm7 flange, not for {arm}; set "
                    "robot.tools to null (point tools at robot.tool_offset) or give the tool's "
                    "capsules in the flange frame")
        offset = section.get("tool_offset")
        return cls(urdf=urdf, name=name,
                   tool_offset=None if offset is None else tuple(offset),  # type: ignore[arg-type]
                   tools=None if tools.pepper is None and tools.peduncle is None else tools)

    @property
    def urdf_path(self) -> Path:
        """The URDF file: `urdf`, or the named robot's packaged one (what renders draw)."""
        return Path(self.urdf) if self.urdf is not None else ROBOTS[self.name].path

    def load(self) -> Robot:
        """The robot model (PyBullet-read tables): robot.registry.load_robot."""
        return load_robot(self.urdf if self.urdf is not None else self.name, self.tool_offset)
