"""Every typed setting of a whole config, for callers outside the workflow (CLI, notebooks).

The workflow never builds this bundle: each rule builds only the settings of the config sections
it declares as params, so that Snakemake reruns it exactly when one of them changes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import Any

from smmdesign.design import DesignSettings, SearchSpace
from smmdesign.environment import Environment
from smmdesign.metric.settings import MetricSettings
from smmdesign.optimize.baseline_settings import BaselineSettings
from smmdesign.optimize.pso_settings import PsoSettings
from smmdesign.render.settings import RenderSettings
from smmdesign.robot.settings import RobotSettings
from smmdesign.smm.settings import SmmSettings
from smmdesign.study_model import StudyModel
from smmdesign.task.settings import TaskSettings


@dataclass(frozen=True)
class StudySettings:
    """The typed sections of a validated config."""

    robot: RobotSettings
    environment: Environment
    tasks: TaskSettings
    smm: SmmSettings
    task_metric: MetricSettings
    design: DesignSettings
    pso: PsoSettings
    baseline: BaselineSettings
    render: RenderSettings

    @classmethod
    def from_config(cls, config: Mapping[str, Any]) -> StudySettings:
        """From a config validated by smmdesign.config (defaults filled in)."""
        return cls(robot=RobotSettings.from_config(config["robot"]),
                   environment=Environment.from_config(config["environment"]),
                   tasks=TaskSettings.from_config(config["tasks"]),
                   smm=SmmSettings.from_config(config["smm"]),
                   task_metric=MetricSettings.from_config(config["metric"]),
                   design=DesignSettings.from_config(config["design"]),
                   pso=PsoSettings.from_config(config["optimizer"]["pso"]),
                   baseline=BaselineSettings.from_config(config["baseline"]),
                   render=RenderSettings.from_config(config["render"]))

    @cached_property
    def model(self) -> StudyModel:
        """The model being scored: robot, environment, SMM and metric settings and the
        design's parameterization."""
        return StudyModel(robot=self.robot, environment=self.environment, smm=self.smm,
                          metric=self.task_metric, parameterization=self.design.parameterization)

    @property
    def space(self) -> SearchSpace:
        """The design search space."""
        return self.design.space
