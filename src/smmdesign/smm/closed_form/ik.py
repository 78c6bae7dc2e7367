"""Closed-form inverse kinematics of the xArm7 for a fixed q7.

With q7 fixed, the wrist W and the link-6 orientation are known; |W - S| fixes q4 (2 roots),
a pointing problem fixes q6, q5 (2 roots), and ZYZ Euler angles give q1, q2, q3 (2 roots):
8 branches, indexed b = 4*s4 + 2*s6 + s2 with s* in {0, 1} selecting the root sign.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smmdesign.errors import RobotModelError
from smmdesign.robot.model import Robot
from smmdesign.smm.angles import wrap_angles

N_BRANCHES = 8
_TOL_STRUCT = 1e-12


def _rx(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


@dataclass(frozen=True)
class ArmGeometry:
    """Constants of the closed form, read from the robot's joint frames."""

    shoulder: np.ndarray  # (3,) S in the base frame
    p4: np.ndarray
    p5: np.ndarray
    p7: np.ndarray
    r4: np.ndarray  # fixed rotations of joints 4..7, (3,3)
    r5: np.ndarray
    r6: np.ndarray
    r7: np.ndarray
    k_b_c: tuple[float, float, float]  # |W-S|² = K + B cos q4 + C sin q4
    c0: np.ndarray
    h: np.ndarray  # R6ᵀ e_z
    wrap_low: np.ndarray  # (7,) lower end of each joint's representative interval

    @property
    def packed(self) -> np.ndarray:
        """The constants as one vector (61,), the layout kernels._ik_row reads."""
        return np.concatenate([self.r4.ravel(), self.r5.ravel(), self.r6.ravel(),
                               self.r7.ravel(), self.p5, self.p7, self.c0, self.h,
                               np.array(self.k_b_c), self.shoulder, self.wrap_low]).astype(float)

    @staticmethod
    def from_robot(robot: Robot) -> ArmGeometry:
        """Check the xArm7 structure (intersecting axes, right angles) and derive the constants."""
        f = robot.parent_to_joint
        rot, pos = f[:, :3, :3], f[:, :3, 3]
        checks = {
            "joint 1 frame is a pure translation": np.allclose(rot[0], np.eye(3), atol=_TOL_STRUCT),
            "joint 2 is Rx(-pi/2) at the shoulder": np.allclose(rot[1], _rx(-np.pi / 2),
                                                                atol=_TOL_STRUCT)
            and np.allclose(pos[1], 0.0, atol=_TOL_STRUCT),
            "joint 3 is Rx(pi/2)": np.allclose(rot[2], _rx(np.pi / 2), atol=_TOL_STRUCT),
            "axis 3 passes through the shoulder": np.allclose((rot[2].T @ pos[2])[:2], 0.0,
                                                              atol=_TOL_STRUCT),
            "axes 5 and 6 intersect": np.allclose(pos[5], 0.0, atol=_TOL_STRUCT),
            "axis 1 is vertical through the base origin": np.allclose(pos[0][:2], 0.0,
                                                                      atol=_TOL_STRUCT),
        }
        failed = [name for name, ok in checks.items() if not ok]
        if failed:
            raise RobotModelError("the closed-form SMM needs the xArm7 structure; violated: "
                                  + "; ".join(failed))
        c0 = pos[3] + rot[2].T @ pos[2]
        g = rot[3].T @ c0
        p5 = pos[4]
        k = float(c0 @ c0 + p5 @ p5 + 2 * g[2] * p5[2])
        b = float(2 * (g[0] * p5[0] + g[1] * p5[1]))
        c = float(2 * (g[1] * p5[0] - g[0] * p5[1]))
        lo = robot.joint_limits[:, 0]
        wrap_low = np.where(robot.circular, -np.pi, lo)
        return ArmGeometry(shoulder=pos[0].copy(), p4=pos[3].copy(), p5=p5.copy(),
                           p7=pos[6].copy(), r4=rot[3].copy(), r5=rot[4].copy(),
                           r6=rot[5].copy(), r7=rot[6].copy(), k_b_c=(k, b, c), c0=c0,
                           h=rot[5].T @ np.array([0.0, 0.0, 1.0]), wrap_low=wrap_low)


def _rz_apply(angle: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rz(angle) @ v for broadcast arrays angle (...), v (..., 3)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1], v[..., 2]],
                    axis=-1)


