"""The design variable rho and the base poses B0(rho), B1(rho) (paper Sec. III, eq. dual-fk).

rho = (x, y, z, pitch_deg, camber_deg): the two bases sit at (x, +y, z) and (x, -y, z), share the
pitch theta (rotation about the world y axis) and have mirrored cambers +xi / -xi:

    B0 = T(x,  y, z) · Ry(theta) · Rx(pi/2) · Ry(pi/2 - xi)      arm 0, +y side, reaches P_i
    B1 = T(x, -y, z) · Ry(theta) · Rx(pi/2) · Ry(pi/2 + xi)      arm 1, -y side, reaches C_i

B1 is the mirror image of B0 through the world plane y = 0: B1 = M · B0 · M' with
M = diag(1, -1, 1) in the world and M' = diag(-1, 1, 1) in the base frame (the base x axis flips
so that the frame stays right-handed).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from smmdesign.errors import ConfigError

DESIGN_FIELDS: tuple[str, ...] = ("x", "y", "z", "pitch_deg", "camber_deg")
N_DESIGN = len(DESIGN_FIELDS)
DESIGN_UNITS: tuple[str, ...] = ("m", "m", "m", "deg", "deg")


def as_rho(rho: np.ndarray | list[float] | tuple[float, ...]) -> np.ndarray:
    """Validate a design array (..., 5) of finite floats and return it as float64."""
    arr = np.asarray(rho, dtype=float)
    if arr.shape[-1:] != (N_DESIGN,):
        raise ConfigError(f"design rho must have shape (..., 5) {DESIGN_FIELDS}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"design rho must be finite, got {arr.tolist()}")
    return arr


def rho_to_dict(rho: np.ndarray) -> dict[str, float]:
    """Design (5,) -> {"x", "y", "z" [m], "pitch_deg", "camber_deg" [deg]} of Python floats."""
    arr = as_rho(rho)
    if arr.shape != (N_DESIGN,):
        raise ConfigError(f"rho_to_dict takes one design of shape (5,), got {arr.shape}")
    return {name: float(v) for name, v in zip(DESIGN_FIELDS, arr, strict=True)}


def rho_from_dict(d: Mapping[str, float]) -> np.ndarray:
    """{"x", "y", "z", "pitch_deg", "camber_deg"} -> design (5,); every key required, no others."""
    if not isinstance(d, Mapping):
        raise ConfigError(f"design must be a mapping with keys {DESIGN_FIELDS}, got {d!r}")
    missing = [k for k in DESIGN_FIELDS if k not in d]
    extra = [k for k in d if k not in DESIGN_FIELDS]
    if missing or extra:
        raise ConfigError(f"design keys must be exactly {DESIGN_FIELDS}; missing {missing}, "
                          f"unknown {extra}")
    values = []
    for k in DESIGN_FIELDS:
        try:
            values.append(float(d[k]))
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"design.{k} must be a number, got {d[k]!r}") from exc
    return as_rho(values)


def _rot_x(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(np.shape(a) + (3, 3))
    out[..., 0, 0] = 1.0
    out[..., 1, 1], out[..., 1, 2] = c, -s
    out[..., 2, 1], out[..., 2, 2] = s, c
    return out


def _rot_y(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(np.shape(a) + (3, 3))
    out[..., 1, 1] = 1.0
    out[..., 0, 0], out[..., 0, 2] = c, s
    out[..., 2, 0], out[..., 2, 2] = -s, c
    return out


def _pose(rot: np.ndarray, pos: np.ndarray) -> np.ndarray:
    out = np.zeros(rot.shape[:-2] + (4, 4))
    out[..., :3, :3] = rot
    out[..., :3, 3] = pos
    out[..., 3, 3] = 1.0
    return out


def base_poses(rho: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Poses of the two arm bases in the world for designs rho.

    Args:
        rho: Designs (..., 5): x, y, z [m], pitch, camber [deg].

    Returns:
        (B0_in_world, B1_in_world), each (..., 4, 4): arm 0 at +y (reaches P_i), arm 1 at -y
        (reaches C_i).
    """
    arr = as_rho(rho)
    x, y, z = arr[..., 0], arr[..., 1], arr[..., 2]
    pitch = np.radians(arr[..., 3])
    camber = np.radians(arr[..., 4])
    common = _rot_y(pitch) @ _rot_x(np.full(pitch.shape, np.pi / 2))
    rot0 = common @ _rot_y(np.pi / 2 - camber)
    rot1 = common @ _rot_y(np.pi / 2 + camber)
    b0_in_world = _pose(rot0, np.stack([x, y, z], axis=-1))
    b1_in_world = _pose(rot1, np.stack([x, -y, z], axis=-1))
    return b0_in_world, b1_in_world
