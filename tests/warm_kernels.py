"""Compile (or load from numba's on-disk cache) the package's kernels, for tests/conftest.py.

The suite runs its tests on one core; on a fresh clone about a minute of it is numba compiling
kernels on first use. conftest.py starts this script in a background process at the start of the
session, so that the idle core compiles ahead: kernels it has cached are loaded by the tests
instead of compiled. It computes nothing the tests check, and a failure here costs only time.
"""

from __future__ import annotations

import numpy as np

from smmdesign.environment import Ridge
from smmdesign.metric import MetricSettings
from smmdesign.robot import ROBOTS
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm import SmmSettings
from smmdesign.study_model import StudyModel
from smmdesign.task import generate_taskset


def main() -> None:
    """One small design evaluation per code path: continuation (Panda), closed form with tools
    and the arm-arm check (xArm7)."""
    tasks = generate_taskset(Ridge(), 2, seed=1)
    rho = np.array([0.3, 0.35, 0.5, 90.0, 25.0])
    settings = SmmSettings(2.0, 0.1)
    StudyModel(RobotSettings(name="panda"), smm=settings,
               metric=MetricSettings(arm_arm=False)).evaluate(rho, tasks)
    xarm = RobotSettings(tool_offset=(0.0, 0.0, 0.0), tools=ROBOTS["xarm7"].default_tools())
    StudyModel(xarm, smm=settings, metric=MetricSettings(arm_arm=True)).evaluate(rho, tasks)


if __name__ == "__main__":
    main()
