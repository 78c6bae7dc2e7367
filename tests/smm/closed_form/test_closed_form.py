"""Self-motion manifolds: exactness, coverage against random configurations, arc length."""

import warnings

import numpy as np
import pytest

from smmdesign.errors import SmmDesignError
from smmdesign.smm import compute_smm, compute_smm_batch
from smmdesign.smm.angles import angle_diff
from smmdesign.smm.closed_form.ik import ArmGeometry, ik_fixed_q7

MAX_GAP = 0.02


def test_closed_form_reproduces_poses(robot_tool, rng):
    geom = ArmGeometry.from_robot(robot_tool)
    q = robot_tool.random_configurations(500, rng)
    flange = robot_tool.link_poses(q)[:, 7]
    sol, valid = ik_fixed_q7(geom, flange, q[:, 6])
    err = np.abs(robot_tool.link_poses(sol)[..., 7, :, :] - flange[:, None]).max(axis=(-1, -2))
    assert np.all(err[valid] < 1e-12)
    # The generating configuration is one of the (up to 8) roots.
    dist = np.where(valid, np.abs(angle_diff(sol, q[:, None])).max(-1), np.inf)
    assert dist.min(axis=1).max() < 1e-8


def test_every_sample_reproduces_its_pose(robot_tool, rng):
    q = robot_tool.random_configurations(60, rng)
    poses = robot_tool.fk(q)
    smm = compute_smm_batch(robot_tool, poses)
    assert len(smm) > 0 and smm.n_targets == 60
    assert _pose_error(robot_tool, smm.q, poses[smm.target]).max() < 1e-9


def _pose_error(robot, q: np.ndarray, poses: np.ndarray, chunk: int = 20000) -> np.ndarray:
    """Largest entry of |FK(q) - pose| per sample, (K,), in chunks of FK (~1.5 kB a sample)."""
    return np.concatenate([np.abs(robot.fk(q[k:k + chunk]) - poses[k:k + chunk]).max(axis=(1, 2))
                           for k in range(0, q.shape[0], chunk)])


def test_smm_covers_random_configurations(robot, rng):
    """For every q within limits, the SMM of FK(q) has a sample within max_gap of q (mod 2π)."""
    q = robot.random_configurations(500, rng)
    nearest = np.full(500, np.inf)
    for part in np.array_split(np.arange(500), 5):  # 100 targets a call: ~0.4 M samples each
        smm = compute_smm_batch(robot, robot.fk(q[part]), step_deg=0.5, max_gap_rad=MAX_GAP)
        dist = np.abs(angle_diff(smm.q, q[part[smm.target]])).max(axis=1)
        np.minimum.at(nearest, part[smm.target], dist)
    assert nearest.max() <= MAX_GAP


_KEEP = np.array([[j for j in range(7) if j != i] for i in range(7)])  # (7, 6): drop column i


