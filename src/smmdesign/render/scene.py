"""A headless PyBullet scene of a dual-arm design: two arms, ridge canopy, ground and targets.

Everything is visual only (no collision shapes, no simulation): the scene exists to be drawn by
PyBullet's TinyRenderer in DIRECT mode, so it runs on machines without a display or GPU.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pybullet as pb

from smmdesign.environment.transforms import quaternion_xyzw
from smmdesign.errors import ConfigError

RIDGE_RGBA = (0.30, 0.62, 0.25, 1.0)  # canopy green
FRAME_RGBA = (0.35, 0.35, 0.38, 1.0)  # the mounting frame (torso)
GROUND_RGBA = (0.62, 0.52, 0.40, 1.0)  # soil
OBSTACLE_RGBA = (0.45, 0.45, 0.50, 1.0)
PEPPER_RGBA = (0.85, 0.10, 0.05, 1.0)  # P_i, grasp target
CUT_RGBA = (1.00, 0.55, 0.00, 1.0)  # C_i, cut target
ARM_TINT = ((0.20, 0.40, 0.85, 1.0), (0.85, 0.55, 0.15, 1.0))  # arm 0 blue-ish, arm 1 amber


@dataclass(frozen=True)
class RidgeGeometry:
    """The semi-elliptic ridge: footprint centre [m], height h, full width w, length along y."""

    center: tuple[float, float, float] = (1.0, 0.0, 0.0)
    height: float = 0.8
    width: float = 0.6
    length: float = 0.6

    def __post_init__(self) -> None:
        for name in ("height", "width", "length"):
            if not getattr(self, name) > 0:
                raise ConfigError(f"ridge {name} must be > 0 m, got {getattr(self, name)!r}")


@dataclass(frozen=True)
class SceneObstacle:
    """A box obstacle drawn grey: centre [m], half extents [m], URDF roll-pitch-yaw [deg]."""

    center: tuple[float, float, float]
    half_extents: tuple[float, float, float]
    rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Scene:
    """What to draw.

    Attributes:
        base_in_world: (2, 4, 4) base poses B0, B1 of the two arms.
        q: (2, 7) joint angles [rad] of each arm (NaN rows are drawn at zero and greyed out).
        targets: (2, 4, 4) the pair drawn, P (arm 0) and C (arm 1), world frames.
        ridge: The canopy.
        ground: Whether to draw the ground.
        obstacles: Extra obstacles.
        other_targets: (K, 2, 4, 4) further pairs drawn as small dots (optional).
    """

    base_in_world: np.ndarray
    q: np.ndarray
    targets: np.ndarray
    ridge: RidgeGeometry = field(default_factory=RidgeGeometry)
    ground: bool = True
    obstacles: tuple[SceneObstacle, ...] = ()
    other_targets: np.ndarray | None = None


def ridge_mesh(ridge: RidgeGeometry, n_arc: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh of the closed semi-elliptic cylinder, in the world frame.

    The cross-section in x-z is the upper half of the ellipse with semi-axes w/2 (x) and h (z);
    the prism spans y in [cy - l/2, cy + l/2].

    Returns:
        vertices (V, 3) [m] and indices (3T,) int, counter-clockwise seen from outside.
    """
    cx, cy, cz = ridge.center
    phi = np.linspace(0.0, np.pi, n_arc + 1)
    arc_x = cx + 0.5 * ridge.width * np.cos(phi)
    arc_z = cz + ridge.height * np.sin(phi)
    y0, y1 = cy - 0.5 * ridge.length, cy + 0.5 * ridge.length
    m = phi.size
    front = np.stack([arc_x, np.full(m, y0), arc_z], axis=1)  # ring at y0
    back = np.stack([arc_x, np.full(m, y1), arc_z], axis=1)  # ring at y1
    centres = np.array([[cx, y0, cz], [cx, y1, cz]])
    vertices = np.concatenate([front, back, centres])
    i = np.arange(m - 1)
    c0, c1 = 2 * m, 2 * m + 1
    side = np.stack([np.stack([i, i + 1, m + i + 1], 1), np.stack([i, m + i + 1, m + i], 1)], 1)
    cap0 = np.stack([np.full(m - 1, c0), i + 1, i], 1)  # faces -y
    cap1 = np.stack([np.full(m - 1, c1), m + i, m + i + 1], 1)  # faces +y
    # Bottom: two quads through the cap centres, so that every edge is shared (no T-junction).
    bottom = np.array([[0, c0, c1], [0, c1, m], [c0, m - 1, 2 * m - 1], [c0, 2 * m - 1, c1]])
    tris = np.concatenate([side.reshape(-1, 3), cap0, cap1, bottom])
    # Draw both faces: TinyRenderer culls back faces of meshes.
    tris = np.concatenate([tris, tris[:, ::-1]])
    return vertices, tris.reshape(-1).astype(int)


