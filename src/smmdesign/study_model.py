"""The model being scored: robot (with tools), environment, SMM settings, the metric's pairing
and the parameterization, built once, and the task metric τ of a design in it (paper eq. 6).

`StudyModel.evaluate(rho, tasks)` runs Generate → Filter → Criterion for every arm of a design:
the parameterization says which target each arm reaches (in the paper's dual-arm mount arm 0 at
B0, +y, reaches P_i and arm 1 at B1, −y, reaches C_i; `metric.pepper_arm` = 1 swaps them).
τ = Σ_i min over the arms k of crit(U_k,i) (the paper's min(crit(U_P_i), crit(U_C_i)) for two
arms); success rate = fraction of pairs where every arm's feasible set is non-empty. With
`metric.arm_arm` on, a pair succeeds only when some pair of feasible configurations of the two
arms has them apart, and the criteria are the paired ones, M_pair and MD_pair
(smm/pairing/arm_arm.py); off reproduces the paper.

Example:
    >>> model = StudyModel.from_config({"robot": {"name": "panda", "tools": None}})
    >>> ev = model.evaluate(np.array([0.3, 0.2, 0.5, 90.0, 25.0]), tasks)  # doctest: +SKIP
    >>> ev.success_rate, ev.md  # doctest: +SKIP

The loaded robot, its arms with their tools and their closed-form constants are computed on
first use and cached on the instance (not part of equality, hash or pickles).
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from smmdesign.artifacts import to_plain
from smmdesign.design.parameterization import DualArmMount, Parameterization
from smmdesign.design.settings import make_parameterization
from smmdesign.design.shoulder import shoulder_feasible
from smmdesign.environment import Environment
from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.metric.free_rotation import (
    criteria_over_rotations,
    pair_over_rotations,
    rotated_targets,
)
from smmdesign.metric.settings import MetricSettings
from smmdesign.metric.task_metric import DesignEvaluation, concatenate
from smmdesign.robot.model import Robot
from smmdesign.robot.settings import RobotSettings
from smmdesign.robot.tool import attach_tool
from smmdesign.smm.cache import SmmCacheArm, write_smm_cache
from smmdesign.smm.closed_form.ik import ArmGeometry
from smmdesign.smm.compute import compute_smm_batch
from smmdesign.smm.generate import make_generator
from smmdesign.smm.pairing.arm_arm import pair_compatibility
from smmdesign.smm.settings import SmmSettings
from smmdesign.task.taskset import TaskSet

MODEL_SECTIONS = ("robot", "environment", "smm", "metric", "design")  # config sections read
BATCH_PAIRS = 20  # pairs per call of evaluate_in_batches (the paper's task-set size)


@dataclass(frozen=True, eq=False)
class StudyModel:
    """Everything a design's score depends on besides the design and the tasks.

    Attributes:
        robot: The arm every mount carries, with the tools of the two arms.
        environment: Ground, ridge and obstacles.
        smm: SMM resolution and Generate method.
        metric: Which arm reaches P, and whether the two arms must fit together (arm–arm).
        parameterization: Where a design puts the arms and which target each reaches.

    Equality and hash compare the settings' values (not the cached robot).

    Raises:
        ConfigError: On construction, when the metric does not fit the parameterization
            (`metric.pepper_arm` = 1 without a P and a C arm; `metric.arm_arm` with more than
            two arms).
    """

    robot: RobotSettings = field(default_factory=RobotSettings)
    environment: Environment = field(default_factory=Environment)
    smm: SmmSettings = field(default_factory=SmmSettings)
    metric: MetricSettings = field(default_factory=MetricSettings)
    parameterization: Parameterization = field(default_factory=DualArmMount)

    def __post_init__(self) -> None:
        for name, kind in (("robot", RobotSettings), ("environment", Environment),
                           ("smm", SmmSettings), ("metric", MetricSettings),
                           ("parameterization", Parameterization)):
            if not isinstance(getattr(self, name), kind):
                raise ConfigError(f"StudyModel.{name} must be a {kind.__name__}, got "
                                  f"{type(getattr(self, name)).__name__}")
        labels = self.arm_targets
        if self.metric.arm_arm and len(labels) > 2:
            raise ConfigError(f"config field 'metric.arm_arm': pairs two arms, the "
                              f"{self.parameterization.name!r} parameterization has "
                              f"{len(labels)}; set it to false")
        self.metric.free_rotation.check_roles(labels)

    @classmethod
    def from_config(cls, sections: Mapping[str, Any]) -> StudyModel:
        """From config sections `robot`, `environment`, `smm`, `metric` and `design` (only its
        `parameterization` key is read); a missing section takes its defaults, other keys
        (e.g. a rule's further params) are not read.

        Raises:
            ConfigError: Naming the bad field.
        """
        if not isinstance(sections, Mapping):
            raise ConfigError(f"the model's config sections must be a mapping, got "
                              f"{type(sections).__name__}")
        design = sections.get("design") or {}
        if not isinstance(design, Mapping):
            raise ConfigError(f"config field 'design' must be a mapping, got {design!r}")
        return cls(robot=RobotSettings.from_config(sections.get("robot") or {}),
                   environment=Environment.from_config(sections.get("environment") or {}),
                   smm=SmmSettings.from_config(sections.get("smm")),
                   metric=MetricSettings.from_config(sections.get("metric")),
                   parameterization=make_parameterization(
                       design.get("parameterization", DualArmMount.name)))

    # ---- value semantics (the caches below are not part of them) -------------------------
    def _key(self) -> str:
        parts = {f.name: to_plain(getattr(self, f.name)) for f in dataclasses.fields(self)}
        parts["parameterization"] = self.parameterization.key()
        return json.dumps(parts, sort_keys=True, default=repr)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, StudyModel):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __getstate__(self) -> dict[str, Any]:
        """Pickle the settings only: a worker process reloads the robot on first use."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def with_parameterization(self, parameterization: Parameterization) -> StudyModel:
        """This model with another parameterization (itself when it is the same); the loaded
        robot is shared."""
        if parameterization == self.parameterization:
            return self
        other = dataclasses.replace(self, parameterization=parameterization)
        if "robot_model" in self.__dict__:
            other.__dict__["robot_model"] = self.__dict__["robot_model"]
        return other

    def meta(self) -> dict[str, Any]:
        """What scores depend on in this model, JSON-ready (part of a design cache's and a
        landscape's meta): the robot's model hash, the SMM, environment and metric settings
        and the parameterization's name."""
        return {"robot": self.robot_model.model_hash, "smm": to_plain(self.smm),
                "environment": to_plain(self.environment), "task_metric": to_plain(self.metric),
                "parameterization": self.parameterization.key()}

    # ---- cached parts --------------------------------------------------------------------
    @cached_property
    def robot_model(self) -> Robot:
        """The bare arm (PyBullet-read tables, tool point at robot.tool_offset)."""
        return self.robot.load()

    @cached_property
    def arm_targets(self) -> tuple[str, ...]:
        """The role ("P" or "C") each arm reaches, in arm order."""
        return self.metric.assignment.labels(self.parameterization.targets)

    @cached_property
    def arm_robots(self) -> tuple[Robot, ...]:
        """Each arm with the tool of the target it reaches (the bare arm without tools)."""
        tools = self.robot.tools
        arm_tools = (tools.per_target(self.arm_targets) if tools is not None
                     else (None,) * len(self.arm_targets))
        return tuple(attach_tool(self.robot_model, t) for t in arm_tools)

    @cached_property
    def arm_geometries(self) -> tuple[ArmGeometry | None, ...]:
        """Closed-form constants of each arm (None where the closed form does not apply or
        the SMM method is continuation)."""
        if self.smm.method == "continuation":
            return (None,) * len(self.arm_robots)
        shared: dict[int, ArmGeometry | None] = {}
        for r in self.arm_robots:
            if id(r) not in shared:
                try:
                    shared[id(r)] = ArmGeometry.from_robot(r)
                except RobotModelError:
                    shared[id(r)] = None  # make_generator falls back (or raises, closed_form)
        return tuple(shared[id(r)] for r in self.arm_robots)

    @cached_property
    def arm_rotations(self) -> tuple[int, ...]:
        """The rotations about the approach axis each arm's targets may take (1 = none)."""
        return tuple(self.metric.free_rotation.of(label) for label in self.arm_targets)

    @property
    def arm_arm(self) -> bool:
        """Whether the arm–arm pairing applies (asked for, and more than one arm)."""
        return self.metric.arm_arm and len(self.arm_targets) > 1

    # ---- the task metric -----------------------------------------------------------------
    def evaluate(self, rho: np.ndarray, tasks: TaskSet, record: bool = False,
                 per_arm: bool = True) -> DesignEvaluation:
        """Generate → Filter → Criterion for every arm of design `rho` on the task set.

        Args:
            rho: Design (n_fields,) of the parameterization (the paper's x, y, z [m],
                pitch_deg, camber_deg).
            tasks: The target tuples: each arm reaches the frames (N, 4, 4) of its role
                (`arm_targets`: P by arm `metric.pepper_arm`, C by the other), world [m].
            record: Keep every arm's SMM in the result (for SMM caches).
            per_arm: Every arm on every pair (True). False computes an arm's SMM only on the
                pairs that every arm before it reaches, the least a pair's score needs: the
                pair values (success, pair_md, pair_m, compatible_fraction) and the paper's
                success rate are the same, the per-arm values (target_md, target_m,
                reachable, and best_q without arm–arm) of a pair an earlier arm misses are
                0 / False / NaN (not computed).

        Returns:
            The evaluation, per-arm arrays in arm order (column k = arm k at base k); a design
            whose shoulders collide scores 0 without computing any SMM. The Filter checks the
            moving links against the environment's obstacles and those the design's mount
            carries (`Parameterization.mount_obstacles`, e.g. the table top).

        Raises:
            ConfigError: When the task set lacks a role an arm reaches.
        """
        param, robot, labels = self.parameterization, self.robot_model, self.arm_targets
        robots, arm_arm, n_arms = self.arm_robots, self.arm_arm, len(self.arm_targets)
        ks = self.arm_rotations
        rho = param.as_rho(rho)
        arm_frames = tasks.per_arm(labels)
        n = len(tasks)
        bases = param.base_poses(rho)
        hashes = tuple(r.model_hash for r in robots)
        if not bool(shoulder_feasible(robot, rho, self.environment, param)):
            z = np.zeros(n)
            return DesignEvaluation(0.0, 0.0, 0.0, 0.0, 0.0, n, False, z, z.copy(),
                                    np.zeros((n, n_arms)), np.zeros((n, n_arms)),
                                    np.zeros((n, n_arms), bool),
                                    np.full((n, n_arms, 7), np.nan), bases, None, arm_arm,
                                    np.zeros(n, bool),
                                    np.zeros(n) if arm_arm else np.full(n, np.nan), 0.0,
                                    labels, hashes, per_arm, ks, np.full((n, n_arms), -1))
        settings = self.smm
        in_world = self.environment.filter_obstacles() + param.mount_obstacles(rho)
        smms, crit = [], []
        wanted = np.ones(n, dtype=bool)  # the pairs every arm so far reaches
        for arm_robot, geometry, base, targets, k in zip(robots, self.arm_geometries, bases,
                                                         arm_frames, ks, strict=True):
            world_to_base = np.linalg.inv(base)
            obstacles = [o.expressed_in(base) for o in in_world]
            generator = make_generator(arm_robot, settings.method, settings.step_deg, geometry,
                                       settings.continuation)
            sel = np.arange(n) if per_arm else np.flatnonzero(wanted)
            # k rotations of each selected target (rotation-major), metric.free_rotation
            smm = compute_smm_batch(arm_robot, world_to_base @ rotated_targets(targets[sel], k),
                                    settings.step_deg, settings.max_gap_rad, obstacles,
                                    generator=generator, mesh_decisions=settings.mesh_decisions)
            smms.append(smm if sel.size == n else smm.on_targets(
                (np.arange(k)[:, None] * n + sel).ravel(), k * n))
            crit.append(criteria_over_rotations(smms[-1], k))
            wanted &= crit[-1].reachable
        md = np.stack([c.target_md for c in crit], axis=1)
        m = np.stack([c.target_m for c in crit], axis=1)
        reach = np.stack([c.reachable for c in crit], axis=1)
        best = np.stack([c.best_q for c in crit], axis=1)
        rotation = np.where(reach, np.stack([c.rotation for c in crit], axis=1), -1)
        pair_md, pair_m = md.min(axis=1), m.min(axis=1)
        success: np.ndarray = np.asarray(reach.all(axis=1))
        paper_rate = float(success.mean()) if n else 0.0
        fraction = np.full(n, np.nan)
        if arm_arm and ks == (1, 1):
            pc = pair_compatibility((robots[0], robots[1]), bases, (smms[0], smms[1]), md, m,
                                    mesh_band=settings.arm_arm_mesh_band)
            success, fraction, pair_md, pair_m, best = (
                pc.pair_feasible, pc.compatible_fraction, pc.md_pair, pc.m_pair, pc.best_q)
            rotation = np.where(success[:, None], 0, -1).repeat(2, axis=1)
        elif arm_arm:  # each arm may take its own rotation
            rp = pair_over_rotations((robots[0], robots[1]), bases, (smms[0], smms[1]),
                                     (ks[0], ks[1]), [c.md for c in crit], [c.m for c in crit],
                                     mesh_band=settings.arm_arm_mesh_band)
            pc, rotation = rp.compatibility, rp.best_rotation
            success, fraction, pair_md, pair_m, best = (
                pc.pair_feasible, pc.compatible_fraction, pc.md_pair, pc.m_pair, pc.best_q)
        return DesignEvaluation(
            success_rate=float(success.mean()) if n else 0.0,
            md=float(pair_md.mean()) if n else 0.0, m=float(pair_m.mean()) if n else 0.0,
            tau_md=float(pair_md.sum()), tau_m=float(pair_m.sum()), n_targets=n,
            shoulders_feasible=True, pair_md=pair_md, pair_m=pair_m, target_md=md,
            target_m=m, reachable=reach, best_q=best, base_in_world=bases,
            smm=tuple(smms) if record else None, arm_arm=arm_arm, pair_feasible=success,
            compatible_fraction=fraction, paper_success_rate=paper_rate, arm_targets=labels,
            arm_model_hashes=hashes, per_arm=per_arm, arm_rotations=ks,
            best_rotation=rotation)

    def evaluate_in_batches(self, rho: np.ndarray, tasks: TaskSet,
                            batch_pairs: int = BATCH_PAIRS,
                            per_arm: bool = True) -> DesignEvaluation:
        """`evaluate` on a large task set, `batch_pairs` pairs at a time (no SMMs recorded):
        the same result (pairs are scored independently), about twice as fast on 1000 pairs
        as one batch, whose arrays outgrow the caches.

        Raises:
            ConfigError: For batch_pairs < 1.
        """
        if isinstance(batch_pairs, bool) or not isinstance(batch_pairs, int) or batch_pairs < 1:
            raise ConfigError(f"batch_pairs must be an integer >= 1, got {batch_pairs!r}")
        n = len(tasks)
        return concatenate([self.evaluate(rho, tasks.subset(np.arange(i, min(i + batch_pairs, n)),
                                                            tasks.attrs), per_arm=per_arm)
                            for i in range(0, max(1, n), batch_pairs)])

    def write_smm_cache(self, path: str | Path, evaluation: DesignEvaluation,
                        rho: np.ndarray) -> None:
        """Write the SMM cache (smm/cache.py layout) of `evaluation` (made with record=True,
        or of an infeasible design) of design `rho` in this model, atomically."""
        ev, robot, param = evaluation, self.robot_model, self.parameterization
        attrs = {"design": np.asarray(rho, dtype=float), "design_fields": list(param.fields),
                 "parameterization": param.name, "n_arms": int(len(ev.arm_targets)),
                 "step_deg": float(self.smm.step_deg),
                 "max_gap_rad": float(self.smm.max_gap_rad),
                 "robot_model_hash": robot.model_hash, "tool_offset": robot.tool_offset,
                 "robot_name": robot.name, "circular_joints": np.asarray(robot.circular, bool),
                 "n_targets": int(ev.n_targets), "success_rate": float(ev.success_rate),
                 "md": float(ev.md), "m": float(ev.m),
                 "shoulders_feasible": bool(ev.shoulders_feasible)}
        pairs: dict[str, np.ndarray] = {
            "md": ev.pair_md, "m": ev.pair_m,
            "success": np.asarray(np.asarray(ev.reachable, bool).all(axis=1))}
        hashes = ev.arm_model_hashes
        arms = [SmmCacheArm(reaches=reaches, base_in_world=ev.base_in_world[k],
                            target_md=ev.target_md[:, k], target_m=ev.target_m[:, k],
                            target_reachable=ev.reachable[:, k],
                            smm=ev.smm[k] if ev.smm is not None else None,
                            model_hash=hashes[k] if k < len(hashes) else None,
                            rotations=ev.arm_rotations[k] if ev.arm_rotations else 1,
                            best_rotation=(ev.best_rotation[:, k]
                                           if ev.best_rotation is not None else None))
                for k, reaches in enumerate(ev.arm_targets)]
        write_smm_cache(path, attrs, pairs, arms)
