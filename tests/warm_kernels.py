"""Compile (or load from numba's on-disk cache) the package's kernels, for tests/conftest.py.

The suite runs its tests on one core; on a fresh clone about a minute of it is numba compiling
kernels on first use. conftest.py starts this script in a background process at the start of the
session, so that the idle core compiles ahead: kernels it has cached are loaded by the tests
instead of compiled. It computes nothing the tests check, and a failure here costs only time.
"""

from __future__ import annotations

import numpy as np

from smmdesign.environment import Environment, Ridge
from smmdesign.metric import SmmSettings, evaluate_design
from smmdesign.metric.pairing import MetricSettings
from smmdesign.robot import ROBOTS, load_robot
from smmdesign.task import generate_taskset


def main() -> None:
    """One small design evaluation per code path: continuation (Panda), closed form with tools
    and the arm-arm check (xArm7)."""
    tasks = generate_taskset(Ridge(), 2, seed=1)
    rho = np.array([0.3, 0.35, 0.5, 90.0, 25.0])
    settings = SmmSettings(2.0, 0.1)
    evaluate_design(load_robot("panda"), rho, tasks.P, tasks.C, Environment(), settings)
    evaluate_design(load_robot("xarm7"), rho, tasks.P, tasks.C, Environment(), settings,
                    metric=MetricSettings(arm_arm=True), tools=ROBOTS["xarm7"].default_tools())


if __name__ == "__main__":
    main()
