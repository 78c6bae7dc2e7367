"""Tests of smmdesign.environment: clearances against PyBullet and brute force, config parsing."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest
from scipy.optimize import minimize_scalar

from smmdesign.environment import (
    Box,
    Environment,
    HalfSpace,
    Obstacle,
    Ridge,
    ellipse_distance,
    ground,
    invert_transform,
    rot_x,
    rot_y,
    rot_z,
    translation,
)
from smmdesign.errors import ConfigError

PYBULLET_TOL = 1e-5  # [m] PyBullet's GJK distance accuracy (observed ~1e-15 with margin 0)
QUERY = 0.5  # [m] PyBullet closest-point query threshold; farther cases are ignored


# ---- helpers ---------------------------------------------------------------------------------
def _quat_z_to(d: np.ndarray) -> tuple[float, ...]:
    """Quaternion (x, y, z, w) rotating the z axis onto the unit vector d."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, d)
    s, c = np.linalg.norm(axis), float(z @ d)
    if s < 1e-12:
        return (0.0, 0.0, 0.0, 1.0) if c > 0 else (1.0, 0.0, 0.0, 0.0)
    half = 0.5 * np.arctan2(s, c)
    return tuple(np.r_[axis / s * np.sin(half), np.cos(half)])


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def _random_frame(rng: np.random.Generator) -> np.ndarray:
    frame = np.eye(4)
    frame[:3, :3] = _random_rotation(rng)
    frame[:3, 3] = rng.uniform(-1.0, 1.0, 3)
    return frame


def _random_capsules(rng: np.random.Generator, n: int, low: np.ndarray, high: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    a = rng.uniform(low, high, (n, 3))
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    length = rng.uniform(0.0, 0.5, n)
    length[:20] = 0.0  # spheres
    return a, a + length[:, None] * d, rng.uniform(0.01, 0.1, n)


def _pybullet_distances(obstacle_body: int, client: int, a: np.ndarray, b: np.ndarray,
                        r: np.ndarray) -> np.ndarray:
    """PyBullet getClosestPoints distance capsule-obstacle per case, NaN beyond QUERY."""
    out = np.full(len(r), np.nan)
    for i in range(len(r)):
        length = float(np.linalg.norm(b[i] - a[i]))
        d = (b[i] - a[i]) / length if length > 0 else np.array([0.0, 0.0, 1.0])
        shape = pb.createCollisionShape(pb.GEOM_CAPSULE, radius=float(r[i]), height=length,
                                        physicsClientId=client)
        body = pb.createMultiBody(0, shape, basePosition=(0.5 * (a[i] + b[i])).tolist(),
                                  baseOrientation=_quat_z_to(d), physicsClientId=client)
        points = pb.getClosestPoints(body, obstacle_body, QUERY, physicsClientId=client)
        if points:
            out[i] = min(p[8] for p in points)
        pb.removeBody(body, physicsClientId=client)
    return out


@pytest.fixture(scope="module")
def client():
    cid = pb.connect(pb.DIRECT)
    yield cid
    pb.disconnect(cid)


def _check_against_reference(ours: np.ndarray, ref: np.ndarray) -> None:
    known = ~np.isnan(ref)
    apart = known & (ref > PYBULLET_TOL)
    touching = known & (ref < -PYBULLET_TOL)
    assert apart.sum() >= 100 and touching.sum() >= 40
    np.testing.assert_allclose(ours[apart], ref[apart], atol=PYBULLET_TOL)
    assert np.all(ours[touching] <= 0.0)
    assert np.all(ours[~known] > QUERY - PYBULLET_TOL)  # PyBullet found nothing within QUERY


# ---- PyBullet comparisons --------------------------------------------------------------------
def test_box_clearance_matches_pybullet(client: int) -> None:
    rng = np.random.default_rng(1)
    rotation = _random_rotation(rng)
    box = Box(center=[0.1, -0.2, 0.3], half_extents=[0.2, 0.1, 0.3], rotation=rotation)
    shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=box.half_extents.tolist(),
                                    physicsClientId=client)
    # Quaternion of the rotation from its axis-angle (independent of our code).
    angle = np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0))
    axis = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0],
                     rotation[1, 0] - rotation[0, 1]]) / (2.0 * np.sin(angle))
    quat = tuple(np.r_[axis * np.sin(angle / 2), np.cos(angle / 2)])
    body = pb.createMultiBody(0, shape, basePosition=box.center.tolist(), baseOrientation=quat,
                              physicsClientId=client)
    pb.changeDynamics(body, -1, collisionMargin=0.0, physicsClientId=client)  # sharp edges
    a, b, r = _random_capsules(rng, 600, box.center - 0.6, box.center + 0.6)
    ref = _pybullet_distances(body, client, a, b, r)
    _check_against_reference(box.capsule_clearance(a, b, r), ref)
    pb.removeBody(body, physicsClientId=client)


