"""Compile (or load from numba's on-disk cache) the package's kernels, for tests/conftest.py.

On a fresh clone numba has no cache, and every process that first calls a kernel compiles it
(about a minute of CPU for all of them): the two test workers and the Snakemake jobs of the
tiny study would each compile the same kernels. conftest.py therefore runs this script before
the workers start, in two processes at once (`closed_form` and `continuation`, one per core),
and waits: afterwards every process loads the kernels from the cache. It computes nothing the
tests check, and a failure here costs only time. `stamp_key()` names the sources a complete
warm-up compiled, so that a later session with the same sources does not start it again.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

PARTS = ("closed_form", "continuation")


def stamp_key() -> str:
    """A hash of the package's Python sources (the kernels and what they are called with)."""
    from smmdesign.fingerprint import package_root

    h = hashlib.sha256(sys.version.encode())
    root = package_root()
    for path in sorted(root.rglob("*.py")):
        h.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def stamp_file() -> Path:
    """Where a complete warm-up records stamp_key(): beside numba's cache of the package."""
    from smmdesign.fingerprint import package_root

    return package_root() / "__pycache__" / "kernels-warmed.txt"


def warm(part: str) -> None:
    """One small design evaluation per code path: the closed form with tools and the arm-arm
    check (xArm7; plus the IK kernel alone), or the continuation (Panda) with the arm-arm
    mesh decisions."""
    import numpy as np

    from smmdesign.environment import Ridge
    from smmdesign.metric import MetricSettings
    from smmdesign.robot import ROBOTS
    from smmdesign.robot.settings import RobotSettings
    from smmdesign.smm import SmmSettings
    from smmdesign.study_model import StudyModel
    from smmdesign.task import generate_taskset

    tasks = generate_taskset(Ridge(), 2, seed=1)
    rho = np.array([0.3, 0.35, 0.5, 90.0, 25.0])
    settings = SmmSettings(2.0, 0.1)
    if part == "continuation":
        StudyModel(RobotSettings(name="panda"), smm=SmmSettings(2.0, 0.1, arm_arm_mesh_band=0.02),
                   metric=MetricSettings(arm_arm=True)).evaluate(rho, tasks)
        return
    from smmdesign.smm.backend import select_backend
    from smmdesign.smm.closed_form.ik import ArmGeometry
    from smmdesign.smm.closed_form.link_kernel import link_kernel

    xarm = RobotSettings(tool_offset=(0.0, 0.0, 0.0), tools=ROBOTS["xarm7"].default_tools())
    model = StudyModel(xarm, smm=settings, metric=MetricSettings(arm_arm=True))
    model.evaluate(rho, tasks)
    robot = model.robot_model
    flange = robot.link_poses(robot.random_configurations(4, np.random.default_rng(0)))[:, 7]
    compiled, geometry = select_backend("numba"), ArmGeometry.from_robot(robot)
    compiled.ik_margin(geometry, flange, np.zeros(4))
    # The sweep and the linking alone, which the tests compare the evaluation's kernel with.
    tid, _, q, valid = compiled.sweep(geometry, flange, 3.0, 0.1)
    link_kernel(tid, q, valid, 0.1)


if __name__ == "__main__":
    for name in sys.argv[1:] or PARTS:
        warm(name)
