"""The ridge canopy: a semi-elliptic cylinder (paper Sec. IV)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from smmdesign.environment import fields
from smmdesign.environment.ellipse import ellipse_distance
from smmdesign.environment.obstacle import broadcast_capsules, min_along_segments
from smmdesign.errors import ConfigError
from smmdesign.schema import schema_default

_ACCEPTANCE = np.pi / 4.0  # volume fraction of the bounding box that the ridge fills
HEIGHT_READINGS = ("semi_axis", "full_axis")  # what the paper's h = 0.8 m measures


def semi_axis_height(h: float, reading: str, name: str = "environment.ridge.height_is") -> float:
    """The ridge's vertical semi-axis [m] from the paper's h under a reading of it.

    Args:
        h: The configured height h [m].
        reading: "semi_axis" (h is the semi-axis: the ridge is h tall) or "full_axis" (h is
            the full major axis of the ellipse: the ridge is h/2 tall).
        name: Field name for the error message.

    Raises:
        ConfigError: For another reading.
    """
    if reading not in HEIGHT_READINGS:
        raise ConfigError(f"{name} must be one of {list(HEIGHT_READINGS)}, got {reading!r}")
    h = fields.positive(h, "height")
    return h if reading == "semi_axis" else 0.5 * h


@dataclass(frozen=True, eq=False)
class Ridge:
    """Semi-elliptic cylinder along the local y axis, standing on the local plane z = 0.

    In local coordinates u = rotation^T (x - center) the solid is
    {|u_y| <= length/2, u_z >= 0, (u_x / (width/2))^2 + (u_z / height)^2 <= 1}.

    Attributes:
        center: Centre of the ridge's base [m], (3,).
        height: Semi-axis of the ellipse along z (plant height) [m], > 0.
        width: Full width at the base, twice the semi-axis along x [m], > 0.
        length: Extent along y [m], > 0.
        rotation: Local axes in the current frame (columns), (3, 3); identity in the paper.
    """

    center: np.ndarray = field(
        default_factory=lambda: np.array(schema_default("environment.ridge.center"), dtype=float))
    height: float = schema_default("environment.ridge.height")
    width: float = schema_default("environment.ridge.width")
    length: float = schema_default("environment.ridge.length")
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", fields.vector3(self.center, "center"))
        for name in ("height", "width", "length"):
            object.__setattr__(self, name, fields.positive(getattr(self, name), name))
        object.__setattr__(self, "rotation", fields.rotation(self.rotation, "rotation"))

    @property
    def volume(self) -> float:
        """Volume [m^3]: half an ellipse of semi-axes width/2 and height, times the length."""
        return float(np.pi * self.width * self.height * self.length / 4.0)

    def to_local(self, points: np.ndarray) -> np.ndarray:
        """Points (..., 3) in ridge-local coordinates (origin at the base centre)."""
        return (np.asarray(points, dtype=float) - self.center) @ self.rotation

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Whether points (..., 3) lie in the closed solid, (...) bool."""
        local = self.to_local(points)
        ellipse = (local[..., 0] / (0.5 * self.width)) ** 2 + (local[..., 2] / self.height) ** 2
        return ((np.abs(local[..., 1]) <= 0.5 * self.length) & (local[..., 2] >= 0.0)
                & (ellipse <= 1.0))

    def sample_points(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """Points uniform in the volume, by rejection from the bounding box, (n, 3) [m].

        Deterministic given the Generator's state: batches of candidates are drawn until n are
        accepted, and the first n accepted are returned in draw order.
        """
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 0:
            raise ConfigError(f"n must be an integer in [0, inf), got {n!r}")
        half = np.array([0.5 * self.width, 0.5 * self.length, 0.5 * self.height])
        box_center = np.array([0.0, 0.0, 0.5 * self.height])
        accepted: list[np.ndarray] = []
        count = 0
        while count < n:
            batch = int(np.ceil(1.2 * (n - count) / _ACCEPTANCE)) + 16
            local = box_center + rng.uniform(-1.0, 1.0, size=(batch, 3)) * half
            world = local @ self.rotation.T + self.center
            keep = world[self.contains(world)]
            accepted.append(keep)
            count += keep.shape[0]
        return np.concatenate(accepted, axis=0)[:n] if accepted else np.zeros((0, 3))

    def point_signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Exact signed distance [m] of points (..., 3) to the solid (negative inside)."""
        local = self.to_local(points)
        u, v = local[..., 0], local[..., 2]
        semi_w = 0.5 * self.width
        d_curve = ellipse_distance(u, v, semi_w, self.height)
        in_ellipse = (u / semi_w) ** 2 + (v / self.height) ** 2 <= 1.0
        # Signed distance to the half-ellipse cross-section in the (u, v) plane.
        below = np.hypot(np.maximum(np.abs(u) - semi_w, 0.0), v)  # nearest point on the base
        above = np.where(in_ellipse, -np.minimum(v, d_curve), d_curve)
        sd_section = np.where(v >= 0.0, above, below)
        sd_length = np.abs(local[..., 1]) - 0.5 * self.length
        # Product of two convex sets: exact signed distance from the two factors.
        outside = np.hypot(np.maximum(sd_section, 0.0), np.maximum(sd_length, 0.0))
        inside = np.minimum(np.maximum(sd_section, sd_length), 0.0)
        return outside + inside

    def capsule_clearance(self, a: np.ndarray, b: np.ndarray,
                          radius: np.ndarray | float) -> np.ndarray:
        """Signed clearance [m] of capsules a-b (..., 3) with radii (...); see Obstacle.

        Exact (to about 1e-10 m) when apart; when the segment enters the ridge the value is
        minus the depth of its deepest point minus the radius.
        """
        a, b, radius = broadcast_capsules(a, b, radius)
        seg_sd = min_along_segments(self.point_signed_distance, a.reshape(-1, 3),
                                    b.reshape(-1, 3))
        return seg_sd.reshape(radius.shape) - radius

    def expressed_in(self, frame_in_current: np.ndarray) -> Ridge:
        """The same ridge in a frame with pose `frame_in_current` (4, 4)."""
        frame = fields.frame(frame_in_current)
        rot, trans = frame[:3, :3], frame[:3, 3]
        return Ridge(rot.T @ (self.center - trans), self.height, self.width, self.length,
                     rot.T @ self.rotation)
