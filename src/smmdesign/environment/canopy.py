"""The ridge canopy as an obstacle of some links only (`environment.canopy_collision: links`).

The paper keeps only the shoulders out of the ridge; the wrist and the tool must enter the
foliage to reach a pepper. `CanopyObstacle` is the ridge for a chosen set of links (by default
links 1..5: everything up to the forearm), which the SMM Filter then checks like any obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smmdesign.environment.obstacle import broadcast_capsules
from smmdesign.environment.ridge import Ridge
from smmdesign.errors import ConfigError
from smmdesign.schema import schema_default

CANOPY_MODES = ("shoulders", "links", "none")
DEFAULT_CANOPY_LINKS: tuple[int, ...] = tuple(schema_default("environment.canopy_links"))
_TANGENT_ANGLES = np.radians(np.arange(10.0, 171.0, 10.0))  # tangent points on the ellipse


@dataclass(frozen=True, eq=False)
class CanopyObstacle:
    """The ridge, checked against the capsules of `links` only (Filter's obstacle stage).

    Attributes:
        ridge: The canopy (in the current frame).
        links: Link indices (1..7) whose capsules must stay out of it.
    """

    ridge: Ridge
    links: tuple[int, ...] = DEFAULT_CANOPY_LINKS

    def __post_init__(self) -> None:
        links = tuple(int(x) for x in self.links)
        if not links or any(not 1 <= x <= 7 for x in links) or len(set(links)) != len(links):
            raise ConfigError(f"canopy_links must be distinct link indices in [1, 7], got "
                              f"{list(self.links)}")
        object.__setattr__(self, "links", links)

    def capsule_clearance(self, a: np.ndarray, b: np.ndarray,
                          radius: np.ndarray | float) -> np.ndarray:
        """Signed clearance [m] of capsules (..., 3) to the ridge; capsules clearly outside the
        ridge's bounding box get +inf without the exact (iterative) distance."""
        a, b, radius = broadcast_capsules(a, b, radius)
        la, lb = self.ridge.to_local(a), self.ridge.to_local(b)
        r = radius[..., None]
        low = np.array([-0.5 * self.ridge.width, -0.5 * self.ridge.length, 0.0])
        high = np.array([0.5 * self.ridge.width, 0.5 * self.ridge.length, self.ridge.height])
        apart = ((np.maximum(la, lb) + r < low) | (np.minimum(la, lb) - r > high)).any(axis=-1)
        # Tangent planes of the elliptic section support the (convex) ridge: a capsule wholly
        # beyond one of them is apart too.
        semi_w, h = 0.5 * self.ridge.width, self.ridge.height
        for t in _TANGENT_ANGLES:
            n = np.array([np.cos(t) / semi_w, 0.0, np.sin(t) / h])
            n /= np.linalg.norm(n)
            offset = n[0] * semi_w * np.cos(t) + n[2] * h * np.sin(t)
            apart |= np.minimum(la @ n, lb @ n) - radius > offset
        out = np.full(radius.shape, np.inf)
        near = ~apart
        if near.any():
            out[near] = self.ridge.capsule_clearance(a[near], b[near], radius[near])
        return out

    def expressed_in(self, frame_in_current: np.ndarray) -> CanopyObstacle:
        """The same obstacle in a frame with pose `frame_in_current` (4, 4)."""
        return CanopyObstacle(self.ridge.expressed_in(frame_in_current), self.links)
