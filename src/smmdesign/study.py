"""The study, one function per Snakemake rule (the rules' scripts only unpack `snakemake`).

Each function takes the validated config and explicit paths, so it can be called and tested
without Snakemake. Progress goes to the `smmdesign` logger; `logged(path)` sends it and stderr
to the rule's log file.
"""

from __future__ import annotations

import json
import logging
import sys
import time
import traceback
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

import smmdesign
from smmdesign.io import SCHEMA_VERSION, atomic_path, write_json

log = logging.getLogger("smmdesign")
PathLike = str | Path
PSO_METHODS = ("MD", "M")


@contextmanager
def logged(path: PathLike) -> Iterator[None]:
    """Send stderr and the `smmdesign` logger to `path` (a rule's log:) for the block."""
    with open(path, "w", buffering=1) as fh:
        old = sys.stderr
        sys.stderr = fh
        handler = logging.StreamHandler(fh)
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
        log.addHandler(handler)
        log.setLevel(logging.INFO)
        try:
            yield
        except BaseException:
            fh.write(traceback.format_exc())
            raise
        finally:
            log.removeHandler(handler)
            sys.stderr = old


# ---- shared construction -----------------------------------------------------------------------
def load_robot(config: Mapping[str, Any]) -> Any:
    """The arm of `robot` (both arms use it)."""
    from smmdesign.robot import load_xarm7

    return load_xarm7(config["robot"]["urdf"], tuple(config["robot"]["tool_offset"]))


def load_environment(config: Mapping[str, Any]) -> Any:
    """The environment of `environment`."""
    from smmdesign.environment import Environment

    return Environment.from_config(config["environment"])


def smm_settings(config: Mapping[str, Any]) -> Any:
    """SmmSettings of `smm`."""
    from smmdesign.metric import SmmSettings

    return SmmSettings(step_deg=float(config["smm"]["step_deg"]),
                       max_gap_rad=float(config["smm"]["max_gap_rad"]))


def read_targets(path: PathLike) -> tuple[np.ndarray, np.ndarray]:
    """(P, C) world frames (N, 4, 4) of a task-set file."""
    from smmdesign.task import read_taskset

    ts = read_taskset(path)
    return np.asarray(ts.P, dtype=float), np.asarray(ts.C, dtype=float)


def _summary_numbers(ev: Any) -> dict[str, float]:
    return {"success_rate": float(ev.success_rate), "md": float(ev.md), "m": float(ev.m),
            "tau_md": float(ev.tau_md), "tau_m": float(ev.tau_m)}


class DesignObjective:
    """Picklable PSO objective: rho -> {objective, success_rate, md, m, tau_md, tau_m}.

    Robot and environment are built lazily in each worker process from the config.
    """

    def __init__(self, config: Mapping[str, Any], metric: str, P: np.ndarray,
                 C: np.ndarray) -> None:
        self.config = json.loads(json.dumps(config))
        self.metric = metric
        self.P, self.C = P, C
        self._parts: tuple[Any, Any, Any] | None = None

    def __getstate__(self) -> dict[str, Any]:
        return {**self.__dict__, "_parts": None}

    def __call__(self, rho: np.ndarray) -> dict[str, float]:
        from smmdesign.metric import evaluate_design

        if self._parts is None:
            self._parts = (load_robot(self.config), load_environment(self.config),
                           smm_settings(self.config))
        robot, env, settings = self._parts
        ev = evaluate_design(robot, np.asarray(rho, float), self.P, self.C, env, settings)
        numbers = _summary_numbers(ev)
        return {"objective": numbers["md" if self.metric == "MD" else "m"], **numbers}


# ---- rules -------------------------------------------------------------------------------------
def tasks(config: Mapping[str, Any], taskset: str, output: PathLike) -> None:
    """Rule tasks: generate one task set (train or heldout_NN) -> results/tasks/{taskset}.h5."""
    from smmdesign.task import generate_taskset, taskset_seed, write_taskset

    t = config["tasks"]
    seed = taskset_seed(int(t["seed"]), taskset)
    ts = generate_taskset(load_environment(config).ridge, n_pairs=int(t["n_pairs"]), seed=seed,
                          sigma1=float(t["sigma1"]), sigma2=float(t["sigma2"]),
                          peduncle_offset=float(t["peduncle_offset"]))
    write_taskset(output, ts)
    log.info("task set %s: %d pairs, seed %d -> %s", taskset, t["n_pairs"], seed, output)


