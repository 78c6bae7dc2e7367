"""The tiny study end to end (config/test.yaml): its outputs, determinism across --cores, what a
config edit reruns, and the reported pairs in PyBullet. Its own file, so that pytest-xdist runs
it on one worker while the rest of the suite runs on the other."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import h5py
import matplotlib.image as mpimg
import pytest
from tests.workflow.test_workflow import METHODS, ROOT, TINY_TASKSETS, _copy_workflow, _snakemake

N_TEST = 40  # config/test.yaml: tasks.n_test


# ---- the tiny study, end to end -----------------------------------------------------------------
def _run_tiny(dest: Path, cores: int, *targets: str) -> Path:
    wd = _copy_workflow(dest)
    # targets before --configfile, which takes every following argument as a file
    res = _snakemake(wd, "--cores", str(cores), *targets, "--configfile", "config/test.yaml")
    assert res.returncode == 0, res.stderr[-5000:]
    return wd


# The second run, on one core, makes what --cores changes: a PSO run and the baseline (one
# worker process instead of two); the rest is the same code either way.
ONE_CORE_TARGETS = ("results/designs/MD.json", "results/designs/B.json")


@pytest.fixture(scope="module")
def tiny_runs(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:  # the one-core run beside the other
        two = pool.submit(_run_tiny, tmp_path_factory.mktemp("tiny2"), 2)
        one = pool.submit(_run_tiny, tmp_path_factory.mktemp("tiny1"), 1, *ONE_CORE_TARGETS)
        return two.result(), one.result()


@pytest.mark.slow
def test_tiny_study_outputs(tiny_runs: tuple[Path, Path]) -> None:
    wd = tiny_runs[0]
    res = wd / "results"
    for ts in TINY_TASKSETS:
        with h5py.File(res / "tasks" / f"{ts}.h5") as f:
            assert f["P"].shape == (3, 4, 4) and f["C"].shape == (3, 4, 4)
            assert bool(f.attrs["complete"])
    with h5py.File(res / "tasks" / "expected.h5") as f:
        assert f["P"].shape == (4, 4, 4)  # optimizer.expected.n_pairs
    with h5py.File(res / "tasks" / "test.h5") as f:
        assert f["P"].shape == (N_TEST, 4, 4)  # tasks.n_test
    for method in METHODS:
        design = json.loads((res / "designs" / f"{method}.json").read_text())
        assert design["method"] == method and set(design["rho"]) == {
            "x", "y", "z", "pitch_deg", "camber_deg"}
        for ts in TINY_TASKSETS:
            with h5py.File(res / "smm" / method / f"{ts}.h5") as f:
                assert bool(f.attrs["complete"])
        img = mpimg.imread(res / "figures" / "designs" / f"{method}.png")
        assert img.shape[:2] == (180, 240)
        assert mpimg.imread(res / "figures" / "smm" / f"{method}.png").shape[0] > 100
        html = (res / "viewer" / f"{method}.html").read_text()
        assert "<script" in html and not re.search(r"<script[^>]*src=", html)  # embedded
    from smmdesign.evaluate import read_metrics_csv

    metrics = read_metrics_csv(res / "evaluation" / "metrics.csv")
    assert len(metrics) == len(METHODS) * (len(TINY_TASKSETS) + 1)
    test = metrics["split"] == "test"
    assert (metrics.loc[~test, "n_targets"] == 3).all()
    assert (metrics.loc[test, "n_targets"] == N_TEST).all() and test.sum() == len(METHODS)
    assert set(metrics["split"]) == {"train", "heldout", "test"}
    table = (res / "evaluation" / "table.md").read_text()
    assert all(f"| {m} |" in table for m in METHODS)
    assert f"Test: the {N_TEST} pairs of the test set" in table
    import pandas as pd

    pairs = pd.read_csv(res / "evaluation" / "comparisons.csv")
    assert len(pairs) == len(METHODS) * (len(METHODS) - 1) // 2
    assert (pairs["n_pairs"] == N_TEST).all()
    assert ((pairs["sr_diff_lo"] <= pairs["sr_diff"]) & (pairs["sr_diff"] <= pairs["sr_diff_hi"])
            ).all()
    for name in ("success_rate", "manipulability_density", "md_vs_sr", "convergence",
                 "comparisons",
                 "designs", "fidelity", "anytime", "pareto", "landscape"):
        assert mpimg.imread(res / "figures" / f"{name}.png").shape[0] > 100, name
    history = (res / "optimize" / "MD_history.csv").read_text().splitlines()
    assert len(history) == 1 + 2  # header + 2 PSO iterations
    assert (res / "optimize" / "MD_cache.h5").exists()
    assert (res / "logs" / "optimize" / "MD.log").stat().st_size > 0
    assert (res / "benchmarks" / "optimize" / "MD.tsv").exists()
    assert not (wd / "logs").exists() and not (wd / "benchmarks").exists()
    runs = pd.read_csv(res / "optimization" / "runs.csv")
    assert sorted(zip(runs["budget"], runs["seed"], strict=True)) == [
        ("4x2", 0), ("4x2", 1), ("4x3", 0), ("4x3", 1)]
    assert (runs["evaluations"] <= [8 if b == "4x2" else 12 for b in runs["budget"]]).all()
    pareto = pd.read_csv(res / "optimization" / "pareto.csv")
    assert pareto["non_dominated"].any() and len(pareto) >= 48  # every swept design
    with h5py.File(res / "landscape" / "landscape.h5") as f:
        assert f["rho"].shape == (48, 5) and bool(f.attrs["complete"])
    fidelity = pd.read_csv(res / "fidelity" / "paper_designs.csv")
    # variants x paper designs x sets (train, held-out, test)
    assert len(fidelity) == 1 * 2 * (len(TINY_TASKSETS) + 1)
    summary = (res / "fidelity" / "summary.md").read_text()
    assert f"test ({N_TEST} pairs) gap" in summary and "| perfect reproduction" in summary
    report = _snakemake(wd, "--configfile", "config/test.yaml", "--report", "report.html")
    assert report.returncode == 0, report.stderr[-3000:]
    assert (wd / "report.html").stat().st_size > 10_000


@pytest.mark.slow
def test_tiny_study_is_deterministic_across_cores(tiny_runs: tuple[Path, Path]) -> None:
    a, b = (wd / "results" for wd in tiny_runs)
    for target in ONE_CORE_TARGETS:
        da = json.loads((a / target.removeprefix("results/")).read_text())
        db = json.loads((b / target.removeprefix("results/")).read_text())
        # What the invocation computed itself (new_evaluations, cache_hits) depends on whether
        # the study's runs, which share the design cache, ran before it; the design does not.
        for key in ("seconds", "new_evaluations", "cache_hits"):
            da.pop(key, None), db.pop(key, None)
        assert da["evaluations"] > 0 and da == db, target


# ---- what a config edit reruns ------------------------------------------------------------------
def _downstream(smm: int, designs: int) -> dict[str, int]:
    """What follows from `designs` new designs: their smm jobs, the table, the pictures, the
    landscape's and the Pareto front's comparison with the methods."""
    return {"smm": smm, "test_set": designs, "metrics": 1, "comparisons": 1, "figures": 1,
            "render": designs, "designs_panel": 1, "smm_figure": designs, "viewer": designs,
            "landscape_figure": 1, "pareto": 1}


_FIDELITY = {"fidelity_job": 2, "fidelity": 1}  # 1 variant x 2 paper designs
_STUDY = {"pso_run": 4, "runs": 1, "anytime": 1}  # MD x 2 budgets x 2 seeds
_LANDSCAPE = {"landscape_shard": 2, "landscape": 1}
_ALL = {"tasks": 2, "expected_tasks": 1, "test_tasks": 1, "optimize": 2, "expert": 1, "baseline": 1,
        "convergence": 1, **_downstream(smm=8, designs=4), **_FIDELITY, **_STUDY,
        **_LANDSCAPE}
_SCORING = {k: v for k, v in _ALL.items() if k not in ("tasks", "expected_tasks",
                                                         "test_tasks")}
RERUNS = [  # one changed key -> exactly the jobs that depend on it (tiny study: 2 task sets)
    ("tasks: {seed: 7}", _ALL),
    ("tasks: {sigma1: 0.3}", _ALL),
    ("environment: {ridge: {height: 0.9}}", _ALL),  # the canopy the peppers are drawn in
    ("smm: {max_gap_rad: 0.15}", {k: v for k, v in _SCORING.items() if k != "baseline"}),
    ("robot: {tool_offset: [0.0, 0.0, 0.15]}", _SCORING),
    ("environment: {ground: false}", _SCORING),
    ("metric: {pepper_arm: 1}", _SCORING),
    # the optimizer study and the landscape run in the study's model too (study.model {})
    ("metric: {arm_arm: false}", {k: v for k, v in _SCORING.items() if k != "baseline"}),
    ("optimizer: {pso: {inertia: 0.6}}", {"optimize": 2, "convergence": 1, **_STUDY,
                                          **_downstream(smm=4, designs=2)}),
    ("optimizer: {expected: {n_pairs: 5}}", {"expected_tasks": 1, "optimize": 1,
                                             "convergence": 1, **_downstream(smm=2, designs=1)}),
    ("baseline: {controller: {lam: 0.02}}", {"baseline": 1, **_downstream(smm=2, designs=1)}),
    ("design: {expert: {x: 0.2}}", {"expert": 1, **_downstream(smm=2, designs=1)}),
    ("design: {space: {z: {min: 0.2, max: 1.0, step: 0.05}}}",  # the landscape step divides it
     {"optimize": 2, "baseline": 1, "convergence": 1, **_STUDY, **_LANDSCAPE,
      **_downstream(smm=6, designs=3)}),
    ("study: {seeds: [0, 2]}", {"pso_run": 2, "runs": 1, "anytime": 1, "pareto": 1}),
    ("landscape: {shards: 3}", {"landscape_shard": 3, "landscape": 1, "landscape_figure": 1,
                                "pareto": 1}),
    ("render: {width: 400}", {"render": 4, "designs_panel": 1, "smm_figure": 4}),  # ghosts too
    ("render: {viewer_configs: 30}", {"viewer": 4}),
    ("tasks: {n_heldout: 2}", {"tasks": 1, "smm": 4, "metrics": 1, "figures": 1,  # heldout_01
                               "runs": 1, **_FIDELITY}),
    ("tasks: {n_test: 30}", {"test_tasks": 1, "test_set": 4, "metrics": 1, "comparisons": 1,
                             "figures": 1, **_FIDELITY}),
    ("evaluation: {resamples: 500}", {"metrics": 1, "comparisons": 1, "figures": 1,
                                      "fidelity": 1}),
    ("study: {model: {metric: {arm_arm: false}}}",  # the paper's model for the study
     {**_STUDY, **_LANDSCAPE, "landscape_figure": 1, "pareto": 1}),
    ("fidelity: {variants: [{name: facing+full_axis, override: {tasks: "
     "{region: {side: facing}}}}]}", {"fidelity_job": 2, "fidelity": 1}),
]


def _scheduled(stdout: str) -> dict[str, int]:
    """Rule -> job count of a dry run's job-stats table (without the target rule `all`)."""
    jobs = {}
    for line in stdout.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit() and parts[0] in {*_ALL, "all"}:
            jobs[parts[0]] = int(parts[1])
    jobs.pop("all", None)
    return jobs


