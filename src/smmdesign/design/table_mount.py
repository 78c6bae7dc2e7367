"""A single arm on a table, tilted towards the canopy: the second design parameterization.

rho = (x, y, z, tilt_deg): the base sits at (x, y, z) (z is the table height) and is tilted by
`tilt` about the world y axis, towards the ridge (+x) for tilt > 0:

    B0 = T(x, y, z) · Ry(tilt)       one arm, reaches P_i (a picking tool that grasps and cuts)

This is the layout of single-arm harvesters; with it the study asks where such an arm must stand
and lean, with the same task sets, metrics and optimizers as the paper's dual-arm mount. The
table top is not an obstacle (only the arm's immobile parts are checked against the ridge, the
ground and the extra obstacles, as for the dual-arm mount).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import ClassVar

import numpy as np

from smmdesign.design.parameterization import Parameterization, pose, rot_y


class TableMount(Parameterization):
    """One arm standing on a table at (x, y, z), tilted about y by tilt_deg; reaches P."""

    name = "table"
    fields = ("x", "y", "z", "tilt_deg")
    units = ("m", "m", "m", "deg")
    targets = ("P",)
    default_space: ClassVar[Mapping[str, Mapping[str, float]]] = {
        "x": {"min": -0.1, "max": 0.6, "step": 0.025},
        "y": {"min": -0.3, "max": 0.3, "step": 0.025},
        "z": {"min": 0.0, "max": 0.8, "step": 0.025},
        "tilt_deg": {"min": -30.0, "max": 90.0, "step": 5.0},
    }
    default_expert: ClassVar[Mapping[str, float]] = {
        "x": 0.3, "y": 0.0, "z": 0.3, "tilt_deg": 0.0}  # upright, 0.4 m before the canopy
    default_landscape_step: ClassVar[Mapping[str, float]] = {
        "x": 0.1, "y": 0.15, "z": 0.2, "tilt_deg": 30.0}  # 8 x 5 x 5 x 5 = 1000 designs

    def base_poses(self, rho: np.ndarray) -> np.ndarray:
        """(..., 4) -> (..., 1, 4, 4)."""
        arr = self.as_rho(rho)
        tilt = np.radians(arr[..., 3])
        return pose(rot_y(tilt), arr[..., :3])[..., None, :, :]
