"""Second-order differential kinematics: the kinematic Hessian and the manipulability Jacobian.

Follows Haviland & Corke, "Manipulator Differential Kinematics, Part I" (2023) and "A purely-
reactive manipulability-maximising motion controller" (2020), written for our revolute chain
whose joint i turns about the local z axis of link i's frame, at that frame's origin.

With z_i, p_i the axis and origin of joint i and p_e the tool point (all in the base frame),
the geometric Jacobian has columns J_i = [z_i × (p_e − p_i); z_i]. Differentiating w.r.t. q_j:

    ∂z_i/∂q_j = z_j × z_i                       for j < i, else 0
    ∂J_v,i/∂q_j = z_a × (z_b × (p_e − p_b))     with a = min(i, j), b = max(i, j)

(the linear block is symmetric in i, j; the angular one is not).

Layout: ``H[..., r, i, j] = ∂J[..., r, i] / ∂q_j``, so ``H[..., :, :, j]`` is ∂J/∂q_j.
"""

from __future__ import annotations

import numpy as np

from smmdesign.robot.model import N_JOINTS, Robot, manipulability_of

MU_FLOOR = 1e-12  # below this μ the gradient of sqrt(det) is undefined; J_m is set to 0

_N = N_JOINTS
_I, _J = np.meshgrid(np.arange(_N), np.arange(_N), indexing="ij")  # [i, j] index grids
_LO, _HI = np.minimum(_I, _J), np.maximum(_I, _J)
_BELOW = (_J < _I)[..., None]  # angular block is nonzero for j < i only


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis with broadcasting (cheaper than np.cross when small)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def kinematic_hessian(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Analytic kinematic Hessian of the tool point in the base frame.

    Args:
        robot: The arm.
        q: Joint angles [rad], (..., 7).

    Returns:
        (..., 6, 7, 7) with ``H[..., r, i, j] = ∂J[r, i]/∂q_j`` (rows: linear [m/rad²],
        angular [1/rad]).
    """
    return kinematic_hessian_from_links(robot, robot.link_poses(q))


def kinematic_hessian_from_links(robot: Robot, link_poses: np.ndarray) -> np.ndarray:
    """Kinematic Hessian from link poses (..., 8, 4, 4) -> (..., 6, 7, 7); see module doc."""
    return jacobian_and_hessian_from_links(robot, link_poses)[1]


def jacobian_and_hessian_from_links(robot: Robot,
                                    link_poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Geometric Jacobian (..., 6, 7) and kinematic Hessian (..., 6, 7, 7) from link poses.

    One pass for the controller's inner loop; equal to robot.jacobian_from_links and
    kinematic_hessian_from_links.
    """
    z = link_poses[..., 1:, :3, 2]  # (..., 7, 3) joint axes
    p = link_poses[..., 1:, :3, 3]  # (..., 7, 3) joint origins
    tip = robot.tool_pose(link_poses)[..., None, :3, 3]  # (..., 1, 3)
    jv = _cross(z, tip - p)  # (..., 7, 3) linear columns
    jac = np.swapaxes(np.concatenate([jv, z], axis=-1), -1, -2)
    # zz[..., a, b, :] = z_a × z_b ;  zjv[..., a, b, :] = z_a × Jv_b
    zz = _cross(z[..., :, None, :], z[..., None, :, :])
    zjv = _cross(z[..., :, None, :], jv[..., None, :, :])
    hv = zjv[..., _LO, _HI, :]  # (..., 7i, 7j, 3): z_min × Jv_max
    hw = zz[..., _J, _I, :] * _BELOW  # z_j × z_i for j < i
    h = np.concatenate([hv, hw], axis=-1)  # (..., 7i, 7j, 6)
    return jac, np.moveaxis(h, -1, -3)


def manipulability_jacobian(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Gradient of Yoshikawa's μ = sqrt(det(J Jᵀ)) (full 6-row J) w.r.t. the joint angles.

    Args:
        robot: The arm.
        q: Joint angles [rad], (..., 7).

    Returns:
        (..., 7) J_m with J_m[j] = μ · vec(J H_jᵀ)ᵀ vec((J Jᵀ)⁻¹) [1/rad]; 0 where μ < 1e-12.
    """
    jac, hess = jacobian_and_hessian_from_links(robot, robot.link_poses(q))
    return manipulability_jacobian_from(jac, hess)


def manipulability_jacobian_from(jac: np.ndarray, hess: np.ndarray) -> np.ndarray:
    """J_m from a Jacobian (..., 6, 7) and its Hessian (..., 6, 7, 7) -> (..., 7).

    Uses vec(J H_jᵀ)ᵀ vec(A⁻¹) = tr(H_j Jᵀ A⁻¹) = Σ H_j ∘ (A⁻¹ J), A = J Jᵀ symmetric.
    """
    mu = manipulability_of(jac)
    ok = mu >= MU_FLOOR
    jjt = jac @ np.swapaxes(jac, -1, -2)
    if not np.all(ok):  # A⁻¹ J only where A is regular (identity elsewhere: solve cannot fail)
        jjt = np.where(ok[..., None, None], jjt, np.eye(jjt.shape[-1]))
    ainv_j = np.linalg.solve(jjt, jac)  # (..., 6, 7)
    trace = np.einsum("...ri,...rij->...j", ainv_j, hess)
    return np.where(ok[..., None], mu[..., None] * trace, 0.0)
