"""Validation of obstacle fields: ConfigError messages that name the field, value and range."""

from __future__ import annotations

from typing import Any

import numpy as np

from smmdesign.environment.transforms import is_rotation, se3_defect
from smmdesign.errors import ConfigError


def vector3(value: Any, name: str) -> np.ndarray:
    """A finite float 3-vector (a read-only copy), else ConfigError."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{name} must be a finite 3-vector, got {value!r}") from exc
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ConfigError(f"{name} must be a finite 3-vector, got {value!r}")
    arr.setflags(write=False)
    return arr


def positive_vector3(value: Any, name: str) -> np.ndarray:
    """A 3-vector with every entry > 0, else ConfigError."""
    arr = vector3(value, name)
    if np.any(arr <= 0.0):
        raise ConfigError(f"{name} must have every entry in (0, inf) [m], got {arr.tolist()}")
    return arr


def real(value: Any, name: str) -> float:
    """A finite real number, else ConfigError."""
    if isinstance(value, bool):
        raise ConfigError(f"{name} must be a finite number, got {value!r}")
    try:
        out = float(value)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{name} must be a finite number, got {value!r}") from exc
    if not np.isfinite(out):
        raise ConfigError(f"{name} must be a finite number, got {value!r}")
    return out


def positive(value: Any, name: str) -> float:
    """A finite number > 0, else ConfigError."""
    out = real(value, name)
    if out <= 0.0:
        raise ConfigError(f"{name} must be in (0, inf) [m], got {out!r}")
    return out


def rotation(value: Any, name: str) -> np.ndarray:
    """A (3, 3) rotation matrix (orthonormal, det +1 to 1e-9), else ConfigError."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{name} must be a 3x3 rotation matrix, got {value!r}") from exc
    if not is_rotation(arr):
        raise ConfigError(f"{name} must be a 3x3 rotation matrix (orthonormal, det +1 to 1e-9), "
                          f"got {arr.tolist()}")
    arr.setflags(write=False)
    return arr


def frame(value: Any, name: str = "frame_in_current") -> np.ndarray:
    """A (4, 4) rigid transform in SE(3) to 1e-9, else ConfigError."""
    arr = np.asarray(value, dtype=float)
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)) or se3_defect(arr) > 1e-9:
        raise ConfigError(f"{name} must be a finite (4, 4) rigid transform in SE(3), got "
                          f"{np.asarray(value).tolist()!r}")
    return arr
