"""Generate by numerical continuation: the self-motion manifold of any serial 7-revolute chain.

1. Seeds: rounds of `seeds_per_round` damped least-squares IK starts, uniform over the joint
   torus (the same starts for every target, so a target's result does not depend on its batch),
   each converged by Newton to `newton_tol`.
2. A converged seed farther than `max_gap_rad` (max-norm, mod 2π) from every traced sample
   starts a new component, traced along the unit null vector t of the 6×7 flange Jacobian:
   predictor q + h t/|t|∞, corrector Newton on [J; tᵀ] Δq = [e; 0] (pseudo-arclength) to
   `newton_tol`; h is halved until consecutive samples are ≤ max_gap_rad apart and the tangent
   turns by less than acos(cos_turn), and doubled back (≤ 0.95 max_gap_rad) after easy steps.
   The trace ends when it is back within max_gap_rad of its start, heading towards it: a
   closed loop. No joint limits while tracing (the Filter removes what lies outside them);
   afterwards, where an edge crosses a joint limit, the crossing on the manifold is inserted
   as a sample (limit_kernel.py), so every in-limit arc has its two ends sampled.
3. Branch points (rank drops of J: the null space becomes 2-D) are detected by a sign change
   of det([J; tᵀ]) between consecutive samples; the other curve through the point is started
   ±2 max_gap_rad off it along the second null direction and traced as part of the component.
4. Stopping rule: after at least `min_rounds` rounds, stop when `patience` consecutive rounds
   found no new component (at most `max_rounds`); stop after the first round if no start
   converged at all (an unreachable pose: on 2000 random reachable poses of the paper's arm,
   ≥ 8 of the 96 starts of the first round converged). Defaults: rounds of 96 starts, stop after the
   first round (from the second on) without a new component. Measured recall on the paper's arm
   against the closed form (random reachable poses, gripper tool): 6480 of 6480 components
   on 1000 poses (seed 99); 99.98 % of the components on 2000 poses (seed 2: 3 poses with one
   component missed, none extra). patience=2 gains little (2 misses) at +50 % time.
   Targets beyond the reach bound Σ_{i≥2} |F_i translation| from joint 1's origin are not
   seeded.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from smmdesign.errors import ConfigError
from smmdesign.schema import check_range, schema_default


@dataclass(frozen=True)
class ContinuationSettings:
    """Settings of the continuation tracer (config section `smm.continuation`).

    Attributes:
        seeds_per_round: IK starts per seed round (1..4096).
        min_rounds: Seed rounds always run (1..max_rounds).
        max_rounds: Most seed rounds (1..64).
        patience: Stop after this many consecutive rounds without a new component (≥ 1).
        newton_tol: Pose residual every sample is corrected to, max-norm of (position [m],
            rotation vector [rad]), in (0, 1e-6].
        damping: Damping λ of the seed IK [m], in (0, 1].
        dls_iterations: Iteration cap of one seed IK (10..1000).
        cos_turn: Cosine of the largest tangent turn between samples, in (0, 1).
        max_steps: Step cap of one trace (≥ 100).
        seed: Seed of the random IK starts (≥ 0).
    """

    seeds_per_round: int = schema_default("smm.continuation.seeds_per_round")
    min_rounds: int = schema_default("smm.continuation.min_rounds")
    max_rounds: int = schema_default("smm.continuation.max_rounds")
    patience: int = schema_default("smm.continuation.patience")
    newton_tol: float = schema_default("smm.continuation.newton_tol")
    damping: float = schema_default("smm.continuation.damping")
    dls_iterations: int = schema_default("smm.continuation.dls_iterations")
    cos_turn: float = schema_default("smm.continuation.cos_turn")
    max_steps: int = schema_default("smm.continuation.max_steps")
    seed: int = schema_default("smm.continuation.seed")

    def __post_init__(self) -> None:
        for f in fields(self):  # types and ranges: the config schema's
            check_range(f"smm.continuation.{f.name}", getattr(self, f.name))
        if self.min_rounds > self.max_rounds:  # a cross-field rule the schema cannot state
            raise ConfigError(f"config field 'smm.continuation.min_rounds': got "
                              f"{self.min_rounds!r}; expected an integer in [1, max_rounds = "
                              f"{self.max_rounds}]")

    @staticmethod
    def from_config(section: Mapping[str, Any]) -> ContinuationSettings:
        """Settings from the `smm.continuation` config mapping (missing keys: defaults)."""
        known = {f.name for f in fields(ContinuationSettings)}
        unknown = sorted(set(section) - known)
        if unknown:
            raise ConfigError(f"smm.continuation has unknown keys {unknown}; allowed: "
                              f"{sorted(known)}")
        return ContinuationSettings(**dict(section))

    @property
    def packed(self) -> np.ndarray:
        """The kernel's parameter vector (layout continuation_kernel.P_*)."""
        return np.array([self.newton_tol, self.damping, self.dls_iterations, self.min_rounds,
                         self.patience, self.max_steps, self.cos_turn], dtype=float)

    def seeds(self) -> np.ndarray:
        """The IK starts [rad], (max_rounds, seeds_per_round, 7), uniform in [-π, π)."""
        rng = np.random.default_rng(self.seed)
        return rng.uniform(-np.pi, np.pi, size=(self.max_rounds, self.seeds_per_round, 7))


