"""Visual-only PyBullet primitives of a scene: boxes, spheres, rods, RGB frame axes, the tool.

Every body is created with mass 0 and no collision shape; positions in the world frame [m].
"""

from __future__ import annotations

import numpy as np
import pybullet as pb

from smmdesign.environment.transforms import quaternion_xyzw

Rgba = tuple[float, float, float, float]
IDENTITY_QUAT = (0.0, 0.0, 0.0, 1.0)
AXIS_RGBA: tuple[Rgba, Rgba, Rgba] = ((0.90, 0.10, 0.10, 1.0), (0.10, 0.75, 0.10, 1.0),
                                      (0.10, 0.25, 0.95, 1.0))  # x red, y green, z blue
TOOL_BODY_RGBA: Rgba = (0.18, 0.19, 0.21, 1.0)
TOOL_FINGER_RGBA: Rgba = (0.55, 0.57, 0.60, 1.0)


def visual_body(client: int, shape_id: int, position: np.ndarray,
                orientation: tuple[float, ...] = IDENTITY_QUAT) -> int:
    """A static body showing one visual shape at a pose; returns its body id."""
    return int(pb.createMultiBody(baseMass=0, baseVisualShapeIndex=shape_id,
                                  basePosition=[float(v) for v in position],
                                  baseOrientation=orientation, physicsClientId=client))


def add_box(client: int, center: np.ndarray, half: np.ndarray, rgba: tuple[float, ...],
            orientation: tuple[float, ...] = IDENTITY_QUAT) -> int:
    """A box of half extents `half` (3,) [m]."""
    shape = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[float(v) for v in half],
                                 rgbaColor=rgba, physicsClientId=client)
    return visual_body(client, shape, center, orientation)


def add_sphere(client: int, center: np.ndarray, radius: float, rgba: tuple[float, ...]) -> int:
    """A sphere of `radius` [m]."""
    shape = pb.createVisualShape(pb.GEOM_SPHERE, radius=radius, rgbaColor=rgba,
                                 physicsClientId=client)
    return visual_body(client, shape, center)


def _z_onto(direction: np.ndarray) -> np.ndarray:
    """A rotation matrix whose z column is the unit vector `direction` (3,)."""
    z = direction / np.linalg.norm(direction)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def add_rod(client: int, a: np.ndarray, b: np.ndarray, radius: float,
            rgba: tuple[float, ...]) -> int | None:
    """A cylinder of `radius` [m] from point a to point b (3,); None if they coincide."""
    axis = np.asarray(b, float) - np.asarray(a, float)
    length = float(np.linalg.norm(axis))
    if length < 1e-9:
        return None
    shape = pb.createVisualShape(pb.GEOM_CYLINDER, radius=radius, length=length, rgbaColor=rgba,
                                 physicsClientId=client)
    return visual_body(client, shape, 0.5 * (np.asarray(a) + np.asarray(b)),
                       quaternion_xyzw(_z_onto(axis)))


def add_axes(client: int, frame: np.ndarray, length: float = 0.08,
             radius: float = 0.004) -> list[int]:
    """A frame (4, 4) drawn as three rods: x red, y green, z blue, each `length` [m] long."""
    origin = frame[:3, 3]
    bodies = [add_rod(client, origin, origin + length * frame[:3, k], radius, AXIS_RGBA[k])
              for k in range(3)]
    return [b for b in bodies if b is not None]


def tool_parts(tool_offset: np.ndarray) -> list[tuple[str, np.ndarray, np.ndarray, Rgba]]:
    """The tool as boxes in the flange frame: (name, centre (3,), half extents (3,), colour).

    A parallel gripper / cutter silhouette scaled to the tool point: a housing over the first
    60 % of the flange-to-tool-point distance, then two fingers up to the tool point. The
    boxes are aligned with the flange axes; the tool point is assumed to lie on the flange z
    axis (as for the packaged grippers); an off-axis offset still ends the fingers at its height.
    """
    reach = float(np.linalg.norm(tool_offset))
    if reach < 1e-6:
        return []
    housing = 0.6 * reach
    finger = reach - housing
    return [
        ("housing", np.array([0.0, 0.0, 0.5 * housing]), np.array([0.030, 0.045, 0.5 * housing]),
         TOOL_BODY_RGBA),
        ("finger+", np.array([0.0, 0.022, housing + 0.5 * finger]),
         np.array([0.012, 0.006, 0.5 * finger]), TOOL_FINGER_RGBA),
        ("finger-", np.array([0.0, -0.022, housing + 0.5 * finger]),
         np.array([0.012, 0.006, 0.5 * finger]), TOOL_FINGER_RGBA),
    ]


def add_tool(client: int, flange_in_world: np.ndarray, tool_offset: np.ndarray,
             rgba: tuple[float, ...] | None = None) -> list[int]:
    """Draw the tool at the flange pose (4, 4); `rgba` overrides every part's colour."""
    quat = quaternion_xyzw(flange_in_world[:3, :3])
    bodies = []
    for _, centre, half, colour in tool_parts(np.asarray(tool_offset, float)):
        world = flange_in_world[:3, :3] @ centre + flange_in_world[:3, 3]
        bodies.append(add_box(client, world, half, rgba or colour, quat))
    return bodies
