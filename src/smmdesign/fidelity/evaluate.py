"""Score the paper's designs under an assumption variant (Generate -> Filter -> Criterion)."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from functools import lru_cache
from typing import Any

import pandas as pd

from smmdesign.fidelity.paper import FidelitySettings, PaperDesign
from smmdesign.fidelity.variants import Variant, apply_variant

COLUMNS = ("variant", "design", "taskset", "split", "success_rate", "md", "m")


@lru_cache(maxsize=8)
def _parts(config_json: str) -> tuple[Any, Any, Any, Any, Any, Any]:
    """Robot, geometry, environment, SMM settings, arm assignment, task settings of a config."""
    from smmdesign.environment import Environment
    from smmdesign.metric import MetricSettings, SmmSettings
    from smmdesign.robot.settings import RobotSettings
    from smmdesign.smm.closed_form.ik import ArmGeometry
    from smmdesign.task import TaskSettings

    config = json.loads(config_json)
    settings = RobotSettings.from_config(config["robot"])
    robot = settings.load()
    smm = SmmSettings.from_config(config["smm"])
    return (robot, ArmGeometry.from_robot(robot), Environment.from_config(config["environment"]),
            smm, (MetricSettings.from_config(config["metric"]), settings.tools),
            TaskSettings.from_config(config["tasks"]))


def evaluate_variant_design(config: Mapping[str, Any], variant: Variant, design: PaperDesign,
                            tasksets: Sequence[str],
                            settings: FidelitySettings | None = None) -> pd.DataFrame:
    """One paper design on the variant's own task sets.

    The variant's config (study config + override) decides everything: robot and tool, ridge,
    SMM resolution, arm assignment and the task generator; each named task set is drawn with the
    variant's `tasks` settings and the study's seed for that name (taskset_seed), then scored
    with `smmdesign.metric.evaluate_design`.

    Args:
        config: The validated study config.
        variant: The reading to apply.
        design: The paper design to score.
        tasksets: Names such as `train`, `heldout_00`.
        settings: The fidelity settings; with them the variant is applied through
            `FidelitySettings.config_of` (base reading and paper model), else its override alone.

    Returns:
        One row per task set with COLUMNS (success_rate 0-1; md, m = τ/N).
    """
    from smmdesign.evaluate import split_of
    from smmdesign.metric import evaluate_design

    cfg = (settings.config_of(config, variant) if settings is not None
           else apply_variant(config, variant.override, variant.name))
    robot, geometry, env, smm, (metric, tools), tasks = _parts(json.dumps(cfg, sort_keys=True))
    rows = []
    for name in tasksets:
        ts = tasks.generate(env.ridge, name)
        ev = evaluate_design(robot, design.rho_array, ts.P, ts.C, env, smm, geometry=geometry,
                             metric=metric, tools=tools)
        rows.append({"variant": variant.name, "design": design.name, "taskset": name,
                     "split": split_of(name), "success_rate": float(ev.success_rate),
                     "md": float(ev.md), "m": float(ev.m)})
    return pd.DataFrame(rows, columns=list(COLUMNS))
