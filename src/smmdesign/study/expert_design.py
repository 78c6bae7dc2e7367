"""Rule expert: the expert's hand-chosen design E, scored like the PSO designs."""

from __future__ import annotations

import time

from smmdesign.design import DesignSettings, write_design_json
from smmdesign.environment import Environment
from smmdesign.metric.task_metric import MetricSettings, SmmSettings, evaluate_design
from smmdesign.optimize.objective import evaluation_numbers
from smmdesign.robot.settings import RobotSettings
from smmdesign.study.common import PathLike, read_targets


def expert(robot: RobotSettings, environment: Environment, smm: SmmSettings,
           task_metric: MetricSettings, design_settings: DesignSettings, taskset: PathLike,
           output: PathLike) -> None:
    """The expert design (config `design.expert`) -> results/designs/E.json.

    Its objective is MD (τ_MD / N) on the training set, like the PSO runs' objective for MD.
    """
    P, C = read_targets(taskset)
    start = time.perf_counter()
    rho, param = design_settings.expert, design_settings.parameterization
    ev = evaluate_design(robot.load(), rho, P, C, environment, smm, metric=task_metric,
                         tools=robot.tools, parameterization=param)
    write_design_json(output, "E", rho, objective=float(ev.md), evaluations=1,
                      seconds=time.perf_counter() - start, parameterization=param,
                      objective_metric="MD",
                      **evaluation_numbers(ev), note="hand-chosen design (the paper's expert)")
