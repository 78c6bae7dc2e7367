"""Kinematic Hessian and manipulability Jacobian against central finite differences."""

from __future__ import annotations

import numpy as np
import pytest

from smmdesign.robot import load_xarm7, manipulability_of
from smmdesign.robot.hessian import (
    jacobian_and_hessian_from_links,
    kinematic_hessian,
    manipulability_jacobian,
    manipulability_jacobian_from,
)

STEP = 1e-6  # central-difference step [rad]; truncation ~1e-12, rounding ~1e-10


@pytest.fixture(scope="module")
def robot():
    return load_xarm7(tool_offset=(0.01, -0.02, 0.15))  # an offset exercises the tool point


@pytest.fixture(scope="module")
def configs(robot):
    return robot.random_configurations(250, np.random.default_rng(7))


def _central_difference(fun, q: np.ndarray) -> np.ndarray:
    """d fun / d q_j stacked on a new last axis."""
    eye = np.eye(q.shape[-1])
    cols = [(fun(q + STEP * eye[j]) - fun(q - STEP * eye[j])) / (2 * STEP)
            for j in range(q.shape[-1])]
    return np.stack(cols, axis=-1)


def test_hessian_matches_finite_differences_of_jacobian(robot, configs):
    hess = kinematic_hessian(robot, configs)
    assert hess.shape == (250, 6, 7, 7)
    numeric = _central_difference(robot.jacobian, configs)
    np.testing.assert_allclose(hess, numeric, rtol=0, atol=1e-6)


def test_hessian_linear_block_symmetric_and_batch_shapes(robot, configs):
    hess = kinematic_hessian(robot, configs[:12].reshape(3, 4, 7))
    assert hess.shape == (3, 4, 6, 7, 7)
    lin = hess[..., :3, :, :]
    np.testing.assert_allclose(lin, np.swapaxes(lin, -1, -2), atol=1e-12)
    # the angular column i does not depend on joints j >= i
    ang = hess[..., 3:, :, :]
    upper = np.triu(np.ones((7, 7), dtype=bool))  # [i, j] with j >= i
    assert np.all(ang[..., upper] == 0.0)
    single = kinematic_hessian(robot, configs[0])
    np.testing.assert_allclose(single, hess[0, 0], atol=1e-15)


def test_manipulability_jacobian_matches_finite_differences(robot, configs):
    jm = manipulability_jacobian(robot, configs)
    assert jm.shape == (250, 7)
    numeric = _central_difference(robot.manipulability, configs)
    np.testing.assert_allclose(jm, numeric, rtol=0, atol=1e-6)
    assert np.abs(jm).max() > 1e-2  # the check is not vacuous


def test_manipulability_jacobian_zero_at_exact_singularity(robot):
    jac = robot.jacobian(np.zeros(7))
    jac[:, 1] = jac[:, 0]  # two identical columns: rank 5
    hess = kinematic_hessian(robot, np.zeros(7))
    assert manipulability_of(jac) < 1e-12
    out = manipulability_jacobian_from(jac, hess)
    assert np.all(np.isfinite(out)) and np.all(out == 0.0)


def test_one_pass_jacobian_matches_robot_jacobian(robot, configs):
    jac, hess = jacobian_and_hessian_from_links(robot, robot.link_poses(configs))
    np.testing.assert_allclose(jac, robot.jacobian(configs), rtol=0, atol=1e-14)
    np.testing.assert_allclose(hess, kinematic_hessian(robot, configs), rtol=0, atol=0)
