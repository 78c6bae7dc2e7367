"""Draw a `Scene` with PyBullet's TinyRenderer (headless) and save it as a PNG."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb

from smmdesign.errors import ConfigError
from smmdesign.io import atomic_path
from smmdesign.render.scene import Scene, build_scene
from smmdesign.robot import default_urdf

RIDGE_OPACITY = 0.55  # blend weight of the canopy over what lies behind it


@dataclass(frozen=True)
class Camera:
    """A look-at camera: eye and target points [m] in the world, vertical field of view [deg]."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    fov_deg: float = 45.0


def default_camera(scene: Scene) -> Camera:
    """Look from behind-left of the robot across it towards the ridge, slightly from above.

    The target is between the shoulders and the canopy; the distance scales with the span of
    robot and ridge so that both are in view.
    """
    bases = scene.base_in_world[:, :3, 3]
    ridge = np.asarray(scene.ridge.center, float)
    top = ridge + np.array([0.0, 0.0, 0.5 * scene.ridge.height])
    target = 0.5 * (bases.mean(axis=0) + top)
    target[2] = max(0.35 * scene.ridge.height, 0.5 * target[2])
    span = max(np.linalg.norm(ridge[:2] - bases[:, :2].mean(axis=0)) + scene.ridge.width,
               scene.ridge.length, np.ptp(bases[:, 1]) + 0.8, 1.2)
    direction = np.array([-0.9, -0.6, 0.65])
    eye = target + 1.45 * span * direction / np.linalg.norm(direction)
    return Camera(eye=(float(eye[0]), float(eye[1]), float(eye[2])),
                  target=(float(target[0]), float(target[1]), float(target[2])))


def render_scene(scene: Scene, width: int = 800, height: int = 600,
                 camera: Camera | None = None, urdf: str | Path | None = None) -> np.ndarray:
    """Render the scene headless.

    Args:
        scene: What to draw.
        width: Image width [px].
        height: Image height [px].
        camera: Viewpoint; `default_camera(scene)` when None.
        urdf: The arm's URDF; the package's xArm7 when None.

    Returns:
        (height, width, 3) uint8 RGB image.
    """
    if not (16 <= width <= 4096 and 16 <= height <= 4096):
        raise ConfigError(f"render size {width}x{height} px outside the allowed 16..4096")
    cam = camera or default_camera(scene)
    client = pb.connect(pb.DIRECT)
    try:
        ridge = build_scene(client, scene, Path(urdf) if urdf is not None else default_urdf())
        view = pb.computeViewMatrix(cameraEyePosition=cam.eye, cameraTargetPosition=cam.target,
                                    cameraUpVector=[0, 0, 1], physicsClientId=client)
        proj = pb.computeProjectionMatrixFOV(fov=cam.fov_deg, aspect=width / height,
                                             nearVal=0.05, farVal=20.0, physicsClientId=client)
        full, seg = _snapshot(client, width, height, view, proj)
        # TinyRenderer has no transparency: draw again without the canopy and blend, so the
        # peppers and the arms inside the canopy show through it.
        pb.removeBody(ridge, physicsClientId=client)
        behind, _ = _snapshot(client, width, height, view, proj)
    finally:
        pb.disconnect(client)
    out = full.astype(float)
    mask = seg == ridge
    out[mask] = RIDGE_OPACITY * out[mask] + (1 - RIDGE_OPACITY) * behind[mask]
    return np.ascontiguousarray(np.round(out).astype(np.uint8))


def _snapshot(client: int, width: int, height: int, view: list[float],
              proj: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """RGB (H, W, 3) uint8 and segmentation (H, W) body ids from TinyRenderer."""
    _, _, rgba, _, seg = pb.getCameraImage(
        width, height, viewMatrix=view, projectionMatrix=proj,
        renderer=pb.ER_TINY_RENDERER, lightDirection=[-0.4, -0.6, 1.0],
        lightDistance=6.0, shadow=1, lightAmbientCoeff=0.55, lightDiffuseCoeff=0.55,
        lightSpecularCoeff=0.05, physicsClientId=client)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    return rgb, np.asarray(seg).reshape(height, width) & ((1 << 24) - 1)


def write_png(path: str | Path, image: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as PNG, atomically."""
    import matplotlib.image as mpimg

    with atomic_path(path) as tmp:
        mpimg.imsave(tmp, image, format="png")
