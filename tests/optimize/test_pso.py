"""Tests of smmdesign.optimize.pso: grid-snapped, memoized, deterministic, resumable PSO."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from smmdesign.design import SearchSpace
from smmdesign.errors import ConfigError
from smmdesign.optimize import DesignCache, run_pso

TINY = SearchSpace.from_config({
    "x": {"min": 0.0, "max": 0.2, "step": 0.05},
    "y": {"min": 0.2, "max": 0.4, "step": 0.05},
    "z": {"min": 0.2, "max": 0.6, "step": 0.1},
    "pitch_deg": {"min": -20.0, "max": 20.0, "step": 10.0},
    "camber_deg": {"min": -20.0, "max": 20.0, "step": 10.0},
})
OPTIMUM = np.array([0.1, 0.3, 0.4, 10.0, -10.0])  # a grid point of TINY
META = {"metric": "quadratic", "version": 1}
COMPARED = ["iteration", "best_objective", "mean_objective", "n_new_evaluations",
            "n_cache_hits"]


@dataclass(frozen=True)
class Quadratic:
    """Picklable analytic objective, maximal (1.0) at OPTIMUM; logs each finished evaluation."""

    log: str | None = None
    delay: float = 0.0  # [s] per evaluation, to make a run slow enough to kill

    def __call__(self, rho: np.ndarray) -> dict[str, float]:
        if self.delay:
            time.sleep(self.delay)
        scaled = (rho - OPTIMUM) / (TINY.upper - TINY.lower)
        value = 1.0 - float((scaled**2).sum())
        if self.log:
            with open(self.log, "a") as f:
                f.write(",".join(repr(float(v)) for v in rho) + "\n")
        return {"objective": value, "md": value / 2, "success_rate": float(value > 0.9)}


def _logged(path: Path) -> list[tuple[float, ...]]:
    if not path.exists():
        return []
    return [tuple(float(v) for v in line.split(",")) for line in path.read_text().splitlines()]


def _cached(cache: DesignCache) -> set[tuple[float, ...]]:
    table = cache.records()
    return set(map(tuple, table[["x", "y", "z", "pitch_deg", "camber_deg"]].to_numpy().tolist()))


def test_finds_the_grid_optimum_on_grid_positions():
    # The paper's settings: 30 particles, 10 iterations (found OPTIMUM for seeds 0-19).
    result = run_pso(Quadratic(), TINY, n_particles=30, iterations=10, seed=0)
    np.testing.assert_array_equal(result.best_rho, OPTIMUM)
    assert result.best_value == 1.0 and result.best_record["md"] == 0.5
    assert result.positions.shape == (10, 30, 5) and result.objectives.shape == (10, 30)
    assert np.all(TINY.contains(result.positions.reshape(-1, 5), tol=0.0))
    # Objectives are those of the snapped positions; the best is the best ever seen.
    expected = np.array([Quadratic()(p)["objective"] for p in result.positions.reshape(-1, 5)])
    np.testing.assert_allclose(result.objectives.ravel(), expected)
    assert result.best_value == result.objectives.max()
    history = result.history
    assert list(history["iteration"]) == list(range(10))
    assert np.all(np.diff(history["best_objective"]) >= 0)
    np.testing.assert_allclose(history["mean_objective"], result.objectives.mean(axis=1))
    assert np.all(history["n_new_evaluations"] + history["n_cache_hits"] == 30)
    # Each distinct design is evaluated exactly once.
    n_distinct = len(np.unique(result.positions.reshape(-1, 5), axis=0))
    assert result.evaluations == history["n_new_evaluations"].sum() == n_distinct
    assert result.distinct_designs == n_distinct and result.evaluation_seconds > 0
    assert result.cache_hits == 300 - n_distinct
    assert history.loc[9, ["best_x", "best_pitch_deg"]].tolist() == [0.1, 10.0]


def test_same_result_with_one_or_two_processes(tmp_path):
    runs = {}
    for threads in (1, 2):
        log = tmp_path / f"log{threads}.txt"
        cache = DesignCache(tmp_path / f"cache{threads}.h5", TINY, META)
        runs[threads] = run_pso(Quadratic(log=str(log)), TINY, n_particles=8, iterations=4,
                                seed=5, cache=cache, threads=threads)
        logged = _logged(log)
        assert len(logged) == len(set(logged)) == runs[threads].evaluations == len(cache)
        assert set(logged) == _cached(cache)
    one, two = runs[1], runs[2]
    np.testing.assert_array_equal(one.best_rho, two.best_rho)
    assert one.best_value == two.best_value
    np.testing.assert_array_equal(one.positions, two.positions)
    np.testing.assert_array_equal(one.objectives, two.objectives)
    pd.testing.assert_frame_equal(one.history[COMPARED], two.history[COMPARED])


def test_memoized_designs_are_not_evaluated_again(tmp_path):
    log = tmp_path / "log.txt"
    path = tmp_path / "cache.h5"
    first = run_pso(Quadratic(log=str(log)), TINY, n_particles=10, iterations=6, seed=1,
                    cache=DesignCache(path, TINY, META))
    n_first = len(_logged(log))
    assert n_first == first.evaluations > 0
    # Same seed, existing cache: nothing new, same answer.
    again = run_pso(Quadratic(log=str(log)), TINY, n_particles=10, iterations=6, seed=1,
                    cache=DesignCache(path, TINY, META))
    assert again.evaluations == 0 and again.cache_hits == 60
    assert again.distinct_designs == first.distinct_designs == first.evaluations
    assert again.evaluation_seconds == pytest.approx(first.evaluation_seconds)
    assert len(_logged(log)) == n_first
    np.testing.assert_array_equal(again.best_rho, first.best_rho)
    np.testing.assert_array_equal(again.positions, first.positions)
    assert list(again.history["n_new_evaluations"]) == [0] * 6
    # Another seed on the same cache evaluates only designs the cache lacks.
    cache = DesignCache(path, TINY, META)
    before = _cached(cache)
    other = run_pso(Quadratic(log=str(log)), TINY, n_particles=10, iterations=6, seed=2,
                    cache=cache)
    new = _logged(log)[n_first:]
    assert len(new) == other.evaluations == len(set(new))
    assert not set(new) & before
    assert _cached(cache) == before | set(new)


def test_global_numpy_rng_is_neither_used_nor_disturbed():
    class NoisyQuadratic(Quadratic):
        def __call__(self, rho):
            np.random.random(7)  # noqa: NPY002 (an objective using the global RNG)
            return super().__call__(rho)

    np.random.seed(123)  # noqa: NPY002
    state = np.random.get_state()[1].copy()  # noqa: NPY002
    quiet = run_pso(Quadratic(), TINY, n_particles=6, iterations=4, seed=9)
    np.testing.assert_array_equal(np.random.get_state()[1], state)  # noqa: NPY002
    noisy = run_pso(NoisyQuadratic(), TINY, n_particles=6, iterations=4, seed=9)
    np.testing.assert_array_equal(quiet.positions, noisy.positions)
    different = run_pso(Quadratic(), TINY, n_particles=6, iterations=4, seed=10)
    assert not np.array_equal(quiet.positions, different.positions)


def test_on_iteration_and_validation():
    seen = []
    run_pso(Quadratic(), TINY, n_particles=4, iterations=3, seed=0, on_iteration=seen.append)
    assert [info.iteration for info in seen] == [0, 1, 2]
    assert seen[0].positions.shape == (4, 5) and seen[-1].best_value >= seen[0].best_value
    with pytest.raises(ConfigError, match="n_particles"):
        run_pso(Quadratic(), TINY, n_particles=0)
    with pytest.raises(ConfigError, match="inertia"):
        run_pso(Quadratic(), TINY, inertia=float("nan"))
    with pytest.raises(ConfigError, match="objective"):
        run_pso(lambda rho: {"value": 1.0}, TINY, n_particles=2, iterations=1)


@dataclass(frozen=True)
class FailsAt(Quadratic):
    """Raises for designs with x above a threshold."""

    x_max: float = 0.1

    def __call__(self, rho):
        if rho[0] > self.x_max:
            raise RuntimeError(f"cannot evaluate x = {rho[0]}")
        return super().__call__(rho)


def test_worker_failure_propagates_and_keeps_finished_results(tmp_path):
    cache = DesignCache(tmp_path / "c.h5", TINY, META)
    with pytest.raises(RuntimeError, match="cannot evaluate"):
        run_pso(FailsAt(), TINY, n_particles=12, iterations=3, seed=0, cache=cache, threads=2)
    assert len(cache) > 0  # what finished before the failure is kept
    assert np.all(cache.records()["x"] <= 0.1)


def test_cache_of_another_space_is_refused(tmp_path):
    cache = DesignCache(tmp_path / "c.h5", SearchSpace.paper(), META)
    with pytest.raises(ConfigError, match="another search space"):
        run_pso(Quadratic(), TINY, n_particles=2, iterations=1, cache=cache)


_RUNNER = """
import sys
sys.path.insert(0, {tests!r})
from test_pso import META, TINY, Quadratic
from smmdesign.optimize import DesignCache, run_pso
if __name__ == "__main__":
    cache = DesignCache(sys.argv[1], TINY, META)
    run_pso(Quadratic(log=sys.argv[2], delay=0.05), TINY, n_particles=10, iterations=8, seed=3,
            cache=cache, threads=int(sys.argv[3]))
    print("finished")
