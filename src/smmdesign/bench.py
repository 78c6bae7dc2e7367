"""Benchmark: `python -m smmdesign.bench [--quick] [--json] [--convergence]`.

Measures, in one process, the SMM throughput, one design evaluation of the paper's task on the
fast path, the same evaluation through a PyBullet reference path on the same samples (time and
agreement), their ratio, and one MMC-baseline design evaluation. Numbers are ratios against a
reference measured in the same run; nothing here is asserted in tests.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import pybullet as pb

from smmdesign.environment import Environment, HalfSpace, from_config
from smmdesign.environment.transforms import quaternion_xyzw
from smmdesign.metric import MetricSettings
from smmdesign.robot import ROBOTS, Robot, load_robot, load_xarm7
from smmdesign.robot.reference import PyBulletArm
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm import SMM, SmmSettings, compute_smm_batch
from smmdesign.smm.closed_form.ik import ArmGeometry
from smmdesign.smm.closed_form.ik_kernel import ik_kernel
from smmdesign.smm.continuation.tracer import trace_smm
from smmdesign.smm.filter.clearance import MOVING_LINKS
from smmdesign.study_model import StudyModel
from smmdesign.task import generate_taskset

PAPER_MD_DESIGN = np.array([0.3, 0.2, 0.5, 90.0, 25.0])
BENCH_SHELF = {"type": "mesh", "file": "pybullet_data:kiva_shelf/meshes/pod_lowres.stl",
               "rpy_deg": [90.0, 0.0, 0.0], "position": [-0.25, 0.0, 0.0]}  # behind the mount
TEST_SET_SEED = 987_654  # the bench's 1,000-pair test set (no study seed)


def _warm_median(model: StudyModel, tasks: Any, quick: bool) -> tuple[float, Any]:
    """Median seconds of the paper's MD design evaluated in `model` (after one warm-up call),
    and the evaluation."""
    model.evaluate(PAPER_MD_DESIGN, tasks)
    return _median_time(lambda: model.evaluate(PAPER_MD_DESIGN, tasks), 3 if quick else 7)


def _median_time(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    times, out = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times)), out


def _cpu() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _halfspace_box(arm: PyBulletArm, h: HalfSpace) -> None:
    """A 100 m x 100 m x 20 m box whose top face is the half-space's boundary plane."""
    z = h.normal
    x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    rot = np.column_stack([x, np.cross(z, x), z])
    arm.add_box(z * (h.offset - 10.0), np.array([50.0, 50.0, 10.0]), quaternion_xyzw(rot))


