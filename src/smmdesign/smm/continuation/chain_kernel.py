"""Compiled (numba) kinematics of a generic serial 7-revolute chain for the continuation tracer.

Joint i's frame is parent · F_i (F_i = Robot.parent_to_joint[i], any rigid transform) and the
joint turns about its local z axis, as robot/model.py's Robot.link_poses; the chain ends at the
flange (link 7). Tests hold these equal to Robot.link_poses and Robot.jacobian.

Layout of the workspace `ws` (7, 6): row i = joint i's axis z_i (0:3) and origin p_i (3:6) in
the base frame.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def fk_jacobian(frames: np.ndarray, q: np.ndarray, rot: np.ndarray, pos: np.ndarray,
                jac: np.ndarray, ws: np.ndarray) -> None:  # pragma: no cover - compiled
    """Flange pose (rot (3, 3), pos (3,)) and geometric Jacobian jac (6, 7) (rows: linear,
    angular) of configuration q (7,) [rad] of the chain `frames` (7, 4, 4)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px, py, pz = 0.0, 0.0, 0.0
    for i in range(7):
        f = frames[i]
        px += r00 * f[0, 3] + r01 * f[1, 3] + r02 * f[2, 3]
        py += r10 * f[0, 3] + r11 * f[1, 3] + r12 * f[2, 3]
        pz += r20 * f[0, 3] + r21 * f[1, 3] + r22 * f[2, 3]
        a00 = r00 * f[0, 0] + r01 * f[1, 0] + r02 * f[2, 0]
        a01 = r00 * f[0, 1] + r01 * f[1, 1] + r02 * f[2, 1]
        a02 = r00 * f[0, 2] + r01 * f[1, 2] + r02 * f[2, 2]
        a10 = r10 * f[0, 0] + r11 * f[1, 0] + r12 * f[2, 0]
        a11 = r10 * f[0, 1] + r11 * f[1, 1] + r12 * f[2, 1]
        a12 = r10 * f[0, 2] + r11 * f[1, 2] + r12 * f[2, 2]
        a20 = r20 * f[0, 0] + r21 * f[1, 0] + r22 * f[2, 0]
        a21 = r20 * f[0, 1] + r21 * f[1, 1] + r22 * f[2, 1]
        a22 = r20 * f[0, 2] + r21 * f[1, 2] + r22 * f[2, 2]
        ws[i, 0], ws[i, 1], ws[i, 2] = a02, a12, a22
        ws[i, 3], ws[i, 4], ws[i, 5] = px, py, pz
        c, s = math.cos(q[i]), math.sin(q[i])
        r00, r01, r02 = c * a00 + s * a01, -s * a00 + c * a01, a02
        r10, r11, r12 = c * a10 + s * a11, -s * a10 + c * a11, a12
        r20, r21, r22 = c * a20 + s * a21, -s * a20 + c * a21, a22
    rot[0, 0], rot[0, 1], rot[0, 2] = r00, r01, r02
    rot[1, 0], rot[1, 1], rot[1, 2] = r10, r11, r12
    rot[2, 0], rot[2, 1], rot[2, 2] = r20, r21, r22
    pos[0], pos[1], pos[2] = px, py, pz
    for i in range(7):
        zx, zy, zz = ws[i, 0], ws[i, 1], ws[i, 2]
        dx, dy, dz = px - ws[i, 3], py - ws[i, 4], pz - ws[i, 5]
        jac[0, i] = zy * dz - zz * dy
        jac[1, i] = zz * dx - zx * dz
        jac[2, i] = zx * dy - zy * dx
        jac[3, i], jac[4, i], jac[5, i] = zx, zy, zz


