"""Arm–arm compatibility of the two feasible sets against PyBullet and a brute-force reference."""

import numpy as np
import pytest

from smmdesign.design import base_poses
from smmdesign.environment import Environment
from smmdesign.metric import (
    MetricSettings,
    manipulability_density,
    max_manipulability,
)
from smmdesign.robot import (
    ROBOTS,
    attach_tool,
    load_xarm7,
    simple_cutter,
    xarm_gripper,
)
from smmdesign.robot.reference import PyBulletArmPair
from smmdesign.smm import compute_smm_batch
from smmdesign.smm.pairing.arm_arm import capsules_in_world, pair_compatibility
from smmdesign.smm.pairing.arm_arm_kernel import pair_kernel
from smmdesign.smm.segment_distance import segment_distance
from smmdesign.task import generate_taskset

TIE = 1e-6  # pairs whose PyBullet distance is this close to contact may get either verdict
RHO = np.array([0.3, 0.2, 0.5, 90.0, 25.0])  # the paper's MD design: the arms work side by side


@pytest.fixture(scope="module")
def arms():
    bare = load_xarm7()
    return attach_tool(bare, xarm_gripper()), attach_tool(bare, simple_cutter())


def _brute(robots, bases, q0, q1):
    """c_ij by numpy over every capsule pair, (n0, n1) bool."""
    a0, b0 = capsules_in_world(robots[0], bases[0], q0)
    a1, b1 = capsules_in_world(robots[1], bases[1], q1)
    r = robots[0].capsules.radius[:, None] + robots[1].capsules.radius[None, :]
    return np.array([((segment_distance(a0[i][None, :, None], b0[i][None, :, None],
                                        a1[:, None], b1[:, None]) - r) > 0).all(axis=(1, 2))
                     for i in range(a0.shape[0])]).reshape(a0.shape[0], a1.shape[0])


def test_pair_verdicts_match_pybullet(arms):
    rng = np.random.default_rng(5)
    bases = np.stack(base_poses(RHO))
    q0 = arms[0].random_configurations(50, rng)
    q1 = arms[1].random_configurations(50, rng)
    a1, b1 = capsules_in_world(arms[1], bases[1], q1)
    r0, r1 = arms[0].capsules.radius, arms[1].capsules.radius
    fast = np.zeros((50, 50), dtype=bool)
    ones = np.ones(50)
    none = np.zeros((r0.size, r1.size), dtype=bool)
    for i in range(50):  # one arm-0 sample against the arm-1 set: t_count is row i of c_ij
        a0, b0 = capsules_in_world(arms[0], bases[0], q0[i:i + 1])
        _, t, _, t_count, *_ = pair_kernel(a0, b0, r0, ones[:1], ones[:1], a1, b1, r1, ones,
                                           ones, none, False, np.zeros(none.shape))
        fast[i] = t_count > 0.5
    with PyBulletArmPair(arms, bases) as ref:
        dist = np.array([[ref.clearance(x, y, distance=0.5) for y in q1] for x in q0])
    decided = np.abs(dist) > TIE
    assert decided.size >= 2000
    assert 0.1 < (dist > 0).mean() < 0.9  # both verdicts are well represented
    assert np.array_equal(fast[decided], (dist > 0)[decided])
    assert np.array_equal(_brute(arms, bases, q0, q1), fast)


def _kernel_matches_brute_force(arms, bases, q, w, mu) -> None:
    """The pair kernel's sums (weighted and counts) and best pair on sample sets q (two arms)
    equal brute force over every sample pair; no band, so every pair is decided."""
    a0, b0 = capsules_in_world(arms[0], bases[0], q[0])
    a1, b1 = capsules_in_world(arms[1], bases[1], q[1])
    none = np.zeros((a0.shape[1], a1.shape[1]), dtype=bool)
    s, t, sc, tc, best, bi, bj, _, und, _ = pair_kernel(
        a0, b0, arms[0].capsules.radius, w[0], mu[0], a1, b1, arms[1].capsules.radius, w[1],
        mu[1], none, False, np.zeros(none.shape))
    assert und.shape == (1, 3)  # no band: every sample pair decided
    c = _brute(arms, bases, q[0], q[1])
    assert 0.05 < c.mean() < 0.95
    assert np.allclose(s, c @ w[1], rtol=1e-12, atol=1e-12)
    assert np.allclose(t, w[0] @ c, rtol=1e-12, atol=1e-12)
    assert np.array_equal(sc, c.sum(1)) and np.array_equal(tc, c.sum(0))
    m = np.where(c, np.minimum(mu[0][:, None], mu[1][None]), -np.inf)
    assert best == m.max() and c[bi, bj] and min(mu[0][bi], mu[1][bj]) == best