def pybullet_filter(robot: Robot, smm: SMM, halfspaces: list[HalfSpace]
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Feasibility and μ of every sample, one configuration at a time through PyBullet."""
    feasible = np.zeros(len(smm), dtype=bool)
    mu = np.zeros(len(smm))
    with PyBulletArm(robot) as arm:
        for h in halfspaces:
            _halfspace_box(arm, h)
        lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
        for k, q in enumerate(smm.q):
            mu[k] = arm.manipulability(q)
            if np.any(q < lo) or np.any(q > hi):
                continue
            if arm.self_clearance(q, robot.self_collision_pairs, distance=0.02) <= 0.0:
                continue
            feasible[k] = arm.obstacle_clearance(q, MOVING_LINKS, distance=0.02) > 0.0
    return feasible, mu


def _criteria(smm: SMM, feasible: np.ndarray, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = smm.n_targets
    t, w = smm.target[feasible], smm.arc_weight[feasible]
    length = np.bincount(t, w, n)
    md = np.where(length > 0, np.bincount(t, mu[feasible] * w, n) / np.maximum(length, 1e-300),
                  0.0)
    m = np.zeros(n)
    np.maximum.at(m, t, mu[feasible])
    return md, m


def smm_throughput(robot: Robot, n_targets: int, seed: int = 0) -> dict[str, float]:
    """IK candidates/s of the closed form and filtered configurations/s of the whole sweep."""
    rng = np.random.default_rng(seed)
    poses = robot.fk(robot.random_configurations(n_targets, rng))
    geom = ArmGeometry.from_robot(robot)
    flange = poses.copy()
    flange[:, :3, 3] -= poses[:, :3, :3] @ robot.tool_offset
    points = 20000
    fl = np.repeat(flange, points // n_targets + 1, axis=0)[:points]
    q7 = rng.uniform(-np.pi, np.pi, size=(fl.shape[0],))
    ik_kernel(fl[:10], q7[:10], geom.packed)
    t_ik, _ = _median_time(lambda: ik_kernel(fl, q7, geom.packed), 3)
    compute_smm_batch(robot, poses[:2])
    t_smm, smm = _median_time(lambda: compute_smm_batch(robot, poses, geometry=geom), 3)
    return {"smm_candidates_per_s": 8 * fl.shape[0] / t_ik, "configs_per_s": len(smm) / t_smm,
            "smm_batch_s": t_smm, "smm_batch_targets": n_targets,
            "smm_ms_per_target": 1e3 * t_smm / n_targets}


def continuation_speed(robot: Robot, n_targets: int, seed: int = 1) -> dict[str, float]:
    """Generate + Filter per target [ms]: continuation tracer and closed form on the same
    random reachable poses (FK of in-limit configurations) in the same run, how often their
    component counts agree, the tracer alone (Generate) on the xArm7 and the Panda, and
    Generate + Filter (self-collision; method auto = continuation) on the packaged Panda and
    iiwa7 with their default tool points."""
    rng = np.random.default_rng(seed)
    poses = robot.fk(robot.random_configurations(n_targets, rng))
    compute_smm_batch(robot, poses[:2], method="continuation")  # compile
    compute_smm_batch(robot, poses[:2], method="closed_form")
    t_cont, cont = _median_time(lambda: compute_smm_batch(robot, poses, method="continuation"), 3)
    t_cf, cf = _median_time(lambda: compute_smm_batch(robot, poses, method="closed_form"), 3)
    counts = [np.zeros(n_targets, dtype=int) for _ in range(2)]
    for smm, c in zip((cf, cont), counts, strict=True):
        np.maximum.at(c, smm.target, smm.component + 1)
    flange = robot.link_poses(robot.random_configurations(n_targets, rng))[:, 7]
    t_trace, _ = _median_time(lambda: trace_smm(robot.parent_to_joint, flange, 0.02), 3)
    out = {"continuation_ms_per_target": 1e3 * t_cont / n_targets,
           "closed_form_ms_per_target": 1e3 * t_cf / n_targets,
           "continuation_trace_ms_per_target": 1e3 * t_trace / n_targets,
           "continuation_targets": n_targets,
           "continuation_samples_per_target": len(cont) / n_targets,
           "continuation_component_counts_equal": float(np.mean(counts[0] == counts[1]))}
    for name in ("panda", "iiwa7"):
        t_arm, t_gen, samples = _packaged_arm_speed(name, n_targets, rng)
        out[f"continuation_ms_per_target_{name}"] = t_arm
        out[f"continuation_samples_per_target_{name}"] = samples
        if name == "panda":
            out["continuation_trace_ms_per_target_panda"] = t_gen
    return out


def _packaged_arm_speed(name: str, n_targets: int, rng: np.random.Generator
                        ) -> tuple[float, float, float]:
    """Generate + Filter and the tracer alone [ms per target], and samples per target, on
    the packaged arm `name` (default tool point) at FK poses of in-limit configurations."""
    arm = load_robot(name)
    q = arm.random_configurations(n_targets, rng)
    poses, flange = arm.fk(q), arm.link_poses(q)[:, 7]
    t_smm, smm = _median_time(lambda: compute_smm_batch(arm, poses), 3)
    t_gen, _ = _median_time(lambda: trace_smm(arm.parent_to_joint, flange, 0.02), 3)
    return 1e3 * t_smm / n_targets, 1e3 * t_gen / n_targets, len(smm) / n_targets


def run(quick: bool = False) -> dict[str, Any]:
    """All measurements as a dict (keys documented in docs/performance.md)."""
    import numba

    env = Environment()
    xarm = RobotSettings(name="xarm7", tool_offset=(0.0, 0.0, 0.172))
    model = StudyModel(robot=xarm, environment=env, smm=SmmSettings(),
                       metric=MetricSettings(arm_arm=False))  # the paper's model
    robot = model.robot_model
    tasks = generate_taskset(env.ridge, 20, seed=0)
    out: dict[str, Any] = {"cpu": _cpu(), "numpy": np.__version__, "numba": numba.__version__,
                           "pybullet_api": pb.getAPIVersion(), "threads": 1, "quick": quick}
    out.update(smm_throughput(robot, 40))
    out.update(continuation_speed(robot, 20 if quick else 100))
    model.evaluate(PAPER_MD_DESIGN, tasks)  # loads the robot and its closed form
    t_eval, ev = _median_time(lambda: model.evaluate(PAPER_MD_DESIGN, tasks, record=True),
                              3 if quick else 7)
    out["design_eval_s"] = t_eval
    out["design_eval_samples"] = int(sum(len(s) for s in ev.smm))
    # The same evaluation with the default tools and the arm-arm check (metric.arm_arm: true).
    paired = StudyModel(robot=RobotSettings(name="xarm7", tool_offset=xarm.tool_offset,
                                            tools=ROBOTS["xarm7"].default_tools()),
                        environment=env, smm=model.smm, metric=MetricSettings(arm_arm=True))
    t_pair, ev_pair = _warm_median(paired, tasks, quick)
    out["arm_arm_design_eval_s"] = t_pair
    out["arm_arm_over_design_eval"] = t_pair / t_eval
    out["arm_arm_success_rate"] = ev_pair.success_rate
    out["arm_arm_paper_success_rate"] = ev_pair.paper_success_rate
    # The same evaluation with the Kiva shelf's mesh standing behind the mount (obstacle).
    meshed = StudyModel(robot=xarm, environment=from_config({"obstacles": [BENCH_SHELF]}),
                        smm=model.smm, metric=model.metric)
    t_mesh, ev_mesh = _warm_median(meshed, tasks, quick)
    out["mesh_obstacle_design_eval_s"] = t_mesh
    out["mesh_obstacle_over_design_eval"] = t_mesh / t_eval
    out["mesh_obstacle_success_rate"] = ev_mesh.success_rate
    out["mesh_obstacle_triangles"] = int(meshed.environment.obstacles[0].mesh.triangles.shape[0])
    # A test set: 1,000 fresh pairs (a seed of their own) scored in the full model, pair
    # values only (as the optimizer's objective and a test-set score read them).
    test = generate_taskset(env.ridge, 1000, seed=TEST_SET_SEED)
    t_test, ev_test = _median_time(lambda: paired.evaluate(PAPER_MD_DESIGN, test, per_arm=False),
                                   1 if quick else 3)
    out["test_set_eval_s"] = t_test
    cpu = time.process_time()  # CPU time of this process: what one core spends on a busy machine
    paired.evaluate(PAPER_MD_DESIGN, test, per_arm=False)
    out["test_set_eval_cpu_s"] = time.process_time() - cpu
    out["test_set_success_rate"] = ev_test.success_rate
    # The Filter with capsules alone (smm.mesh_decisions: false): the mesh decisions' cost, and
    # the verdicts the PyBullet path (capsule shapes) reproduces.
    capsules = StudyModel(robot=xarm, environment=env,
                          smm=SmmSettings(mesh_decisions=False), metric=model.metric)
    capsules.evaluate(PAPER_MD_DESIGN, tasks)
    t_caps, ev = _median_time(lambda: capsules.evaluate(PAPER_MD_DESIGN, tasks, record=True),
                              3 if quick else 7)
    out["design_eval_capsules_s"] = t_caps
    out["mesh_decisions_over_capsules"] = t_eval / t_caps
    out.update(panda_arm_arm(env))
    # The PyBullet path: the same closed-form samples, then per-configuration PyBullet checks.
    from smmdesign.design import base_poses

    bases = base_poses(PAPER_MD_DESIGN)
    start = time.perf_counter()
    equal = True
    worst = 0.0
    checked = 0
    for arm, smm in enumerate(ev.smm):
        targets = np.arange(smm.n_targets)
        if quick:  # three reachable targets of each arm
            targets = np.flatnonzero(ev.reachable[:, arm])[:3]
            smm = _subset(smm, np.isin(smm.target, targets))
        checked += len(smm)
        halfspaces = [o.expressed_in(bases[arm]) for o in env.filter_obstacles()
                      if isinstance(o, HalfSpace)]
        feasible, mu = pybullet_filter(robot, smm, halfspaces)
        md, m = _criteria(smm, feasible, mu)
        equal &= bool(np.array_equal(feasible, smm.feasible))
        worst = max(worst, float(np.abs(md - ev.target_md[:, arm])[targets].max()),
                    float(np.abs(m - ev.target_m[:, arm])[targets].max()))
    t_pb = time.perf_counter() - start
    frac = checked / max(out["design_eval_samples"], 1)
    out["pybullet_checked_samples"] = checked
    out["pybullet_filter_s"] = t_pb / frac  # extrapolated to all samples in --quick
    out["pybullet_design_eval_s"] = out["pybullet_filter_s"] + t_eval  # + the shared sweep
    out["speedup_vs_pybullet"] = out["pybullet_design_eval_s"] / t_eval
    out["verdicts_equal"] = bool(equal and worst <= 1e-9)
    out["metrics_max_abs_diff"] = worst
    from smmdesign.optimize.baseline import mmc_design_score

    t_mmc, _ = _median_time(lambda: mmc_design_score(robot, PAPER_MD_DESIGN, tasks,
                                                      env), 1 if quick else 3)
    out["mmc_design_eval_s"] = t_mmc
    return out


PANDA_EXPERT = np.array([0.175, 0.35, 0.4, 0.0, 0.0])  # the dual-arm mount's expert design


def panda_arm_arm(env: Environment, n_pairs: int = 8) -> dict[str, float]:
    """Two Pandas (point tools) at the expert design with the arm–arm check, on the first
    n_pairs target pairs of the default training set (pairs 3 and 6 fit on the meshes):
    capsules alone and with the arm–arm mesh decisions (band 2 cm), one run each after a
    warm-up on one pair [s], and their success rates."""
    from smmdesign.task.settings import TaskSettings

    tasks = TaskSettings().generate(env.ridge, "train")
    some = tasks.subset(np.arange(n_pairs), tasks.attrs)
    out: dict[str, float] = {}
    for key, band in (("capsules", 0.0), ("meshes", 0.02)):
        model = StudyModel(robot=RobotSettings(name="panda"), environment=env,
                           smm=SmmSettings(arm_arm_mesh_band=band),
                           metric=MetricSettings(arm_arm=True))
        model.evaluate(PANDA_EXPERT, tasks.subset(np.arange(1), tasks.attrs))  # loads, compiles
        start = time.perf_counter()
        ev = model.evaluate(PANDA_EXPERT, some)
        out[f"panda_arm_arm_{key}_s"] = time.perf_counter() - start
        out[f"panda_arm_arm_{key}_success_rate"] = ev.success_rate
    return out


def _subset(smm: SMM, keep: np.ndarray) -> SMM:
    fields = ("q", "target", "branch", "component", "within_limits", "self_collision_free",
              "obstacle_free", "feasible", "mu", "arc_weight")
    return SMM(**{f: getattr(smm, f)[keep] for f in fields}, n_targets=smm.n_targets)


def convergence(n_targets: int = 50, seed: int = 0) -> list[dict[str, float]]:
    """MD of random targets against the sweep step and the refinement gap."""
    robot = load_xarm7(tool_offset=(0.0, 0.0, 0.172))
    rng = np.random.default_rng(seed)
    poses = robot.fk(robot.random_configurations(n_targets, rng))
    from smmdesign.metric import manipulability_density

    def md(step: float, gap: float) -> tuple[np.ndarray, float, int]:
        start = time.perf_counter()
        smm = compute_smm_batch(robot, poses, step, gap)
        return manipulability_density(smm), time.perf_counter() - start, len(smm)

    ref, _, _ = md(0.05, 0.005)
    rows = []
    for step, gap in [(2.0, 0.02), (1.0, 0.02), (0.5, 0.02), (0.25, 0.02), (0.1, 0.02),
                      (0.5, 0.2), (0.5, 0.1), (0.5, 0.05), (0.5, 0.01)]:
        value, seconds, n = md(step, gap)
        ok = ref > 0
        rel = np.abs(value[ok] - ref[ok]) / ref[ok]
        rows.append({"step_deg": step, "max_gap_rad": gap, "mean_rel_err": float(rel.mean()),
                     "max_rel_err": float(rel.max()), "samples_per_target": n / n_targets,
                     "seconds": seconds})
    return rows


def main(argv: list[str] | None = None) -> int:
    """Command line entry point."""
    p = argparse.ArgumentParser(prog="python -m smmdesign.bench", description=__doc__)
    p.add_argument("--quick", action="store_true", help="fewer repetitions, PyBullet on 3 pairs")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--convergence", action="store_true", help="MD against step and gap")
    args = p.parse_args(argv)
    result: Any = convergence() if args.convergence else run(args.quick)
    if args.json:
        print(json.dumps(result, indent=2, sort_keys=True))
    elif args.convergence:
        for row in result:
            print("  ".join(f"{k} {v:.4g}" for k, v in row.items()))
    else:
        for k, v in result.items():
            print(f"{k:28s} {v}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
