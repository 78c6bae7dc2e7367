"""The packaged Panda and iiwa7 descriptions (and the xArm7's SRDF) against their sources.

References are independent of tools/: the source URDFs in pybullet_data as PyBullet reads them,
their collision meshes read here, PyBullet's getClosestPoints. Capsules are read back through
PyBullet (getCollisionShapeData, frames relative to the inertial frame), like the loader does.
"""

from __future__ import annotations

import importlib.util
import itertools
import sys
import tempfile
from importlib import resources
from pathlib import Path

import numpy as np
import pybullet as pb
import pybullet_data
import pytest

from smmdesign.errors import RobotModelError
from smmdesign.robot.pybullet_meshes import (
    PYBULLET_DATA_URI,
    loadable_urdf_text,
    resolve_pybullet_data,
)
from smmdesign.robot.srdf import enabled_link_pairs, read_disabled_pairs
from smmdesign.smm.segment_distance import segment_distance

# The link pairs MoveIt's SRDF of the xArm7 keeps enabled (0 = base), typed from MoveIt's
# official list: an independent reference for the packaged SRDF.
XARM7_PAIRS = ((0, 4), (0, 5), (0, 6), (0, 7), (1, 5), (1, 6), (1, 7), (2, 4), (2, 5), (2, 6),
               (2, 7))

DATA = Path(pybullet_data.getDataPath())
ROBOT_DIR = Path(str(resources.files("smmdesign.robot")))
SOURCES = {"panda": DATA / "franka_panda" / "panda.urdf",
           "iiwa7": DATA / "kuka_iiwa" / "model.urdf"}
FK_TOL = 1e-12  # [m] and [-] (rotation matrix entries): our file vs the source, same PyBullet
# Every point of every collision surface lies this deep inside its link's capsules (fitted for
# 2 mm), checked on samples at SPACING: a surface point is within SPACING of a sample and the
# union's depth is 1-Lipschitz, so the check is sample depth <= -(MIN_DEPTH + SPACING).
MIN_DEPTH = 0.001  # [m]
SPACING = 0.001  # [m]
TOOLS = Path(__file__).resolve().parents[2] / "tools"