def test_kernel_sums_match_brute_force_on_smooth_sets(arms):
    """Samples along smooth joint-space paths (like SMM curves): row/column sums and best pair."""
    rng = np.random.default_rng(1)  # a seed whose paths are partly compatible (about 20 %)
    bases = np.stack(base_poses(RHO))
    q = []
    for n in (150, 120):
        start = arms[0].random_configurations(1, rng)[0]
        q.append(start + np.cumsum(rng.normal(scale=0.03, size=(n, 7)), 0))
    w = [rng.random(len(x)) for x in q]
    mu = [rng.random(len(x)) for x in q]
    _kernel_matches_brute_force(arms, bases, q, w, mu)


@pytest.fixture(scope="module")
def coarse_smms(arms):
    env = Environment()
    tasks = generate_taskset(env.ridge, 4, seed=3)
    bases = np.stack(base_poses(RHO))
    out = []
    for arm, targets in ((0, tasks["P"]), (1, tasks["C"])):
        obstacles = [o.expressed_in(bases[arm]) for o in env.filter_obstacles()]
        out.append(compute_smm_batch(arms[arm], np.linalg.inv(bases[arm]) @ targets, 4.0, 0.2,
                                     obstacles))
    return bases, tuple(out)


def test_paired_criteria_against_brute_force(arms, coarse_smms):
    bases, smms = coarse_smms
    md = np.stack([manipulability_density(s) for s in smms], 1)
    m = np.stack([max_manipulability(s) for s in smms], 1)
    pc = pair_compatibility(arms, bases, smms, md, m)
    checked = 0
    for i in range(smms[0].n_targets):
        sel = [np.flatnonzero(s.feasible & (s.target == i)) for s in smms]
        if not all(x.size for x in sel):
            assert not pc.pair_feasible[i]
            continue
        c = _brute(arms, bases, smms[0].q[sel[0]], smms[1].q[sel[1]])
        w0, w1 = smms[0].arc_weight[sel[0]], smms[1].arc_weight[sel[1]]
        mu0, mu1 = smms[0].mu[sel[0]], smms[1].mu[sel[1]]
        assert pc.pair_feasible[i] == c.any()
        cw = c * np.outer(w0, w1)
        assert np.isclose(pc.compatible_fraction[i], cw.sum() / (w0.sum() * w1.sum()),
                          rtol=1e-10, atol=1e-15)
        if c.any():
            checked += 1
            md_arms = ((cw * mu0[:, None]).sum() / cw.sum(), (cw * mu1[None]).sum() / cw.sum())
            assert np.isclose(pc.md_pair[i], min(md_arms), rtol=1e-10)
            assert pc.m_pair[i] == np.where(c, np.minimum(mu0[:, None], mu1[None]), 0).max()
            q0, q1 = pc.best_q[i]
            assert _brute(arms, bases, q0[None], q1[None])[0, 0]
    assert checked >= 1 and not pc.compatible_fraction[pc.pair_feasible].min() == 1.0


def test_far_apart_arms_reduce_to_the_paper(arms, coarse_smms):
    bases, smms = coarse_smms
    far = bases.copy()
    far[1, 0, 3] += 10.0  # arm 1 and its targets 10 m away: no pair can touch
    moved = (smms[0], smms[1])
    md = np.stack([manipulability_density(s) for s in moved], 1)
    m = np.stack([max_manipulability(s) for s in moved], 1)
    pc = pair_compatibility(arms, far, moved, md, m)
    both = np.array([all((s.feasible & (s.target == i)).any() for s in moved)
                     for i in range(moved[0].n_targets)])
    assert both.any()
    assert np.array_equal(pc.pair_feasible, both)
    assert np.array_equal(pc.md_pair[both], md.min(1)[both])  # exactly the paper's values
    assert np.array_equal(pc.m_pair[both], m.min(1)[both])
    assert np.all(pc.compatible_fraction[both] == 1.0)