"""


@pytest.mark.parametrize("threads", [1, 2])
def test_sigkill_resume(tmp_path, threads):
    reference = run_pso(Quadratic(), TINY, n_particles=10, iterations=8, seed=3)
    script = tmp_path / "runner.py"
    script.write_text(_RUNNER.format(tests=str(Path(__file__).parent)))
    cache_file, log1, log2 = tmp_path / "cache.h5", tmp_path / "log1.txt", tmp_path / "log2.txt"
    proc = subprocess.Popen([sys.executable, str(script), str(cache_file), str(log1),
                             str(threads)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while len(_logged(log1)) < 15:
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() < deadline, "the PSO subprocess made no progress"
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)  # the PSO process only, not its workers
        proc.wait()
        time.sleep(0.3)  # orphaned workers finish (and log) their running evaluation
    finally:
        proc.kill()
        proc.wait()
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever is left of the session we started
        except ProcessLookupError:
            pass
    assert proc.returncode == -signal.SIGKILL
    before_kill = set(_logged(log1))
    assert len(before_kill) < reference.evaluations  # killed mid-run
    # The cache survived the kill intact; at most the evaluations in flight are lost.
    cache = DesignCache(cache_file, TINY, META)
    cached = _cached(cache)
    assert cached <= before_kill and len(before_kill - cached) <= threads
    resumed = run_pso(Quadratic(log=str(log2)), TINY, n_particles=10, iterations=8, seed=3,
                      cache=cache)
    again = _logged(log2)
    assert not set(again) & cached  # nothing the cache held is evaluated again
    assert len(set(again) & before_kill) <= threads
    np.testing.assert_array_equal(resumed.best_rho, reference.best_rho)
    assert resumed.best_value == reference.best_value
    np.testing.assert_array_equal(resumed.positions, reference.positions)
    assert resumed.evaluations == reference.evaluations - len(cached)


def test_pyswarms_leaves_logging_and_working_directory_alone(tmp_path):
    import subprocess
    import sys

    code = ("import logging; from smmdesign.optimize.pso import run_pso\n"
            "from smmdesign.design import SearchSpace\n"
            "sp = SearchSpace(lower=[0,0,0,0,0], upper=[1,1,1,1,1], step=[0.5]*5)\n"
            "n = len(logging.getLogger().handlers)\n"
            "run_pso(lambda r: {'objective': -float(sum(r))}, sp, n_particles=3, iterations=2)\n"
            "assert len(logging.getLogger().handlers) == n\n")
    subprocess.run([sys.executable, "-c", code], cwd=tmp_path, check=True)
    assert not (tmp_path / "report.log").exists()
