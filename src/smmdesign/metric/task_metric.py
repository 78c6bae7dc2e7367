"""Task metric τ(ρ; T) and success rate (paper eq. 6, DESIGN.md §5), for any number of arms.

The parameterization says which target each arm reaches; in the paper's dual-arm mount arm 0
(base B0, +y) reaches P_i and arm 1 (B1, −y) reaches C_i, and an ArmAssignment with
pepper_arm = 1 swaps them. τ = Σ_i min over the arms k of crit(U_k,i) (the paper's
min(crit(U_P_i), crit(U_C_i)) for two arms); success rate = fraction of pairs where every arm's
feasible set is non-empty. With `metric.arm_arm` on (MetricSettings), a
pair succeeds only when some pair of feasible configurations of the two arms has them apart,
and the criteria are the paired ones, M_pair and MD_pair (smm/arm_arm.py); off reproduces the
paper.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from smmdesign.design.parameterization import Parameterization
from smmdesign.environment import Environment
from smmdesign.errors import ConfigError
from smmdesign.metric.assignment import ArmAssignment
from smmdesign.metric.criteria import (
    best_configurations,
    manipulability_density,
    max_manipulability,
    reachable,
)
from smmdesign.metric.pairing import MetricSettings
from smmdesign.robot.model import Robot
from smmdesign.robot.tool import ToolSettings, attach_tool
from smmdesign.smm.closed_form.ik import ArmGeometry
from smmdesign.smm.compute import SMM, compute_smm_batch
from smmdesign.smm.continuation.tracer import ContinuationSettings
from smmdesign.smm.generate import METHODS as GENERATE_METHODS
from smmdesign.smm.generate import make_generator

METRICS = ("MD", "M")


@dataclass(frozen=True)
class SmmSettings:
    """Resolution and Generate method of the SMMs.

    Attributes:
        step_deg: q7 grid step of the closed form [deg], in (0, 90].
        max_gap_rad: Largest joint-space spacing of consecutive samples [rad], in (0, 1].
        method: Generate implementation: 'auto' (the closed form where the robot's structure
            allows it, else continuation), 'closed_form' or 'continuation'.
        continuation: Settings of the continuation tracer.
    """

    step_deg: float = 0.5
    max_gap_rad: float = 0.02
    method: str = "auto"
    continuation: ContinuationSettings = field(default_factory=ContinuationSettings)

    def __post_init__(self) -> None:
        if not (isinstance(self.step_deg, int | float) and 0.0 < self.step_deg <= 90.0):
            raise ConfigError(f"smm.step_deg must lie in (0, 90] degrees, got {self.step_deg!r}")
        if not (isinstance(self.max_gap_rad, int | float) and 0.0 < self.max_gap_rad <= 1.0):
            raise ConfigError(f"smm.max_gap_rad must lie in (0, 1] rad, got {self.max_gap_rad!r}")
        if self.method not in GENERATE_METHODS:
            raise ConfigError(f"smm.method must be one of {GENERATE_METHODS}, got "
                              f"{self.method!r}")

    @staticmethod
    def from_config(section: Mapping[str, Any]) -> SmmSettings:
        """Settings from the `smm` config mapping (missing keys: defaults)."""
        known = {"step_deg", "max_gap_rad", "method", "continuation"}
        unknown = sorted(set(section) - known)
        if unknown:
            raise ConfigError(f"smm has unknown keys {unknown}; allowed: {sorted(known)}")
        defaults = SmmSettings()
        return SmmSettings(
            step_deg=section.get("step_deg", defaults.step_deg),
            max_gap_rad=section.get("max_gap_rad", defaults.max_gap_rad),
            method=section.get("method", defaults.method),
            continuation=ContinuationSettings.from_config(section.get("continuation", {})))


@dataclass(frozen=True)
class DesignEvaluation:
    """Score of one design on one task set (N target pairs).

    With arm–arm checks on, success_rate, md, m, tau_*, pair_md and pair_m are the paired
    values (pair_feasible, MD_pair, M_pair) and best_q a compatible pair; target_md,
    target_m and reachable stay the per-arm (paper) values.
    """

    success_rate: float
    md: float  # τ_MD / N
    m: float  # τ_M / N
    tau_md: float
    tau_m: float
    n_targets: int
    shoulders_feasible: bool
    pair_md: np.ndarray  # (N,)
    pair_m: np.ndarray  # (N,)
    target_md: np.ndarray  # (N, n_arms) MD of each arm's target (P, C unless swapped)
    target_m: np.ndarray  # (N, n_arms)
    reachable: np.ndarray  # (N, n_arms) bool
    best_q: np.ndarray  # (N, n_arms, 7), NaN where unreachable
    base_in_world: np.ndarray  # (n_arms, 4, 4)
    smm: tuple[SMM, ...] | None = field(default=None, repr=False)
    arm_arm: bool = False
    pair_feasible: np.ndarray | None = None  # (N,) bool; reachable.all(1) when arm_arm off
    compatible_fraction: np.ndarray | None = None  # (N,) weighted; NaN when arm_arm off
    paper_success_rate: float | None = None  # the paper's per-arm success rate
    arm_targets: tuple[str, ...] = ("P", "C")  # the target each arm reaches
    arm_model_hashes: tuple[str, ...] = ()  # model hash of each arm with its tool

    def objective(self, metric: str) -> float:
        """τ/N for metric 'MD' or 'M'."""
        if metric not in METRICS:
            raise ConfigError(f"metric must be one of {METRICS}, got {metric!r}")
        return self.md if metric == "MD" else self.m


def evaluate_design(robot: Robot, rho: np.ndarray, P: np.ndarray, C: np.ndarray,
                    environment: Environment, settings: SmmSettings | None = None,
                    record: bool = False, geometry: ArmGeometry | None = None,
                    assignment: ArmAssignment | None = None,
                    metric: MetricSettings | None = None, tools: ToolSettings | None = None,
                    parameterization: Parameterization | None = None) -> DesignEvaluation:
    """Generate → Filter → Criterion for every arm of a design on target pairs.

    Args:
        robot: The arm model (every arm is the same).
        rho: Design (n_fields,) of `parameterization` (the paper's x, y, z [m], pitch_deg,
            camber_deg).
        P: Pepper frames in the world, (N, 4, 4), reached by arm `assignment.pepper_arm`.
        C: Peduncle frames in the world, (N, 4, 4), reached by the other arm.
        environment: Ground, ridge and obstacles.
        settings: SMM resolution.
        record: Keep both arms' SMMs in the result (for SMM caches).
        geometry: Precomputed closed-form constants of `robot` (used by the closed form).
        assignment: Which arm reaches P_i; None = arm 0 (B0), the paper's task text.
        metric: Arm–arm pairing; None = the paper's model (arm_arm off), so that existing
            callers keep their numbers bit for bit.
        tools: The tools (geometry in the Filter, TCP) of the arm grasping P and of the arm
            cutting at C; None = `robot` as given (the paper's point tool at tool_offset).
        parameterization: Where the bases go and which target each arm reaches; None = the
            paper's dual-arm mount.

    Returns:
        The evaluation, per-arm arrays in arm order (column k = arm k at base k); a design
        whose shoulders collide scores 0 without computing any SMM.

    Raises:
        ConfigError: arm–arm pairing asked for a parameterization with more than two arms.
    """
    from smmdesign.design import DualArmMount, shoulder_feasible

    param = parameterization if parameterization is not None else DualArmMount()
    settings = settings if settings is not None else SmmSettings()
    if assignment is None:
        assignment = metric.assignment if metric is not None else ArmAssignment()
    labels = assignment.labels(param.targets)
    n_arms = len(labels)
    arm_arm = metric is not None and metric.arm_arm and n_arms > 1  # one arm: nothing to pair
    if arm_arm and n_arms != 2:
        raise ConfigError(f"config field 'metric.arm_arm': pairs two arms, the "
                          f"{param.name!r} parameterization has {n_arms}; set it to false")
    arm_tools = tools.per_target(labels) if tools is not None else (None,) * n_arms
    robots = tuple(attach_tool(robot, t) for t in arm_tools)
    rho = param.as_rho(rho)
    P, C = np.asarray(P, dtype=float), np.asarray(C, dtype=float)
    n = P.shape[0]
    bases = param.base_poses(rho)
    if not bool(shoulder_feasible(robot, rho, environment, param)):
        z = np.zeros(n)
        return DesignEvaluation(0.0, 0.0, 0.0, 0.0, 0.0, n, False, z, z.copy(),
                                np.zeros((n, n_arms)), np.zeros((n, n_arms)),
                                np.zeros((n, n_arms), bool), np.full((n, n_arms, 7), np.nan),
                                bases, None, arm_arm, np.zeros(n, bool),
                                np.zeros(n) if arm_arm else np.full(n, np.nan), 0.0, labels,
                                tuple(r.model_hash for r in robots))
    smms = []
    for arm_robot, base, targets in zip(robots, bases,
                                        assignment.targets_per_arm(P, C, param.targets),
                                        strict=True):
        world_to_base = np.linalg.inv(base)
        obstacles = [o.expressed_in(base) for o in environment.filter_obstacles()]
        generator = make_generator(arm_robot, settings.method, settings.step_deg,
                                   geometry if arm_robot is robot else None,
                                   settings.continuation)
        smms.append(compute_smm_batch(arm_robot, world_to_base @ targets, settings.step_deg,
                                      settings.max_gap_rad, obstacles, generator=generator))
    md = np.stack([manipulability_density(s) for s in smms], axis=1)
    m = np.stack([max_manipulability(s) for s in smms], axis=1)
    reach = np.stack([reachable(s) for s in smms], axis=1)
    best = np.stack([best_configurations(s) for s in smms], axis=1)
    pair_md, pair_m = md.min(axis=1), m.min(axis=1)
    success: np.ndarray = np.asarray(reach.all(axis=1))
    paper_rate = float(success.mean()) if n else 0.0
    fraction = np.full(n, np.nan)
    if arm_arm:
        from smmdesign.smm.pairing.arm_arm import pair_compatibility

        pc = pair_compatibility((robots[0], robots[1]), bases, (smms[0], smms[1]), md, m)
        success, fraction, pair_md, pair_m, best = (
            pc.pair_feasible, pc.compatible_fraction, pc.md_pair, pc.m_pair, pc.best_q)
    return DesignEvaluation(
        success_rate=float(success.mean()) if n else 0.0,
        md=float(pair_md.mean()) if n else 0.0, m=float(pair_m.mean()) if n else 0.0,
        tau_md=float(pair_md.sum()), tau_m=float(pair_m.sum()), n_targets=n,
        shoulders_feasible=True, pair_md=pair_md, pair_m=pair_m, target_md=md, target_m=m,
        reachable=reach, best_q=best, base_in_world=bases,
        smm=tuple(smms) if record else None, arm_arm=arm_arm, pair_feasible=success,
        compatible_fraction=fraction, paper_success_rate=paper_rate, arm_targets=labels,
        arm_model_hashes=tuple(r.model_hash for r in robots))
