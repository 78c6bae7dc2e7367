"""The xArm7 URDF's geometry: capsules cover the official meshes, exact kinematics, q = 0 is free.

Capsules are read through `load_xarm7().capsules`, i.e. PyBullet's view of the URDF, never from
tools/make_urdf.py's table. The official meshes come with the package (`mesh_dir("xarm7")`).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest

from smmdesign.errors import RobotModelError
from smmdesign.robot import default_urdf, load_xarm7, mesh_dir
from smmdesign.smm.segment_distance import segment_distance

LINKS = ["link_base"] + [f"link{i}" for i in range(1, 8)]
MESH_DIR = mesh_dir("xarm7")  # the official meshes, shipped inside the package

# The official xArm7 description: joint origin xyz [m], roll [rad], limits [rad].
JOINT_TABLE = [
    ((0.0, 0.0, 0.267), 0.0, (-2 * math.pi, 2 * math.pi)),
    ((0.0, 0.0, 0.0), -math.pi / 2, (-2.059, 2.0944)),
    ((0.0, -0.293, 0.0), math.pi / 2, (-2 * math.pi, 2 * math.pi)),
    ((0.0525, 0.0, 0.0), math.pi / 2, (-0.19198, 3.927)),
    ((0.0775, -0.3425, 0.0), math.pi / 2, (-2 * math.pi, 2 * math.pi)),
    ((0.0, 0.0, 0.0), math.pi / 2, (-1.69297, math.pi)),
    ((0.076, 0.097, 0.0), -math.pi / 2, (-2 * math.pi, 2 * math.pi)),
]
# Self-collision pairs kept by MoveIt's SRDF (the official xArm7 description), base = 0.
PAIRS = [(0, 4), (0, 5), (0, 6), (0, 7), (1, 5), (1, 6), (1, 7), (2, 4), (2, 5), (2, 6), (2, 7)]
# Bbox sides that face the neighbouring link (perpendicular to a joint axis) or, for the base's
# -z, the mounting plate: the capsules' round ends may protrude there, into volume that is taken.
MATING = {"link_base": "-z +z", "link1": "-z +y", "link2": "-z -y", "link3": "-z -y",
          "link4": "-z -y", "link5": "-z -y", "link6": "-z -y +y", "link7": "-z +z"}
SIDES = ["-x", "-y", "-z", "+x", "+y", "+z"]
MIN_MARGIN = 0.002  # [m] every vertex at least this deep inside its capsules
FREE_SIDE_EXCESS = 0.036  # [m] max protrusion beyond the mesh bbox on the other sides
MATING_SIDE_EXCESS = 0.062  # [m] max protrusion on mating sides


def read_stl_vertices(path: Path) -> np.ndarray:
    """Unique vertices of a binary STL file, (V, 3)."""
    data = path.read_bytes()
    n = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    assert len(data) == 84 + n * rec.itemsize, f"{path} is not a binary STL"
    tri = np.frombuffer(data, dtype=rec, count=n, offset=84)
    return np.unique(tri["v"].reshape(-1, 3).astype(float), axis=0)


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances of points p (N, 3) to segments a-b (K, 3) -> (K, N)."""
    ab = b - a
    den = np.maximum(np.einsum("ki,ki->k", ab, ab), 1e-18)
    t = np.clip(np.einsum("kni,ki->kn", p[None] - a[:, None], ab) / den[:, None], 0.0, 1.0)
    return np.linalg.norm(p[None] - (a[:, None] + t[..., None] * ab[:, None]), axis=-1)


@pytest.fixture(scope="module")
def robot():
    return load_xarm7()


@pytest.fixture(scope="module")
def meshes() -> dict[int, np.ndarray]:
    return {i: read_stl_vertices(MESH_DIR / f"{n}.stl") for i, n in enumerate(LINKS)}