@njit(cache=True, error_model="numpy")
def pose_error(rot: np.ndarray, pos: np.ndarray, target: np.ndarray,
               err: np.ndarray) -> float:  # pragma: no cover - compiled
    """err (6,) = (p_target - p, ½ Σ_k r_k × t_k) (≈ the rotation vector from rot to the
    target's rotation, base frame) for a target pose (4, 4); returns the max-norm of err."""
    err[0] = target[0, 3] - pos[0]
    err[1] = target[1, 3] - pos[1]
    err[2] = target[2, 3] - pos[2]
    ex, ey, ez = 0.0, 0.0, 0.0
    for k in range(3):
        ax, ay, az = rot[0, k], rot[1, k], rot[2, k]
        bx, by, bz = target[0, k], target[1, k], target[2, k]
        ex += ay * bz - az * by
        ey += az * bx - ax * bz
        ez += ax * by - ay * bx
    err[3], err[4], err[5] = 0.5 * ex, 0.5 * ey, 0.5 * ez
    m = 0.0
    for k in range(6):
        a = abs(err[k])
        if a > m:
            m = a
    return m


@njit(cache=True, error_model="numpy")
def damped_step(jac: np.ndarray, err: np.ndarray, damping: float, a: np.ndarray,
                dq: np.ndarray) -> bool:  # pragma: no cover - compiled
    """dq (7,) = Jᵀ (J Jᵀ + damping² I)⁻¹ err (damped least squares; damping 0: minimum-norm
    Newton step) by Cholesky in a (6, 6); False where J Jᵀ + damping² I is not positive."""
    for i in range(6):
        for j in range(i + 1):
            s = 0.0
            for k in range(7):
                s += jac[i, k] * jac[j, k]
            a[i, j] = s
        a[i, i] += damping * damping
    for j in range(6):  # Cholesky: lower triangle of a
        s = a[j, j]
        for k in range(j):
            s -= a[j, k] * a[j, k]
        if not s > 1e-300:
            return False
        d = math.sqrt(s)
        a[j, j] = d
        for i in range(j + 1, 6):
            s = a[i, j]
            for k in range(j):
                s -= a[i, k] * a[j, k]
            a[i, j] = s / d
    y = np.empty(6)
    for i in range(6):
        s = err[i]
        for k in range(i):
            s -= a[i, k] * y[k]
        y[i] = s / a[i, i]
    for i in range(5, -1, -1):
        s = y[i]
        for k in range(i + 1, 6):
            s -= a[k, i] * y[k]
        y[i] = s / a[i, i]
    for k in range(7):
        s = 0.0
        for i in range(6):
            s += jac[i, k] * y[i]
        dq[k] = s
    return True


@njit(cache=True, error_model="numpy")
def bordered_solve(jac: np.ndarray, t: np.ndarray, rhs: np.ndarray, last: float,
                   a: np.ndarray, x: np.ndarray) -> float:  # pragma: no cover - compiled
    """Solve the bordered system [J; tᵀ] x = [rhs; last] (7 × 7, Gaussian elimination with
    partial pivoting in a (7, 8)); returns det([J; tᵀ]) (0 where singular, x then unset).

    The sign of the determinant is the orientation of the null vector of J relative to t:
    it changes where the traced curve crosses a branch point (rank drop of J).
    """
    for i in range(6):
        for k in range(7):
            a[i, k] = jac[i, k]
        a[i, 7] = rhs[i]
    for k in range(7):
        a[6, k] = t[k]
    a[6, 7] = last
    det = 1.0
    for c in range(7):
        p, best = c, abs(a[c, c])
        for r in range(c + 1, 7):
            v = abs(a[r, c])
            if v > best:
                p, best = r, v
        if best == 0.0:
            return 0.0
        if p != c:
            det = -det
            for k in range(c, 8):
                a[c, k], a[p, k] = a[p, k], a[c, k]
        piv = a[c, c]
        det *= piv
        for r in range(c + 1, 7):
            f = a[r, c] / piv
            if f != 0.0:
                for k in range(c + 1, 8):
                    a[r, k] -= f * a[c, k]
    for r in range(6, -1, -1):
        s = a[r, 7]
        for k in range(r + 1, 7):
            s -= a[r, k] * x[k]
        x[r] = s / a[r, r]
    return det
