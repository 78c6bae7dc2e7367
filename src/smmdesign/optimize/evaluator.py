"""The shared evaluator of every optimizer: memoized, parallel scoring of grid designs.

An optimizer hands it positions; it snaps them to the search grid, evaluates each unique grid
design that is not memoized yet (in grid-index order, in parallel processes when threads > 1,
each result stored in the memo, e.g. the persistent design cache, as soon as it completes) and
returns the objective of every position. PSO is its first user; a new optimizer only decides
where to look next.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Callable, Mapping
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from types import TracebackType
from typing import Any, Protocol

import numpy as np

from smmdesign.design.space import SearchSpace
from smmdesign.errors import ConfigError
from smmdesign.optimize.cache import check_record

Objective = Callable[[np.ndarray], Mapping[str, Any]]
_START_METHOD = "spawn"  # workers never inherit locks, PyBullet clients or h5py handles
_PR_SET_PDEATHSIG = 1  # linux/prctl.h


class Memo(Protocol):
    """What the Evaluator needs from a cache: DesignCache satisfies it."""

    def get(self, rho: np.ndarray) -> dict[str, float] | None: ...
    def put(self, rho: np.ndarray, record: Mapping[str, Any]) -> None: ...


class _MemoryMemo:
    """The memo used when no persistent cache is given."""

    def __init__(self, space: SearchSpace) -> None:
        self.space = space
        self._rows: dict[tuple[int, ...], dict[str, float]] = {}

    def get(self, rho: np.ndarray) -> dict[str, float] | None:
        return self._rows.get(self.space.index(rho))  # type: ignore[arg-type]

    def put(self, rho: np.ndarray, record: Mapping[str, Any]) -> None:
        self._rows[self.space.index(rho)] = dict(record)  # type: ignore[index]


# ---- evaluation (also in worker processes) ------------------------------------------------------
_WORKER_OBJECTIVE: Objective | None = None


def _die_with_parent(parent_pid: int) -> None:
    """Make this worker die when the optimizer process does (Linux), so a killed run leaves
    no orphan evaluating queued designs whose results nobody stores."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)


def _init_worker(objective: Objective, parent_pid: int) -> None:
    global _WORKER_OBJECTIVE
    _die_with_parent(parent_pid)
    _WORKER_OBJECTIVE = objective


def _timed_call(objective: Objective, rho: np.ndarray) -> dict[str, float]:
    start = time.perf_counter()
    record = dict(objective(rho.copy()))
    record.setdefault("seconds", time.perf_counter() - start)
    return check_record(record)


def _worker_call(rho: np.ndarray) -> dict[str, float]:
    assert _WORKER_OBJECTIVE is not None, "worker not initialised"
    return _timed_call(_WORKER_OBJECTIVE, rho)


def _evaluate_pending(pending: list[np.ndarray], objective: Objective, memo: Memo,
                      pool: ProcessPoolExecutor | None) -> None:
    """Evaluate designs (in the given order) and put each record as soon as it completes."""
    if pool is None:
        for rho in pending:
            memo.put(rho, _timed_call(objective, rho))
        return
    futures: dict[Future[dict[str, float]], np.ndarray] = {
        pool.submit(_worker_call, rho): rho for rho in pending}
    failure: BaseException | None = None
    for fut in as_completed(futures):
        if fut.cancelled():
            continue
        error = fut.exception()
        if error is None:
            memo.put(futures[fut], fut.result())  # stored as soon as it completes
        elif failure is None:
            failure = error
            for other in futures:  # drop the queued ones; the running ones still finish
                other.cancel()
    if failure is not None:
        raise failure


def _evaluate_swarm(positions: np.ndarray, space: SearchSpace, objective: Objective, memo: Memo,
                    pool: ProcessPoolExecutor | None) -> tuple[np.ndarray, int]:
    """Objectives (n,) of snapped positions (n, d) and the number of new evaluations."""
    index = np.asarray(space.index(positions)).reshape(-1, space.dim)
    unique = np.unique(index, axis=0)  # lexicographic grid-index order
    pending = [space.value(k) for k in unique if memo.get(space.value(k)) is None]
    _evaluate_pending(pending, objective, memo, pool)
    values = np.empty(len(positions))
    for i, k in enumerate(index):
        row = memo.get(space.value(k))
        assert row is not None
        values[i] = row["objective"]
    return values, len(pending)



class Evaluator:
    """Memoized, parallel evaluation of grid designs (a context manager: it owns the workers).

    Args:
        objective: Picklable, deterministic rho (d,) -> {"objective": float (maximised), ...}.
        space: The search grid; positions are snapped to it.
        memo: Where records are looked up and stored (a DesignCache); in memory when None.
        threads: Worker processes for new evaluations (1: evaluate in this process).
    """

    def __init__(self, objective: Objective, space: SearchSpace, memo: Memo | None = None,
                 threads: int = 1) -> None:
        memo_space = getattr(memo, "space", space)
        if memo_space != space:
            raise ConfigError(f"the design cache was opened for another search space "
                              f"{memo_space.to_config()} than the one optimized "
                              f"{space.to_config()}")
        self.objective, self.space, self.threads = objective, space, int(threads)
        self.memo: Memo = memo if memo is not None else _MemoryMemo(space)
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> Evaluator:
        if self.threads > 1:
            self._pool = ProcessPoolExecutor(
                max_workers=self.threads, initializer=_init_worker,
                initargs=(self.objective, os.getpid()),
                mp_context=multiprocessing.get_context(_START_METHOD))
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def evaluate(self, positions: np.ndarray) -> tuple[np.ndarray, int]:
        """Objectives (n,) of positions (n, d) snapped to the grid, and how many designs were
        newly evaluated (the rest came from the memo)."""
        return _evaluate_swarm(np.asarray(positions, float), self.space, self.objective,
                               self.memo, self._pool)

    def record(self, rho: np.ndarray) -> dict[str, float] | None:
        """The memoized record of the grid design nearest to rho, or None."""
        return self.memo.get(self.space.snap(rho))