def test_evaluate_arm_arm_switch():
    from smmdesign.robot.settings import RobotSettings
    from smmdesign.smm import SmmSettings
    from smmdesign.study_model import StudyModel

    robot = load_xarm7(tool_offset=(0.0, 0.0, 0.172))
    env = Environment()
    tasks = generate_taskset(env.ridge, 4, seed=1)
    coarse = SmmSettings(2.0, 0.1)
    arm = RobotSettings(tool_offset=(0.0, 0.0, 0.172))
    paper = StudyModel(arm, env, coarse, MetricSettings(arm_arm=False)).evaluate(RHO, tasks)
    assert not paper.arm_arm and np.isnan(paper.compatible_fraction).all()
    assert np.array_equal(paper.pair_feasible, paper.reachable.all(1))
    on = StudyModel(RobotSettings(tool_offset=arm.tool_offset,
                                  tools=ROBOTS["xarm7"].default_tools()), env,
                    coarse, MetricSettings()).evaluate(RHO, tasks)
    assert paper.reachable.all(1).any()  # some pair succeeds in the paper model
    assert on.arm_arm and on.paper_success_rate >= on.success_rate
    assert np.all(on.pair_feasible <= on.reachable.all(1))
    # Every reported best_q of a successful pair is collision-free in PyBullet.
    arms = tuple(attach_tool(robot, tool) for tool in ROBOTS["xarm7"].default_tools().per_arm(0))
    with PyBulletArmPair(arms, on.base_in_world) as ref:
        for i in np.flatnonzero(on.pair_feasible):
            assert ref.clearance(*on.best_q[i], distance=0.5) > 0
    assert np.isnan(on.best_q[~on.pair_feasible]).all()
    with pytest.raises(Exception, match="arm_arm"):
        MetricSettings.from_config({"arm_arm": "yes"})


def test_best_only_search_finds_the_same_best_pair(arms, coarse_smms):
    bases, smms = coarse_smms
    md = np.stack([manipulability_density(s) for s in smms], 1)
    m = np.stack([max_manipulability(s) for s in smms], 1)
    full = pair_compatibility(arms, bases, smms, md, m)
    best = pair_compatibility(arms, bases, smms, md, m, best_only=True)
    assert np.array_equal(full.pair_feasible, best.pair_feasible)
    assert np.array_equal(full.m_pair, best.m_pair)
    assert best.node_pairs.sum() < full.node_pairs.sum()
    assert np.all(np.isnan(best.compatible_fraction))
    for i in np.flatnonzero(best.pair_feasible):  # its pair is compatible and attains M_pair
        q0, q1 = best.best_q[i]
        assert _brute(arms, bases, q0[None], q1[None])[0, 0]


def test_kernel_sums_match_brute_force_on_curves_with_ends(arms):
    """Sets made of several smooth paths one after another (as an SMM's curves, with jumps
    between them, one near each end so that the trees are deep and unbalanced): the nodes
    split at the jumps, the sums and the best pair stay those of brute force."""
    from smmdesign.smm.pairing.arm_arm_kernel import build_tree

    rng = np.random.default_rng(4)
    bases = np.stack(base_poses(RHO))
    q = []
    for arm, sizes in ((0, (3, 60, 50, 2)), (1, (70, 4, 45, 5, 1))):
        paths = [arms[arm].random_configurations(1, rng)[0]
                 + np.cumsum(rng.normal(scale=0.03, size=(n, 7)), 0) for n in sizes]
        q.append(np.concatenate(paths))
    w = [rng.random(len(x)) for x in q]
    mu = [rng.random(len(x)) for x in q]
    a0, b0 = capsules_in_world(arms[0], bases[0], q[0])
    node, *_, depth = build_tree(a0, b0, w[0], mu[0])
    assert node[node[0, 3], 1] in (3, 63, 113)  # the root splits at a curve end
    assert depth > int(np.ceil(np.log2(len(q[0]))))  # deeper than a balanced tree
    _kernel_matches_brute_force(arms, bases, q, w, mu)


