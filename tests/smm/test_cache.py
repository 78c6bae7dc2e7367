"""SMM cache: layout, round trip and refusals."""

import h5py
import numpy as np
import pytest

from smmdesign.environment import Ridge
from smmdesign.errors import ArtifactError
from smmdesign.metric import MetricSettings
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm import SmmSettings, read_smm_cache
from smmdesign.study_model import StudyModel
from smmdesign.task import generate_taskset

PAPER = MetricSettings(arm_arm=False)  # the paper's per-arm model


@pytest.fixture(scope="module")
def cache_file(tmp_path_factory):
    tasks = generate_taskset(Ridge(), 4, seed=3)
    rho = np.array([0.3, 0.2, 0.5, 90.0, 25.0])
    model = StudyModel(RobotSettings(tool_offset=(0.01, -0.02, 0.12)), smm=SmmSettings(2.0, 0.1),
                       metric=PAPER)
    ev = model.evaluate(rho, tasks, record=True)
    path = tmp_path_factory.mktemp("smm") / "cache.h5"
    model.write_smm_cache(path, ev, rho)
    return path, ev


def test_round_trip_keeps_every_sample(cache_file, robot_tool):
    path, ev = cache_file
    data = read_smm_cache(path)
    assert data["attrs"]["complete"] and data["attrs"]["robot_model_hash"] == robot_tool.model_hash
    assert data["attrs"]["md"] == pytest.approx(ev.md)
    for arm in range(2):
        g = data[f"arm{arm}"]
        smm = ev.smm[arm]
        assert np.array_equal(g["q"], smm.q) and np.array_equal(g["stage"], smm.stage)
        assert np.array_equal(g["feasible"], smm.feasible)
        assert np.allclose(g["target_md"], ev.target_md[:, arm])
        assert g["q"].shape == (len(smm), 7) and g["mu"].shape == (len(smm),)
    assert np.array_equal(data["pairs"]["success"], ev.reachable.all(axis=1))
    assert not list(path.parent.glob("*.tmp"))


def test_one_arm_cache_and_per_arm_tool_hashes(tmp_path, robot):
    from smmdesign.design import TableMount
    from smmdesign.robot.registry import ROBOTS
    from smmdesign.robot.tool import attach_tool

    tasks = generate_taskset(Ridge(), 3, seed=4)
    tools = ROBOTS["xarm7"].default_tools()
    rho = np.array([0.3, 0.0, 0.3, 20.0])
    model = StudyModel(RobotSettings(tool_offset=(0.0, 0.0, 0.0), tools=tools),
                       smm=SmmSettings(2.0, 0.1), metric=PAPER, parameterization=TableMount())
    ev = model.evaluate(rho, tasks, record=True)
    model.write_smm_cache(tmp_path / "t.h5", ev, rho)
    data = read_smm_cache(tmp_path / "t.h5")
    assert [k for k in data if k.startswith("arm")] == ["arm0"]
    assert data["attrs"]["parameterization"] == "table" and data["attrs"]["n_arms"] == 1
    assert list(data["attrs"]["design_fields"]) == ["x", "y", "z", "tilt_deg"]
    assert data["arm0"]["attrs"]["reaches"] == "P"
    # arm 0 reaches P: it carries the pepper tool, and its hash is the tool-carrying model's
    assert data["arm0"]["attrs"]["model_hash"] == attach_tool(robot, tools.pepper).model_hash
    assert data["arm0"]["attrs"]["model_hash"] != robot.model_hash


def test_refuses_incomplete_and_foreign_files(cache_file, tmp_path):
    path, _ = cache_file
    bad = tmp_path / "bad.h5"
    bad.write_bytes(path.read_bytes())
    with h5py.File(bad, "a") as f:
        f.attrs["complete"] = False
    with pytest.raises(ArtifactError, match="incomplete"):
        read_smm_cache(bad)
    with h5py.File(bad, "a") as f:
        f.attrs["complete"] = True
        f.attrs["schema_version"] = 99
    with pytest.raises(ArtifactError, match="schema_version"):
        read_smm_cache(bad)
    text = tmp_path / "text.h5"
    text.write_text("not hdf5")
    with pytest.raises(ArtifactError, match="not an HDF5"):
        read_smm_cache(text)
    with pytest.raises(ArtifactError, match="does not exist"):
        read_smm_cache(tmp_path / "missing.h5")


def test_atomic_writes_leave_no_temp_files_and_normal_permissions(tmp_path):
    import os

    from smmdesign.artifacts import atomic_path, write_json

    write_json(tmp_path / "a.json", {"x": 1})
    umask = os.umask(0)
    os.umask(umask)
    assert (tmp_path / "a.json").stat().st_mode & 0o777 == 0o666 & ~umask
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "b.json") as tmp:
        tmp.write_text("half")
        raise RuntimeError("interrupted")
    assert not (tmp_path / "b.json").exists() and list(tmp_path.iterdir()) == [tmp_path / "a.json"]