def _null_direction(jac: np.ndarray) -> np.ndarray:
    """Unit null vector of 6 x 7 Jacobians (n, 6, 7) -> (n, 7): the signed 6 x 6 minors."""
    v = np.linalg.det(np.swapaxes(jac[..., _KEEP], -2, -3)) * (-1.0) ** np.arange(7)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _continuation_lengths(robot, q0: np.ndarray, h: float = 0.004, max_steps: int = 10000):
    """Independent numerical null-space continuation from each q0 until the curve closes.

    Two fronts per curve leave q0 in opposite directions in steps of h [rad]: a midpoint
    predictor along the null space, then three Newton steps (least-norm, J^T (J J^T)^-1 e) back
    onto the pose. The length [rad] is the sum of both fronts' steps plus the chord between them
    when they meet (within 2h; each moves <= h a step, so they have not crossed yet). At this h
    the lengths agree with h / 2 to 3e-7 (relative).
    """
    n = q0.shape[0]
    pose0 = np.concatenate([robot.fk(q0)] * 2)  # rows i and n + i: the two fronts of curve i
    tangent0 = _null_direction(robot.jacobian(q0))
    q, tangent = np.concatenate([q0, q0]), np.concatenate([tangent0, -tangent0])
    length = np.zeros(n)
    done = np.zeros(n, dtype=bool)
    for _ in range(max_steps):
        curves = np.flatnonzero(~done)
        if not curves.size:
            break
        rows = np.concatenate([curves, n + curves])
        qa, t0, tgt = q[rows], tangent[rows], pose0[rows]
        # Midpoint predictor along the null space, keeping the direction consistent.
        t_mid = _null_direction(robot.jacobian(qa + 0.5 * h * t0))
        t_mid *= np.sign(np.einsum("ni,ni->n", t_mid, t0))[:, None]
        qn = qa + h * t_mid
        for _ in range(3):  # Newton corrector back onto the pose
            links = robot.link_poses(qn)
            tp, jac = robot.tool_pose(links), robot.jacobian_from_links(links)
            dp = tgt[:, :3, 3] - tp[:, :3, 3]
            rerr = tgt[:, :3, :3] @ np.swapaxes(tp[:, :3, :3], 1, 2)
            dw = 0.5 * np.stack([rerr[:, 2, 1] - rerr[:, 1, 2], rerr[:, 0, 2] - rerr[:, 2, 0],
                                 rerr[:, 1, 0] - rerr[:, 0, 1]], axis=1)
            e = np.concatenate([dp, dw], axis=1)[..., None]  # (rows, 6, 1)
            qn = qn + (np.swapaxes(jac, 1, 2)
                       @ np.linalg.solve(jac @ np.swapaxes(jac, 1, 2), e))[..., 0]
        t_new = _null_direction(robot.jacobian(qn))
        t_new *= np.sign(np.einsum("ni,ni->n", t_new, t_mid))[:, None]
        step = np.linalg.norm(angle_diff(qn, qa), axis=1)
        length[curves] += step[:curves.size] + step[curves.size:]
        q[rows], tangent[rows] = qn, t_new
        gap = np.linalg.norm(angle_diff(qn[:curves.size], qn[curves.size:]), axis=1)
        closed = (length[curves] > 40 * h) & (gap <= 2 * h)
        length[curves[closed]] += gap[closed]
        done[curves[closed]] = True
    return length, done


def test_component_length_matches_numerical_continuation(robot):
    rng = np.random.default_rng(7)
    q = robot.random_configurations(40, rng)
    mu = robot.manipulability(q)
    q = q[mu > 0.02][:16]  # well-conditioned starting points
    smm = compute_smm_batch(robot, robot.fk(q), step_deg=0.5, max_gap_rad=MAX_GAP)
    length, closed = _continuation_lengths(robot, q)
    assert closed.all()
    for i in range(q.shape[0]):
        mine = smm.of_target(i)
        k = np.abs(angle_diff(mine.q, q[i])).max(axis=1).argmin()
        comp = mine.component == mine.component[k]
        assert mine.arc_weight[comp].sum() == pytest.approx(length[i], rel=0.01)


