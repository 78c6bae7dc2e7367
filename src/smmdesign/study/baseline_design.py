"""Rule baseline: the MMC-scored local design search with random restarts (designs B, B-t)."""

from __future__ import annotations

import time
from typing import Any

from smmdesign.design import DesignSettings, read_design_json, write_design_json
from smmdesign.errors import ConfigError
from smmdesign.optimize.baseline import BaselineModel, MMCObjective, baseline_search
from smmdesign.optimize.baseline_settings import BaselineSettings
from smmdesign.optimize.budget import BaselineBudget
from smmdesign.study.common import PathLike, read_tasks
from smmdesign.study.rule_log import PROGRESS_SECONDS, log


def baseline(model: BaselineModel, design_settings: DesignSettings, settings: BaselineSettings,
             taskset: PathLike, output: PathLike, threads: int = 1, method: str = "B",
             pso_design: PathLike | None = None) -> None:
    """Random-restart local search of the MMC design score within the search space's box.

    Args:
        model: The model being scored (a StudyModel: robot, environment, arm assignment;
            the design settings' parameterization is used).
        method: Name written into the design JSON (B: `baseline.budget`; B-t: equal time).
        pso_design: A PSO design JSON: the search then gets that run's time instead of
            `baseline.budget` — its evaluation seconds spread over the same number of workers
            (`threads`), the paper's "computation time comparable to a single PSO run".
    """
    tasks = read_tasks(taskset)
    budget = settings.budget
    if pso_design is not None:
        budget = BaselineBudget("seconds", read_design_json(pso_design)["seconds"] / threads)
    if budget.kind == "seconds" and budget.value is None:
        raise ConfigError("config field 'baseline.budget.value': null with kind seconds means "
                          "the PSO run's time, but no PSO design was given")
    param = design_settings.parameterization
    lower, upper = design_settings.space.bounds
    objective = MMCObjective(model.with_parameterization(param), settings.controller, tasks)
    start = time.perf_counter()
    state: dict[str, float] = {"restarts": 0, "evaluations": 0, "best": float("-inf")}
    last = [start]

    def on_restart(restart: int, run: list[dict[str, Any]]) -> None:
        state["restarts"] += 1
        state["evaluations"] += len(run)
        state["best"] = max([state["best"], *(e["score"] for e in run)])
        now = time.perf_counter()
        if now - last[0] >= PROGRESS_SECONDS:
            last[0] = now
            log.info("baseline %s: %d restarts done, %d evaluations, best MMC score %.6g, "
                     "%.0f s", method, state["restarts"], state["evaluations"], state["best"],
                     now - start)

    result = baseline_search(objective, lower, upper, restarts=settings.restarts,
                             seed=settings.seed,
                             max_evals_per_restart=settings.max_evals_per_restart,
                             method=settings.method, threads=threads, budget=budget,
                             on_restart=on_restart)
    seconds = time.perf_counter() - start
    final = objective.design_score(result.rho, lazy=False)
    write_design_json(output, method, result.rho, result.objective, result.evaluations, seconds,
                      param,
                      mmc_success_rate=final.success_rate, search_method=settings.method,
                      budget_kind=budget.kind, budget_value=budget.value,
                      objective_metric="MMC: sum over pairs of min(mu) at the final configurations")
    log.info("baseline %s done: rho %s, MMC score %.6g, %d evaluations, %.1f s", method,
             result.rho.tolist(), result.objective, result.evaluations, seconds)
