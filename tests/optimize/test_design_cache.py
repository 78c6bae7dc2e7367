"""Tests of smmdesign.optimize.cache: the persistent HDF5 memo of design evaluations."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

import smmdesign
from smmdesign.artifacts import SCHEMA_VERSION
from smmdesign.design import SearchSpace
from smmdesign.errors import ArtifactError, ConfigError
from smmdesign.optimize.cache import DesignCache, cache_path, meta_hash

META = {"metric": "md", "taskset_hash": "abc123", "robot_hash": "feed", "step_deg": 0.5}
EXPERT = np.array([0.175, 0.35, 0.4, 0.0, 0.0])


@pytest.fixture
def space():
    return SearchSpace.paper()


def test_put_get_contains_len(tmp_path, space):
    cache = DesignCache(tmp_path / "c.h5", space, META)
    assert len(cache) == 0 and EXPERT not in cache and cache.get(EXPERT) is None
    cache.put(EXPERT, {"objective": 0.02, "success_rate": 0.7, "md": 0.02, "m": 0.05,
                       "seconds": 3.0})
    assert EXPERT in cache and len(cache) == 1
    # Keyed by grid index: a nearby off-grid design maps to the same record.
    assert cache.get(EXPERT + [0.004, 0.0, 0.0, 1.0, -2.0]) == {
        "objective": 0.02, "success_rate": 0.7, "md": 0.02, "m": 0.05, "seconds": 3.0}
    cache.put(EXPERT + [0.025, 0, 0, 0, 0], {"objective": 0.01})  # no extras, no seconds
    assert np.isnan(cache.get(EXPERT + [0.025, 0, 0, 0, 0])["seconds"])
    assert "success_rate" not in cache.get(EXPERT + [0.025, 0, 0, 0, 0])


def test_persists_across_instances(tmp_path, space):
    path = tmp_path / "c.h5"
    cache = DesignCache(path, space, META)
    rng = np.random.default_rng(0)
    designs = space.sample(20, rng)
    for i, rho in enumerate(designs):
        cache.put(rho, {"objective": float(i), "md": i / 10})
    again = DesignCache(path, space, dict(META))
    assert len(again) == len(cache)
    for i, rho in enumerate(designs):
        got = again.get(rho)
        assert got["objective"] == i and got["md"] == i / 10 and np.isnan(got["seconds"])
    table = again.records()
    assert list(table.columns[:5]) == ["x", "y", "z", "pitch_deg", "camber_deg"]
    assert {"objective", "md", "seconds", "k_x"} <= set(table.columns)
    np.testing.assert_array_equal(table[["x", "y", "z", "pitch_deg", "camber_deg"]].to_numpy(),
                                  space.value(np.array(list(again))))
    np.testing.assert_array_equal(table["objective"], np.arange(20.0))  # evaluation order


def test_file_layout_and_attrs(tmp_path, space):
    path = tmp_path / "c.h5"
    cache = DesignCache(path, space, META)
    cache.put(EXPERT, {"objective": 0.5, "success_rate": 1.0})
    with h5py.File(path, "r") as f:
        assert bool(f.attrs["complete"]) is True
        assert f.attrs["schema_version"] == SCHEMA_VERSION
        assert f.attrs["package_version"] == smmdesign.__version__
        assert f.attrs["meta_hash"] == meta_hash(META)
        assert f.attrs["meta.metric"] == '"md"'
        np.testing.assert_array_equal(f["index"][()], [[9, 6, 8, 18, 18]])
        np.testing.assert_array_equal(f["rho"][()], [EXPERT])
        assert f["objective"][0] == 0.5 and f["success_rate"][0] == 1.0
        assert f["index"].dtype.kind == "i"


def test_meta_or_space_mismatch_is_refused_or_ignored(tmp_path, space):
    path = tmp_path / "c.h5"
    DesignCache(path, space, META).put(EXPERT, {"objective": 1.0})
    with pytest.raises(ArtifactError, match="meta"):
        DesignCache(path, space, {**META, "metric": "m"})
    other = SearchSpace.from_config({**space.to_config(),
                                     "x": {"min": 0.0, "max": 0.5, "step": 0.05}})
    with pytest.raises(ArtifactError, match="search space"):
        DesignCache(path, other, META)
    with pytest.warns(UserWarning, match="starting a fresh cache"):
        fresh = DesignCache(path, space, {**META, "metric": "m"}, on_mismatch="fresh")
    assert len(fresh) == 0
    # The original file is untouched until the fresh cache writes.
    assert len(DesignCache(path, space, META)) == 1


def test_incomplete_or_corrupt_file_is_refused(tmp_path, space):
    path = tmp_path / "c.h5"
    DesignCache(path, space, META).put(EXPERT, {"objective": 1.0})
    with h5py.File(path, "a") as f:
        f.attrs["complete"] = False
    with pytest.raises(ArtifactError, match="incomplete"):
        DesignCache(path, space, META)
    path.write_bytes(b"not an hdf5 file")
    with pytest.raises(ArtifactError, match="unreadable"):
        DesignCache(path, space, META)


def test_failed_write_leaves_the_old_file(tmp_path, space, monkeypatch):
    path = tmp_path / "c.h5"
    cache = DesignCache(path, space, META)
    cache.put(EXPERT, {"objective": 1.0})
    before = path.read_bytes()

    def broken(*args, **kwargs):
        raise KeyboardInterrupt  # stands in for a kill in the middle of writing

    monkeypatch.setattr(h5py.Group, "create_dataset", broken)
    with pytest.raises(KeyboardInterrupt):
        cache.put(EXPERT + [0.025, 0, 0, 0, 0], {"objective": 2.0})
    monkeypatch.undo()
    assert path.read_bytes() == before
    leftovers = sorted(p.name for p in tmp_path.iterdir())
    assert leftovers == ["c.h5", "c.h5.lock"]  # no temporary file left (the lock file stays)
    assert len(DesignCache(path, space, META)) == 1


def test_bad_records_are_rejected(tmp_path, space):
    cache = DesignCache(tmp_path / "c.h5", space, META)
    with pytest.raises(ConfigError, match="objective"):
        cache.put(EXPERT, {"md": 1.0})
    with pytest.raises(ConfigError, match="must be a number"):
        cache.put(EXPERT, {"objective": 1.0, "note": "text"})
    with pytest.raises(ConfigError, match="finite"):
        cache.put(EXPERT, {"objective": float("nan")})
    assert len(cache) == 0 and not (tmp_path / "c.h5").exists()


def test_cache_path_depends_on_meta_and_space(tmp_path, space):
    a = cache_path(tmp_path, "pso-MD", META, space)
    assert a == cache_path(tmp_path, "pso-MD", dict(reversed(list(META.items()))), space)
    assert a != cache_path(tmp_path, "pso-MD", {**META, "step_deg": 0.25}, space)
    other = SearchSpace.from_config({**space.to_config(),
                                     "y": {"min": 0.2, "max": 0.4, "step": 0.05}})
    assert a != cache_path(tmp_path, "pso-MD", META, other)
    assert a.name.startswith("pso-MD-") and a.suffix == ".h5"


def _put_many(path: str, start: int, n: int) -> None:
    space = SearchSpace.paper()
    cache = DesignCache(path, space, META)
    for k in range(start, start + n):
        cache.put(space.value((k % 31, 0, 0, 0, 0)), {"objective": float(k), "md": 0.5})


def test_processes_sharing_a_cache_keep_every_record(tmp_path, space):
    """Two processes putting into one file at the same time: the union survives, and a cache
    opened before sees the other process's records on a miss."""
    import multiprocessing

    path = tmp_path / "shared.h5"
    early = DesignCache(path, space, META)
    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_put_many, args=(str(path), start, 15)) for start in (0, 15)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
        assert p.exitcode == 0
    late = DesignCache(path, space, META)
    assert len(late) == 30
    assert {late.get(space.value((k, 0, 0, 0, 0)))["objective"] for k in range(30)} == set(
        map(float, range(30)))
    assert early.get(space.value((29, 0, 0, 0, 0)))["objective"] == 29.0  # refreshed on a miss
    early.put(space.value((30, 0, 0, 0, 0)), {"objective": 30.0})  # merges, does not overwrite
    assert len(DesignCache(path, space, META)) == 31