def test_halfspace_clearance_matches_pybullet(client: int) -> None:
    rng = np.random.default_rng(2)
    normal = rng.normal(size=3)
    normal /= np.linalg.norm(normal)
    half = HalfSpace(normal * 2.0, 0.6)  # stored normalised: offset 0.3 along the unit normal
    np.testing.assert_allclose(half.normal, normal)
    assert half.offset == pytest.approx(0.3)
    shape = pb.createCollisionShape(pb.GEOM_PLANE, planeNormal=normal.tolist(),
                                    physicsClientId=client)
    body = pb.createMultiBody(0, shape, basePosition=(0.3 * normal).tolist(),
                              physicsClientId=client)
    a, b, r = _random_capsules(rng, 600, 0.3 * normal - 0.5, 0.3 * normal + 0.5)
    ref = _pybullet_distances(body, client, a, b, r)
    _check_against_reference(half.capsule_clearance(a, b, r), ref)
    pb.removeBody(body, physicsClientId=client)


# ---- ridge against brute force ---------------------------------------------------------------
def _ridge_surface(ridge: Ridge):
    """Parametrisations [0, 1]^2 -> world points of the ridge's four boundary patches."""
    sa, sb, half_len = 0.5 * ridge.width, ridge.height, 0.5 * ridge.length

    def to_world(x, y, z):
        return np.stack([x, y, z], axis=-1) @ ridge.rotation.T + ridge.center

    return [
        lambda s, t: to_world(sa * np.cos(np.pi * s), ridge.length * (t - 0.5),
                              sb * np.sin(np.pi * s)),
        lambda s, t: to_world(sa * (2 * s - 1), ridge.length * (t - 0.5), 0 * s),
        lambda s, t: to_world(sa * s * np.cos(np.pi * t), half_len + 0 * s,
                              sb * s * np.sin(np.pi * t)),
        lambda s, t: to_world(sa * s * np.cos(np.pi * t), -half_len + 0 * s,
                              sb * s * np.sin(np.pi * t)),
    ]