def optimize(config: Mapping[str, Any], metric: str, taskset: PathLike, design: PathLike,
             history: PathLike, cache: PathLike, threads: int = 1) -> None:
    """Rule optimize: PSO on one metric (MD or M) over the training set.

    Writes the design JSON and the per-iteration history CSV; `cache` is the persistent design
    cache (not a Snakemake output, so that a rerun after a kill keeps it).
    """
    from smmdesign.design import SearchSpace, write_design_json
    from smmdesign.optimize.cache import DesignCache
    from smmdesign.optimize.pso import run_pso

    P, C = read_targets(taskset)
    space = SearchSpace.from_config(config["design"]["space"])
    robot = load_robot(config)
    meta = {"metric": metric, "targets": _array_hash(P, C), "robot": robot.model_hash,
            "smm": config["smm"], "environment": config["environment"],
            "package_version": smmdesign.__version__, "code": _metric_code_hash()}
    memo = DesignCache(cache, space, meta, on_mismatch="fresh")
    pso = config["optimizer"]["pso"]
    log.info("PSO %s: %d particles x %d iterations, %d threads, cache %s", metric,
             pso["n_particles"], pso["iterations"], threads, cache)

    def progress(info: Any) -> None:
        log.info("iteration %d: best %.6g, %d new evaluations, %d cached, %.1f s",
                 info.iteration, info.best_value, info.n_new_evaluations, info.n_cache_hits,
                 info.seconds)

    result = run_pso(DesignObjective(config, metric, P, C), space,
                     n_particles=int(pso["n_particles"]), iterations=int(pso["iterations"]),
                     inertia=float(pso["inertia"]), c1=float(pso["c1"]), c2=float(pso["c2"]),
                     seed=int(pso["seed"]), cache=memo, threads=int(threads),
                     on_iteration=progress)

    with atomic_path(history) as tmp:
        result.history.to_csv(tmp, index=False, float_format="%.10g")
    rec = result.best_record
    # evaluations/seconds: the cost of the run from an empty cache (the same after a resume);
    # what this invocation computed itself is new_evaluations (its wall time is in the log).
    write_design_json(design, metric, result.best_rho, result.best_value,
                      result.distinct_designs, result.evaluation_seconds, metric=metric,
                      new_evaluations=result.evaluations,
                      cache_hits=result.cache_hits,
                      **{k: rec[k] for k in ("success_rate", "md", "m") if k in rec})
    log.info("PSO %s done: rho %s, objective %.6g", metric, result.best_rho.tolist(),
             result.best_value)


def expert(config: Mapping[str, Any], taskset: PathLike, output: PathLike) -> None:
    """Rule expert: the expert's design E from `design.expert` -> results/designs/E.json.

    Its objective is MD (τ_MD / N) on the training set, like the PSO runs' objective for MD.
    """
    from smmdesign.design import rho_from_dict, write_design_json
    from smmdesign.metric import evaluate_design

    rho = rho_from_dict(config["design"]["expert"])
    P, C = read_targets(taskset)
    start = time.perf_counter()
    ev = evaluate_design(load_robot(config), rho, P, C, load_environment(config),
                         smm_settings(config))
    write_design_json(output, "E", rho, objective=float(ev.md), evaluations=1,
                      seconds=time.perf_counter() - start, objective_metric="MD",
                      **_summary_numbers(ev), note="hand-chosen design (the paper's expert)")


