import numpy as np
import pytest

from smmdesign.robot import Robot, load_xarm7


@pytest.fixture(scope="session")
def robot() -> Robot:
    return load_xarm7()


@pytest.fixture(scope="session")
def robot_tool() -> Robot:
    return load_xarm7(tool_offset=(0.01, -0.02, 0.12))


@pytest.fixture()
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)
