"""End-effector tools with collision geometry: capsules in the flange frame, the TCP, and the
links of their own arm each tool capsule may touch.

An arm's default tool models are its description's (robot.description: `tools`); only the
xArm7 has them (robot.registry). Its default gripper (on the arm that grasps P) is modelled on
the UFACTORY xArm Gripper. Its TCP, 172 mm along the flange z axis, is the xArm Gripper's
published TCP offset (UFACTORY xArm Gripper user manual / xArm Studio's gripper TCP preset)
and our `robot.tool_offset` default; its stroke, 0 to 86 mm, is from the same datasheet. The
body and finger sizes below are ESTIMATES from the product drawings (not verified against a
published dimension table): a body of about 80 mm diameter from the flange to 105 mm, two
fingers about 25 mm thick ending at 165 mm, held half open (finger axes 30 mm off the tool
axis). The default cutter (on the arm that reaches C) is not a product: a hand-sized body
(70 mm diameter) with a 20 mm blade capsule ending at the same TCP, so that the tasks' C frames
keep their meaning.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from smmdesign.errors import ConfigError
from smmdesign.robot.model import Capsules, Robot

FLANGE_LINK = 7
_TOOL_KEYS = {"name", "tcp", "capsules"}
_CAPSULE_KEYS = {"a", "b", "radius", "allowed_links"}


@dataclass(frozen=True, eq=False)
class Tool:
    """A rigid tool on the flange (link 7).

    Attributes:
        name: Label, e.g. 'gripper'.
        tcp: Tool centre point in the flange frame [m], (3,).
        a, b: Capsule segment ends in the flange frame [m], (T, 3) each.
        radius: Capsule radii [m], (T,), > 0.
        allowed_links: Per capsule, the links of the same arm (0 = base .. 7 = flange) it may
            touch: those pairs are not checked for self-collision.
    """

    name: str
    tcp: np.ndarray
    a: np.ndarray
    b: np.ndarray
    radius: np.ndarray
    allowed_links: tuple[tuple[int, ...], ...]

    def __post_init__(self) -> None:
        tcp = np.asarray(self.tcp, dtype=float)
        if tcp.shape != (3,) or not np.all(np.isfinite(tcp)):
            raise ConfigError(f"tool {self.name!r}: tcp must be a finite 3-vector [m], got "
                              f"{self.tcp!r}")
        a = np.asarray(self.a, dtype=float).reshape(-1, 3)
        b = np.asarray(self.b, dtype=float).reshape(-1, 3)
        r = np.asarray(self.radius, dtype=float).reshape(-1)
        if not (a.shape == b.shape and a.shape[0] == r.shape[0] == len(self.allowed_links)):
            raise ConfigError(f"tool {self.name!r}: a, b, radius and allowed_links must have one "
                              f"entry per capsule, got {a.shape[0]}, {b.shape[0]}, {r.shape[0]}, "
                              f"{len(self.allowed_links)}")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise ConfigError(f"tool {self.name!r}: capsule ends must be finite [m]")
        if not np.all((r > 0) & np.isfinite(r)):
            raise ConfigError(f"tool {self.name!r}: capsule radius must lie in (0, inf) m, got "
                              f"{r.tolist()}")
        allowed = tuple(tuple(int(x) for x in links) for links in self.allowed_links)
        for links in allowed:
            if any(not 0 <= x <= FLANGE_LINK for x in links):
                raise ConfigError(f"tool {self.name!r}: allowed_links must be link indices in "
                                  f"[0, {FLANGE_LINK}], got {list(links)}")
        for name, value in (("tcp", tcp), ("a", a), ("b", b), ("radius", r)):
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "allowed_links", allowed)

    @property
    def n_capsules(self) -> int:
        """Number of tool capsules T."""
        return int(self.radius.shape[0])

    @classmethod
    def from_config(cls, d: Mapping[str, Any], path: str = "robot.tools.pepper") -> Tool:
        """A tool from `{name, tcp: [x, y, z], capsules: [{a, b, radius, allowed_links}]}`.

        Raises:
            ConfigError: Naming the key path and the bad value.
        """
        if not isinstance(d, Mapping):
            raise ConfigError(f"{path} must be a mapping or null, got {d!r}")
        unknown = sorted(set(d) - _TOOL_KEYS)
        if unknown:
            raise ConfigError(f"{path} has unknown keys {unknown}; allowed keys: "
                              f"{sorted(_TOOL_KEYS)}")
        caps = d.get("capsules", [])
        if not isinstance(caps, Sequence):
            raise ConfigError(f"{path}.capsules must be a list, got {caps!r}")
        for i, c in enumerate(caps):
            if not isinstance(c, Mapping) or set(c) - _CAPSULE_KEYS or not {"a", "b", "radius"
                                                                            } <= set(c):
                raise ConfigError(f"{path}.capsules[{i}] must be a mapping with keys a, b, "
                                  f"radius and optional allowed_links, got {c!r}")
        try:
            return cls(name=str(d.get("name", path.rsplit(".", 1)[-1])),
                       tcp=np.asarray(d.get("tcp", [0.0, 0.0, 0.172]), dtype=float),
                       a=np.array([c["a"] for c in caps], dtype=float),
                       b=np.array([c["b"] for c in caps], dtype=float),
                       radius=np.array([c["radius"] for c in caps], dtype=float),
                       allowed_links=tuple(tuple(c.get("allowed_links", [FLANGE_LINK]))
                                           for c in caps))
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"{path}: {exc}") from exc


def xarm_gripper() -> Tool:
    """The default gripper (see the module docstring for where the numbers come from)."""
    return Tool(name="xarm_gripper", tcp=np.array([0.0, 0.0, 0.172]),
                a=np.array([[0.0, 0.0, 0.040], [0.0, 0.030, 0.105], [0.0, -0.030, 0.105]]),
                b=np.array([[0.0, 0.0, 0.065], [0.0, 0.030, 0.153], [0.0, -0.030, 0.153]]),
                radius=np.array([0.040, 0.0125, 0.0125]),
                allowed_links=((6, 7), (7,), (7,)))


def simple_cutter() -> Tool:
    """The default cutter: a body and a blade ending at the TCP 172 mm along the flange z."""
    return Tool(name="cutter", tcp=np.array([0.0, 0.0, 0.172]),
                a=np.array([[0.0, 0.0, 0.035], [0.0, 0.0, 0.100]]),
                b=np.array([[0.0, 0.0, 0.070], [0.0, 0.0, 0.162]]),
                radius=np.array([0.035, 0.010]),
                allowed_links=((6, 7), (7,)))


ToolFactories = tuple[Callable[[], Tool], Callable[[], Tool]]  # (pepper, peduncle) defaults


@dataclass(frozen=True, eq=False)
class ToolSettings:
    """The tools of the two arms (config `robot.tools`); None = the paper's point tool.

    Attributes:
        pepper: Tool of the arm that grasps P (metric.pepper_arm), e.g. the arm's default
            gripper model (its description's).
        peduncle: Tool of the arm that cuts at C, e.g. the arm's default cutter.
    """

    pepper: Tool | None
    peduncle: Tool | None

    @classmethod
    def defaults(cls, factories: ToolFactories) -> ToolSettings:
        """The default tools of an arm from its description's factories
        (robot.description.RobotDescription.tools)."""
        return cls(factories[0](), factories[1]())

    @classmethod
    def from_config(cls, section: Mapping[str, Any] | None,
                    defaults: ToolFactories | None = None,
                    arm: str = "this arm") -> ToolSettings:
        """From `robot.tools`: null = no tools; `{pepper: ..., peduncle: ...}`, each a tool
        mapping, 'default' or null; a missing key takes the default tool.

        Args:
            section: The config section `robot.tools`.
            defaults: The arm's default tool models (its description's `tools`), or None
                when it has none: then 'default' (or a missing key) is refused.
            arm: How the error message names the arm, e.g. "robot.name = 'panda'".

        Raises:
            ConfigError: Naming the key path and the bad value.
        """
        if section is None:
            return cls(None, None)
        if not isinstance(section, Mapping):
            raise ConfigError(f"robot.tools must be a mapping or null, got {section!r}")
        unknown = sorted(set(section) - {"pepper", "peduncle"})
        if unknown:
            raise ConfigError(f"robot.tools has unknown keys {unknown}; allowed: ['peduncle', "
                              "'pepper']")
        out: list[Tool | None] = []
        for k, key in enumerate(("pepper", "peduncle")):
            value = section.get(key, "default")
            if value == "default" and defaults is None:
                raise ConfigError(
                    f"config field 'robot.tools.{key}': {arm} has no default tool models (only "
                    "an arm whose description has them); set robot.tools to null (point tools "
                    "at robot.tool_offset) or give the tool's capsules in the flange frame")
            if value == "default":
                out.append(defaults[k]())  # type: ignore[index]
            elif value is None:
                out.append(None)
            else:
                out.append(Tool.from_config(value, f"robot.tools.{key}"))
        return cls(out[0], out[1])

    def per_arm(self, pepper_arm: int = 0) -> tuple[Tool | None, Tool | None]:
        """(tool of arm 0, tool of arm 1) when arm `pepper_arm` grasps P."""
        return ((self.pepper, self.peduncle) if pepper_arm == 0
                else (self.peduncle, self.pepper))

    def per_target(self, labels: tuple[str, ...]) -> tuple[Tool | None, ...]:
        """The tool of each arm from the target it reaches: "P" the pepper tool, "C" the
        peduncle tool."""
        return tuple(self.pepper if t == "P" else self.peduncle for t in labels)


def attach_tool(robot: Robot, tool: Tool | None) -> Robot:
    """The robot carrying `tool`: its TCP becomes the tool point and the tool capsules are
    appended to the capsules as capsules of the flange link (7), in the flange frame.

    Args:
        robot: An arm without a tool (its `tool` is None).
        tool: The tool; None returns `robot` itself.
    """
    if tool is None:
        return robot
    if robot.tool is not None:
        raise ConfigError(f"robot already carries tool {robot.tool.name!r}")
    caps = robot.capsules
    n = tool.n_capsules
    capsules = Capsules(link=np.concatenate([caps.link, np.full(n, FLANGE_LINK, dtype=int)]),
                        a=np.vstack([caps.a, tool.a]), b=np.vstack([caps.b, tool.b]),
                        radius=np.concatenate([caps.radius, tool.radius]))
    blob = (robot.model_hash.encode() + tool.tcp.tobytes() + tool.a.tobytes() + tool.b.tobytes()
            + tool.radius.tobytes() + repr(tool.allowed_links).encode())
    return dataclasses.replace(robot, tool_offset=np.array(tool.tcp), capsules=capsules,
                               tool=tool, model_hash=hashlib.sha256(blob).hexdigest()[:16])


def tool_capsule_pairs(robot: Robot) -> np.ndarray:
    """Self-collision capsule pairs (link capsule, tool capsule) of a robot with a tool, (P, 2).

    Every tool capsule is paired with every capsule of the arm's links except those of its
    allowed links. Empty without a tool.
    """
    tool = robot.tool
    if tool is None:
        return np.zeros((0, 2), dtype=int)
    link = robot.capsules.link
    n_link = link.shape[0] - tool.n_capsules
    pairs = [(j, n_link + t) for t in range(tool.n_capsules) for j in range(n_link)
             if int(link[j]) not in tool.allowed_links[t]]
    return np.array(pairs, dtype=int).reshape(-1, 2)


def _rpy_of_axis(direction: np.ndarray) -> tuple[float, float, float]:
    """URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) whose z axis is the unit `direction`."""
    d = direction / np.linalg.norm(direction)
    return 0.0, float(np.arccos(np.clip(d[2], -1.0, 1.0))), float(np.arctan2(d[1], d[0]))


def urdf_with_tool(urdf_text: str, tool: Tool, parent: str = "link7") -> str:
    """The URDF text with one fixed link `tool_<t>` per tool capsule t on `parent` (for the
    PyBullet reference, where they are links 7 + t; the fast path reads the Tool itself)."""
    parts = []
    for t, (a, b, r) in enumerate(zip(tool.a, tool.b, tool.radius, strict=True)):
        axis = b - a
        length = float(np.linalg.norm(axis))
        rpy = _rpy_of_axis(axis) if length > 0 else (0.0, 0.0, 0.0)
        mid = [float(x) for x in 0.5 * (a + b)]
        parts.append(
            f'  <link name="tool_{t}">\n    <inertial><origin xyz="0 0 0" rpy="0 0 0"/>'
            '<mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" '
            'izz="1e-4"/></inertial>\n'
            f'    <collision><origin xyz="{mid[0]!r} {mid[1]!r} {mid[2]!r}" '
            f'rpy="{rpy[0]!r} {rpy[1]!r} {rpy[2]!r}"/><geometry><capsule '
            f'radius="{float(r)!r}" length="{length!r}"/></geometry></collision>\n  </link>\n'
            f'  <joint name="tool_joint_{t}" type="fixed"><parent link="{parent}"/>'
            f'<child link="tool_{t}"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>')
    head, tail = urdf_text.rsplit("</robot>", 1)
    return head + "\n".join(parts) + "\n</robot>" + tail
