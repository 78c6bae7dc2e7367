"""The forearm in the canopy: environment.canopy_collision and the ridge in the Filter."""

import numpy as np
import pytest

from smmdesign.design import base_poses, shoulder_feasible
from smmdesign.environment import Ridge, from_config
from smmdesign.environment.canopy import CanopyObstacle
from smmdesign.errors import ConfigError
from smmdesign.robot import load_xarm7
from smmdesign.smm.filter.clearance import capsules_in_base, obstacle_clearance


def test_canopy_obstacle_checks_only_its_links_exactly():
    robot = load_xarm7()
    rng = np.random.default_rng(21)
    q = robot.random_configurations(300, rng)
    ridge = Ridge(center=np.array([0.45, 0.0, -0.2]), height=0.6, width=0.5, length=0.5)
    links = robot.link_poses(q)
    canopy = CanopyObstacle(ridge, (2, 3, 4))
    mine = obstacle_clearance(robot, links, [canopy])
    # Reference: the ridge's own exact clearance of the selected links' capsules only.
    a, b = capsules_in_base(robot, links)
    sel = np.isin(robot.capsules.link, (2, 3, 4))
    ref = ridge.capsule_clearance(a[:, sel], b[:, sel], robot.capsules.radius[sel]).min(axis=1)
    assert 0.05 < (ref <= 0).mean() < 0.95
    assert np.array_equal(mine > 0, ref > 0)  # the box shortcut keeps every verdict
    touching = ref <= 0
    assert np.array_equal(mine[touching], ref[touching])  # same depths where in contact
    assert np.all(mine >= ref)  # elsewhere an upper bound (capsules outside the box skipped)
    # Every moving link: at least as many collisions.
    every = obstacle_clearance(robot, links, [ridge])
    assert np.all((mine <= 0) <= (every <= 0)) and (every <= 0).sum() > (mine <= 0).sum()
    assert not np.isfinite(mine).all()  # some samples are decided by the box alone


def test_canopy_modes_from_config():
    paper = from_config({})
    assert paper.canopy_collision == "shoulders"
    assert not any(isinstance(o, CanopyObstacle) for o in paper.filter_obstacles())
    links = from_config({"canopy_collision": "links", "canopy_links": [1, 2, 3]})
    (canopy,) = [o for o in links.filter_obstacles() if isinstance(o, CanopyObstacle)]
    assert canopy.links == (1, 2, 3)
    assert isinstance(canopy.expressed_in(np.eye(4)), CanopyObstacle)
    none = from_config({"canopy_collision": "none"})
    assert none.ridge not in none.shoulder_obstacles()
    with pytest.raises(ConfigError, match="canopy_collision"):
        from_config({"canopy_collision": "leaves"})
    with pytest.raises(ConfigError, match="canopy_links"):
        from_config({"canopy_collision": "links", "canopy_links": [0, 8]})


def test_canopy_none_frees_shoulders_inside_the_ridge():
    robot = load_xarm7()
    rho = np.array([1.0, 0.2, 0.4, 0.0, 0.0])  # shoulders inside the ridge (centred at x = 1)
    assert base_poses(rho)[0][0, 3] == 1.0
    assert not shoulder_feasible(robot, rho, from_config({}))
    assert shoulder_feasible(robot, rho, from_config({"canopy_collision": "none"}))