def _visual_body(client: int, shape_id: int, position: np.ndarray,
                 orientation: tuple[float, ...] = (0.0, 0.0, 0.0, 1.0)) -> int:
    return pb.createMultiBody(baseMass=0, baseVisualShapeIndex=shape_id,
                              basePosition=[float(v) for v in position],
                              baseOrientation=orientation, physicsClientId=client)


def _add_box(client: int, center: np.ndarray, half: np.ndarray, rgba: tuple[float, ...],
             orientation: tuple[float, ...] = (0.0, 0.0, 0.0, 1.0)) -> int:
    shape = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[float(v) for v in half],
                                 rgbaColor=rgba, physicsClientId=client)
    return _visual_body(client, shape, center, orientation)


def _add_sphere(client: int, center: np.ndarray, radius: float, rgba: tuple[float, ...]) -> int:
    shape = pb.createVisualShape(pb.GEOM_SPHERE, radius=radius, rgbaColor=rgba,
                                 physicsClientId=client)
    return _visual_body(client, shape, center)


def _add_target(client: int, frame: np.ndarray, rgba: tuple[float, ...], size: float) -> None:
    """A target frame: a sphere at its origin and a short bar along its z (approach) axis."""
    origin = frame[:3, 3]
    _add_sphere(client, origin, size, rgba)
    bar_half = np.array([0.15 * size, 0.15 * size, 1.6 * size])
    centre = origin + frame[:3, 2] * bar_half[2]
    _add_box(client, centre, bar_half, (0.1, 0.1, 0.1, 1.0), quaternion_xyzw(frame[:3, :3]))


def _add_arm(client: int, urdf: Path, base_in_world: np.ndarray, q: np.ndarray,
             tint: tuple[float, ...]) -> int:
    """Load the arm's URDF at its base pose and set its joints (zero and grey if q has NaN)."""
    body = pb.loadURDF(str(urdf), basePosition=[float(v) for v in base_in_world[:3, 3]],
                       baseOrientation=quaternion_xyzw(base_in_world[:3, :3]), useFixedBase=True,
                       physicsClientId=client)
    unreachable = not np.all(np.isfinite(q))
    q = np.zeros(7) if unreachable else q
    for j in range(7):
        pb.resetJointState(body, j, float(q[j]), physicsClientId=client)
    # Tint every other link with the arm's colour so the two arms read apart.
    for link in range(-1, 7):
        rgba = (0.6, 0.6, 0.6, 0.5) if unreachable else (tint if link % 2 else (0.92,) * 3 + (1,))
        pb.changeVisualShape(body, link, rgbaColor=rgba, physicsClientId=client)
    return body


def _add_frame(client: int, base_in_world: np.ndarray) -> None:
    """A torso: a bar between the two bases and a post down to the ground (visual only)."""
    b0, b1 = base_in_world[0, :3, 3], base_in_world[1, :3, 3]
    mid = 0.5 * (b0 + b1)
    half_bar = 0.5 * np.linalg.norm(b0 - b1)
    axis = (b0 - b1) / max(2 * half_bar, 1e-9)
    yaw = float(np.arctan2(axis[1], axis[0]))
    _add_box(client, mid, np.array([half_bar, 0.025, 0.025]), FRAME_RGBA,
             pb.getQuaternionFromEuler([0.0, -float(np.arcsin(np.clip(axis[2], -1, 1))), yaw]))
    if mid[2] > 0:
        _add_box(client, np.array([mid[0], mid[1], 0.5 * mid[2]]),
                 np.array([0.03, 0.03, 0.5 * mid[2]]), FRAME_RGBA)


def build_scene(client: int, scene: Scene, urdf: Path) -> int:
    """Create every visual body of `scene` in the PyBullet client; return the ridge's body id."""
    ridge = scene.ridge
    if scene.ground:
        _add_box(client, np.array([ridge.center[0] - 0.5, ridge.center[1], -0.01]),
                 np.array([2.5, 2.5, 0.01]), GROUND_RGBA)
    vertices, indices = ridge_mesh(ridge)
    shape = pb.createVisualShape(pb.GEOM_MESH, vertices=vertices.tolist(),
                                 indices=indices.tolist(), rgbaColor=RIDGE_RGBA,
                                 physicsClientId=client)
    ridge_body = _visual_body(client, shape, np.zeros(3))
    _add_frame(client, scene.base_in_world)
    for obs in scene.obstacles:
        quat = pb.getQuaternionFromEuler([float(v) for v in np.radians(obs.rpy_deg)])
        _add_box(client, np.asarray(obs.center), np.asarray(obs.half_extents), OBSTACLE_RGBA,
                 quat)
    if scene.other_targets is not None:
        for pair in scene.other_targets:
            _add_sphere(client, pair[0, :3, 3], 0.012, (0.55, 0.15, 0.10, 1.0))
    _add_target(client, scene.targets[0], PEPPER_RGBA, 0.04)
    _add_target(client, scene.targets[1], CUT_RGBA, 0.03)
    for arm in range(2):
        _add_arm(client, urdf, scene.base_in_world[arm], np.asarray(scene.q[arm], float),
                 ARM_TINT[arm])
    return ridge_body
