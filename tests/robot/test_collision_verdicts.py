"""The Filter's self-collision and ground verdicts against the arms' real collision meshes.

Reference: coal triangle-triangle intersection of the source collision meshes (the official
meshes for the xArm7) at the packaged robot's link frames, and the meshes' lowest vertex for the
ground (tools/mesh_collision.py, tools/collision_verdicts.py). Safety: no configuration where
the meshes collide (any non-adjacent pair, enabled in the SRDF or not, or the ground) passes the
Filter. Tightness: the share of mesh-free configurations that the Filter rejects stays below
CONSERVATIVE_MAX, the capsules-only rate measured on 10,000 configurations plus 3 sigma of a
1,500 sample (the target of 1 % needs borderline verdicts decided on the meshes).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[2] / "tools"
N = 1500
SEED = 7  # not the tool's seed: a fresh sample
CONSERVATIVE_MAX = {"panda": 0.46, "iiwa7": 0.016, "xarm7": 0.052}


@pytest.fixture(scope="module")
def tools():
    if str(TOOLS) not in sys.path:
        sys.path.insert(0, str(TOOLS))
    import collision_verdicts

    return collision_verdicts


@pytest.mark.parametrize("robot", ["panda", "iiwa7", "xarm7"])
def test_filter_has_no_false_negatives_against_the_meshes(tools, robot: str) -> None:
    v = tools.verdicts(robot, N, SEED)
    fn = v.false_negatives
    assert fn.sum() == 0, tools.table(v, tuple(f"l{i}" for i in range(8)))
    # Not vacuous: the meshes do collide in this sample, and the Filter catches those.
    assert v.mesh_collides.sum() >= 50
    assert v.conservative_rate <= CONSERVATIVE_MAX[robot], (robot, v.conservative_rate)
