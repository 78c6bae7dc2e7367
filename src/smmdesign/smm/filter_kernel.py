"""Compiled (numba) Filter stage and manipulability: FK, joint limits, capsule self-collision,
half-space obstacles and μ per sample, with exactly the formulas of filter.py, geometry.py and
robot/model.py (tests hold them equal to that reference and to PyBullet).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def _segment_distance(ca: np.ndarray, cb: np.ndarray, i: int, j: int) -> float:
    """Distance between segments ca[i]-cb[i] and ca[j]-cb[j] (same steps as geometry.py)."""
    eps = 1e-14
    d1x, d1y, d1z = cb[i, 0] - ca[i, 0], cb[i, 1] - ca[i, 1], cb[i, 2] - ca[i, 2]
    d2x, d2y, d2z = cb[j, 0] - ca[j, 0], cb[j, 1] - ca[j, 1], cb[j, 2] - ca[j, 2]
    rx, ry, rz = ca[i, 0] - ca[j, 0], ca[i, 1] - ca[j, 1], ca[i, 2] - ca[j, 2]
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    c = d1x * rx + d1y * ry + d1z * rz
    b = d1x * d2x + d1y * d2y + d1z * d2z
    a_safe = a if a > eps else 1.0
    e_safe = e if e > eps else 1.0
    denom = a * e - b * b
    if denom > eps * max(a * e, eps):
        s = min(1.0, max(0.0, (b * f - c * e) / denom))
    else:
        s = 0.0
    t = (b * s + f) / e_safe
    if t < 0.0:
        s = min(1.0, max(0.0, -c / a_safe))
    elif t > 1.0:
        s = min(1.0, max(0.0, (b - c) / a_safe))
    t = min(1.0, max(0.0, t))
    if a <= eps:
        t = min(1.0, max(0.0, f / e_safe))
        s = 0.0
    if e <= eps:
        if a > eps:
            s = min(1.0, max(0.0, -c / a_safe))
        t = 0.0
    dx = (rx + d1x * s) - d2x * t
    dy = (ry + d1y * s) - d2y * t
    dz = (rz + d1z * s) - d2z * t
    return math.sqrt(dx * dx + dy * dy + dz * dz)


@njit(cache=True, error_model="numpy")
def filter_kernel(q: np.ndarray, target: np.ndarray, flange_targets: np.ndarray,
                  fixed: np.ndarray, tool: np.ndarray, limits: np.ndarray, cap_link: np.ndarray,
                  cap_a: np.ndarray, cap_b: np.ndarray, cap_r: np.ndarray, pair_i: np.ndarray,
                  pair_j: np.ndarray, moving: np.ndarray, hs_normal: np.ndarray,
                  hs_offset: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                  np.ndarray, np.ndarray]:  # pragma: no cover
    """Per sample: flange pose error, within limits, self clearance, half-space clearance, μ.

    Samples outside the joint limits get no FK (error 0, μ 0). Clearances are only computed
    where the earlier stages passed (NaN otherwise); the self
    clearance has the exact sign (the verdict) but is a bound where it is not the minimum.
    """
    n = q.shape[0]
    n_cap = cap_link.shape[0]
    err = np.empty(n)
    within = np.empty(n, dtype=np.bool_)
    self_cl = np.full(n, np.nan)
    hs_cl = np.full(n, np.nan)
    mu = np.empty(n)
    rot = np.zeros((8, 3, 3))
    pos = np.zeros((8, 3))
    rot[0, 0, 0] = rot[0, 1, 1] = rot[0, 2, 2] = 1.0
    ca = np.empty((n_cap, 3))
    cb = np.empty((n_cap, 3))
    jac = np.empty((6, 7))
    jjt = np.empty((6, 6))
    tmp = np.empty((3, 3))
    bound = np.empty(n_cap)  # bounding-sphere radius about each capsule's midpoint
    for c_ in range(n_cap):
        half = 0.0
        for r_ in range(3):
            half += (cap_b[c_, r_] - cap_a[c_, r_]) ** 2
        bound[c_] = 0.5 * math.sqrt(half) + cap_r[c_]
    for k in range(n):
        ok = True
        for j in range(7):
            if q[k, j] < limits[j, 0] or q[k, j] > limits[j, 1]:
                ok = False
        within[k] = ok
        if not ok:  # not a configuration of the robot: no FK, μ = 0
            err[k] = 0.0
            mu[k] = 0.0
            continue
        for i in range(7):
            for r_ in range(3):
                acc = pos[i, r_]
                for c_ in range(3):
                    acc += rot[i, r_, c_] * fixed[i, c_, 3]
                pos[i + 1, r_] = acc
                for c_ in range(3):
                    tmp[r_, c_] = (rot[i, r_, 0] * fixed[i, 0, c_] + rot[i, r_, 1] * fixed[i, 1, c_]
                                   + rot[i, r_, 2] * fixed[i, 2, c_])
            c, s = math.cos(q[k, i]), math.sin(q[k, i])
            for r_ in range(3):
                rot[i + 1, r_, 0] = c * tmp[r_, 0] + s * tmp[r_, 1]
                rot[i + 1, r_, 1] = -s * tmp[r_, 0] + c * tmp[r_, 1]
                rot[i + 1, r_, 2] = tmp[r_, 2]
        e = 0.0
        t = target[k]
        for r_ in range(3):
            for c_ in range(3):
                e = max(e, abs(rot[7, r_, c_] - flange_targets[t, r_, c_]))
            e = max(e, abs(pos[7, r_] - flange_targets[t, r_, 3]))
        err[k] = e
        if ok:
            for c_ in range(n_cap):
                lk = cap_link[c_]
                for r_ in range(3):
                    ca[c_, r_] = (rot[lk, r_, 0] * cap_a[c_, 0] + rot[lk, r_, 1] * cap_a[c_, 1]
                                  + rot[lk, r_, 2] * cap_a[c_, 2] + pos[lk, r_])
                    cb[c_, r_] = (rot[lk, r_, 0] * cap_b[c_, 0] + rot[lk, r_, 1] * cap_b[c_, 1]
                                  + rot[lk, r_, 2] * cap_b[c_, 2] + pos[lk, r_])
            # Verdict-exact shortcut: pairs whose bounding spheres are apart cannot touch,
            # and the first touching pair decides; `best` is then a bound, not the minimum.
            best = math.inf
            for p in range(pair_i.shape[0]):
                i, j = pair_i[p], pair_j[p]
                sx = 0.5 * (ca[i, 0] + cb[i, 0] - ca[j, 0] - cb[j, 0])
                sy = 0.5 * (ca[i, 1] + cb[i, 1] - ca[j, 1] - cb[j, 1])
                sz = 0.5 * (ca[i, 2] + cb[i, 2] - ca[j, 2] - cb[j, 2])
                reach = bound[i] + bound[j]
                c2 = sx * sx + sy * sy + sz * sz
                if c2 > reach * reach:
                    dist = math.sqrt(c2) - reach
                else:
                    dist = _segment_distance(ca, cb, i, j) - (cap_r[i] + cap_r[j])
                if dist < best:
                    best = dist
                    if best <= 0.0:
                        break
            self_cl[k] = best
            if best > 0.0:
                hbest = math.inf
                for h in range(hs_offset.shape[0]):
                    for c_ in range(n_cap):
                        if moving[c_]:
                            da = (ca[c_, 0] * hs_normal[h, 0] + ca[c_, 1] * hs_normal[h, 1]
                                  + ca[c_, 2] * hs_normal[h, 2])
                            db = (cb[c_, 0] * hs_normal[h, 0] + cb[c_, 1] * hs_normal[h, 1]
                                  + cb[c_, 2] * hs_normal[h, 2])
                            cl = min(da, db) - hs_offset[h] - cap_r[c_]
                            if cl < hbest:
                                hbest = cl
                hs_cl[k] = hbest
        # Jacobian of the tool point and μ = sqrt(det(J Jᵀ)).
        tip0 = rot[7, 0, 0] * tool[0] + rot[7, 0, 1] * tool[1] + rot[7, 0, 2] * tool[2] + pos[7, 0]
        tip1 = rot[7, 1, 0] * tool[0] + rot[7, 1, 1] * tool[1] + rot[7, 1, 2] * tool[2] + pos[7, 1]
        tip2 = rot[7, 2, 0] * tool[0] + rot[7, 2, 1] * tool[1] + rot[7, 2, 2] * tool[2] + pos[7, 2]
        for i in range(7):
            z0, z1, z2 = rot[i + 1, 0, 2], rot[i + 1, 1, 2], rot[i + 1, 2, 2]
            dx0, dx1, dx2 = tip0 - pos[i + 1, 0], tip1 - pos[i + 1, 1], tip2 - pos[i + 1, 2]
            jac[0, i] = z1 * dx2 - z2 * dx1
            jac[1, i] = z2 * dx0 - z0 * dx2
            jac[2, i] = z0 * dx1 - z1 * dx0
            jac[3, i], jac[4, i], jac[5, i] = z0, z1, z2
        for r_ in range(6):
            for c_ in range(r_, 6):
                acc = 0.0
                for i in range(7):
                    acc += jac[r_, i] * jac[c_, i]
                jjt[r_, c_] = acc
                jjt[c_, r_] = acc
        mu[k] = math.sqrt(max(_det(jjt), 0.0))
    return err, within, self_cl, hs_cl, mu


@njit(cache=True, inline="always", error_model="numpy")
def _det(m: np.ndarray) -> float:
    """Determinant by LU with partial pivoting (m is overwritten)."""
    n = m.shape[0]
    det = 1.0
    for c in range(n):
        p = c
        for r in range(c + 1, n):
            if abs(m[r, c]) > abs(m[p, c]):
                p = r
        if m[p, c] == 0.0:
            return 0.0
        if p != c:
            for j in range(n):
                m[c, j], m[p, j] = m[p, j], m[c, j]
            det = -det
        det *= m[c, c]
        for r in range(c + 1, n):
            f = m[r, c] / m[c, c]
            for j in range(c, n):
                m[r, j] -= f * m[c, j]
    return det
