"""Manipulability-maximising reactive motion controller (MMC) of Haviland & Corke (2020).

The inner metric of baseline B. Each control step solves the QP over x = [q̇ (7); δ (6)]

    min  ½ q̇ᵀ(λI)q̇ + ½ δᵀ(I/e)δ − J_mᵀ q̇
    s.t. J q̇ + δ = ν,                       (servo with slack)
         q̇_lo ≤ q̇ ≤ q̇_hi                    (velocity limits ∩ joint-velocity dampers)

and integrates q ← q + q̇·dt. Here J is the base-frame geometric Jacobian of the tool point,
J_m the manipulability Jacobian (smmdesign.robot.hessian), ν = k·[p_err; θ·a] a proportional
pose servo (θ·a the angle-axis vector of R_t Rᵀ) and e the scalar spatial error, chosen by
MMCSettings.error:

- ``l2_angle_axis`` (default): e = ‖[p_err; θ·a]‖₂, metres and radians mixed.
- ``l1_rpy``: Haviland & Corke's published example, e = Σ|ᵉt| + (π/180)·Σ|rpy(ᵉR)| with
  ᵉT = T_tool⁻¹·T_target the error in the end-effector frame and rpy its ZYX roll-pitch-yaw
  angles in radians (spatialmath's ``rpy()`` default unit): the π/180 factor reads as a
  degree-to-radian conversion but applies to radians, so rotation weighs 57× less than in a
  plain L1 sum. That example stops when roboticstoolbox's ``p_servo`` finds the L1 norm of
  [ᵉt; rpy] below its threshold (0.1 by default).

e only enters the slack cost I/e and the stall test; arrival is always pos_tol and ang_tol_deg
on the position error and the rotation angle. Haviland's servo works in the end-effector frame
with the end-effector Jacobian; we express ν and J in the base frame, which is the same QP
rotated (μ and the isotropic costs are invariant under that rotation; the L1 error is not, so
l1_rpy computes it in the end-effector frame as the example does).

Joint-velocity damper (Haviland & Corke): with d the distance [rad] of joint i to a limit,
inside the influence distance d_i the velocity towards that limit is capped at
g·(d − d_s)/(d_i − d_s), d_s the safety distance. With g·dt < d_i − d_s (checked) an iterate can
never come closer than d_s to a limit, so the controller never leaves the joint limits.
Joint limits only: no collision avoidance, as in the paper's baseline. Haviland's ±10 bounds on
the slack are omitted (the quadratic slack cost keeps δ bounded).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import qpsolvers

from smmdesign.errors import ConfigError
from smmdesign.robot.description import ready_configuration
from smmdesign.robot.hessian import jacobian_and_hessian_from_links, manipulability_jacobian_from
from smmdesign.robot.model import N_JOINTS, Robot, manipulability_of
from smmdesign.schema import check_range, schema_default

ERRORS = ("l2_angle_axis", "l1_rpy")  # definitions of the scalar spatial error e
_DIAG = np.arange(N_JOINTS + 6)


@dataclass(frozen=True)
class MMCSettings:
    """Settings of the MMC controller (config section `baseline.controller`; defaults and
    ranges: the config schema's).

    Attributes:
        lam: Joint-velocity cost λ (> 0).
        gain: Proportional servo gain k [1/s] (> 0).
        dt: Integration step [s] (> 0).
        max_steps: Iteration cap (≥ 1).
        pos_tol: Arrival tolerance on the position error [m] (> 0).
        ang_tol_deg: Arrival tolerance on the orientation error [deg], in (0, 180].
        influence: Damper influence distance d_i [rad] (> safety).
        safety: Damper safety distance d_s [rad] (≥ 0).
        damper_gain: Damper gain g [1/s] (> 0, g·dt < influence − safety).
        qd_max: Joint speed limit [rad/s] (> 0), the same for every joint.
        q_start: Start configuration [rad], 7 values within the joint limits; None = the
            arm's ready configuration (robot.description.ready_configuration).
        stall_steps: Stop early when the spatial error has not dropped by 0.1 % over this many
            steps (≥ 0; 0 disables).
        error: Definition of the scalar spatial error e, one of ERRORS (see the module text).
    """

    lam: float = schema_default("baseline.controller.lam")
    gain: float = schema_default("baseline.controller.gain")
    dt: float = schema_default("baseline.controller.dt")
    max_steps: int = schema_default("baseline.controller.max_steps")
    pos_tol: float = schema_default("baseline.controller.pos_tol")
    ang_tol_deg: float = schema_default("baseline.controller.ang_tol_deg")
    influence: float = schema_default("baseline.controller.influence")
    safety: float = schema_default("baseline.controller.safety")
    damper_gain: float = schema_default("baseline.controller.damper_gain")
    qd_max: float = schema_default("baseline.controller.qd_max")
    q_start: tuple[float, ...] | None = schema_default("baseline.controller.q_start")
    stall_steps: int = schema_default("baseline.controller.stall_steps")
    error: str = schema_default("baseline.controller.error")

    def __post_init__(self) -> None:
        if self.error not in ERRORS:
            raise ConfigError(f"MMCSettings.error must be one of {list(ERRORS)}, got "
                              f"{self.error!r}")
        for name in ("lam", "gain", "dt", "max_steps", "pos_tol", "ang_tol_deg", "influence",
                     "safety", "damper_gain", "qd_max", "stall_steps"):
            check_range(f"baseline.controller.{name}", getattr(self, name))
        if not (0 <= self.safety < self.influence):  # cross-field rules the schema cannot state
            raise ConfigError(f"config field 'baseline.controller.safety': got "
                              f"{self.safety!r}; expected 0 <= safety < influence = "
                              f"{self.influence!r} [rad]")
        if self.damper_gain * self.dt >= self.influence - self.safety:
            raise ConfigError(f"config field 'baseline.controller.damper_gain': got "
                              f"{self.damper_gain!r} (times dt {self.dt!r}: "
                              f"{self.damper_gain * self.dt:g} rad); expected damper_gain * dt "
                              f"< influence - safety = {self.influence - self.safety:g} rad")
        if self.q_start is None:  # the arm's ready configuration, resolved per robot
            return
        q0 = np.asarray(self.q_start, dtype=float)
        if q0.shape != (N_JOINTS,) or not np.all(np.isfinite(q0)):
            raise ConfigError(f"MMCSettings.q_start must be 7 finite angles [rad] or None, got "
                              f"{self.q_start!r}")
        object.__setattr__(self, "q_start", tuple(float(v) for v in q0))  # hashable, exact


@dataclass(frozen=True)
class MMCResult:
    """Outcome of one reach.

    Attributes:
        success: Arrived within the tolerances.
        q: Final configuration [rad], (7,).
        mu: Manipulability at q.
        steps: Control steps taken.
        pos_err: Final position error [m].
        ang_err: Final orientation error [rad].
        status: "arrived", "max_steps", "stalled" or "qp_failed".
    """

    success: bool
    q: np.ndarray
    mu: float
    steps: int
    pos_err: float
    ang_err: float
    status: str = "arrived"


def rotation_log(rot: np.ndarray) -> np.ndarray:
    """Rotation vector θ·a of a rotation matrix (3, 3) -> (3,), θ ∈ [0, π]; robust near 0 and π."""
    w = np.array([rot[2, 1] - rot[1, 2], rot[0, 2] - rot[2, 0], rot[1, 0] - rot[0, 1]])
    cos = (np.trace(rot) - 1.0) / 2.0
    sin = np.linalg.norm(w) / 2.0
    theta = math.atan2(sin, cos)
    if theta < 1e-6:
        return w / 2.0
    if theta < math.pi - 1e-3:
        return w * (theta / (2.0 * math.sin(theta)))
    # near π: a aᵀ = ((R + Rᵀ)/2 − cos θ I) / (1 − cos θ); sign from the skew part
    aat = ((rot + rot.T) / 2.0 - cos * np.eye(3)) / (1.0 - cos)
    k = int(np.argmax(np.diag(aat)))
    axis = aat[:, k] / math.sqrt(max(aat[k, k], 1e-300))
    if axis @ w < 0:
        axis = -axis
    return theta * axis / np.linalg.norm(axis)


def pose_error(tool_in_base: np.ndarray, target_in_base: np.ndarray) -> np.ndarray:
    """Spatial error [p_t − p; log(R_t Rᵀ)] in the base frame, (6,) [m, rad]."""
    err = np.empty(6)
    err[:3] = target_in_base[:3, 3] - tool_in_base[:3, 3]
    err[3:] = rotation_log(target_in_base[:3, :3] @ tool_in_base[:3, :3].T)
    return err


def rpy_zyx(rot: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw [rad] of R = Rz(yaw)·Ry(pitch)·Rx(roll), (..., 3, 3) -> (..., 3)."""
    roll = np.arctan2(rot[..., 2, 1], rot[..., 2, 2])
    pitch = np.arctan2(-rot[..., 2, 0], np.hypot(rot[..., 0, 0], rot[..., 1, 0]))
    yaw = np.arctan2(rot[..., 1, 0], rot[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)


def spatial_error(tool_in_base: np.ndarray, target_in_base: np.ndarray, err: np.ndarray,
                  kind: str = "l2_angle_axis") -> np.ndarray:
    """The scalar spatial error e of the QP's slack cost, (...,).

    Args:
        tool_in_base: Current tool poses (..., 4, 4).
        target_in_base: Target poses (..., 4, 4).
        err: Their pose_error vectors (..., 6) [m, rad] (used by l2_angle_axis).
        kind: "l2_angle_axis" (‖err‖₂) or "l1_rpy" (Haviland & Corke's example, see the
            module text).
    """
    if kind == "l2_angle_axis":  # (the 1-D call keeps numpy's summation order of before)
        return np.asarray(np.linalg.norm(err, axis=-1) if err.ndim > 1 else np.linalg.norm(err))
    if kind != "l1_rpy":
        raise ConfigError(f"error must be one of {list(ERRORS)}, got {kind!r}")
    rot_t = np.swapaxes(tool_in_base[..., :3, :3], -1, -2)
    e_rot = rot_t @ target_in_base[..., :3, :3]  # ᵉR = R_toolᵀ R_target
    e_pos = (rot_t @ (target_in_base[..., :3, 3] - tool_in_base[..., :3, 3])[..., None])[..., 0]
    return np.abs(e_pos).sum(axis=-1) + (np.pi / 180.0) * np.abs(rpy_zyx(e_rot)).sum(axis=-1)


def velocity_bounds(q: np.ndarray, joint_limits: np.ndarray,
                    settings: MMCSettings) -> tuple[np.ndarray, np.ndarray]:
    """Joint-velocity bounds [rad/s], (7,) each: speed limits intersected with the dampers."""
    span = settings.influence - settings.safety
    d_lo = q - joint_limits[:, 0]
    d_hi = joint_limits[:, 1] - q
    damp_lo = np.where(d_lo <= settings.influence,
                       -settings.damper_gain * (d_lo - settings.safety) / span, -np.inf)
    damp_hi = np.where(d_hi <= settings.influence,
                       settings.damper_gain * (d_hi - settings.safety) / span, np.inf)
    lo = np.minimum(np.maximum(damp_lo, -settings.qd_max), settings.qd_max)
    hi = np.maximum(np.minimum(damp_hi, settings.qd_max), lo)
    return lo, hi


def solve_mmc_qp(jac: np.ndarray, jm: np.ndarray, nu: np.ndarray, err_norm: float,
                 qd_lo: np.ndarray, qd_hi: np.ndarray, lam: float) -> np.ndarray | None:
    """Solve one MMC step QP.

    Args:
        jac: Base-frame geometric Jacobian (6, 7).
        jm: Manipulability Jacobian (7,).
        nu: Desired tool twist in the base frame (6,) [m/s, rad/s].
        err_norm: Spatial error e (> 0); the slack cost is I/e.
        qd_lo: Lower joint-velocity bounds (7,) [rad/s].
        qd_hi: Upper joint-velocity bounds (7,) [rad/s].
        lam: Joint-velocity cost λ.

    Returns:
        x = [q̇ (7); δ (6)], or None when quadprog and daqp both fail.
    """
    n = jac.shape[1]
    p_mat = np.zeros((n + 6, n + 6))
    p_mat[_DIAG[:n], _DIAG[:n]] = lam
    p_mat[_DIAG[n:n + 6], _DIAG[n:n + 6]] = 1.0 / max(err_norm, 1e-12)
    c_vec = np.zeros(n + 6)
    c_vec[:n] = -jm
    a_eq = np.zeros((6, n + 6))
    a_eq[:, :n] = jac
    a_eq[_DIAG[:6], n + _DIAG[:6]] = 1.0
    g_in = np.zeros((2 * n, n + 6))  # [I 0; −I 0]: q̇ ≤ hi, −q̇ ≤ −lo
    g_in[_DIAG[:n], _DIAG[:n]] = 1.0
    g_in[n + _DIAG[:n], _DIAG[:n]] = -1.0
    h_in = np.concatenate([qd_hi, -qd_lo])
    for solver in ("quadprog", "daqp"):
        try:
            x = qpsolvers.solve_qp(p_mat, c_vec, g_in, h_in, a_eq, nu, solver=solver)
        except Exception:  # noqa: BLE001 - any solver failure falls through to the next
            x = None
        if x is not None and np.all(np.isfinite(x)):
            return np.asarray(x)
    return None


def start_configuration(robot: Robot, settings: MMCSettings) -> np.ndarray:
    """Where every reach starts [rad], (7,): settings.q_start, or the robot's ready
    configuration (its description's) when that is None.

    Raises:
        ConfigError: When the start is outside the robot's joint limits.
    """
    q0 = (ready_configuration(robot) if settings.q_start is None
          else np.asarray(settings.q_start, dtype=float))
    if not robot.within_limits(q0):
        raise ConfigError(f"MMCSettings.q_start {q0.tolist()!r} is outside the joint limits "
                          f"{robot.joint_limits.tolist()}")
    return q0


def _check_pose(pose: np.ndarray, name: str) -> np.ndarray:
    pose = np.asarray(pose, dtype=float)
    if pose.shape[-2:] != (4, 4) or not np.all(np.isfinite(pose)):
        raise ConfigError(f"{name} must be finite homogeneous 4x4 poses, got shape {pose.shape}")
    return pose


def mmc_reach(robot: Robot, pose_in_base: np.ndarray,
              settings: MMCSettings | None = None) -> MMCResult:
    """Drive the arm from settings.q_start towards a target tool pose with the MMC.

    Args:
        robot: The arm.
        pose_in_base: Target tool pose in the arm's base frame, (4, 4).
        settings: Controller settings (defaults when None).

    Returns:
        The outcome; success when position and orientation errors are within tolerance.
    """
    settings = settings or MMCSettings()
    target = _check_pose(pose_in_base, "pose_in_base")
    if target.shape != (4, 4):
        raise ConfigError(f"pose_in_base must be one 4x4 pose, got shape {target.shape}")
    q = start_configuration(robot, settings).copy()
    ang_tol = math.radians(settings.ang_tol_deg)
    best, best_step = math.inf, 0
    status, steps = "max_steps", 0
    while True:
        links = robot.link_poses(q)  # one FK per step; J, H and the tool pose derive from it
        tool = robot.tool_pose(links)
        err = pose_error(tool, target)
        pos_err, ang_err = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
        e = float(spatial_error(tool, target, err, settings.error))
        jac, hess = jacobian_and_hessian_from_links(robot, links)
        if pos_err <= settings.pos_tol and ang_err <= ang_tol:
            status = "arrived"
            break
        if steps >= settings.max_steps:
            break
        if e < best * (1.0 - 1e-3):
            best, best_step = e, steps
        elif settings.stall_steps and steps - best_step >= settings.stall_steps:
            status = "stalled"
            break
        jm = manipulability_jacobian_from(jac, hess)
        qd_lo, qd_hi = velocity_bounds(q, robot.joint_limits, settings)
        x = solve_mmc_qp(jac, jm, settings.gain * err, e, qd_lo, qd_hi, settings.lam)
        if x is None:
            status = "qp_failed"
            break
        q = q + x[:N_JOINTS] * settings.dt
        steps += 1
    return MMCResult(success=status == "arrived", q=q, mu=float(manipulability_of(jac)),
                     steps=steps, pos_err=pos_err, ang_err=ang_err, status=status)


def mmc_reach_many(robot: Robot, poses_in_base: np.ndarray,
                   settings: MMCSettings | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """mmc_reach for every target, stepped together: kinematics batched over the targets still
    moving, one QP per target and step (QPs cannot be batched).

    Args:
        robot: The arm.
        poses_in_base: Target tool poses in the base frame, (N, 4, 4).
        settings: Controller settings (defaults when None).

    Returns:
        success (N,) bool, final configurations q (N, 7) [rad], manipulability mu (N,).
    """
    settings = settings or MMCSettings()
    poses = _check_pose(poses_in_base, "poses_in_base")
    if poses.ndim != 3:
        raise ConfigError(f"poses_in_base must have shape (N, 4, 4), got {poses.shape}")
    n = poses.shape[0]
    q = np.tile(start_configuration(robot, settings), (n, 1))
    success = np.zeros(n, dtype=bool)
    mu = np.zeros(n)
    ang_tol = math.radians(settings.ang_tol_deg)
    best = np.full(n, math.inf)
    best_step = np.zeros(n, dtype=int)
    active = np.arange(n)
    steps = 0
    while active.size:
        links = robot.link_poses(q[active])
        tools = robot.tool_pose(links)
        err = np.stack([pose_error(tools[k], poses[i]) for k, i in enumerate(active)])
        pos_err = np.linalg.norm(err[:, :3], axis=1)
        ang_err = np.linalg.norm(err[:, 3:], axis=1)
        e = spatial_error(tools, poses[active], err, settings.error)
        jac, hess = jacobian_and_hessian_from_links(robot, links)
        arrived = (pos_err <= settings.pos_tol) & (ang_err <= ang_tol)
        improved = e < best[active] * (1.0 - 1e-3)
        best[active] = np.where(improved, e, best[active])
        best_step[active] = np.where(improved, steps, best_step[active])
        stalled = ~improved & bool(settings.stall_steps) & (
            steps - best_step[active] >= settings.stall_steps)
        done = arrived | (steps >= settings.max_steps) | stalled
        jm = manipulability_jacobian_from(jac, hess)
        moved = np.ones(active.size, dtype=bool)
        for k in np.flatnonzero(~done):
            i = active[k]
            qd_lo, qd_hi = velocity_bounds(q[i], robot.joint_limits, settings)
            x = solve_mmc_qp(jac[k], jm[k], settings.gain * err[k], float(e[k]), qd_lo, qd_hi,
                             settings.lam)
            if x is None:  # qp_failed: stop this target where it is
                moved[k] = False
                continue
            q[i] = q[i] + x[:N_JOINTS] * settings.dt
        finished = done | ~moved
        success[active[arrived]] = True
        mu[active[finished]] = manipulability_of(jac[finished])
        active = active[~finished]
        steps += 1
    return success, q, mu
