"""Half-space obstacles, the ground plane among them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smmdesign.environment import fields
from smmdesign.environment.obstacle import broadcast_capsules
from smmdesign.errors import ConfigError


@dataclass(frozen=True, eq=False)
class HalfSpace:
    """The solid {x : n . x <= offset}; the free side is n . x > offset.

    Attributes:
        normal: Outward normal n (pointing into free space), (3,); stored normalised.
        offset: Offset [m] along the normalised normal.
    """

    normal: np.ndarray
    offset: float

    def __post_init__(self) -> None:
        normal = fields.vector3(self.normal, "normal")
        norm = float(np.linalg.norm(normal))
        if norm < 1e-12:
            raise ConfigError(f"normal must be a non-zero 3-vector (norm in (1e-12, inf)), got "
                              f"{normal.tolist()}")
        offset = fields.real(self.offset, "offset")
        unit = normal / norm
        unit.setflags(write=False)
        object.__setattr__(self, "normal", unit)
        object.__setattr__(self, "offset", offset / norm)

    def point_signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance [m] of points (..., 3) to the solid (exact, negative inside)."""
        return np.asarray(points, dtype=float) @ self.normal - self.offset

    def capsule_clearance(self, a: np.ndarray, b: np.ndarray,
                          radius: np.ndarray | float) -> np.ndarray:
        """Exact signed clearance [m] of capsules a-b (..., 3) with radii (...); see Obstacle."""
        a, b, radius = broadcast_capsules(a, b, radius)
        return np.minimum(a @ self.normal, b @ self.normal) - self.offset - radius

    def expressed_in(self, frame_in_current: np.ndarray) -> HalfSpace:
        """The same half-space in a frame with pose `frame_in_current` (4, 4)."""
        frame = fields.frame(frame_in_current)
        rot, trans = frame[:3, :3], frame[:3, 3]
        # n . (R x' + t) <= offset  <=>  (R^T n) . x' <= offset - n . t
        return HalfSpace(rot.T @ self.normal, self.offset - float(self.normal @ trans))


def ground() -> HalfSpace:
    """The ground: the solid z <= 0 (free space z > 0)."""
    return HalfSpace(np.array([0.0, 0.0, 1.0]), 0.0)
