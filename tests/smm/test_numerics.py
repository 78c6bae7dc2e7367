"""Numerical health at the edges: singular poses, workspace boundary, unreachable poses."""

import warnings

import numpy as np
import pytest

from smmdesign.metric import manipulability_density, max_manipulability
from smmdesign.smm import compute_smm_batch


def _edge_configurations(robot) -> np.ndarray:
    rng = np.random.default_rng(17)
    q = robot.random_configurations(60, rng)
    q[0:10, 1] = 0.0  # q2 = 0: axes 1 and 3 aligned
    q[10:20, 3] = 2.7415  # near the stretched elbow (max |W - S|)
    q[20:30, 5] = robot.joint_limits[5, 1]  # q6 at its upper limit
    q[30:40, 5] = robot.joint_limits[5, 0]  # and at its lower limit
    q[40:50, 4] = 0.0  # q5 = 0
    q[50:60, 3] = robot.joint_limits[3, 0]  # q4 at its limit
    return q


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_singular_and_boundary_poses_stay_finite(robot_tool, backend):
    q = _edge_configurations(robot_tool)
    poses = robot_tool.fk(q)
    far = np.tile(np.eye(4), (3, 1, 1))
    far[0, :3, 3] = (1.5, 0.0, 0.3)  # beyond reach
    far[1, :3, 3] = (0.0, 0.0, 0.267)  # tool point at the shoulder
    far[2, :3, :3] = np.diag([1.0, -1.0, -1.0])
    far[2, 0, 3] = 0.7 + 0.172 + 1e-3  # just past the stretched arm
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        smm = compute_smm_batch(robot_tool, np.concatenate([poses, far]), 2.0, 0.05,
                                backend=backend)
        md, m = manipulability_density(smm), max_manipulability(smm)
    for arr in (smm.q, smm.mu, smm.arc_weight, md, m):
        assert np.all(np.isfinite(arr))
    assert np.all(smm.mu >= 0) and np.all(md >= 0)
    err = np.abs(robot_tool.fk(smm.q) - np.concatenate([poses, far])[smm.target])
    assert err.max() < 1e-9
    counts = np.bincount(smm.target, minlength=63)
    assert np.all(counts[:60] > 0)  # every generated pose has samples
    assert counts[60] == 0 and counts[62] == 0


def test_exact_singularity_has_zero_manipulability(robot):
    q = np.zeros((1, 7))  # q2 = 0 and q4 = 0 at once
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mu = robot.manipulability(q)
    assert np.isfinite(mu).all() and mu[0] < 1e-12