@dataclass(frozen=True)
class TraceResult:
    """Traced samples of M targets (K samples), before the Filter.

    Attributes:
        q: Configurations [rad], (K, 7), unwrapped (continuous along each curve).
        target, curve, component: Per sample, (K,); curves and components numbered from 0
            per target in trace order.
        arc_weight: Half the joint-space length of the edges at each sample [rad], (K,).
        stats: Per target (M, 5): seed rounds run (0: beyond the chain's reach, not
            seeded), seeds converged, curves traced, branch points crossed, traces that did
            not close.
    """

    q: np.ndarray
    target: np.ndarray
    curve: np.ndarray
    component: np.ndarray
    arc_weight: np.ndarray
    stats: np.ndarray


def trace_smm(parent_to_joint: np.ndarray, flange_in_base: np.ndarray, max_gap_rad: float,
              settings: ContinuationSettings | None = None,
              joint_limits: np.ndarray | None = None) -> TraceResult:
    """Trace the self-motion manifolds of flange poses of a serial 7-revolute chain.

    Args:
        parent_to_joint: The chain's fixed joint transforms (7, 4, 4) (Robot.parent_to_joint).
        flange_in_base: Flange (link 7) target poses, (M, 4, 4).
        max_gap_rad: Largest max-norm joint-space distance of consecutive samples [rad].
        settings: Tracer settings (defaults when None).
        joint_limits: Joint limits (7, 2) [rad]; where a curve crosses one, the crossing (on
            the manifold, LIMIT_MARGIN inside the limit) is a sample, the arc weights of the
            edge split between its pieces. None: no limits, no samples inserted.

    Returns:
        The traced samples of every target.
    """
    from smmdesign.smm.continuation.continuation_kernel import continuation_kernel

    settings = settings if settings is not None else ContinuationSettings()
    flange = np.ascontiguousarray(np.asarray(flange_in_base, dtype=float).reshape(-1, 4, 4))
    frames = np.ascontiguousarray(np.asarray(parent_to_joint, dtype=float))
    # Reach bound: the flange origin is within Σ_{i≥2} |translation of F_i| of joint 1's
    # origin (which joint 1 does not move); targets beyond it have no samples, no seeds run.
    radius = float(np.linalg.norm(frames[1:, :3, 3], axis=1).sum())
    near = np.linalg.norm(flange[:, :3, 3] - frames[0, :3, 3], axis=1) <= radius + 1e-9
    idx = np.flatnonzero(near)
    if joint_limits is None:
        limits = np.tile([-np.pi, np.pi], (7, 1))  # no joint is bounded
    else:
        limits = np.asarray(joint_limits, dtype=float)
        if limits.shape != (7, 2) or not np.all(limits[:, 0] <= limits[:, 1]):
            raise ConfigError(f"joint_limits must be a (7, 2) array of [lower, upper] with "
                              f"lower <= upper [rad], got {limits!r}")
    q, target, curve, comp, weight, stats_near = continuation_kernel(
        np.ascontiguousarray(flange[idx]), frames, settings.seeds(), float(max_gap_rad),
        settings.packed, np.ascontiguousarray(limits))
    stats = np.zeros((flange.shape[0], stats_near.shape[1]), dtype=np.int64)
    stats[idx] = stats_near
    return TraceResult(q=q, target=idx[target], curve=curve, component=comp,
                       arc_weight=weight, stats=stats)
