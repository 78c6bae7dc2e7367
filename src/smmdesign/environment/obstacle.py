"""The obstacle protocol and the 1-D search that turns point distances into capsule distances.

The signed distance to a convex solid is a convex function of the point, hence a convex function
of the parameter t along a segment; the capsule clearance is its minimum on [0, 1] minus the
radius. Golden-section search finds that minimum for a whole batch of segments at once.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, runtime_checkable

import numpy as np

_INV_PHI = (np.sqrt(5.0) - 1.0) / 2.0  # 0.618..., golden-section shrink factor
SEARCH_TOL = 1e-10  # [m] bracket width times segment length at which the search stops


@runtime_checkable
class Obstacle(Protocol):
    """A solid the robot must not touch."""

    def capsule_clearance(self, a: np.ndarray, b: np.ndarray,
                          radius: np.ndarray | float) -> np.ndarray:
        """Signed clearance [m] between capsules and the obstacle.

        Args:
            a: Segment start points, (..., 3) [m].
            b: Segment end points, (..., 3) [m].
            radius: Capsule radii, broadcastable to (...) [m].

        Returns:
            (...) distance between the solid capsule and the solid obstacle: > 0 when apart,
            <= 0 when touching or penetrating (penetration depth approximate but <= 0).
        """
        ...

    def expressed_in(self, frame_in_current: np.ndarray) -> Obstacle:
        """The same obstacle in a new frame whose pose (4, 4) in the current frame is given."""
        ...


def broadcast_capsules(a: np.ndarray, b: np.ndarray,
                       radius: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Broadcast segment ends (..., 3) and radii (...) to a common batch shape."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape[-1:] != (3,) or b.shape[-1:] != (3,):
        raise ValueError(f"segment ends must have shape (..., 3), got {a.shape} and {b.shape}")
    radius = np.asarray(radius, dtype=float)
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1], radius.shape)
    return (np.broadcast_to(a, shape + (3,)), np.broadcast_to(b, shape + (3,)),
            np.broadcast_to(radius, shape))


def min_along_segments(point_sd: Callable[[np.ndarray], np.ndarray], a: np.ndarray,
                       b: np.ndarray, tol: float = SEARCH_TOL) -> np.ndarray:
    """Minimum over t in [0, 1] of a convex signed distance along segments a + t (b - a).

    Args:
        point_sd: Signed distance of points, (M, 3) -> (M,) [m]; convex in the point.
        a: Segment starts, (M, 3) [m].
        b: Segment ends, (M, 3) [m].
        tol: The search stops when bracket width x segment length <= tol [m]; as the point
            distance is 1-Lipschitz, the returned minimum is then accurate to about tol.

    Returns:
        (M,) the minimum signed distance along each segment [m].
    """
    d = b - a
    m = a.shape[0]
    best = np.minimum(point_sd(a), point_sd(b))
    length = float(np.sqrt((d * d).sum(axis=-1)).max()) if m else 0.0
    if length <= tol:
        return best
    n_iter = int(np.ceil(np.log(tol / length) / np.log(_INV_PHI)))
    lo = np.zeros(m)
    hi = np.ones(m)
    t1 = hi - _INV_PHI
    t2 = lo + _INV_PHI
    f1 = point_sd(a + t1[:, None] * d)
    f2 = point_sd(a + t2[:, None] * d)
    for _ in range(n_iter):
        left = f1 <= f2  # the minimum lies in [lo, t2]
        hi = np.where(left, t2, hi)
        lo = np.where(left, lo, t1)
        # Reuse the surviving interior point; evaluate one new point per segment.
        t_new = np.where(left, hi - _INV_PHI * (hi - lo), lo + _INV_PHI * (hi - lo))
        f_new = point_sd(a + t_new[:, None] * d)
        t1, t2, f1, f2 = (np.where(left, t_new, t2), np.where(left, t1, t_new),
                          np.where(left, f_new, f2), np.where(left, f1, f_new))
    return np.minimum(best, np.minimum(f1, f2))
