"""PSO over the design grid with memoized evaluations (paper Secs. III and IV-D).

The swarm is pyswarms' global-best PSO, stepped through its backend (`create_swarm`, `Star`
topology, `compute_pbest`): each iteration hands the particles to the shared Evaluator
(optimize/evaluator.py: snapped to the grid, each unique design not memoized yet evaluated in
grid-index order, in parallel processes when threads > 1, stored in the design cache as soon as it
completes), then moves the swarm. pyswarms minimises, so its cost is -objective.

Determinism: the initial positions come from a seeded numpy Generator; pyswarms draws from the
global numpy RNG, so it runs on its own seeded global state, swapped in around every pyswarms
call and out again. Evaluations run elsewhere (or do not touch that state), so the trajectory
depends only on the seed and the objective values, not on `threads` or on what was cached: a
killed run resumed with the same seed and cache replays the same trajectory at no cost up to
where it was killed.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from smmdesign.design.space import SearchSpace
from smmdesign.optimize.evaluator import Evaluator, Memo, Objective
from smmdesign.optimize.pso_settings import validate_pso


@dataclass(frozen=True)
class IterationInfo:
    """What on_iteration receives after each iteration."""

    iteration: int
    positions: np.ndarray  # (n_particles, d) snapped designs evaluated this iteration
    objectives: np.ndarray  # (n_particles,)
    best_rho: np.ndarray  # (d,) best design so far
    best_value: float
    n_new_evaluations: int
    n_cache_hits: int
    seconds: float


@dataclass(frozen=True)
class PSOResult:
    """Outcome of run_pso.

    Attributes:
        best_rho: (5,) best grid design found.
        best_value: Its objective.
        best_record: Its full record (objective, extra columns, seconds).
        evaluations: Objective evaluations made by this run (memoized designs excluded).
        cache_hits: Particle evaluations answered by the memo (n_particles * iterations -
            evaluations).
        history: One row per iteration: iteration, best_objective, mean_objective,
            n_new_evaluations, n_cache_hits, seconds, best_<field> for the design fields.
        positions: (iterations, n_particles, 5) snapped designs of every iteration.
        objectives: (iterations, n_particles) their objectives.
        seconds: Wall time of the run [s].
        distinct_designs: Number of distinct grid designs the swarm visited, i.e. the cost of
            the run from an empty cache; the same for a fresh, a resumed or a replayed run.
        evaluation_seconds: Sum of the recorded evaluation times of those designs [s] (NaN
            entries skipped); like distinct_designs, independent of what was cached before.
    """

    best_rho: np.ndarray
    best_value: float
    best_record: dict[str, float]
    evaluations: int
    cache_hits: int
    history: pd.DataFrame
    positions: np.ndarray
    objectives: np.ndarray
    seconds: float = field(default=0.0)
    distinct_designs: int = field(default=0)
    evaluation_seconds: float = field(default=0.0)


class _GlobalRandomScope:
    """A private numpy global RNG state, active only inside `with scope:` blocks."""

    def __init__(self, seed: int) -> None:
        self._state = np.random.RandomState(seed).get_state()

    @contextmanager
    def active(self) -> Iterator[None]:
        # The legacy global RNG on purpose: it is what pyswarms draws from.
        outer = np.random.get_state()  # noqa: NPY002
        np.random.set_state(self._state)  # noqa: NPY002
        try:
            yield
        finally:
            self._state = np.random.get_state()  # noqa: NPY002
            np.random.set_state(outer)  # noqa: NPY002


# ---- the optimizer ----------------------------------------------------------------------------
@contextmanager
def _pyswarms_logging_untouched() -> Iterator[None]:
    """Import and build pyswarms objects without their logging set-up: by default pyswarms'
    Reporter (created at import and in every constructor) configures the root logger with a
    console handler and a report.log file in the working directory; pointing LOG_CFG at a
    no-op configuration keeps logging as it is."""
    from importlib import resources

    old = os.environ.get("LOG_CFG")
    os.environ["LOG_CFG"] = str(resources.files("smmdesign.optimize") / "pyswarms_logging.yaml")
    try:
        yield
    finally:
        if old is None:
            del os.environ["LOG_CFG"]
        else:
            os.environ["LOG_CFG"] = old


def run_pso(objective: Objective, space: SearchSpace, n_particles: int = 30,
            iterations: int = 10, inertia: float = 0.5, c1: float = 2.0, c2: float = 2.0,
            seed: int = 0, cache: Memo | None = None, threads: int = 1,
            on_iteration: Callable[[IterationInfo], None] | None = None,
            boundary: str = "intermediate") -> PSOResult:
    """Maximise objective over the grid of `space` with global-best PSO.

    Args:
        objective: Picklable callable rho (5,) -> {"objective": float (maximised), ...other
            numbers, e.g. success_rate, md, m}; deterministic.
        space: The discretized search space; particles are snapped to its grid.
        n_particles: Swarm size.
        iterations: Swarm evaluations (pyswarms' `iters`).
        inertia: Inertia weight w.
        c1: Cognitive (personal best) coefficient.
        c2: Social (global best) coefficient.
        seed: Seed of the initial positions and of pyswarms' random coefficients.
        cache: Memo of evaluations, e.g. a DesignCache; an in-memory memo when None.
        threads: Worker processes for new evaluations (1: evaluate in this process).
        on_iteration: Called with an IterationInfo after every iteration.
        boundary: pyswarms BoundaryHandler strategy for particles leaving the box. The default
            "intermediate" (halfway between the previous position and the face) found optima
            in the interior and on the faces best among nearest/reflective/intermediate on
            quadratics over the paper's grid (30 particles, 10 iterations); pyswarms' own
            default "periodic" wraps pitch 95 deg to -85 deg, which makes no physical sense.

    Returns:
        The best design, its value, evaluation counts and the per-iteration history.
    """
    validate_pso(n_particles, iterations, threads, inertia, c1, c2)
    evaluator = Evaluator(objective, space, cache, threads)
    with _pyswarms_logging_untouched():  # lazy import: pyswarms imports matplotlib
        from pyswarms.backend import compute_pbest, create_swarm
        from pyswarms.backend.handlers import BoundaryHandler, VelocityHandler
        from pyswarms.backend.topology import Star

    start = time.perf_counter()
    memo = evaluator.memo
    init_seq, swarm_seq = np.random.SeedSequence(seed).spawn(2)
    rng = np.random.default_rng(init_seq)
    randomness = _GlobalRandomScope(int(swarm_seq.generate_state(1)[0]))
    bounds = space.bounds
    with _pyswarms_logging_untouched():
        topology = Star()
        bh = BoundaryHandler(strategy=boundary)
        vh = VelocityHandler(strategy="unmodified")
    with randomness.active():
        swarm = create_swarm(n_particles=n_particles, dimensions=space.dim, bounds=bounds,
                             options={"c1": c1, "c2": c2, "w": inertia},
                             init_pos=space.sample(n_particles, rng))
    swarm.pbest_cost = np.full(n_particles, np.inf)
    bh.memory = swarm.position
    vh.memory = swarm.position

    rows: list[dict[str, Any]] = []
    all_positions = np.zeros((iterations, n_particles, space.dim))
    all_values = np.zeros((iterations, n_particles))
    with evaluator:
        for it in range(iterations):
            t0 = time.perf_counter()
            swarm.position = space.snap(swarm.position)
            values, n_new = evaluator.evaluate(swarm.position)
            swarm.current_cost = -values
            swarm.pbest_pos, swarm.pbest_cost = compute_pbest(swarm)
            swarm.best_pos, swarm.best_cost = topology.compute_gbest(swarm)
            best_rho = space.snap(np.asarray(swarm.best_pos))
            all_positions[it], all_values[it] = swarm.position, values
            if it < iterations - 1:
                with randomness.active():
                    swarm.velocity = topology.compute_velocity(swarm, None, vh, bounds)
                    swarm.position = topology.compute_position(swarm, bounds, bh)
            info = IterationInfo(iteration=it, positions=all_positions[it].copy(),
                                 objectives=values.copy(), best_rho=best_rho,
                                 best_value=float(-swarm.best_cost), n_new_evaluations=n_new,
                                 n_cache_hits=n_particles - n_new,
                                 seconds=time.perf_counter() - t0)
            row = {"iteration": it, "best_objective": info.best_value,
                   "mean_objective": float(values.mean()), "n_new_evaluations": n_new,
                   "n_cache_hits": info.n_cache_hits, "seconds": info.seconds}
            row.update({f"best_{name}": float(best_rho[j]) for j, name in enumerate(space.fields)})
            rows.append(row)
            if on_iteration is not None:
                on_iteration(info)
    history = pd.DataFrame(rows)
    best_record = memo.get(best_rho)
    assert best_record is not None
    evaluations = int(history["n_new_evaluations"].sum())
    visited = np.unique(np.asarray(space.index(all_positions.reshape(-1, space.dim))), axis=0)
    visited_seconds = np.array([(memo.get(space.value(k)) or {}).get("seconds", np.nan)
                                for k in visited], dtype=float)
    return PSOResult(best_rho=best_rho, best_value=float(best_record["objective"]),
                     best_record=dict(best_record), evaluations=evaluations,
                     cache_hits=n_particles * iterations - evaluations, history=history,
                     positions=all_positions, objectives=all_values,
                     seconds=time.perf_counter() - start, distinct_designs=len(visited),
                     evaluation_seconds=float(np.nansum(visited_seconds)))