class MMCObjective:
    """Picklable baseline score: rho -> Σ min(μ) of the MMC controller's final configurations."""

    def __init__(self, config: Mapping[str, Any], P: np.ndarray, C: np.ndarray) -> None:
        self.config = json.loads(json.dumps(config))
        self.P, self.C = P, C
        self._parts: tuple[Any, Any, Any] | None = None

    def __getstate__(self) -> dict[str, Any]:
        return {**self.__dict__, "_parts": None}

    def __call__(self, rho: np.ndarray) -> float:
        from smmdesign.optimize.baseline import mmc_design_score

        if self._parts is None:
            self._parts = (load_robot(self.config), load_environment(self.config),
                           mmc_settings(self.config))
        robot, env, settings = self._parts
        return mmc_design_score(robot, rho, self.P, self.C, env, settings, lazy=True).score


def mmc_settings(config: Mapping[str, Any]) -> Any:
    """MMCSettings of `baseline.controller`."""
    from smmdesign.optimize.mmc import MMCSettings

    ctrl = config["baseline"]["controller"]
    kwargs: dict[str, Any] = {k: (tuple(v) if isinstance(v, list) else v) for k, v in ctrl.items()}
    return MMCSettings(**kwargs)


def baseline(config: Mapping[str, Any], taskset: PathLike, output: PathLike,
             threads: int = 1) -> None:
    """Rule baseline: MMC-scored local design search with random restarts -> B.json."""
    from smmdesign.design import SearchSpace, write_design_json
    from smmdesign.optimize.baseline import baseline_search, mmc_design_score

    P, C = read_targets(taskset)
    robot, env, settings = load_robot(config), load_environment(config), mmc_settings(config)
    b = config["baseline"]
    space = SearchSpace.from_config(config["design"]["space"])
    lower, upper = space.bounds

    start = time.perf_counter()
    result = baseline_search(MMCObjective(config, P, C), lower, upper,
                             restarts=int(b["restarts"]), seed=int(b["seed"]),
                             max_evals_per_restart=int(b["max_evals_per_restart"]),
                             method=str(b["method"]), threads=threads)
    seconds = time.perf_counter() - start
    final = mmc_design_score(robot, result.rho, P, C, env, settings)
    write_design_json(output, "B", result.rho, result.objective, result.evaluations, seconds,
                      mmc_success_rate=final.success_rate, search_method=b["method"],
                      objective_metric="MMC: sum over pairs of min(mu) at the final configurations")
    log.info("baseline done: rho %s, MMC score %.6g, %d evaluations, %.1f s",
             result.rho.tolist(), result.objective, result.evaluations, seconds)


