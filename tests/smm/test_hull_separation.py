"""The hull-separation proof against coal on the meshes.

Random in-limit configurations of two arms whose bases stand close together; every part of one
arm against every part of the other. Where the kernel proves a pair apart (by more than its
margin), coal on the meshes must find no contact within that margin, without exception; and it
must prove most pairs that coal finds clearly apart (else it saves nothing).
"""

from __future__ import annotations

import numpy as np
import pytest

from smmdesign.robot import load_robot, load_xarm7
from smmdesign.robot.tool import attach_tool, xarm_gripper
from smmdesign.smm.hull_separation_kernel import hulls_apart
from smmdesign.smm.mesh_verdict import Parts, collide, hull_points, parts_of

N_CONFIGS = 150  # configuration pairs per arm, each with 64 or more part pairs


def _case(robot, rng: np.random.Generator) -> tuple[Parts, np.ndarray, np.ndarray]:
    parts = parts_of(robot)
    assert parts is not None
    q0 = robot.random_configurations(N_CONFIGS, rng)
    q1 = robot.random_configurations(N_CONFIGS, rng)
    base1 = np.eye(4)
    base1[:3, 3] = (0.2, 0.0, 0.0)  # the second arm 20 cm beside the first: close contact
    return parts, robot.link_poses(q0), base1 @ robot.link_poses(q1)


@pytest.mark.parametrize("tool", [False, True], ids=["panda", "xarm7_gripper"])
def test_proofs_agree_with_coal_on_the_meshes(tool: bool, rng: np.random.Generator) -> None:
    robot = (attach_tool(load_xarm7(tool_offset=(0.0, 0.0, 0.172)), xarm_gripper()) if tool
             else load_robot("panda"))
    parts, poses0, poses1 = _case(robot, rng)
    n_part = parts.link.size
    k, p, q = (a.ravel() for a in np.meshgrid(np.arange(N_CONFIGS), np.arange(n_part),
                                               np.arange(n_part), indexing="ij"))
    margin = np.where(rng.random(k.size) < 0.5, 0.0, rng.uniform(0.0, 0.02, k.size))
    v, ptr, radius = hull_points(parts)
    apart = hulls_apart(poses0, parts.link, v, ptr, radius, poses1, parts.link, v, ptr, radius,
                        k, p, k, q, margin)
    touch = np.array([collide(parts, int(a), parts.transform(poses0[c, parts.link[a]], int(a)),
                              parts, int(b), parts.transform(poses1[c, parts.link[b]], int(b)),
                              float(m))
                      for c, a, b, m in zip(k, p, q, margin, strict=True)])
    assert not (apart & touch).any()  # a proof is never wrong
    clear = ~touch
    assert touch.sum() >= 20 and clear.sum() >= 5000  # both kinds occur
    if tool:  # the tool's capsules (points with a radius) are proven too
        assert (apart & (p >= 8)).any() and (touch & (p >= 8)).any()
    assert apart[clear].mean() >= 0.98, apart[clear].mean()