def test_near_rigid_verdicts_against_brute_force(arms, coarse_smms):
    """touch_rigid on the near-rigid links (base, link 6, flange and tool), whose capsules
    move within a target's SMM: a 'dead' sample touches every sample of the other arm, an
    'apart' one clears those capsules in every one of them (numpy segment distances)."""
    from smmdesign.smm.pairing.arm_arm import RIGID_LINKS
    from smmdesign.smm.pairing.target_pairs_kernel import touch_rigid

    bases, smms = coarse_smms
    rigid = np.isin(arms[1].capsules.link, RIGID_LINKS)
    r0, r1 = arms[0].capsules.radius, arms[1].capsules.radius
    dead_seen = apart_seen = 0
    for i in range(smms[0].n_targets):
        sel = [np.flatnonzero(s.feasible & (s.target == i))[::3][:60] for s in smms]
        if not all(x.size for x in sel):
            continue
        a0, b0 = capsules_in_world(arms[0], bases[0], smms[0].q[sel[0]])
        for shift in (0.0, 0.5):  # arm 1 as it is, and moved away along -y (some apart)
            a1, b1 = capsules_in_world(arms[1], bases[1], smms[1].q[sel[1]])
            a1[..., 1] -= shift
            b1[..., 1] -= shift
            dead, apart = touch_rigid(a0, b0, r0, a1, b1, r1, rigid)
            gap = (segment_distance(a0[:, :, None, None], b0[:, :, None, None], a1[None, None],
                                    b1[None, None])
                   - (r0[None, :, None, None] + r1[None, None, None]))  # (n0, C0, n1, C1)
            assert (gap[dead] <= 0).any(axis=(1, 3)).all()  # touches each sample of arm 1
            assert (gap[apart][:, :, :, rigid] > 0).all()
            dead_seen, apart_seen = dead_seen + dead.sum(), apart_seen + apart.sum()
            assert np.abs(a1[:, rigid] - a1[:1, rigid]).max() > 1e-3  # link 6 moves
    assert dead_seen > 0 and apart_seen > 0


def test_capsule_ends_match_the_numpy_link_poses(arms):
    from smmdesign.smm.filter.clearance import capsules_in_base

    rng = np.random.default_rng(2)
    bases = np.stack(base_poses(RHO))
    for arm in (0, 1):
        q = arms[arm].random_configurations(200, rng)
        a, b = capsules_in_world(arms[arm], bases[arm], q)
        la, lb = capsules_in_base(arms[arm], arms[arm].link_poses(q))
        rot, pos = bases[arm][:3, :3], bases[arm][:3, 3]
        assert np.allclose(a, la @ rot.T + pos, rtol=0, atol=1e-12)
        assert np.allclose(b, lb @ rot.T + pos, rtol=0, atol=1e-12)


def test_sample_order_does_not_change_the_paired_values(arms, coarse_smms):
    """Samples not sorted by target (here shuffled) are grouped by target first: the same
    verdicts, MD_pair within summation order, M_pair exactly."""
    from dataclasses import fields, replace

    bases, smms = coarse_smms
    md = np.stack([manipulability_density(s) for s in smms], 1)
    m = np.stack([max_manipulability(s) for s in smms], 1)
    rng = np.random.default_rng(0)
    shuffled = []
    for s in smms:
        perm = rng.permutation(len(s))
        shuffled.append(replace(s, **{f.name: getattr(s, f.name)[perm] for f in fields(s)
                                      if f.name != "n_targets"}))
    a = pair_compatibility(arms, bases, smms, md, m)
    b = pair_compatibility(arms, bases, tuple(shuffled), md, m)
    assert a.pair_feasible.any()
    assert np.array_equal(a.pair_feasible, b.pair_feasible)
    assert np.array_equal(a.m_pair, b.m_pair)
    assert np.allclose(a.md_pair, b.md_pair, rtol=0, atol=1e-12)
    assert np.allclose(a.compatible_fraction, b.compatible_fraction, rtol=0, atol=1e-12)
