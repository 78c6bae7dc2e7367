"""Rule smm: one design on one task set through the SMM pipeline (cache + summary)."""

from __future__ import annotations

import time

import numpy as np

import smmdesign
from smmdesign.artifacts import SCHEMA_VERSION, write_json
from smmdesign.design import read_design_json
from smmdesign.evaluate import split_of
from smmdesign.optimize.objective import evaluation_numbers
from smmdesign.study.common import PathLike, read_tasks
from smmdesign.study.rule_log import log
from smmdesign.study_model import StudyModel


def evaluate(model: StudyModel, method: str, taskset_name: str, design: PathLike,
             taskset: PathLike, smm: PathLike, summary: PathLike) -> None:
    """Score the design of `design` on the task set; write its SMM cache and JSON summary.

    The design is scored with the parameterization its JSON names. The summary holds the
    metrics, per-pair values and the best configuration of each arm per pair (used by the
    render rule).
    """
    d = read_design_json(design)
    rho, param = d["rho"], d["parameterization"]
    tasks = read_tasks(taskset)
    model = model.with_parameterization(param)
    start = time.perf_counter()
    ev = model.evaluate(rho, tasks, record=True)
    model.write_smm_cache(smm, ev, rho)
    best_q = np.asarray(ev.best_q, dtype=float)
    data = {"method": method, "taskset": taskset_name, "split": split_of(taskset_name),
            "n_targets": int(ev.n_targets), "shoulders_feasible": bool(ev.shoulders_feasible),
            **evaluation_numbers(ev), "rho": rho.tolist(),
            "parameterization": param.name, "arm_targets": list(ev.arm_targets),
            # without the arm-arm check (the paper's per-arm model), and the compatible share
            "success_rate_per_arm": float(ev.success_rate if ev.paper_success_rate is None
                                          else ev.paper_success_rate),
            "pair_feasible": None if ev.pair_feasible is None else np.asarray(
                ev.pair_feasible, bool).tolist(),
            "compatible_fraction": None if ev.compatible_fraction is None else [
                None if not np.isfinite(v) else float(v) for v in ev.compatible_fraction],
            "pair_md": np.asarray(ev.pair_md, float).tolist(),
            "pair_m": np.asarray(ev.pair_m, float).tolist(),
            "reachable": np.asarray(ev.reachable, bool).tolist(),
            "best_q": [[None if not np.all(np.isfinite(q)) else q.tolist() for q in pair]
                       for pair in best_q],
            "seconds": time.perf_counter() - start,
            "schema_version": SCHEMA_VERSION,
            "package_version": smmdesign.__version__}
    write_json(summary, data)
    log.info("%s on %s: SR %.3f, MD %.5f, M %.5f", method, taskset_name, ev.success_rate, ev.md,
             ev.m)