@pytest.mark.slow
def test_a_config_edit_reruns_exactly_what_depends_on_it(tiny_runs: tuple[Path, Path],
                                                          tmp_path: Path) -> None:
    wd = tiny_runs[0]
    res = _snakemake(wd, "-n", "--cores", "2", "--configfile", "config/test.yaml")
    assert res.returncode == 0 and "Nothing to be done" in res.stdout, res.stdout[-2000:]

    def dry_run(i: int) -> subprocess.CompletedProcess:
        path = tmp_path / f"overlay_{i}.yaml"
        path.write_text(RERUNS[i][0] + "\n")
        return _snakemake(wd, "-n", "--nolock", "--cores", "2", "--configfile",
                          "config/test.yaml", str(path))

    # One after the other: run two at a time in the same folder, one exited with status 255 on
    # a fresh clone (probably two runs started in the same second share .snakemake/log's name).
    results = [dry_run(i) for i in range(len(RERUNS))]
    for (overlay, expected), res in zip(RERUNS, results, strict=True):
        assert res.returncode == 0, res.stderr[-2000:]
        assert _scheduled(res.stdout) == expected, (overlay, res.stdout[-3000:])



@pytest.mark.slow
def test_reported_pairs_do_not_collide_in_pybullet(tiny_runs: tuple[Path, Path]) -> None:
    """The best_q of every successful pair of every design and task set: both arms apart."""
    from smmdesign.config import load_config
    from smmdesign.evaluate.arm_arm_check import colliding_best_pairs
    from smmdesign.robot.settings import RobotSettings

    cfg = load_config(ROOT / "config/test.yaml")
    checked, bad = colliding_best_pairs(tiny_runs[0] / "results",
                                        RobotSettings.from_config(cfg["robot"]))
    assert checked >= 3 and bad == []
