"""Filter stage: the fast paths (numpy and compiled) give PyBullet's verdicts."""

import numpy as np
import pytest

from smmdesign.environment import Box, HalfSpace
from smmdesign.robot.reference import PyBulletArm
from smmdesign.smm.filter.clearance import (
    MOVING_LINKS,
    obstacle_clearance,
    self_collision_clearance,
)
from smmdesign.smm.segment_distance import segment_distance

N = 2000
TIE = 1e-6  # clearances this close to contact may get either verdict


def test_self_collision_verdicts_match_pybullet(robot, filter_verdicts):
    rng = np.random.default_rng(2024)
    q = robot.random_configurations(N, rng)
    mine = self_collision_clearance(robot, robot.link_poses(q))
    err, within, fast, _, mu = filter_verdicts(robot, q)
    with PyBulletArm(robot) as ref:
        pairs = robot.self_collision_pairs
        theirs = np.array([ref.self_clearance(x, pairs, distance=1.0) for x in q])
    assert np.all(within)
    decided = np.abs(theirs) > TIE
    assert 0.02 < (theirs <= 0).mean() < 0.5  # the sample has both verdicts
    assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])
    assert np.array_equal((fast > 0)[decided], (theirs > 0)[decided])
    # PyBullet's capsule distances are exact: the numpy minimum agrees to 1e-9.
    assert np.abs(mine - theirs).max() < 1e-9
    assert err.max() < 1e-12 and np.allclose(mu, robot.manipulability(q), rtol=1e-10, atol=1e-15)


def test_obstacle_verdicts_match_pybullet(robot_tool, filter_verdicts):
    robot = robot_tool
    rng = np.random.default_rng(7)
    q = robot.random_configurations(N, rng)
    box = Box(np.array([0.35, 0.1, 0.3]), np.array([0.12, 0.2, 0.08]))
    floor = HalfSpace(np.array([0.0, 0.0, 1.0]), 0.05)  # z <= 0.05 is solid
    links = robot.link_poses(q)
    mine_box = obstacle_clearance(robot, links, [box])
    mine_floor = obstacle_clearance(robot, links, [floor])
    _, _, self_cl, hs_cl, _ = filter_verdicts(robot, q, [floor])
    with PyBulletArm(robot) as ref:
        ref.add_box(box.center, box.half_extents)
        theirs_box = np.array([ref.obstacle_clearance(x, MOVING_LINKS, distance=1.0) for x in q])
    with PyBulletArm(robot) as ref:
        ref.add_box(np.array([0.0, 0.0, 0.05 - 5.0]), np.array([20.0, 20.0, 5.0]))
        theirs_floor = np.array([ref.obstacle_clearance(x, MOVING_LINKS, distance=1.0)
                                 for x in q])
    for mine, theirs in ((mine_box, theirs_box), (mine_floor, theirs_floor)):
        decided = np.abs(theirs) > TIE
        assert 0.02 < (theirs <= 0).mean() < 0.98
        assert np.array_equal((mine > 0)[decided], (theirs > 0)[decided])
        apart = theirs > TIE
        assert np.abs(mine - theirs)[apart].max() < 1e-6
    checked = self_cl > 0  # the compiled half-space stage runs where self-collision passed
    decided = np.abs(theirs_floor) > TIE
    assert np.array_equal((hs_cl > 0)[checked & decided], (theirs_floor > 0)[checked & decided])


def test_segment_distance_against_dense_sampling(sampled_segment_distance):
    rng = np.random.default_rng(3)
    p1, q1, p2, q2 = (rng.normal(size=(300, 3)) * 0.2 for _ in range(4))
    q2[:20] = p2[:20]  # degenerate (point) segments
    q1[20:40] = p1[20:40] + 0.5 * (q2[20:40] - p2[20:40])  # parallel segments
    brute = sampled_segment_distance(p1, q1, p2, q2, n=801)  # min over 801 x 801 sample pairs
    exact = segment_distance(p1, q1, p2, q2)
    step = np.maximum(np.linalg.norm(q1 - p1, axis=1), np.linalg.norm(q2 - p2, axis=1)) / 800
    assert np.all(exact <= brute + 1e-12)
    assert np.all(brute - exact <= step + 1e-12)


@pytest.mark.parametrize("n", [1, 7])
def test_kernel_and_numpy_agree_on_stage_masks(robot_tool, n, filter_verdicts):
    rng = np.random.default_rng(n)
    q = robot_tool.random_configurations(200 * n, rng)
    q[::5, 3] = 4.2  # some out of limits
    err, within, self_cl, _, mu = filter_verdicts(robot_tool, q)
    assert np.array_equal(within, robot_tool.within_limits(q))
    mine = self_collision_clearance(robot_tool, robot_tool.link_poses(q))
    assert np.array_equal(self_cl[within] > 0, mine[within] > 0)
    assert np.all(np.isnan(self_cl[~within])) and np.all(mu[~within] == 0.0)
    assert np.allclose(mu[within], robot_tool.manipulability(q[within]), rtol=1e-10,
                       atol=1e-15)


def test_kernel_manipulability_at_singularities_is_finite(robot, filter_verdicts):
    sing = np.zeros((3, 7))  # q2 = 0 aligns axes 1 and 3; q4 = 0 stretches the elbow
    sing[1, 3] = np.arctan2(0.0525, 0.3425)
    sing[2, 1] = 0.3
    _, within, _, _, mu = filter_verdicts(robot, sing)
    assert np.all(within) and np.all(np.isfinite(mu)) and np.all(mu >= 0) and mu[0] < 1e-6
    assert np.allclose(mu, robot.manipulability(sing), rtol=1e-10, atol=1e-8)
