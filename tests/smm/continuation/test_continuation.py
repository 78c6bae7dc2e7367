"""Continuation tracer: generic-chain kinematics, agreement with the xArm7 closed form."""

import dataclasses

import numpy as np
import pytest
from scipy.spatial import cKDTree

from smmdesign.environment import Environment, Ridge
from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.metric import MetricSettings, manipulability_density
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm import Backend, SmmSettings, compute_smm, compute_smm_batch, select_backend
from smmdesign.smm.angles import angle_diff
from smmdesign.smm.continuation.chain_kernel import fk_jacobian
from smmdesign.smm.continuation.curve_kernel import S_BRANCH_POINTS, S_OPEN
from smmdesign.smm.continuation.tracer import ContinuationSettings, trace_smm
from smmdesign.smm.generate import (
    ClosedFormGenerator,
    ContinuationGenerator,
    closed_form_applies,
    make_generator,
)
from smmdesign.study_model import StudyModel
from smmdesign.task import generate_taskset

TWO_PI = 2 * np.pi
MAX_GAP = 0.02


def _generic_chain(robot):
    """The xArm7 with tilted joint frames and offsets: no intersecting axes, no closed form."""
    rng = np.random.default_rng(3)
    frames = robot.parent_to_joint.copy()
    for i in range(1, 7):
        a, b = rng.normal(0.0, 0.15, 2)
        ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
        tilt = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]]) @ np.array(
            [[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
        frames[i, :3, :3] = frames[i, :3, :3] @ tilt
        frames[i, :3, 3] += rng.normal(0.0, 0.02, 3)
    return dataclasses.replace(robot, parent_to_joint=frames)


def test_chain_kernel_matches_robot_model(robot, rng):
    """Compiled FK and Jacobian of the flange equal Robot.link_poses / Robot.jacobian (no tool
    offset) to rounding, on the xArm7 and on a generic chain."""
    for arm in (robot, _generic_chain(robot)):
        q = rng.uniform(-np.pi, np.pi, (40, 7))
        links, jac_ref = arm.link_poses(q), arm.jacobian(q)
        rot, pos, jac, ws = np.empty((3, 3)), np.empty(3), np.empty((6, 7)), np.empty((7, 6))
        for k in range(q.shape[0]):
            fk_jacobian(arm.parent_to_joint, q[k], rot, pos, jac, ws)
            assert np.abs(rot - links[k, 7, :3, :3]).max() < 1e-13
            assert np.abs(pos - links[k, 7, :3, 3]).max() < 1e-13
            assert np.abs(jac - jac_ref[k]).max() < 1e-13


class _Generated:
    """A Generator that returns the samples generated once by `method` (so a test can check
    them before compute_smm_batch's Filter and reuse them)."""

    name = "fixed"

    def __init__(self, arm, poses: np.ndarray, method: str) -> None:
        flange = poses.copy()
        flange[:, :3, 3] -= poses[:, :3, :3] @ arm.tool_offset
        self.samples = make_generator(arm, method).generate(flange, MAX_GAP,
                                                            select_backend("numba"))

    def generate(self, flange_in_base: np.ndarray, max_gap_rad: float, backend: Backend):
        return self.samples


def _pose_error(arm, q: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """Max-abs pose-matrix error of FK(q) against poses, in chunks (bounded memory)."""
    return np.concatenate([np.abs(arm.fk(q[i:i + 20000]) - poses[i:i + 20000]).max(axis=(1, 2))
                           for i in range(0, len(q), 20000)])


def _nearest(a: np.ndarray, ta: np.ndarray, b: np.ndarray, tb: np.ndarray) -> np.ndarray:
    """For each sample (a, target ta), max-norm distance (angles mod 2π) to the nearest sample
    of b of the same target (tb); the target is an 8th coordinate 10 apart (never nearest)."""
    box = np.r_[np.full(7, TWO_PI), 1e9]
    tree = cKDTree(np.c_[np.mod(b, TWO_PI), 10.0 * tb], boxsize=box)
    query = np.c_[np.mod(a, TWO_PI), 10.0 * ta]
    return tree.query(query, p=np.inf, distance_upper_bound=0.1)[0]  # inf beyond 0.1


def _agreement(arm, poses: np.ndarray) -> np.ndarray:
    """Per pose (n, 3) bool: samples mutually within 0.03 rad, component counts equal, MD
    within 0.5 %; asserts the per-sample properties (pose to 1e-9, spacing <= max_gap)."""
    n = poses.shape[0]
    cf = compute_smm_batch(arm, poses, max_gap_rad=MAX_GAP, method="closed_form")
    linked = _Generated(arm, poses, "continuation")
    # Every traced sample, before the Filter's guard drops any that miss their pose.
    assert _pose_error(arm, linked.samples.q, poses[linked.samples.target]).max() < 1e-9
    tr = compute_smm_batch(arm, poses, max_gap_rad=MAX_GAP, generator=linked)
    assert len(tr) == len(linked.samples.q)
    # Consecutive traced samples of a curve are at most max_gap apart.
    same = (tr.target[1:] == tr.target[:-1]) & (tr.branch[1:] == tr.branch[:-1])
    assert np.abs(angle_diff(tr.q[1:], tr.q[:-1])).max(axis=1)[same].max() <= MAX_GAP
    worst = np.zeros(n)
    np.maximum.at(worst, cf.target, _nearest(cf.q, cf.target, tr.q, tr.target))
    np.maximum.at(worst, tr.target, _nearest(tr.q, tr.target, cf.q, cf.target))
    counts = [np.zeros(n, dtype=int) for _ in range(2)]
    for smm, c in zip((cf, tr), counts, strict=True):
        np.maximum.at(c, smm.target, smm.component + 1)
    assert np.all(counts[0] > 0) and np.all(counts[1] > 0)  # every pose is reachable
    md_cf, md_tr = manipulability_density(cf), manipulability_density(tr)
    md_close = (np.abs(md_tr - md_cf) <= 0.005 * md_cf) | ((md_cf == 0) & (md_tr == 0))
    return np.stack([worst <= 0.03, counts[0] == counts[1], md_close], axis=1)


@pytest.mark.slow  # the 300-pose proof
def test_continuation_agrees_with_closed_form(robot_tool):
    """300 random reachable poses (FK of in-limit configurations) of the xArm7, in 3 batches
    (bounded memory).

    Tolerances: every closed-form sample within 0.03 rad (max-norm, mod 2π) of a
    traced sample and vice versa on >= 99 % of the poses; component counts equal on >= 99 %;
    MD (same Filter and Criterion) within 0.5 % on >= 99 %; every traced sample reproduces its
    pose to 1e-9 (max-abs over the 3x4 pose matrix).
    """
    q = robot_tool.random_configurations(300, np.random.default_rng(2026))
    poses = robot_tool.fk(q)
    ok = np.concatenate([_agreement(robot_tool, poses[i:i + 100]) for i in (0, 100, 200)])
    assert np.all(ok.mean(axis=0) >= 0.99)


def test_continuation_on_a_generic_chain(robot):
    """A chain without the closed-form structure: auto picks continuation; samples reproduce
    their poses to 1e-9 and the generating configuration of each of 60 random poses lies
    within 0.03 rad (max-norm, mod 2π) of a sample."""
    arm = _generic_chain(robot)
    assert not closed_form_applies(arm) and closed_form_applies(robot)
    q = arm.random_configurations(60, np.random.default_rng(11))
    poses = arm.fk(q)
    linked = _Generated(arm, poses, "auto")
    assert _pose_error(arm, linked.samples.q, poses[linked.samples.target]).max() < 1e-9
    smm = compute_smm_batch(arm, poses, max_gap_rad=MAX_GAP, generator=linked)
    assert _nearest(q, np.arange(60), smm.q, smm.target).max() <= 0.03
    # an in-limit sample stands for at most half of each of its two edges (each <= MAX_GAP in
    # max-norm); a sample outside the limits next to a limit crossing also takes the outside
    # piece of the crossed edge (the crossing sample stands for in-limit length only)
    w, inside = smm.arc_weight, smm.within_limits
    assert np.all(w >= 0) and np.all(w[inside] <= MAX_GAP * np.sqrt(7))
    assert np.all(w <= 1.5 * MAX_GAP * np.sqrt(7))


def test_method_dispatch_and_settings(robot):
    assert isinstance(make_generator(robot), ClosedFormGenerator)
    assert isinstance(make_generator(robot, "continuation"), ContinuationGenerator)
    with pytest.raises(RobotModelError):
        make_generator(_generic_chain(robot), "closed_form")
    with pytest.raises(ConfigError, match="smm.method"):
        make_generator(robot, "newton")
    with pytest.raises(ConfigError, match="smm.method"):
        SmmSettings(method="newton")
    pose = robot.fk(np.array([0.1, 0.4, -0.2, 1.2, 0.3, 0.9, -0.5]))
    one = compute_smm(robot, pose, method="continuation")
    ref = compute_smm(robot, pose, method="continuation", backend="numpy")
    assert one.n_targets == 1 and len(one) > 100 and one.component.max() >= 0
    assert np.array_equal(one.q, ref.q) and np.array_equal(one.feasible, ref.feasible)
    far = np.eye(4)
    far[0, 3] = 0.9  # beyond the flange's reach bound (0.82 m from joint 1's origin)
    res = trace_smm(robot.parent_to_joint, np.stack([far, robot.link_poses(np.zeros(7))[7]]),
                    MAX_GAP)
    assert np.array_equal(np.unique(res.target), [1]) and res.stats[0, 0] == 0
    assert len(compute_smm(robot, far, method="closed_form")) == 0
    smm = SmmSettings.from_config({"step_deg": 1.0, "method": "continuation",
                                   "continuation": {"seeds_per_round": 8}})
    assert smm.method == "continuation" and smm.continuation.seeds_per_round == 8
    assert SmmSettings.from_config({}) == SmmSettings()
    s = ContinuationSettings.from_config({"seeds_per_round": 8, "patience": 2})
    assert s.seeds_per_round == 8 and s.seeds().shape == (s.max_rounds, 8, 7)
    with pytest.raises(ConfigError, match="seeds_per_round"):
        ContinuationSettings.from_config({"seeds_per_round": 0})
    with pytest.raises(ConfigError, match="unknown"):
        ContinuationSettings.from_config({"seeds": 3})
    with pytest.raises(ConfigError, match="newton_tol"):
        ContinuationSettings(newton_tol=1e-3)


# Configurations where the xArm7's Jacobian has rank 5 (σ6 ≈ 1e-15, σ5 > 0.09; found by
# minimising σ6 with Nelder-Mead): the SMM of their pose crosses itself there (a branch point).
RANK_5 = np.array([
    [0.9103811180828971, -1.639353900645058, -2.986352997843839, -3.4754905661255755,
     1.5707963267948437, 2.603705872088731, 0.6236746273710511],
    [1.2223508647310433, 0.7399070579966106, 1.1676924423996287, -0.3998293493570717,
     -3.141592653589385, 1.1085230409294413, 0.1989569672704633],
    [2.0278171268299685, 1.5721284218602198, -1.5933664630129336, 2.7417633042327294,
     -3.1415926535897656, -0.9436240934196355, -1.787161326350886]])


def test_branch_points_are_detected_and_traced_through(robot):
    """At poses whose SMM passes through a rank-5 configuration, the tracer reports branch
    points, samples next to the singular configuration (within 0.03 rad), covers every
    closed-form sample within 0.03 rad, and joins the curves crossing there into one
    component (so at most as many components as the closed form, which cannot see crossings)."""
    sv = np.linalg.svd(robot.jacobian(RANK_5), compute_uv=False)
    assert np.all(sv[:, 5] < 1e-12) and np.all(sv[:, 4] > 0.05)
    flange = robot.link_poses(RANK_5)[:, 7]
    res = trace_smm(robot.parent_to_joint, flange, MAX_GAP)
    assert np.all(res.stats[:, S_BRANCH_POINTS] >= 1)
    assert np.all(res.stats[:, S_OPEN] == 0)
    poses = robot.fk(RANK_5)
    cf = compute_smm_batch(robot, poses, max_gap_rad=MAX_GAP, method="closed_form")
    linked = _Generated(robot, poses, "continuation")
    assert _pose_error(robot, linked.samples.q, poses[linked.samples.target]).max() < 1e-9
    tr = compute_smm_batch(robot, poses, max_gap_rad=MAX_GAP, generator=linked)
    assert _nearest(RANK_5, np.arange(3), tr.q, tr.target).max() <= 0.03
    assert _nearest(cf.q, cf.target, tr.q, tr.target).max() <= 0.03
    counts = [np.zeros(3, dtype=int) for _ in range(2)]
    for smm, c in zip((cf, tr), counts, strict=True):
        np.maximum.at(c, smm.target, smm.component + 1)
    assert np.all(counts[1] >= 1) and np.all(counts[1] <= counts[0])


def test_design_evaluation_by_continuation():
    """The metric's batched design path takes the method: on the paper's MD design, the
    continuation SMMs give the closed form's reachability and MD (within 0.5 %, as above) and
    M (within 1 %: a maximum over samples depends on where they fall)."""
    env = Environment()
    tasks = generate_taskset(Ridge(), 6, seed=11)
    rho = np.array([0.3, 0.2, 0.5, 90.0, 25.0])
    arm = RobotSettings(tool_offset=(0.01, -0.02, 0.12))  # the robot_tool fixture's arm
    ev = {m: StudyModel(arm, env, SmmSettings(method=m), MetricSettings(arm_arm=False)
                        ).evaluate(rho, tasks) for m in ("closed_form", "continuation")}
    cf, tr = ev["closed_form"], ev["continuation"]
    assert cf.reachable.sum() >= 6 and np.array_equal(cf.reachable, tr.reachable)
    assert np.allclose(tr.target_md, cf.target_md, rtol=5e-3, atol=0.0)
    assert np.allclose(tr.target_m, cf.target_m, rtol=1e-2, atol=0.0)
