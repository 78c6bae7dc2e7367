"""Typed settings of the config section `robot`: which arm, with which tool point."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.robot.description import RobotDescription
from smmdesign.robot.model import Robot
from smmdesign.robot.registry import (
    DEFAULT_ROBOT,
    ROBOT_NAMES,
    ROBOTS,
    default_tool_offset,
    description_of,
    load_robot,
)
from smmdesign.robot.tool import ToolSettings
from smmdesign.schema import schema_default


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
            tool_offset, the paper's model). The default tools are the arm's description's
            (robot.description), refused on an arm without them; tools given as capsules
            work on any arm.
    """

    urdf: str | None = None
    tool_offset: tuple[float, float, float] = None  # type: ignore[assignment]  # None: default
    tools: ToolSettings | None = None
    name: str = DEFAULT_ROBOT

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
        """From the config section `robot`; a missing key takes the config schema's default
        (in particular `tools`: the arm's default tools, as in a validated config).

        Raises:
            ConfigError: Naming the field; in particular `robot.tools` with a default tool on
                an arm whose description has no default tool models.
        """
        name = section.get("name", schema_default("robot.name"))
        urdf = section.get("urdf", schema_default("robot.urdf"))
        raw_tools = section.get("tools", schema_default("robot.tools"))
        if urdf is None and name not in ROBOT_NAMES:
            cls(name=name)  # raises the error naming robot.name
        arm = f"robot.urdf = {urdf!r}" if urdf is not None else f"robot.name = {name!r}"
        defaults = None
        if raw_tools is not None:
            defaults = _description(urdf if urdf is not None else name).tools
        tools = ToolSettings.from_config(raw_tools, defaults, arm)
        offset = section.get("tool_offset")
        return cls(urdf=urdf, name=name,
                   tool_offset=None if offset is None else tuple(offset),  # type: ignore[arg-type]
                   tools=None if tools.pepper is None and tools.peduncle is None else tools)

    @property
    def urdf_path(self) -> Path:
        """The URDF file: `urdf`, or the named robot's packaged one (what renders draw)."""
        return Path(self.urdf) if self.urdf is not None else ROBOTS[self.name].urdf

    @property
    def description(self) -> RobotDescription:
        """The arm's description (robot.registry.description_of), without loading the URDF;
        a URDF's ready configuration is resolved only by `load`."""
        return _description(self.urdf if self.urdf is not None else self.name)

    def load(self) -> Robot:
        """The robot model (PyBullet-read tables): robot.registry.load_robot."""
        return load_robot(self.urdf if self.urdf is not None else self.name, self.tool_offset)


def _description(name_or_urdf: str) -> RobotDescription:
    try:
        return description_of(name_or_urdf)
    except RobotModelError as exc:
        raise ConfigError(f"config field 'robot.urdf': {exc}") from exc
