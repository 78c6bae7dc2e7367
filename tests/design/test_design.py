"""Tests of smmdesign.design: parameterization, search space, shoulder feasibility, design files."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from smmdesign.design import (
    DESIGN_FIELDS,
    SearchSpace,
    base_poses,
    immobile_capsules,
    immobile_capsules_in_world,
    read_design_json,
    rho_from_dict,
    rho_to_dict,
    segment_distance,
    shoulder_clearances,
    shoulder_feasible,
    write_design_json,
)
from smmdesign.environment import Box, Environment
from smmdesign.errors import ArtifactError, ConfigError
from smmdesign.optimize.expert import expert_design, write_expert_design
from smmdesign.robot import load_xarm7

EXPERT = np.array([0.175, 0.35, 0.4, 0.0, 0.0])
MIRROR_WORLD = np.diag([1.0, -1.0, 1.0, 1.0])  # reflection through the plane y = 0
MIRROR_BASE = np.diag([-1.0, 1.0, 1.0, 1.0])  # flips the base x axis


@pytest.fixture(scope="module")
def robot():
    return load_xarm7()


def _random_rho(rng: np.random.Generator, n: int) -> np.ndarray:
    space = SearchSpace.paper()
    return space.lower + (space.upper - space.lower) * rng.random((n, 5))


def _scipy_pose(pos, seq, angles_rad) -> np.ndarray:
    """Independent composition of T(pos) · R_seq(angles) with scipy (intrinsic = successive)."""
    out = np.eye(4)
    out[:3, :3] = Rotation.from_euler(seq, angles_rad).as_matrix()
    out[:3, 3] = pos
    return out


# ---- parameterization ---------------------------------------------------------------------------
def test_base_poses_at_expert_design():
    b0, b1 = base_poses(EXPERT)
    # Ry(0)·Rx(90°)·Ry(90°): base x -> world +y, base y -> world +z, base z -> world +x.
    expected_rot = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    np.testing.assert_allclose(b0[:3, :3], expected_rot, atol=1e-15)
    np.testing.assert_allclose(b1[:3, :3], expected_rot, atol=1e-15)
    np.testing.assert_allclose(b0[:3, 3], [0.175, 0.35, 0.4])
    np.testing.assert_allclose(b1[:3, 3], [0.175, -0.35, 0.4])
    np.testing.assert_array_equal(b0[3], [0, 0, 0, 1])


def test_base_poses_match_independent_composition():
    rng = np.random.default_rng(1)
    rho = _random_rho(rng, 20)
    b0, b1 = base_poses(rho)
    for i, (x, y, z, pitch, camber) in enumerate(rho):
        th, xi = np.radians(pitch), np.radians(camber)
        # Intrinsic "YXY" composes Ry(th)·Rx(pi/2)·Ry(pi/2 -+ xi), like the paper's product.
        np.testing.assert_allclose(b0[i], _scipy_pose([x, y, z], "YXY", [th, np.pi / 2,
                                                                         np.pi / 2 - xi]),
                                   atol=1e-12)
        np.testing.assert_allclose(b1[i], _scipy_pose([x, -y, z], "YXY", [th, np.pi / 2,
                                                                          np.pi / 2 + xi]),
                                   atol=1e-12)


def test_bases_are_mirror_images_through_y0():
    rng = np.random.default_rng(2)
    b0, b1 = base_poses(_random_rho(rng, 50))
    np.testing.assert_allclose(b1, MIRROR_WORLD @ b0 @ MIRROR_BASE, atol=1e-12)
    # Positions and joint-1 axes mirror through y = 0.
    np.testing.assert_allclose(b1[:, :3, 3], b0[:, :3, 3] * [1, -1, 1], atol=1e-15)
    np.testing.assert_allclose(b1[:, :3, 2], b0[:, :3, 2] * [1, -1, 1], atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(b1[:, :3, :3]), 1.0, atol=1e-12)


def test_pitch_and_camber_act_as_documented():
    # Camber turns the joint-1 axes (world +x at rho = E) about the world z axis, mirrored.
    b0, b1 = base_poses(np.array([0.2, 0.3, 0.5, 0.0, 30.0]))
    s, c = np.sin(np.radians(30)), np.cos(np.radians(30))
    np.testing.assert_allclose(b0[:3, 2], [c, -s, 0], atol=1e-12)  # arm 0 (+y) turns to -y
    np.testing.assert_allclose(b1[:3, 2], [c, s, 0], atol=1e-12)
    # Pitch turns both axes about the world y axis: +90 deg points them down.
    b0, b1 = base_poses(np.array([0.2, 0.3, 0.5, 90.0, 0.0]))
    np.testing.assert_allclose(b0[:3, 2], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(b1[:3, 2], [0, 0, -1], atol=1e-12)


def test_rho_dict_round_trip_and_errors():
    d = rho_to_dict(EXPERT)
    assert list(d) == list(DESIGN_FIELDS) and d["y"] == 0.35
    np.testing.assert_array_equal(rho_from_dict(d), EXPERT)
    with pytest.raises(ConfigError, match="missing"):
        rho_from_dict({"x": 0.1})
    with pytest.raises(ConfigError, match="design.z"):
        rho_from_dict({**d, "z": "high"})
    with pytest.raises(ConfigError, match="shape"):
        base_poses(np.zeros(4))


# ---- search space -------------------------------------------------------------------------------
def test_paper_space_grid():
    space = SearchSpace.paper()
    assert space.shape == (31, 13, 33, 37, 37)
    assert space.n_points == 31 * 13 * 33 * 37 * 37
    assert space == SearchSpace.from_config(space.to_config())


def test_snap_gives_exact_decimals_and_clips():
    space = SearchSpace.paper()
    snapped = space.snap(np.array([0.1762, 0.33, 0.4124, 3.0, -2.4]))
    assert snapped.tolist() == [0.175, 0.325, 0.4, 5.0, 0.0]
    assert space.snap(np.array([-1.0, 9.0, 0.0, 100.0, -100.0])).tolist() == \
        [-0.05, 0.5, 0.2, 90.0, -90.0]
    assert space.snap(EXPERT).tolist() == EXPERT.tolist()
    # Every grid value is an exact decimal: equal to the float parsed from its decimal text.
    grid_x = space.value(np.stack([np.arange(31)] + [np.zeros(31, int)] * 4, axis=-1))[:, 0]
    assert all(v == float(f"{v:.3f}") for v in grid_x)


def test_index_value_round_trip_vectorized():
    space = SearchSpace.paper()
    rng = np.random.default_rng(3)
    rho = _random_rho(rng, 200)
    k = space.index(rho)
    assert k.shape == (200, 5) and k.dtype == np.int64
    np.testing.assert_array_equal(space.value(k), space.snap(rho))
    np.testing.assert_array_equal(space.index(space.value(k)), k)
    assert space.index(EXPERT) == (9, 6, 8, 18, 18)
    # Nearest: no grid point is closer than the snapped one, coordinate-wise.
    assert np.all(np.abs(space.snap(rho) - rho) <= space.step / 2 + 1e-12)


def test_contains():
    space = SearchSpace.paper()
    assert space.contains(EXPERT) is True
    assert space.contains(EXPERT + [0.01, 0, 0, 0, 0]) is False
    assert space.contains(np.array([0.75, 0.35, 0.4, 0, 0])) is False  # outside the box
    np.testing.assert_array_equal(space.contains(np.stack([EXPERT, EXPERT + 0.001])),
                                  [True, False])
    samples = space.sample(100, np.random.default_rng(4))
    assert np.all(space.contains(samples))


@pytest.mark.parametrize(("field", "entry", "match"), [
    ("y", {"min": 0.2, "max": 0.5, "step": 0.0}, r"design\.space\.y\.step = 0\.0 must be > 0"),
    ("x", {"min": 0.7, "max": -0.05, "step": 0.025}, r"'design\.space\.x': min 0\.7 >= max -0\.05"),
    ("z", {"min": 0.2, "max": 1.0, "step": 0.3}, r"'design\.space\.z\.step': 0\.3 does not divide"),
    ("pitch_deg", {"min": -90, "max": 90}, r"design\.space\.pitch_deg\.step is missing"),
    ("camber_deg", {"min": -90, "max": "90", "step": 5}, r"camber_deg\.max must be a number"),
])
def test_space_validation_names_the_field(field, entry, match):
    config = SearchSpace.paper().to_config()
    config[field] = entry
    with pytest.raises(ConfigError, match=match):
        SearchSpace.from_config(config)


def test_space_rejects_unknown_keys():
    with pytest.raises(ConfigError, match="unknown keys"):
        SearchSpace.from_config({**SearchSpace.paper().to_config(), "roll": {}})


# ---- segment distance ---------------------------------------------------------------------------
def _brute_force_distance(p1, q1, p2, q2, n=2001):
    """Sample segment 1 densely; exact point-to-segment distance to segment 2 for each sample."""
    s1 = p1 + np.linspace(0, 1, n)[:, None] * (q1 - p1)
    d2 = q2 - p2
    t = np.clip((s1 - p2) @ d2 / max(d2 @ d2, 1e-300), 0, 1)
    return np.linalg.norm(s1 - (p2 + t[:, None] * d2), axis=-1).min()


def test_segment_distance_against_brute_force():
    rng = np.random.default_rng(5)
    pts = rng.normal(size=(300, 4, 3))
    # Include parallel, collinear and degenerate (point) segments.
    pts[0, 3] = pts[0, 2] + (pts[0, 1] - pts[0, 0])
    pts[1, 2:] = pts[1, :2] + [0.1, 0.0, 0.0]
    pts[2, 1] = pts[2, 0]
    pts[3, 3] = pts[3, 2]
    pts[4, 1], pts[4, 3] = pts[4, 0], pts[4, 2]
    pts[5, 2], pts[5, 3] = pts[5, 0] + 2 * (pts[5, 1] - pts[5, 0]), pts[5, 0] + 3 * (
        pts[5, 1] - pts[5, 0])
    got = segment_distance(pts[:, 0], pts[:, 1], pts[:, 2], pts[:, 3])
    brute = np.array([_brute_force_distance(*p) for p in pts])
    # Sampling segment 1 at 2000 intervals overestimates by at most |segment 1| / 4000.
    bound = np.linalg.norm(pts[:, 1] - pts[:, 0], axis=-1) / 4000
    assert np.all(got <= brute + 1e-12)
    assert np.all(brute - got <= bound + 1e-12)
    # Symmetric in the two segments.
    np.testing.assert_allclose(segment_distance(pts[:, 2], pts[:, 3], pts[:, 0], pts[:, 1]), got,
                               atol=1e-12)


def test_segment_distance_exact_cases():
    z = np.zeros(3)
    ex, ey, ez = np.eye(3)
    assert segment_distance(z, ex, ey + ez, ey + ez + ex) == pytest.approx(np.sqrt(2))  # parallel
    assert segment_distance(-ex, ex, -ey + ez, ey + ez) == pytest.approx(1.0)  # crossing
    assert segment_distance(z, ex, 3 * ex, 4 * ex) == pytest.approx(2.0)  # collinear
    assert segment_distance(z, z, ey, ey) == pytest.approx(1.0)  # two points


# ---- shoulder feasibility -----------------------------------------------------------------------
class _FarHalfSpace:
    """Solid x >= x0: exact capsule clearance x0 - max(a_x, b_x) - r (an independent stand-in)."""

    def __init__(self, x0: float) -> None:
        self.x0 = x0

    def capsule_clearance(self, a, b, radius):
        return self.x0 - np.maximum(a[..., 0], b[..., 0]) - radius


def _fake_environment(x0: float = 0.7):
    return SimpleNamespace(ground=False, ridge=_FarHalfSpace(x0), obstacles=())


def test_immobile_part_reaches_the_shoulder(robot):
    a, b, radius = immobile_capsules(robot)
    np.testing.assert_allclose(a[-1], 0.0)
    np.testing.assert_allclose(b[-1], [0.0, 0.0, 0.267], atol=1e-12)
    assert radius[-1] == pytest.approx(robot.capsules.radius[robot.capsules.link == 1].max())
    assert len(radius) == 1 + np.sum(robot.capsules.link == 0)
    world = immobile_capsules_in_world(robot, EXPERT)
    np.testing.assert_allclose(world["b"][0, -1], [0.175 + 0.267, 0.35, 0.4], atol=1e-12)
    np.testing.assert_allclose(world["b"][1, -1], [0.175 + 0.267, -0.35, 0.4], atol=1e-12)


def test_shoulder_clearances_with_stand_in_ridge(robot):
    env = _fake_environment(0.7)
    clear = shoulder_clearances(robot, EXPERT, env)
    r_axis = robot.capsules.radius[robot.capsules.link == 1].max()
    # The shoulder capsule tip is the part nearest to x = 0.7; arms are 0.7 m apart in y.
    assert clear["ridge"] == pytest.approx(0.7 - 0.442 - r_axis)
    assert np.isinf(clear["ground"])
    assert shoulder_feasible(robot, EXPERT, env) is True
    assert shoulder_feasible(robot, np.array([0.5, 0.35, 0.4, 0, 0]), env) is False


def test_arm_clearance_against_sampled_capsules(robot):
    rng = np.random.default_rng(6)
    rho = np.column_stack([np.full(12, 0.3), rng.uniform(0.2, 0.3, 12), np.full(12, 0.5),
                           rng.uniform(-90, 90, 12), rng.uniform(-90, 90, 12)])
    clear = shoulder_clearances(robot, rho, _fake_environment(5.0))["arms"]
    world = immobile_capsules_in_world(robot, rho)
    t = np.linspace(0, 1, 201)[:, None]
    for i in range(len(rho)):
        best = np.inf
        for j, rj in enumerate(world["radius"]):
            pj = world["a"][i, 0, j] + t * (world["b"][i, 0, j] - world["a"][i, 0, j])
            for k, rk in enumerate(world["radius"]):
                pk = world["a"][i, 1, k] + t * (world["b"][i, 1, k] - world["a"][i, 1, k])
                d = np.sqrt(((pj[:, None] - pk[None]) ** 2).sum(-1)).min()
                best = min(best, d - rj - rk)
        assert clear[i] <= best + 1e-12
        assert best - clear[i] < 2e-3
    # Cambered inward at a narrow spacing, the shoulders cross each other.
    assert shoulder_feasible(robot, np.array([0.3, 0.2, 0.5, 0.0, 90.0]),
                             _fake_environment(5.0)) is False
    batch = shoulder_feasible(robot, np.stack([EXPERT, [0.3, 0.2, 0.5, 0.0, 90.0]]),
                              _fake_environment(5.0))
    np.testing.assert_array_equal(batch, [True, False])


def test_shoulder_feasibility_in_paper_environment(robot):
    env = Environment()  # defaults: the paper's ground and ridge
    assert shoulder_feasible(robot, EXPERT, env) is True
    # Far forward and low: the shoulder enters the ridge (centred at x = 1, half-width 0.3).
    assert shoulder_clearances(robot, np.array([0.7, 0.2, 0.2, 0, 0]), env)["ridge"] < 0
    # Pitched +90 deg (joint-1 axis straight down) at z = 0.2: the shoulder is in the ground.
    down = np.array([0.175, 0.35, 0.2, 90.0, 0.0])
    assert shoulder_clearances(robot, down, env)["ground"] < 0
    assert shoulder_feasible(robot, down, env) is False
    # Pitched -90 deg (axis up) at z = 0.2: clear of the ground by base radius minus overhang.
    up = np.array([0.175, 0.35, 0.2, -90.0, 0.0])
    assert shoulder_clearances(robot, up, env)["ground"] > 0


# ---- design files -------------------------------------------------------------------------------
def test_design_json_round_trip(tmp_path):
    path = tmp_path / "designs" / "MD.json"
    write_design_json(path, "MD", np.array([0.3, 0.2, 0.5, 90.0, 25.0]), objective=0.039,
                      evaluations=120, seconds=12.5, success_rate=np.float64(1.0), metric="md")
    raw = json.loads(path.read_text())
    assert raw["rho"] == {"x": 0.3, "y": 0.2, "z": 0.5, "pitch_deg": 90.0, "camber_deg": 25.0}
    assert raw["method"] == "MD" and raw["evaluations"] == 120 and raw["success_rate"] == 1.0
    data = read_design_json(path)
    np.testing.assert_array_equal(data["rho"], [0.3, 0.2, 0.5, 90.0, 25.0])
    assert data["objective"] == 0.039 and data["metric"] == "md"


def test_read_design_json_rejects_bad_files(tmp_path):
    with pytest.raises(ArtifactError, match="does not exist"):
        read_design_json(tmp_path / "none.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(ArtifactError, match="not valid JSON"):
        read_design_json(bad)
    bad.write_text(json.dumps({"method": "E", "rho": rho_to_dict(EXPERT), "objective": 1.0}))
    with pytest.raises(ArtifactError, match=r"lacks keys \['evaluations', 'seconds'\]"):
        read_design_json(bad)
    bad.write_text(json.dumps({"method": "E", "rho": {"x": 1}, "objective": 1.0,
                               "evaluations": 1, "seconds": 0.0}))
    with pytest.raises(ArtifactError, match="design keys"):
        read_design_json(bad)


def test_expert_design_file(tmp_path):
    np.testing.assert_array_equal(expert_design(), EXPERT)
    calls = []

    def objective(rho):
        calls.append(rho)
        return {"objective": 0.5, "success_rate": 0.7}

    record = write_expert_design(tmp_path / "E.json", objective)
    data = read_design_json(tmp_path / "E.json")
    assert len(calls) == 1 and record == {"objective": 0.5, "success_rate": 0.7}
    assert data["method"] == "E" and data["evaluations"] == 1 and data["success_rate"] == 0.7
    np.testing.assert_array_equal(data["rho"], EXPERT)


def test_extra_obstacles_count_for_the_shoulders(robot):
    # A wall-like box around the expert's arm-0 shoulder point (0.442, 0.35, 0.4).
    box = Box(center=np.array([0.45, 0.35, 0.4]), half_extents=np.array([0.01, 0.2, 0.2]))
    env = Environment(obstacles=(box,))
    clear = shoulder_clearances(robot, EXPERT, env)
    assert clear["obstacles"] < 0 and clear["ridge"] > 0 and clear["ground"] > 0
    assert shoulder_feasible(robot, EXPERT, env) is False
    assert np.isinf(shoulder_clearances(robot, EXPERT, Environment())["obstacles"])


def test_shoulder_box_shortcut_keeps_the_verdict():
    """The bounding-box shortcut of shoulder_feasible gives the exact clearances' verdict."""
    from smmdesign.design import SearchSpace, shoulder_clearances, shoulder_feasible
    from smmdesign.environment import Environment
    from smmdesign.robot import load_xarm7

    robot, env = load_xarm7(), Environment()
    space = SearchSpace.paper()
    rhos = space.sample(300, np.random.default_rng(8))
    exact = np.all(np.stack(list(shoulder_clearances(robot, rhos, env).values())) > 0, axis=0)
    fast = np.array([shoulder_feasible(robot, r, env) for r in rhos])
    assert np.array_equal(fast, exact) and 0 < exact.mean() < 1