def _point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances of points p (K, ..., 3) to the segments a-b (K, 3) each -> (K, ...)."""
    shape = (a.shape[0],) + (1,) * (p.ndim - 2) + (3,)
    a, d = a.reshape(shape), (b - a).reshape(shape)
    dd = np.einsum("...i,...i->...", d, d)
    t = np.clip(np.einsum("...i,...i->...", p - a, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return np.linalg.norm(p - a - t[..., None] * d, axis=-1)


def _brute_force_distance(patches, dist, k: int) -> np.ndarray:
    """Min of dist over the patches for K problems at once: a dense grid, then zooms.

    dist maps world points (K, m, m, 3) to (K, m, m); returns (K,). Per problem and patch: the
    best of a 121 x 121 grid, then 28 zooms (11 x 11 samples, window halved each time) around
    the best sample so far.
    """
    best = np.full(k, np.inf)
    rows = np.arange(k)
    for patch in patches:
        grid = np.linspace(0.0, 1.0, 121)
        s, t = np.meshgrid(grid, grid, indexing="ij")
        values = dist(np.broadcast_to(patch(s, t), (k, 121, 121, 3))).reshape(k, -1)
        i, j = np.unravel_index(np.argmin(values, axis=1), (121, 121))
        s0, t0, window, value = grid[i], grid[j], 2.0 / 120, values[rows, i * 121 + j]
        for _ in range(28):
            ss = np.linspace(np.maximum(s0 - window, 0.0), np.minimum(s0 + window, 1.0), 11,
                             axis=1)  # (K, 11)
            tt = np.linspace(np.maximum(t0 - window, 0.0), np.minimum(t0 + window, 1.0), 11,
                             axis=1)
            values = dist(patch(*np.broadcast_arrays(ss[:, :, None], tt[:, None, :])))
            values = values.reshape(k, -1)
            i, j = np.unravel_index(np.argmin(values, axis=1), (11, 11))
            s0, t0 = ss[rows, i], tt[rows, j]
            value = np.minimum(value, values[rows, i * 11 + j])
            window /= 2.0
        best = np.minimum(best, value)
    return best


def test_ridge_clearance_matches_brute_force() -> None:
    rng = np.random.default_rng(3)
    ridge = Ridge(center=[1.0, 0.1, 0.05], height=0.8, width=0.6, length=0.6,
                  rotation=rot_z(0.3)[:3, :3])
    patches = _ridge_surface(ridge)
    a, b, r = _random_capsules(rng, 240, np.array([0.3, -0.7, -0.3]), np.array([1.7, 0.9, 1.2]))
    ours = ridge.capsule_clearance(a, b, r)
    seg = np.linspace(a, b, 201, axis=1)  # (240, 201, 3)
    inside = ridge.contains(seg.reshape(-1, 3)).reshape(240, 201).any(axis=1)
    assert np.all(ours[inside] <= 0.0)  # a segment point inside: the capsule penetrates
    out = np.flatnonzero(~inside)
    ref = np.concatenate([  # 40 capsules at a time: ~60 MB of grid points
        _brute_force_distance(patches, lambda p, c=c: _point_segment_distance(p, a[c], b[c]),
                              len(c)) for c in np.array_split(out, -(-len(out) // 40))])
    apart = ref - r[out] > 1e-6
    # 1e-7 m absolute (the brute force's zoom resolves the minimum to ~1e-10 m).
    assert np.all(np.abs(ours[out][apart] - (ref - r[out])[apart]) <= 1e-7)
    touch = ref - r[out] < -1e-6
    assert np.all(ours[out][touch] <= 0.0)
    assert apart.sum() >= 150 and inside.sum() + touch.sum() >= 20


def test_ridge_depth_inside_matches_brute_force() -> None:
    rng = np.random.default_rng(4)
    ridge = Ridge()
    patches = _ridge_surface(ridge)
    points = ridge.sample_points(40, rng)
    sd = ridge.point_signed_distance(points)
    depth = _brute_force_distance(
        patches, lambda q: np.linalg.norm(q - points[:, None, None], axis=-1), len(points))
    assert np.all(np.abs(sd + depth) <= 1e-8)  # [m], absolute


def test_ellipse_distance_matches_scalar_minimisation() -> None:
    rng = np.random.default_rng(5)
    uv = np.concatenate([rng.uniform(-1.0, 1.0, (300, 2)), rng.uniform(-0.01, 0.01, (100, 2)),
                         [[0.0, 0.0], [0.1, 0.0], [0.0, 0.2], [0.5, 0.0], [0.0, 1.0]]])
    semi_u, semi_v = 0.3, 0.8
    ours = ellipse_distance(uv[:, 0], uv[:, 1], semi_u, semi_v)
    coarse = np.linspace(0.0, 2 * np.pi, 4001)
    for (u, v), value in zip(uv, ours, strict=True):
        def f(angle, u=u, v=v):
            return np.hypot(semi_u * np.cos(angle) - u, semi_v * np.sin(angle) - v)
        k = int(np.argmin(f(coarse)))
        res = minimize_scalar(f, bounds=(coarse[k] - 2e-3, coarse[k] + 2e-3), method="bounded",
                              options={"xatol": 1e-12})
        assert value == pytest.approx(min(res.fun, f(coarse[k])), abs=1e-9)
    # Swapping the axes is a reflection of the plane: same distances.
    np.testing.assert_allclose(ellipse_distance(uv[:, 1], uv[:, 0], semi_v, semi_u), ours,
                               atol=1e-14)


# ---- frames, shapes, sampling ----------------------------------------------------------------
@pytest.mark.parametrize("obstacle", [
    HalfSpace([0.2, -0.3, 1.0], 0.1),
    Box([0.3, 0.2, 0.5], [0.1, 0.2, 0.05], rot_x(0.4)[:3, :3] @ rot_y(1.1)[:3, :3]),
    Ridge(),
])
def test_expressed_in_round_trip(obstacle: Obstacle) -> None:
    rng = np.random.default_rng(6)
    assert isinstance(obstacle, Obstacle)
    frame = _random_frame(rng)
    a, b, r = _random_capsules(rng, 50, np.full(3, -0.5), np.full(3, 1.5))
    moved = obstacle.expressed_in(frame)
    inv = invert_transform(frame)
    a_new = a @ inv[:3, :3].T + inv[:3, 3]
    b_new = b @ inv[:3, :3].T + inv[:3, 3]
    np.testing.assert_allclose(moved.capsule_clearance(a_new, b_new, r),
                               obstacle.capsule_clearance(a, b, r), atol=1e-9)
    back = moved.expressed_in(inv)
    np.testing.assert_allclose(back.capsule_clearance(a, b, r),
                               obstacle.capsule_clearance(a, b, r), atol=1e-9)
    np.testing.assert_allclose(invert_transform(frame) @ frame, np.eye(4), atol=1e-12)


def test_clearance_broadcasts_over_leading_dims() -> None:
    rng = np.random.default_rng(7)
    a = rng.uniform(-1.0, 2.0, (4, 5, 3))
    b = a + 0.1
    for obstacle in (ground(), Box([1, 0, 0.5], [0.1, 0.2, 0.3]), Ridge()):
        out = obstacle.capsule_clearance(a, b, np.full(5, 0.05))
        assert out.shape == (4, 5)
        np.testing.assert_allclose(out[2], obstacle.capsule_clearance(a[2], b[2], 0.05))


def test_ground_and_ridge_basics() -> None:
    g = ground()
    assert g.capsule_clearance(np.array([0.0, 0.0, 0.5]), np.array([1.0, 0.0, 0.2]), 0.1) \
        == pytest.approx(0.1)
    assert g.capsule_clearance(np.array([0.0, 0.0, -0.5]), np.array([0.0, 0.0, 1.0]), 0.1) \
        == pytest.approx(-0.6)
    ridge = Ridge()
    assert ridge.volume == pytest.approx(np.pi * 0.3 * 0.8 / 2 * 0.6)
    # The top of the ridge is at z = 0.8 above its centre; a sphere 0.1 above it clears by 0.05.
    top = np.array([1.0, 0.0, 0.9])
    assert ridge.capsule_clearance(top, top, 0.05) == pytest.approx(0.05, abs=1e-12)
    assert ridge.contains(np.array([[1.0, 0.0, 0.4], [1.0, 0.0, -0.01], [1.31, 0, 0.01]])) \
        .tolist() == [True, False, False]


def test_sample_points_inside_uniform_and_deterministic() -> None:
    ridge = Ridge(center=[1.0, 0.0, 0.0], height=0.8, width=0.6, length=0.6)
    points = ridge.sample_points(20000, np.random.default_rng(8))
    assert points.shape == (20000, 3) and ridge.contains(points).all()
    again = ridge.sample_points(20000, np.random.default_rng(8))
    np.testing.assert_array_equal(points, again)
    local = points - ridge.center
    # Halves of the volume by symmetry, and the inner ellipse of half the area.
    inner = (local[:, 0] / 0.3) ** 2 + (local[:, 2] / 0.8) ** 2 <= 0.5
    se = 3.5 * np.sqrt(0.25 / len(points))  # 3.5 standard errors
    for fraction in ((local[:, 0] < 0).mean(), (local[:, 1] < 0).mean(), inner.mean()):
        assert fraction == pytest.approx(0.5, abs=se)
    # Height profile: P(z <= h s) = (s sqrt(1 - s^2) + asin s) / (pi / 2), here s = 1/2.
    zs = 0.5
    expected = (zs * np.sqrt(1 - zs**2) + np.arcsin(zs)) / (np.pi / 2)
    assert (local[:, 2] <= 0.4).mean() == pytest.approx(expected, abs=se)
    assert ridge.sample_points(0, np.random.default_rng(0)).shape == (0, 3)


# ---- validation and configuration ------------------------------------------------------------
@pytest.mark.parametrize("build, field", [
    (lambda: HalfSpace([0, 0, 0], 0.0), "normal"),
    (lambda: HalfSpace([0, 0, 1], np.nan), "offset"),
    (lambda: Box([0, 0], [1, 1, 1]), "center"),
    (lambda: Box([0, 0, 0], [1, 0, 1]), "half_extents"),
    (lambda: Box([0, 0, 0], [1, 1, 1], np.diag([1.0, 1.0, -1.0])), "rotation"),
    (lambda: Ridge(height=0.0), "height"),
    (lambda: Ridge(width=-1.0), "width"),
    (lambda: Ridge(length=np.inf), "length"),
    (lambda: ground().expressed_in(np.eye(4) * 2), "frame_in_current"),
])
def test_constructors_validate(build, field: str) -> None:
    with pytest.raises(ConfigError, match=field):
        build()


def test_environment_from_config() -> None:
    env = Environment.from_config({
        "ground": True,
        "ridge": {"center": [1, 0, 0], "height": 0.8, "width": 0.6, "length": 0.6},
        "obstacles": [{"type": "box", "center": [0.5, 0.5, 0.5], "half_extents": [0.1, 0.1, 0.1],
                       "rpy_deg": [0, 0, 90]},
                      {"type": "halfspace", "normal": [0, 0, -1], "offset": -2.0}],
    })
    filt = env.filter_obstacles()
    assert len(filt) == 3 and isinstance(filt[0], HalfSpace)
    assert not any(isinstance(o, Ridge) for o in filt)
    assert any(isinstance(o, Ridge) for o in env.shoulder_obstacles())
    np.testing.assert_allclose(filt[1].rotation, rot_z(np.pi / 2)[:3, :3], atol=1e-15)
    default = Environment.from_config({})
    # the schema's default reads h = 0.8 m as the full axis: the ridge is 0.4 m tall
    assert default.ground and default.ridge.height == 0.4 and default.obstacles == ()
    assert Environment.from_config({"ground": False}).filter_obstacles() == ()
    np.testing.assert_allclose(translation(np.ones(3))[:3, 3], 1.0)


@pytest.mark.parametrize("config, message", [
    ({"obstacles": [{"type": "halfspace", "normal": [0, 0, 1], "offset": 0},
                    {"type": "box", "center": [0, 0, 0], "half_extents": [1, -1, 1]}]},
     r"environment\.obstacles\[1\]\.half_extents"),
    ({"ridge": {"height": -0.8}}, r"environment\.ridge\.height"),
    ({"ridge": {"heigth": 0.8}}, r"environment\.ridge has unknown keys \['heigth'\]"),
    ({"ground": "yes"}, r"environment\.ground"),
    ({"obstacles": [{"type": "sphere"}]}, r"environment\.obstacles\[0\]\.type"),
    ({"obstacles": [{"type": "box", "center": [0, 0, 0]}]},
     r"environment\.obstacles\[0\]\.half_extents is required"),
    ({"obstacles": [{"type": "box", "center": [0, 0, 0], "half_extents": [1, 1, 1],
                     "rpy_deg": [0, 0]}]}, r"environment\.obstacles\[0\]\.rpy_deg"),
    ({"obstacles": [{"type": "halfspace", "normal": [0, 0, 1], "offset": 0, "x": 1}]},
     r"environment\.obstacles\[0\] has unknown keys"),
])
def test_environment_config_errors_name_the_key(config: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        Environment.from_config(config)


def test_quaternion_of_rotations_matches_pybullet_including_half_turns():
    import pybullet as pb

    from smmdesign.environment.transforms import quaternion_xyzw, rpy_to_matrix

    rng = np.random.default_rng(4)
    rots = [rpy_to_matrix(rng.uniform(-np.pi, np.pi, 3)) for _ in range(200)]
    rots += [np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])]
    for rot in rots:
        back = np.reshape(pb.getMatrixFromQuaternion(quaternion_xyzw(rot)), (3, 3))
        assert np.abs(back - rot).max() < 1e-9