def _link_capsules(robot, link: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    sel = robot.capsules.link == link
    return robot.capsules.a[sel], robot.capsules.b[sel], robot.capsules.radius[sel]


# Visual mesh bounding boxes [m] in each link frame, of the official xArm7 meshes (1 mm rounding).
MESH_BBOX = {
    "link_base": ((-0.092, 0.063), (-0.063, 0.063), (0.0, 0.155)),
    "link1": ((-0.048, 0.048), (-0.057, 0.075), (-0.112, 0.048)),
    "link2": ((-0.048, 0.047), (-0.192, 0.047), (-0.042, 0.119)),
    "link3": ((-0.042, 0.095), (-0.067, 0.069), (-0.101, 0.043)),
    "link4": ((-0.043, 0.120), (-0.169, 0.043), (-0.042, 0.107)),
    "link5": ((-0.042, 0.042), (-0.043, 0.086), (-0.173, 0.037)),
    "link6": ((-0.037, 0.113), (-0.038, 0.069), (-0.037, 0.058)),
    "link7": ((-0.037, 0.037), (-0.052, 0.037), (-0.028, 0.0)),
}


# ---- packaged meshes ---------------------------------------------------------------------------
def test_packaged_meshes_are_the_official_ones(meshes) -> None:
    names = sorted(p.name for p in MESH_DIR.iterdir() if not p.name.startswith("__"))
    assert names == sorted([f"{n}.stl" for n in LINKS] + ["end_tool.stl", "LICENSE-xarm_ros.txt"])
    licence = (MESH_DIR / "LICENSE-xarm_ros.txt").read_text()
    assert "UFACTORY" in licence and "Redistribution and use in source and binary forms" in licence
    assert read_stl_vertices(MESH_DIR / "end_tool.stl").shape[0] > 0
    for i, name in enumerate(LINKS):
        # The table rounds to 1 mm: the files' boxes agree to half a millimetre (plus float32).
        box = np.stack([meshes[i].min(axis=0), meshes[i].max(axis=0)], axis=1)
        assert np.abs(box - np.array(MESH_BBOX[name])).max() <= 5e-4 + 1e-6, name


def test_mesh_dir_rejects_unknown_robots() -> None:
    with pytest.raises(RobotModelError, match="robot = 'ur5'.*allowed: xarm7"):
        mesh_dir("ur5")


# ---- (a) coverage and tightness ---------------------------------------------------------------
def test_every_link_has_one_to_three_capsules(robot) -> None:
    counts = np.bincount(robot.capsules.link, minlength=8)
    assert counts.shape == (8,) and np.all((counts >= 1) & (counts <= 3)), counts


def test_capsules_match_pybullet_collision_shapes(robot) -> None:
    """Independent read of every <collision> element: count, capsule type, frame, size."""
    client = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(default_urdf()), useFixedBase=True, physicsClientId=client)
        for link in range(-1, 7):
            # The loader takes shape frames as link frames: only valid with identity inertials.
            dyn = pb.getDynamicsInfo(body, link, physicsClientId=client)
            assert np.allclose(dyn[3], 0.0) and np.allclose(dyn[4], (0, 0, 0, 1))
            shapes = pb.getCollisionShapeData(body, link, physicsClientId=client)
            a, b, r = _link_capsules(robot, link + 1)
            assert len(shapes) == len(r)
            for k, shape in enumerate(shapes):
                assert shape[2] == pb.GEOM_CAPSULE
                centre = np.asarray(shape[5])
                axis = np.array(pb.getMatrixFromQuaternion(shape[6])).reshape(3, 3)[:, 2]
                assert np.isclose(shape[3][1], r[k], atol=1e-12)
                assert np.allclose((a[k] + b[k]) / 2, centre, atol=1e-12)
                assert np.isclose(np.linalg.norm(b[k] - a[k]), shape[3][0], atol=1e-12)
                if shape[3][0] > 0:
                    assert np.allclose(b[k] - a[k], axis * shape[3][0], atol=1e-12)
    finally:
        pb.disconnect(client)


@pytest.mark.parametrize("link", range(8))
def test_capsules_cover_mesh_vertices(robot, meshes, link: int) -> None:
    verts = meshes[link]
    a, b, r = _link_capsules(robot, link)
    depth = (point_segment_distance(verts, a, b) - r[:, None]).min(axis=0)  # < 0 inside
    worst = int(np.argmax(depth))
    assert depth[worst] <= -MIN_MARGIN, (
        f"{LINKS[link]}: vertex {verts[worst]} is {depth[worst] * 1e3:.2f} mm from the capsule "
        f"surface (must be at least {MIN_MARGIN * 1e3} mm inside)")


@pytest.mark.parametrize("link", range(8))
def test_capsules_are_tight_around_mesh(robot, meshes, link: int) -> None:
    verts = meshes[link]
    a, b, r = _link_capsules(robot, link)
    lo = (np.minimum(a, b) - r[:, None]).min(axis=0)
    hi = (np.maximum(a, b) + r[:, None]).max(axis=0)
    excess = np.concatenate([verts.min(axis=0) - lo, hi - verts.max(axis=0)])
    mating = np.array([s in MATING[LINKS[link]].split() for s in SIDES])
    for side, e, m in zip(SIDES, excess, mating, strict=True):
        limit = MATING_SIDE_EXCESS if m else FREE_SIDE_EXCESS
        assert e <= limit, f"{LINKS[link]}: capsules protrude {e * 1e3:.1f} mm on {side} side"


