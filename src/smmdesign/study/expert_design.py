"""Rule expert: the expert's hand-chosen design E, scored like the PSO designs."""

from __future__ import annotations

import time

from smmdesign.design import DesignSettings, write_design_json
from smmdesign.optimize.objective import evaluation_numbers
from smmdesign.study.common import PathLike, read_tasks
from smmdesign.study_model import StudyModel


def expert(model: StudyModel, design_settings: DesignSettings, taskset: PathLike,
           output: PathLike) -> None:
    """The expert design (config `design.expert`) -> results/designs/E.json.

    Its objective is MD (τ_MD / N) on the training set, like the PSO runs' objective for MD.
    """
    tasks = read_tasks(taskset)
    start = time.perf_counter()
    rho, param = design_settings.expert, design_settings.parameterization
    model = model.with_parameterization(param)
    ev = model.evaluate(rho, tasks)
    write_design_json(output, "E", rho, objective=float(ev.md), evaluations=1,
                      seconds=time.perf_counter() - start, parameterization=param,
                      objective_metric="MD",
                      **evaluation_numbers(ev), note="hand-chosen design (the paper's expert)")
