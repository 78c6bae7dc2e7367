"""The Filter's mesh decisions: the compiled path (half-spaces on the mesh hulls inside the
kernel) equals the numpy reference (smm/filter/mesh_decision.py) verdict for verdict, and the
mesh decisions only ever turn capsule rejections into passes (the capsules cover the meshes).
Truth against the meshes themselves is tests/robot/test_collision_verdicts.py."""

from __future__ import annotations

import numpy as np
import pytest

from smmdesign.environment import HalfSpace
from smmdesign.robot import load_robot
from smmdesign.smm.filter.stage import filter_compiled, filter_reference

N = 600


@pytest.mark.parametrize("name", ["xarm7", "panda"])
def test_compiled_mesh_filter_equals_the_reference(name: str) -> None:
    robot = load_robot(name)
    rng = np.random.default_rng(5)
    lim = robot.joint_limits
    q = lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((N, 7))
    q[::7, 1] = lim[1, 1] + 0.1  # some outside the limits
    flange = robot.link_poses(q)[:, 7]
    target = np.arange(N)
    # The ground 0.25 m below the base, and a tilted wall: both half-spaces.
    obstacles = [HalfSpace(np.array([0.0, 0.0, 1.0]), -0.25),
                 HalfSpace(np.array([0.3, -1.0, 0.2]), -0.45)]
    caps = filter_compiled(robot, q, target, flange, obstacles)
    fast = filter_compiled(robot, q, target, flange, obstacles, mesh_decisions=True)
    ref = filter_reference(robot, q, target, flange, obstacles, mesh_decisions=True)
    for k in (1, 2, 3):
        assert np.array_equal(fast[k], ref[k]), k
        assert not (caps[k] & ~fast[k]).any(), k  # a capsule pass stays a pass
    # Not vacuous: the meshes turn some self-collision and some obstacle rejections into passes.
    assert (fast[2] & ~caps[2]).sum() > 0 or name == "xarm7"
    assert (fast[3] & ~caps[3]).sum() > 0
    assert (~fast[3] & fast[1]).sum() > 20  # and reject others


@pytest.mark.parametrize("name,n", [("xarm7", 1200), ("panda", 1200), ("iiwa7", 12000)])
def test_hull_proofs_change_no_self_collision_verdict(name: str, n: int,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    """Self-collision decided with the separating-plane proofs equals coal alone on every open
    part pair, on random in-limit configurations (some of which the meshes decide)."""
    from smmdesign.smm.filter import mesh_decision
    from smmdesign.smm.mesh_verdict import parts_of

    robot = load_robot(name)
    parts = parts_of(robot)
    assert parts is not None
    poses = robot.link_poses(robot.random_configurations(n, np.random.default_rng(6)))
    fast = mesh_decision.self_touch(robot, parts, poses)
    calls: list[int] = []
    monkeypatch.setattr(mesh_decision, "hulls_apart",
                        lambda *args: calls.append(args[10].size) or np.zeros(args[10].size, bool))
    slow = mesh_decision.self_touch(robot, parts, poses)
    assert calls and calls[0] >= 30, calls  # open part pairs were decided
    assert fast.any() and np.array_equal(fast, slow)