def _two_roots(alpha: np.ndarray, beta: np.ndarray, gamma: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roots of alpha cos x + beta sin x = gamma: (x_minus, x_plus, margin).

    margin = |gamma / r| - 1 with r = hypot(alpha, beta): the roots exist where margin <= 0.
    """
    r = np.hypot(alpha, beta)
    safe = r > 1e-12
    margin = np.where(safe, np.abs(gamma) / np.where(safe, r, 1.0) - 1.0, np.inf)
    ratio = np.where(margin <= 0.0, gamma / np.where(safe, r, 1.0), 0.0)
    phi = np.arctan2(beta, alpha)
    delta = np.arccos(np.clip(ratio, -1.0, 1.0))
    return phi - delta, phi + delta, margin


def ik_fixed_q7(geom: ArmGeometry, flange_in_base: np.ndarray, q7: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """All IK solutions of flange poses for given q7; see ik_fixed_q7_margin."""
    q, margin = ik_fixed_q7_margin(geom, flange_in_base, q7)
    return q, margin <= 0.0


def ik_fixed_q7_margin(geom: ArmGeometry, flange_in_base: np.ndarray, q7: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray]:
    """All IK solutions of flange poses for given q7.

    Args:
        geom: Closed-form constants.
        flange_in_base: Flange (link 7) poses, (n, 4, 4).
        q7: Joint-7 angles [rad], (n,).

    Returns:
        q (n, 8, 7) [rad] wrapped to each joint's representative interval, and margin (n, 8):
        a branch exists where margin <= 0 (its square roots are real), inf where it would
        exist but its ZYZ angles are degenerate (sin q2 = 0).
    """
    n = q7.shape[0]
    r_fl = flange_in_base[:, :3, :3]
    # R6 = R_fl Rz(q7)ᵀ R7ᵀ ; W = o_fl - R6 p7
    c7, s7 = np.cos(q7), np.sin(q7)
    rz7t = np.zeros((n, 3, 3))
    rz7t[:, 0, 0], rz7t[:, 0, 1], rz7t[:, 1, 0], rz7t[:, 1, 1] = c7, s7, -s7, c7
    rz7t[:, 2, 2] = 1.0
    r6 = r_fl @ rz7t @ geom.r7.T
    wrist = flange_in_base[:, :3, 3] - r6 @ geom.p7
    d = wrist - geom.shoulder
    k, b, c = geom.k_b_c
    q4m, q4p, m4 = _two_roots(np.full(n, b), np.full(n, c), np.einsum("ni,ni->n", d, d) - k)
    q4 = np.stack([q4m, q4p], axis=1)  # (n, 2)
    # Pointing problem: Rz(-q5) u = R6f Rz(q6) w with u = R5ᵀ Rz(-q4) R4ᵀ v3(q4), w = R6ᵀ d.
    v3 = geom.c0 + _rz_apply(q4, np.broadcast_to(geom.p5, (n, 2, 3))) @ geom.r4.T
    u = _rz_apply(-q4, v3 @ geom.r4) @ geom.r5  # (n, 2, 3): rows times r5 = r5ᵀ @ vec
    w = np.einsum("nji,nj->ni", r6, d)  # R6ᵀ d, (n, 3)
    h = geom.h
    alpha = h[0] * w[:, 0] + h[1] * w[:, 1]
    beta = h[1] * w[:, 0] - h[0] * w[:, 1]
    gamma = u[..., 2] - h[2] * w[:, 2, None]
    q6m, q6p, m6 = _two_roots(alpha[:, None], beta[:, None], gamma)
    q6 = np.stack([q6m, q6p], axis=2)  # (n, 2, 2) [s4, s6]
    m = _rz_apply(q6, np.broadcast_to(w[:, None, None, :], (n, 2, 2, 3))) @ geom.r6.T
    q5 = np.arctan2(u[:, :, None, 1], u[:, :, None, 0]) - np.arctan2(m[..., 1], m[..., 0])
    # R0_3 = R6 R3_6ᵀ = Rz(q1) Ry(q2) Rz(q3) with R3_6 = R4 Rz(q4) R5 Rz(q5) R6f Rz(q6).
    r36 = _chain(geom, q4[:, :, None], q5, q6)  # (n, 2, 2, 3, 3)
    r03 = r6[:, None, None] @ np.swapaxes(r36, -1, -2)
    sb = np.hypot(r03[..., 0, 2], r03[..., 1, 2])
    q = np.empty((n, 2, 2, 2, 7))
    for s2, sign in enumerate((1.0, -1.0)):
        q[:, :, :, s2, 1] = np.arctan2(sign * sb, r03[..., 2, 2])
        q[:, :, :, s2, 0] = np.arctan2(sign * r03[..., 1, 2], sign * r03[..., 0, 2])
        q[:, :, :, s2, 2] = np.arctan2(sign * r03[..., 2, 1], -sign * r03[..., 2, 0])
    q[..., 3] = q4[:, :, None, None]
    q[..., 4] = q5[..., None]
    q[..., 5] = q6[..., None]
    q[..., 6] = q7[:, None, None, None]
    margin = np.maximum(m4[:, None, None, None], m6[:, :, None, None])
    margin = np.where((sb[..., None] > 1e-12) | (margin > 0.0), margin, np.inf)  # degenerate
    margin = np.where(m4[:, None, None, None] > 0.0, m4[:, None, None, None], margin)  # no wrist
    margin = np.broadcast_to(margin, (n, 2, 2, 2))
    q = wrap_angles(q.reshape(n, N_BRANCHES, 7), geom.wrap_low)
    return q, margin.reshape(n, N_BRANCHES)


def _chain(geom: ArmGeometry, q4: np.ndarray, q5: np.ndarray, q6: np.ndarray) -> np.ndarray:
    """R3_6 = R4 Rz(q4) R5 Rz(q5) R6f Rz(q6) for broadcast angle arrays -> (..., 3, 3)."""
    shape = np.broadcast_shapes(q4.shape, q5.shape, q6.shape)

    def rz(a: np.ndarray) -> np.ndarray:
        a = np.broadcast_to(a, shape)
        out = np.zeros(shape + (3, 3))
        out[..., 0, 0] = out[..., 1, 1] = np.cos(a)
        out[..., 1, 0] = np.sin(a)
        out[..., 0, 1] = -out[..., 1, 0]
        out[..., 2, 2] = 1.0
        return out

    return geom.r4 @ rz(q4) @ geom.r5 @ rz(q5) @ geom.r6 @ rz(q6)
