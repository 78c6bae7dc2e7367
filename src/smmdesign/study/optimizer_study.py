"""Rules runs, anytime and pareto: what the optimizer study says beyond the paper's single run."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from smmdesign.artifacts import atomic_path
from smmdesign.design import read_design_json
from smmdesign.optimize.cache import cache_records
from smmdesign.optimize.landscape import read_landscape
from smmdesign.optimize.objective import DesignObjective
from smmdesign.optimize.pareto import pareto_frame
from smmdesign.plots.study import plot_anytime, plot_pareto
from smmdesign.study.common import PathLike, read_tasks
from smmdesign.study.rule_log import log
from smmdesign.study_model import StudyModel

RUN_HEAD = ("metric", "budget", "seed", "evaluations", "seconds", "objective")
RUN_TAIL = ("train_success_rate", "train_md", "heldout_success_rate", "heldout_md",
            "heldout_success_rate_sd")


def runs(model: StudyModel, designs: Sequence[PathLike], train: PathLike,
         heldout: Sequence[PathLike], csv: PathLike) -> None:
    """One row per PSO run: its cost, objective and design, scored on train and held-out sets.

    Each distinct design is evaluated once on every set (runs of nested budgets often end at
    the same design).
    """
    sets = {"train": read_tasks(train), **{str(p): read_tasks(p) for p in heldout}}
    scores: dict[tuple[float, ...], dict[str, tuple[float, float]]] = {}
    rows = []
    fields: tuple[str, ...] = ()  # the designs' parameterization's, from their files
    for path in designs:
        d = read_design_json(path)
        fields = d["parameterization"].fields
        key = tuple(np.round(d["rho"], 9))
        if key not in scores:
            scores[key] = {}
            scored = model.with_parameterization(d["parameterization"])
            for name, tasks in sets.items():
                ev = scored.evaluate(d["rho"], tasks)
                scores[key][name] = (float(ev.success_rate), float(ev.md))
        held = np.array([scores[key][str(p)] for p in heldout]).reshape(-1, 2)
        rows.append({"metric": d["metric"], "budget": d["budget"], "seed": int(d["seed"]),
                     "evaluations": int(d["evaluations"]), "seconds": float(d["seconds"]),
                     "objective": float(d["objective"]),
                     **{k: float(v) for k, v in zip(fields, d["rho"], strict=True)},
                     "train_success_rate": scores[key]["train"][0],
                     "train_md": scores[key]["train"][1],
                     "heldout_success_rate": float(held[:, 0].mean()),
                     "heldout_md": float(held[:, 1].mean()),
                     "heldout_success_rate_sd": float(held[:, 0].std(ddof=1))
                     if len(held) > 1 else float("nan")})
    frame = pd.DataFrame(rows, columns=[*RUN_HEAD, *fields, *RUN_TAIL])
    with atomic_path(csv) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.10g")
    log.info("runs: %d PSO runs, %d distinct designs -> %s", len(frame), len(scores), csv)


def anytime(histories: Sequence[PathLike], designs: Sequence[PathLike], output: PathLike) -> None:
    """Best objective against evaluations, mean ± sd over seeds (histories and their designs
    in the same order)."""
    parts = []
    for history, design in zip(histories, designs, strict=True):
        d = read_design_json(design)
        h = pd.read_csv(history)
        n_particles = int(str(d["budget"]).split("x")[0])
        parts.append(pd.DataFrame({"metric": d["metric"], "budget": d["budget"],
                                   "seed": int(d["seed"]),
                                   "evaluations": (h["iteration"] + 1) * n_particles,
                                   "best_objective": h["best_objective"]}))
    plot_anytime(pd.concat(parts, ignore_index=True), output)


def method_scores(model: StudyModel, designs: Sequence[PathLike],
                  train: PathLike) -> pd.DataFrame:
    """The methods' designs scored on the training set in the given model: method, the design
    fields, success_rate, md, m (the optimizer study's model may differ from the designs')."""
    tasks = read_tasks(train)
    rows = []
    for path in designs:
        d = read_design_json(path)
        param = d["parameterization"]
        numbers = DesignObjective(model.with_parameterization(param), "MD", tasks)(d["rho"])
        rows.append({"method": d["method"], **dict(zip(param.fields, d["rho"], strict=True)),
                     **{k: numbers[k] for k in ("success_rate", "md", "m")}})
    return pd.DataFrame(rows)


def pareto(model: StudyModel, caches: Sequence[PathLike], landscape: PathLike,
           designs: Sequence[PathLike], train: PathLike, csv: PathLike,
           figure: PathLike) -> None:
    """Every design the study evaluated on the training set (its PSO caches and the landscape
    sweep), its success rate, MD and M, and whether it is non-dominated; the methods' designs
    scored in the same model are marked."""
    tables = []
    for path in caches:
        if Path(path).exists():
            records = cache_records(path)
            tables.append(records.assign(source=Path(path).stem.removesuffix("_cache")))
    land = read_landscape(landscape)
    fields = list(land["fields"])
    tables.append(pd.DataFrame({**{k: land["rho"][:, j] for j, k in enumerate(fields)},
                                "success_rate": land["success_rate"], "md": land["md"],
                                "m": land["m"], "source": "landscape"}))
    frame = pd.concat(tables, ignore_index=True)
    frame = frame.drop_duplicates(subset=fields).reset_index(drop=True)
    frame = pareto_frame(frame[[*fields, "success_rate", "md", "m", "source"]])
    with atomic_path(csv) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.10g")
    plot_pareto(frame, method_scores(model, designs, train), figure)
    log.info("pareto: %d designs, %d non-dominated", len(frame), int(frame["non_dominated"].sum()))