def evaluate(config: Mapping[str, Any], method: str, taskset_name: str, design: PathLike,
             taskset: PathLike, smm: PathLike, summary: PathLike) -> None:
    """Rule smm: one design on one task set through the SMM pipeline.

    Writes the per-design SMM cache and a JSON summary (metrics, per-pair values and the best
    configuration of each arm per pair, used by the render rule).
    """
    from smmdesign.design import read_design_json
    from smmdesign.evaluate import split_of
    from smmdesign.metric import evaluate_design
    from smmdesign.smm import write_smm_cache

    rho = read_design_json(design)["rho"]
    P, C = read_targets(taskset)
    robot, env, settings = load_robot(config), load_environment(config), smm_settings(config)
    start = time.perf_counter()
    ev = evaluate_design(robot, rho, P, C, env, settings, record=True)
    write_smm_cache(smm, ev, rho, settings, robot)
    best_q = np.asarray(ev.best_q, dtype=float)
    data = {"method": method, "taskset": taskset_name, "split": split_of(taskset_name),
            "n_targets": int(ev.n_targets), "shoulders_feasible": bool(ev.shoulders_feasible),
            **_summary_numbers(ev), "rho": rho.tolist(),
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


def metrics(designs: Sequence[PathLike], summaries: Sequence[PathLike], csv: PathLike,
            table: PathLike) -> None:
    """Rule metrics: every summary -> metrics.csv and the paper's Table 1 (table.md)."""
    from smmdesign.design import read_design_json
    from smmdesign.evaluate import metrics_frame, paper_table, write_metrics_csv, write_table

    frame = metrics_frame(json.loads(Path(p).read_text()) for p in summaries)
    write_metrics_csv(frame, csv)
    rhos = {}
    for path in designs:
        d = read_design_json(path)
        rhos[d["method"]] = d["rho_dict"]
    write_table(table, paper_table(frame, rhos))
    log.info("metrics: %d rows -> %s, %s", len(frame), csv, table)


def figures(metrics_csv: PathLike, success_rate: PathLike, manipulability_density: PathLike,
            md_vs_sr: PathLike) -> None:
    """Rule figures: box plots of SR and MD, and the MD-vs-SR scatter with 2-sigma ellipses."""
    from smmdesign.evaluate import read_metrics_csv
    from smmdesign.plots import plot_md_vs_sr, plot_metric_boxplot

    frame = read_metrics_csv(metrics_csv)
    plot_metric_boxplot(frame, "success_rate", "reachability success rate [%]", success_rate)
    plot_metric_boxplot(frame, "md", "manipulability density MD", manipulability_density)
    plot_md_vs_sr(frame, md_vs_sr)


def convergence(histories: Mapping[str, PathLike], output: PathLike) -> None:
    """Rule convergence: PSO best and mean objective per iteration, one panel per metric."""
    import pandas as pd

    from smmdesign.plots import plot_convergence

    plot_convergence({m: pd.read_csv(p) for m, p in histories.items()}, output)


def render(config: Mapping[str, Any], design: PathLike, taskset: PathLike, summary: PathLike,
           output: PathLike) -> None:
    """Rule render: a PyBullet picture of a design reaching its best pepper pair."""
    from smmdesign.design import base_poses, read_design_json
    from smmdesign.render import RidgeGeometry, Scene, SceneObstacle, render_scene, write_png

    rho = read_design_json(design)["rho"]
    P, C = read_targets(taskset)
    info = json.loads(Path(summary).read_text())
    pair = pick_pair(info)
    q = np.array([[np.nan] * 7 if v is None else v for v in info["best_q"][pair]], float)
    b0, b1 = base_poses(rho)
    env = config["environment"]
    ridge = RidgeGeometry(center=tuple(env["ridge"]["center"]), height=env["ridge"]["height"],
                          width=env["ridge"]["width"], length=env["ridge"]["length"])
    obstacles = tuple(SceneObstacle(center=tuple(o["center"]),
                                    half_extents=tuple(o["half_extents"]),
                                    rpy_deg=tuple(o.get("rpy_deg", (0.0, 0.0, 0.0))))
                      for o in env["obstacles"] if o["type"] == "box")  # half-spaces: not drawn
    others = np.stack([P, C], axis=1)
    scene = Scene(base_in_world=np.stack([b0, b1]), q=q, targets=others[pair], ridge=ridge,
                  ground=bool(env["ground"]), obstacles=obstacles,
                  other_targets=np.delete(others, pair, axis=0))
    image = render_scene(scene, int(config["render"]["width"]), int(config["render"]["height"]),
                         urdf=config["robot"]["urdf"])
    write_png(output, image)
    log.info("render: pair %d of %s -> %s", pair, design, output)


def pick_pair(summary: Mapping[str, Any]) -> int:
    """The pair to draw: the reachable pair with the highest MD, else pair 0."""
    reachable = np.asarray(summary["reachable"], bool).reshape(-1, 2).all(axis=1)
    if not reachable.any():
        return 0
    md = np.where(reachable, np.asarray(summary["pair_md"], float), -np.inf)
    return int(np.argmax(md))


def _metric_code_hash() -> str:
    """Hash of the sources a design's score depends on: a code change invalidates design caches."""
    import hashlib

    root = Path(smmdesign.__file__).parent
    h = hashlib.sha256()
    for pattern in ("robot/*.py", "robot/*.urdf", "smm/*.py", "metric/*.py", "environment/*.py",
                    "design/*.py"):
        for path in sorted(root.glob(pattern)):
            h.update(path.name.encode())
            h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _array_hash(*arrays: np.ndarray) -> str:
    import hashlib

    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
    return h.hexdigest()[:16]