def _load_module(name: str):
    path = TOOLS / f"{name}.py"
    if str(TOOLS) not in sys.path:
        sys.path.insert(0, str(TOOLS))  # the tools import each other
    spec = importlib.util.spec_from_file_location(f"_tools_{name}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def _load_ours(client: int, robot: str, visual: bool = False) -> int:
    """Load a packaged URDF as the loader must (robot.pybullet_meshes) from a temporary copy."""
    text = (ROBOT_DIR / f"{robot}.urdf").read_text()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{robot}{'_visual' if visual else ''}.urdf"
        path.write_text(loadable_urdf_text(text, visual))
        flags = 0 if visual else pb.URDF_IGNORE_VISUAL_SHAPES
        return pb.loadURDF(str(path), useFixedBase=True, flags=flags, physicsClientId=client)


def _frame(pos, quat) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
    out[:3, 3] = pos
    return out


def _capsules(client: int, body: int, link: int) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """Capsules (a, b, radius) of a link in its link frame (-1 = base), as PyBullet reads them."""
    dyn = pb.getDynamicsInfo(body, link, physicsClientId=client)
    com = _frame(dyn[3], dyn[4])
    out = []
    for shape in pb.getCollisionShapeData(body, link, physicsClientId=client):
        assert shape[2] == pb.GEOM_CAPSULE
        local = com @ _frame(shape[5], shape[6])
        half = local[:3, 2] * shape[3][0] / 2
        out.append((local[:3, 3] - half, local[:3, 3] + half, float(shape[3][1])))
    return out


@pytest.fixture(scope="module")
def client():
    cid = pb.connect(pb.DIRECT)
    yield cid
    pb.disconnect(cid)


# ---- kinematics ----
@pytest.mark.parametrize("robot", ["panda", "iiwa7"])
def test_fk_equals_source_urdf(client: int, robot: str) -> None:
    src = pb.loadURDF(str(SOURCES[robot]), useFixedBase=True, physicsClientId=client)
    ours = _load_ours(client, robot)
    n = pb.getNumJoints(ours, physicsClientId=client)
    assert n == {"panda": 8, "iiwa7": 7}[robot]  # the Panda keeps its flange panda_link8
    limits = np.zeros((7, 2))
    for j in range(n):
        a = pb.getJointInfo(src, j, physicsClientId=client)
        b = pb.getJointInfo(ours, j, physicsClientId=client)
        assert a[1:3] == b[1:3] and a[8:10] == b[8:10] and a[12:] == b[12:], (a, b)
        # Mass and inertial frame; PyBullet derives the inertia diagonal from the collision
        # shapes (without URDF_USE_INERTIA_FROM_FILE), so that differs and is not compared.
        dyn_a, dyn_b = (pb.getDynamicsInfo(x, j, physicsClientId=client) for x in (src, ours))
        assert (dyn_a[0], dyn_a[3], dyn_a[4]) == (dyn_b[0], dyn_b[3], dyn_b[4])
        if j < 7:
            assert b[2] == pb.JOINT_REVOLUTE and np.allclose(b[13], (0, 0, 1), atol=1e-15)
            limits[j] = b[8:10]
    assert pb.getJointInfo(ours, n - 1, physicsClientId=client)[2] in (pb.JOINT_REVOLUTE,
                                                                       pb.JOINT_FIXED)
    rng = np.random.default_rng(12)
    worst = 0.0
    for q in limits[:, 0] + (limits[:, 1] - limits[:, 0]) * rng.random((300, 7)):
        for j in range(7):
            pb.resetJointState(src, j, q[j], physicsClientId=client)
            pb.resetJointState(ours, j, q[j], physicsClientId=client)
        for j in range(n):
            a = pb.getLinkState(src, j, computeForwardKinematics=True, physicsClientId=client)
            b = pb.getLinkState(ours, j, computeForwardKinematics=True, physicsClientId=client)
            worst = max(worst, np.abs(_frame(a[4], a[5]) - _frame(b[4], b[5])).max())
    assert worst <= FK_TOL, worst


# ---- collision geometry ----
def _grid_on_triangles(tri: np.ndarray, h: float) -> np.ndarray:
    """Points A + (i/n)(B - A) + (j/n)(C - A), i + j <= n, n = ceil(longest edge / h), per
    triangle: every point of a triangle is within h of one (a sub-triangle's corner)."""
    out = []
    for a, b, c in tri:
        n = max(int(np.ceil(max(np.linalg.norm(b - a), np.linalg.norm(c - b),
                                np.linalg.norm(a - c)) / h)), 1)
        i, j = np.triu_indices(n + 1)  # j >= i; use (i, j - i) so that i + (j - i) <= n
        u, v = i / n, (j - i) / n
        out.append(a + u[:, None] * (b - a) + v[:, None] * (c - a))
    return np.concatenate(out)


def _union_depth(p: np.ndarray, caps: list[tuple[np.ndarray, np.ndarray, float]]) -> np.ndarray:
    """min over capsules of (distance to the segment - radius), (N,) [m]."""
    out = np.full(len(p), np.inf)
    for a, b, r in caps:
        ab = b - a
        t = np.clip((p - a) @ ab / max(float(ab @ ab), 1e-18), 0.0, 1.0)
        out = np.minimum(out, np.linalg.norm(p - (a + t[:, None] * ab), axis=1) - r)
    return out


def _worst_sample_depth(mesh: Path, frame: np.ndarray, scale: np.ndarray,
                        caps: list[tuple[np.ndarray, np.ndarray, float]]) -> float:
    import trimesh

    m = trimesh.load(mesh, force="mesh", process=False)
    tri = (np.asarray(m.vertices) * scale)[np.asarray(m.faces)]
    tri = tri @ frame[:3, :3].T + frame[:3, 3]
    pts = _grid_on_triangles(tri, SPACING)
    return float(max(_union_depth(pts[k:k + 200_000], caps).max()
                     for k in range(0, len(pts), 200_000)))


@pytest.mark.parametrize("robot", ["panda", "iiwa7", "xarm7"])
def test_capsules_cover_source_collision_surfaces(client: int, robot: str) -> None:
    """Every point of every face (not just the vertices) of each link's collision mesh is
    MIN_DEPTH inside the link's capsules. Meshes: the source URDF's collision meshes as PyBullet
    places them; for the xArm7 the official meshes at the link frames."""
    if robot == "xarm7":
        ours = pb.loadURDF(str(ROBOT_DIR / "xarm7.urdf"), useFixedBase=True,
                           flags=pb.URDF_IGNORE_VISUAL_SHAPES, physicsClientId=client)
        names = ["link_base"] + [f"link{i}" for i in range(1, 8)]
        meshes = [(ROBOT_DIR / "meshes" / "xarm7" / f"{n}.stl", np.eye(4), np.ones(3))
                  for n in names]
    else:
        src = pb.loadURDF(str(SOURCES[robot]), useFixedBase=True, physicsClientId=client)
        ours = _load_ours(client, robot)
        meshes = []
        for link in range(-1, 7):
            shapes = pb.getCollisionShapeData(src, link, physicsClientId=client)
            assert len(shapes) == 1 and shapes[0][2] == pb.GEOM_MESH
            dyn = pb.getDynamicsInfo(src, link, physicsClientId=client)
            frame = _frame(dyn[3], dyn[4]) @ _frame(shapes[0][5], shapes[0][6])
            meshes.append((Path(shapes[0][4].decode()), frame, np.array(shapes[0][3])))
    for link, (mesh, frame, scale) in zip(range(-1, 7), meshes, strict=True):
        caps = _capsules(client, ours, link)
        assert 1 <= len(caps) <= 3, (robot, link, len(caps))
        worst = _worst_sample_depth(mesh, frame, scale, caps)
        assert worst <= -(MIN_DEPTH + SPACING), (robot, link, worst)
    if robot == "panda":  # the flange carries no collision shape
        assert pb.getCollisionShapeData(ours, 7, physicsClientId=client) == ()


def test_vertex_coverage_misses_a_face_outside() -> None:
    """Why the check above samples faces: a face whose corners are inside two capsules has its
    middle outside (the earlier vertex-only check would pass it)."""
    caps = [(np.array([-1.5, 0, 0]), np.array([-1.5, 0, 0]), 1.0),
            (np.array([1.5, 0, 0]), np.array([1.5, 0, 0]), 1.0)]
    tri = np.array([[[-1.5, 0, 0.5], [1.5, 0, 0.5], [1.5, 0.5, 0]]])
    assert _union_depth(tri[0], caps).max() < 0
    assert _union_depth(_grid_on_triangles(tri, 0.01), caps).max() > 0.5


# ---- visual meshes ----
def test_visual_meshes_resolve_to_pybullet_data(client: int) -> None:
    text = (ROBOT_DIR / "panda.urdf").read_text()
    assert PYBULLET_DATA_URI in text
    assert PYBULLET_DATA_URI not in resolve_pybullet_data(text)
    body = _load_ours(client, "panda", visual=True)
    shapes = pb.getVisualShapeData(body, physicsClientId=client)
    files = {s[1]: Path(s[4].decode()) for s in shapes}
    assert sorted(files) == list(range(-1, 7)) and all(s[2] == pb.GEOM_MESH for s in shapes)
    assert all(f.is_file() and DATA in f.parents for f in files.values())
    # PyBullet cannot find package://pybullet_data/ itself, even ignoring visual shapes.
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "raw.urdf"
        raw.write_text(text)
        with pytest.raises(pb.error):
            pb.loadURDF(str(raw), flags=pb.URDF_IGNORE_VISUAL_SHAPES, physicsClientId=client)


# ---- self-collision pairs ----
def _link_names(client: int, body: int) -> list[str]:
    names = [pb.getBodyInfo(body, physicsClientId=client)[0].decode()]
    return names + [pb.getJointInfo(body, j, physicsClientId=client)[12].decode()
                    for j in range(7)]


@pytest.mark.parametrize("robot", ["panda", "iiwa7", "xarm7"])
def test_srdf_enables_only_non_adjacent_pairs(client: int, robot: str) -> None:
    body = (_load_ours(client, robot) if robot != "xarm7" else
            pb.loadURDF(str(ROBOT_DIR / "xarm7.urdf"), useFixedBase=True,
                        flags=pb.URDF_IGNORE_VISUAL_SHAPES, physicsClientId=client))
    names = _link_names(client, body)
    srdf = ROBOT_DIR / f"{robot}.srdf"
    enabled = enabled_link_pairs(names, srdf)
    disabled = read_disabled_pairs(srdf)
    assert enabled and list(enabled) == sorted(enabled) and all(i < j for i, j in enabled)
    parent = {j + 1: pb.getJointInfo(body, j, physicsClientId=client)[16] + 1 for j in range(7)}
    adjacent = {(parent[c], c) for c in parent}
    assert len(adjacent) == 7 and not adjacent & set(enabled)
    every = set(itertools.combinations(range(8), 2))
    assert {p for p in every if frozenset(names[k] for k in p) in disabled} == every - set(enabled)
    if robot == "xarm7":
        assert enabled == XARM7_PAIRS  # MoveIt's official list


@pytest.mark.parametrize("robot", ["panda", "iiwa7"])
def test_never_pairs_do_not_collide_in_a_smaller_sample(robot: str) -> None:
    """1000 configurations of the SRDF's seed stream (a prefix of its 10,000), on the meshes the
    SRDF says it was sampled on: no "Never" pair collides, and no "Always" pair is free in more
    than 5 % + 3 sigma of them."""
    pairs = _load_module("collision_pairs")
    arm = pairs.load_arm(ROBOT_DIR / f"{robot}.urdf", robot)
    try:
        report = pairs.classify_pairs(arm, n_samples=1000, seed=pairs.SEED)
    finally:
        pb.disconnect(arm.client)
    text = (ROBOT_DIR / f"{robot}.srdf").read_text()
    assert f"seed = {pairs.SEED}, samples = 10000" in text
    assert f'pairs_sampled_on="{arm.mesh.geometry}"' in text and "coal" in arm.mesh.geometry
    names = report.names
    for (i, j), count in report.counts.items():
        tag = f'link1="{names[i]}" link2="{names[j]}" reason='
        if tag + '"Never"' in text:
            assert count == 0, (robot, names[i], names[j], count)
        if tag + '"Always"' in text:
            assert count >= 1000 * (0.95 - 3 * np.sqrt(0.05 * 0.95 / 1000)), (names[i], names[j])


@pytest.mark.parametrize("robot", ["panda", "iiwa7"])
def test_pybullet_pair_check_matches_capsule_distances(client: int, robot: str) -> None:
    """The sampler's collision check (getClosestPoints between two links) against exact
    segment-segment distances of the capsules read from PyBullet, minus the radii."""
    body = _load_ours(client, robot)
    caps = {k: _capsules(client, body, k - 1) for k in range(8)}
    rng = np.random.default_rng(3)
    limits = np.array([pb.getJointInfo(body, j, physicsClientId=client)[8:10] for j in range(7)])
    worst = 0.0
    for q in limits[:, 0] + (limits[:, 1] - limits[:, 0]) * rng.random((20, 7)):
        for j in range(7):
            pb.resetJointState(body, j, q[j], physicsClientId=client)
        pose = {0: np.eye(4)}
        for j in range(7):
            st = pb.getLinkState(body, j, computeForwardKinematics=True, physicsClientId=client)
            pose[j + 1] = _frame(st[4], st[5])

        def world(k: int, p: np.ndarray) -> np.ndarray:
            return pose[k][:3, :3] @ p + pose[k][:3, 3]  # noqa: B023

        for i, k in itertools.combinations(range(8), 2):
            exact = min(float(segment_distance(world(i, a), world(i, b), world(k, c),
                                               world(k, d))) - r - rr
                        for a, b, r in caps[i] for c, d, rr in caps[k])
            pts = pb.getClosestPoints(body, body, 10.0, linkIndexA=i - 1, linkIndexB=k - 1,
                                      physicsClientId=client)
            worst = max(worst, abs(min(p[8] for p in pts) - exact))
    assert worst <= 1e-6, worst  # [m]


# ---- the SRDF reader ----
NAMES = [f"l{i}" for i in range(8)]


def _srdf(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "r.srdf"
    path.write_text(f'<?xml version="1.0"?>\n{body}\n')
    return path


def test_enabled_link_pairs_indexes_the_given_names(tmp_path: Path) -> None:
    path = _srdf(tmp_path, '<robot name="r"><disable_collisions link1="l0" link2="l1" '
                 'reason="Adjacent"/><disable_collisions link1="l5" link2="l2" reason="Never"/>'
                 '<disable_collisions link1="l7" link2="flange" reason="Adjacent"/></robot>')
    assert read_disabled_pairs(path) == {frozenset(("l0", "l1")), frozenset(("l2", "l5")),
                                         frozenset(("l7", "flange"))}
    pairs = enabled_link_pairs(NAMES, path, other_links=("flange",))
    assert len(pairs) == 26 and (0, 1) not in pairs and (2, 5) not in pairs and (0, 2) in pairs
    assert enabled_link_pairs(NAMES[::-1], path, ("flange",))[0] == (0, 1)  # l7, l6: enabled


@pytest.mark.parametrize(("body", "match"), [
    ("<robot><disable_collisions link1='l0' link2='l1'", "not valid XML"),
    ("<srdf/>", "root element is <srdf>"),
    ("<robot><disable_collisions link1='l0'/></robot>", "needs link1 and link2"),
    ("<robot><disable_collisions link1='l3' link2='l3'/></robot>", "names link 'l3' twice"),
    ("<robot><disable_collisions link1='l0' link2='l2' reason='Maybe'/></robot>",
     "reason='Maybe'; allowed: Adjacent"),
    ("<robot><disable_collisions link1='l0' link2='hand'/></robot>",
     r"names links \['hand'\] that the robot does not have"),
])
def test_srdf_errors_name_the_problem(tmp_path: Path, body: str, match: str) -> None:
    with pytest.raises(RobotModelError, match=match):
        enabled_link_pairs(NAMES, _srdf(tmp_path, body))


def test_srdf_reader_rejects_bad_arguments(tmp_path: Path) -> None:
    with pytest.raises(RobotModelError, match="does not exist"):
        read_disabled_pairs(tmp_path / "missing.srdf")
    with pytest.raises(RobotModelError, match="8 distinct names"):
        enabled_link_pairs(NAMES[:7], _srdf(tmp_path, "<robot/>"))