# ---- (b) kinematics ---------------------------------------------------------------------------
def test_right_angles_are_full_precision() -> None:
    text = default_urdf().read_text()
    assert "1.5708\"" not in text and "1.5708 " not in text
    numbers = [float(x) for x in re.findall(r"-?\d+\.\d+(?:e-?\d+)?", text)]
    near = [x for x in numbers if abs(abs(x) - math.pi / 2) < 1e-3]
    assert near, "expected right angles in the URDF"
    assert all(abs(x) == math.pi / 2 for x in near), near


def test_joint_table_through_pybullet_equals_design(robot) -> None:
    client = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(default_urdf()), useFixedBase=True, physicsClientId=client)
        for j, (xyz, roll, limits) in enumerate(JOINT_TABLE):
            info = pb.getJointInfo(body, j, physicsClientId=client)
            assert info[2] == pb.JOINT_REVOLUTE
            assert np.allclose(info[13], (0, 0, 1), atol=1e-15)
            assert np.allclose(info[14], xyz, atol=1e-12)
            assert np.allclose((info[8], info[9]), limits, atol=1e-12)
            rot_x = np.array([[1, 0, 0], [0, math.cos(roll), -math.sin(roll)],
                              [0, math.sin(roll), math.cos(roll)]])
            assert np.allclose(robot.parent_to_joint[j, :3, :3], rot_x, atol=1e-12)
            assert np.allclose(robot.parent_to_joint[j, :3, 3], xyz, atol=1e-12)
    finally:
        pb.disconnect(client)
    assert np.allclose(robot.joint_limits, [lim for _, _, lim in JOINT_TABLE], atol=1e-12)


# ---- (c) self-collision at the zero configuration ---------------------------------------------
def test_segment_distance_matches_brute_force(sampled_segment_distance) -> None:
    rng = np.random.default_rng(7)
    cases = []
    for _ in range(200):
        p0, p1, q0, q1 = rng.normal(size=(4, 3)) * 0.2
        if rng.random() < 0.2:  # parallel and degenerate cases
            q1 = q0 + (p1 - p0) * rng.normal()
        cases.append((p0, p1, q0, q1))
    p0, p1, q0, q1 = (np.array(x) for x in zip(*cases, strict=True))  # (200, 3) each
    exact = np.array([float(segment_distance(*case)) for case in cases])
    brute = sampled_segment_distance(p0, p1, q0, q1, n=401)  # min over 401 x 401 sample pairs
    assert np.all(exact <= brute + 1e-12)
    assert np.all(exact >= brute - 2e-3)
    # The reference skips pairs that cannot be nearest: every 5th case against the whole grid.
    s = np.linspace(0.0, 1.0, 401)[:, None]
    for k in range(0, 200, 5):
        ps, qs = p0[k] + s * (p1[k] - p0[k]), q0[k] + s * (q1[k] - q0[k])
        assert np.linalg.norm(ps[:, None] - qs[None], axis=-1).min() == brute[k]


def pair_clearances(robot, q: np.ndarray) -> dict[tuple[int, int], float]:
    """Capsule surface distance [m] of every checked link pair at q (negative = overlap)."""
    poses = robot.link_poses(q)
    caps = robot.capsules
    a = np.einsum("cij,cj->ci", poses[caps.link, :3, :3], caps.a) + poses[caps.link, :3, 3]
    b = np.einsum("cij,cj->ci", poses[caps.link, :3, :3], caps.b) + poses[caps.link, :3, 3]
    out = {}
    for i, j in PAIRS:
        out[(i, j)] = min(float(segment_distance(a[m], b[m], a[n], b[n]))
                          - caps.radius[m] - caps.radius[n]
                          for m in np.flatnonzero(caps.link == i)
                          for n in np.flatnonzero(caps.link == j))
    return out


def test_zero_configuration_is_self_collision_free(robot) -> None:
    clearance = pair_clearances(robot, np.zeros(7))
    bad = {p: round(c, 4) for p, c in clearance.items() if c <= 0.0}
    assert not bad, f"capsules overlap at q = 0 for pairs {bad}"