def test_unreachable_and_bad_poses_give_empty_results(robot):
    far = np.eye(4)
    far[:3, 3] = (2.0, 0.0, 0.3)
    nan = np.full((4, 4), np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        smm = compute_smm_batch(robot, np.stack([far, nan]))
    assert len(smm) == 0 and smm.n_targets == 2
    single = compute_smm(robot, far)
    assert single.q.shape == (0, 7) and single.mu.shape == (0,)


def test_arguments_are_validated(robot):
    with pytest.raises(SmmDesignError, match="step_deg"):
        compute_smm(robot, np.eye(4), step_deg=0.0)
    with pytest.raises(SmmDesignError, match="max_gap_rad"):
        compute_smm(robot, np.eye(4), max_gap_rad=-1.0)
    with pytest.raises(SmmDesignError, match="pose_in_base"):
        compute_smm(robot, np.eye(3))


def test_masks_are_consistent(robot, rng):
    q = robot.random_configurations(20, rng)
    smm = compute_smm_batch(robot, robot.fk(q))
    assert np.array_equal(smm.within_limits, robot.within_limits(smm.q))
    assert not np.any(smm.self_collision_free & ~smm.within_limits)
    assert np.array_equal(smm.feasible, smm.within_limits & smm.self_collision_free
                          & smm.obstacle_free)
    assert np.all(smm.arc_weight >= 0) and np.all(np.isfinite(smm.mu))
    w = smm.within_limits
    assert np.allclose(smm.mu[w], robot.manipulability(smm.q[w]), rtol=1e-10, atol=1e-14)
    assert np.all(smm.mu[~w] == 0.0)


def test_compiled_and_numpy_backends_agree(robot_tool):
    from smmdesign.environment import Box, ground

    rng = np.random.default_rng(99)
    q = robot_tool.random_configurations(8, rng)
    obstacles = [ground().expressed_in(np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.2],
                                                 [0, 0, 0, 1]])),
                 Box(np.array([0.3, 0.0, 0.1]), np.array([0.1, 0.1, 0.1]))]
    fast = compute_smm_batch(robot_tool, robot_tool.fk(q), 1.0, 0.05, obstacles, backend="numba")
    ref = compute_smm_batch(robot_tool, robot_tool.fk(q), 1.0, 0.05, obstacles, backend="numpy")
    assert len(fast) == len(ref) > 0
    assert np.abs(angle_diff(fast.q, ref.q)).max() < 1e-9
    for name in ("target", "branch", "component", "within_limits", "self_collision_free",
                 "obstacle_free", "feasible"):
        assert np.array_equal(getattr(fast, name), getattr(ref, name)), name
    assert np.allclose(fast.mu, ref.mu, rtol=1e-9, atol=1e-14)
    assert np.allclose(fast.arc_weight, ref.arc_weight, rtol=1e-9, atol=1e-12)
    assert 0 < fast.feasible.sum() < len(fast)


def test_no_targets_give_an_empty_manifold(robot):
    smm = compute_smm_batch(robot, np.zeros((0, 4, 4)))
    assert len(smm) == 0 and smm.n_targets == 0 and smm.q.shape == (0, 7)


def test_compiled_sweep_gives_the_breadth_first_samples(robot_tool):
    """The one-kernel depth-first sweep splits exactly the intervals the reference splits."""
    from smmdesign.smm.backend import select_backend
    from smmdesign.smm.closed_form.sweep import breadth_first_sweep

    rng = np.random.default_rng(5)
    flange = robot_tool.link_poses(robot_tool.random_configurations(30, rng))[:, 7].copy()
    flange[::6, 0, 3] += 0.8  # some unreachable targets
    geom = ArmGeometry.from_robot(robot_tool)
    for step, gap in ((0.5, 0.02), (3.0, 0.1)):
        compiled = select_backend("numba")
        fast = compiled.sweep(geom, flange, step, gap)
        ref = breadth_first_sweep(geom, flange, step, gap, compiled.ik_margin)
        assert len(fast[0]) == len(ref[0]) > 30 * 360 / step
        for a, b in zip(fast, ref, strict=True):
            assert np.array_equal(a, b)


def test_sweep_linked_target_by_target_gives_the_linked_sweep(robot_tool):
    """The one-kernel sweep and linking per target gives link_kernel's nodes of the whole
    sweep bit for bit (a coarse grid with a fine gap grows its stores)."""
    from smmdesign.smm.backend import select_backend
    from smmdesign.smm.closed_form.link_kernel import link_kernel

    rng = np.random.default_rng(8)
    flange = robot_tool.link_poses(robot_tool.random_configurations(30, rng))[:, 7].copy()
    flange[::5, 0, 3] += 0.8  # some unreachable targets
    geom = ArmGeometry.from_robot(robot_tool)
    compiled = select_backend("numba")
    for step, gap in ((0.5, 0.02), (3.0, 0.02), (3.0, 0.1)):
        tid, _, q, valid = compiled.sweep(geom, flange, step, gap)
        ref = link_kernel(tid, q, valid, gap)
        fast = compiled.linked_sweep(geom, flange, step, gap)
        assert len(ref[0]) > 30 * 360 / step
        for a, b in zip(fast, ref, strict=True):
            assert a.dtype == b.dtype and np.array_equal(a, b)
