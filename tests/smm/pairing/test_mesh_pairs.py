"""Arm–arm verdicts decided on the meshes: two Pandas at the expert design.

With capsules alone no target pair of the training set is compatible for two Pandas at the
expert design (the two link-7 capsules, rigid for a target, overlap at the task's 12 cm offset
while the link-7 meshes stay apart). With the arm–arm mesh decisions pair 3 has compatible
configurations; the pair reported is checked on the meshes, link by link (coal, every link of
one arm against every link of the other), independently of the pair kernel's bookkeeping.
"""

from __future__ import annotations

import numpy as np
import pytest

from smmdesign.config import load_config
from smmdesign.design.settings import DesignSettings
from smmdesign.smm.mesh_verdict import collide, parts_of
from smmdesign.study_model import MODEL_SECTIONS, StudyModel
from smmdesign.task.settings import TaskSettings

PAIR = 3  # of the training set (the pair of the verdicts' investigation)


def _model(band: float) -> StudyModel:
    cfg = load_config(["config/config.yaml", "config/panda.yaml"])
    cfg["smm"]["arm_arm_mesh_band"] = band
    return StudyModel.from_config({k: cfg.get(k) for k in MODEL_SECTIONS})


@pytest.fixture(scope="module")
def expert_pair():
    cfg = load_config(["config/config.yaml", "config/panda.yaml"])
    model = _model(0.0)
    ts = TaskSettings.from_config(cfg["tasks"]).generate(model.environment.ridge, "train")
    one = ts.subset(np.arange(PAIR, PAIR + 1), ts.attrs)
    return DesignSettings.from_config(cfg["design"]).expert, one


def test_two_pandas_fit_at_the_expert_design_on_the_meshes(expert_pair) -> None:
    rho, tasks = expert_pair
    capsules = _model(0.0).evaluate(rho, tasks)
    assert capsules.reachable.all()  # each arm alone reaches its target
    assert not capsules.pair_feasible[0]  # the capsules' verdict
    model = _model(0.02)
    ev = model.evaluate(rho, tasks)
    assert ev.pair_feasible[0]
    assert 0.0 < ev.compatible_fraction[0] < 1.0
    # The best pair, checked on the meshes: every link of arm 0 against every link of arm 1.
    robot = model.robot_model
    parts = parts_of(robot)
    assert parts is not None
    poses = [ev.base_in_world[k] @ robot.link_poses(ev.best_q[0, k][None])[0] for k in range(2)]
    for i in range(8):
        for j in range(8):
            assert not collide(parts, i, parts.transform(poses[0][i], i), parts, j,
                               parts.transform(poses[1][j], j)), (i, j)
    assert robot.within_limits(ev.best_q[0]).all()


def test_hull_proofs_change_no_verdict(expert_pair, monkeypatch: pytest.MonkeyPatch) -> None:
    """The same results with every mesh decision taken by coal (no separation proofs), on the
    first 8 training pairs (pairs 3 and 6 fit)."""
    import smmdesign.smm.pairing.mesh_decision as mesh_decision

    rho, _ = expert_pair
    cfg = load_config(["config/config.yaml", "config/panda.yaml"])
    model = _model(0.02)
    ts = TaskSettings.from_config(cfg["tasks"]).generate(model.environment.ridge, "train")
    some = ts.subset(np.arange(8), ts.attrs)
    fast = model.evaluate(rho, some)
    monkeypatch.setattr(mesh_decision, "hulls_apart",
                        lambda *args: np.zeros(args[10].size, dtype=bool))
    slow = model.evaluate(rho, some)
    assert fast.pair_feasible.sum() >= 2
    np.testing.assert_array_equal(fast.pair_feasible, slow.pair_feasible)
    np.testing.assert_allclose(fast.compatible_fraction, slow.compatible_fraction, rtol=1e-12)
    np.testing.assert_allclose(fast.pair_md, slow.pair_md, rtol=1e-12)
    np.testing.assert_array_equal(fast.pair_m, slow.pair_m)


def test_free_rotation_keeps_the_mesh_decisions(expert_pair) -> None:
    """A cutter free to turn about its axis (k = 2 for C, rotation 0 among them) keeps what the
    mesh band finds at k = 1: pair 3 still fits, with at least its compatible pairs."""
    rho, tasks = expert_pair
    cfg = load_config(["config/config.yaml", "config/panda.yaml"])
    cfg["metric"]["free_rotation"] = {"C": {"samples": 2}}
    model = StudyModel.from_config({k: cfg.get(k) for k in MODEL_SECTIONS})
    one = _model(0.02).evaluate(rho, tasks)
    two = model.evaluate(rho, tasks)
    assert one.pair_feasible[0] and two.pair_feasible[0]
    assert two.pair_m[0] >= one.pair_m[0]
