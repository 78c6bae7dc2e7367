"""Homogeneous transforms: elementary rotations, inversion and SE(3) checks (batched numpy)."""

from __future__ import annotations

import numpy as np


def rot_x(angle: np.ndarray | float) -> np.ndarray:
    """Homogeneous rotation about x by `angle` [rad], (...,) -> (..., 4, 4)."""
    return _rot(np.asarray(angle, dtype=float), 1, 2)


def rot_y(angle: np.ndarray | float) -> np.ndarray:
    """Homogeneous rotation about y by `angle` [rad], (...,) -> (..., 4, 4)."""
    return _rot(np.asarray(angle, dtype=float), 2, 0)


def rot_z(angle: np.ndarray | float) -> np.ndarray:
    """Homogeneous rotation about z by `angle` [rad], (...,) -> (..., 4, 4)."""
    return _rot(np.asarray(angle, dtype=float), 0, 1)


def _rot(angle: np.ndarray, i: int, j: int) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    out = np.broadcast_to(np.eye(4), angle.shape + (4, 4)).copy()
    out[..., i, i] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    out[..., j, j] = c
    return out


def translation(p: np.ndarray) -> np.ndarray:
    """Homogeneous translation by `p` [m], (..., 3) -> (..., 4, 4)."""
    p = np.asarray(p, dtype=float)
    out = np.broadcast_to(np.eye(4), p.shape[:-1] + (4, 4)).copy()
    out[..., :3, 3] = p
    return out


def rpy_to_matrix(rpy_rad: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw [rad] (3,) to a rotation matrix Rz(yaw) Ry(pitch) Rx(roll), (3, 3)."""
    roll, pitch, yaw = np.asarray(rpy_rad, dtype=float)
    return (rot_z(yaw) @ rot_y(pitch) @ rot_x(roll))[:3, :3]


def invert_transform(frame: np.ndarray) -> np.ndarray:
    """Inverse of rigid transforms (..., 4, 4) without a general matrix inverse."""
    rot_t = np.swapaxes(frame[..., :3, :3], -1, -2)
    out = np.zeros_like(frame, dtype=float)
    out[..., :3, :3] = rot_t
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", rot_t, frame[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def se3_defect(frames: np.ndarray) -> np.ndarray:
    """How far homogeneous matrices (..., 4, 4) are from SE(3), (...,).

    The maximum of |R^T R - I| (entrywise), |det R - 1| and |last row - (0, 0, 0, 1)|.
    """
    rot = frames[..., :3, :3]
    gram = np.einsum("...ki,...kj->...ij", rot, rot) - np.eye(3)
    orth = np.abs(gram).max(axis=(-2, -1))
    det = np.abs(np.linalg.det(rot) - 1.0)
    last = np.abs(frames[..., 3, :] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=-1)
    return np.maximum(np.maximum(orth, det), last)


def is_rotation(rot: np.ndarray, tol: float = 1e-9) -> bool:
    """Whether a (3, 3) array is a rotation matrix (orthonormal, det +1) to `tol`."""
    rot = np.asarray(rot, dtype=float)
    if rot.shape != (3, 3) or not np.all(np.isfinite(rot)):
        return False
    frame = np.eye(4)
    frame[:3, :3] = rot
    return bool(se3_defect(frame) <= tol)


def quaternion_xyzw(rot: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) quaternion (PyBullet order) of a rotation matrix (3, 3), robust near π."""
    m = rot
    tr = np.trace(m)
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        v = np.zeros(3)
        v[i] = 0.25 * s
        v[j] = (m[j, i] + m[i, j]) / s
        v[k] = (m[k, i] + m[i, k]) / s
        q = v[0], v[1], v[2], (m[k, j] - m[j, k]) / s
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])
