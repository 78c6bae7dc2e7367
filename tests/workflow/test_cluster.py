"""The cluster path: the tiny study through profiles/slurm on a real (one-node) SLURM cluster.

The study's test is marked ``cluster`` and deselected by default (pyproject's addopts); `.ci/run`
starts the cluster with tools/slurm/start_local_cluster.sh and runs ``pytest -m cluster``.
Without a cluster that test fails and says so.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml
from tests.workflow.test_workflow import ROOT, SNAKEMAKE, _copy_workflow

PROFILE = ROOT / "profiles" / "slurm" / "config.yaml"
SUBMITTED = re.compile(r"^Job (\d+) has been submitted with SLURM jobid (\d+) \(log: (.+)\)\.$",
                       re.M)
STATUS_CHECK_S = 5  # first SLURM status check after 5 s (the plugin's default: 40 s)
TIMEOUT_S = 3600  # the tiny study takes minutes; an hour means something hangs


def _node() -> tuple[int, int]:
    """(CPUs, memory [MB]) of the cluster's node; a clear failure when there is no cluster."""
    if shutil.which("sinfo") is None:
        pytest.fail("no SLURM on this machine: run tools/slurm/start_local_cluster.sh (as root)")
    res = subprocess.run(["sinfo", "-h", "-o", "%c %m %T"], capture_output=True, text=True,
                         timeout=30)
    lines = res.stdout.split("\n")[0].split() if res.returncode == 0 else []
    if len(lines) != 3 or lines[2] not in ("idle", "mixed", "allocated"):
        pytest.fail(f"no idle SLURM node (sinfo: {res.stdout.strip()!r} {res.stderr.strip()!r}):"
                    " run tools/slurm/start_local_cluster.sh (as root)")
    return int(lines[0].rstrip("+")), int(lines[1].rstrip("+"))


def fit_to_node(profile: dict, cpus: int, mem_mb: int) -> list[str]:
    """Command-line overrides that shrink the profile's requests to fit one node.

    Only threads above the node's CPUs and memory above its memory change; everything else
    (runtimes, the remaining requests, the executor settings) is the profile as a lab copies it.

    Args:
        profile: The parsed profiles/slurm/config.yaml.
        cpus: CPUs of the node.
        mem_mb: Memory of the node [MB].

    Returns:
        Snakemake arguments (``--set-threads``, ``--set-resources``, ``--default-resources``).
    """
    args: list[str] = []
    threads = [f"{rule}={min(n, cpus)}" for rule, n in profile.get("set-threads", {}).items()]
    if threads:
        args += ["--set-threads", *threads]
    resources = [f"{rule}:mem_mb={mem_mb}" for rule, res in profile.get("set-resources", {}).items()
                 if res.get("mem_mb", 0) > mem_mb]
    if resources:
        args += ["--set-resources", *resources]
    defaults = profile.get("default-resources", {})
    if defaults.get("mem_mb", 0) > mem_mb:
        args += ["--default-resources",
                 *(f"{k}={mem_mb if k == 'mem_mb' else v}" for k, v in defaults.items())]
    return args


def test_fit_to_node_changes_only_what_does_not_fit() -> None:
    profile = {"set-threads": {"a": 20, "b": 1},
               "set-resources": {"a": {"mem_mb": 16000, "runtime": 60}, "b": {"runtime": 5}},
               "default-resources": {"mem_mb": 4000, "runtime": 30}}
    assert fit_to_node(profile, 2, 8000) == ["--set-threads", "a=2", "b=1",
                                             "--set-resources", "a:mem_mb=8000"]
    assert fit_to_node(profile, 32, 64000) == ["--set-threads", "a=20", "b=1"]
    assert fit_to_node(profile, 1, 2000)[-3:] == ["--default-resources", "mem_mb=2000",
                                                  "runtime=30"]


@pytest.mark.cluster  # needs a running SLURM
def test_tiny_study_runs_through_slurm(tmp_path: Path) -> None:
    """Every non-local job of the tiny study is a SLURM job that SLURM ran; the outputs exist."""
    cpus, mem_mb = _node()
    profile = yaml.safe_load(PROFILE.read_text())
    wd = _copy_workflow(tmp_path / "wf")
    args = ["--profile", "profiles/slurm",
            "--slurm-keep-successful-logs",  # the SLURM job logs are this test's evidence
            "--slurm-init-seconds-before-status-checks", str(STATUS_CHECK_S),
            *fit_to_node(profile, cpus, mem_mb),
            "--configfile", "config/test.yaml"]  # last: it takes every following argument
    res = subprocess.run([*SNAKEMAKE, *args], cwd=wd, capture_output=True, text=True,
                         timeout=TIMEOUT_S)
    log = res.stdout + res.stderr
    assert res.returncode == 0, log[-5000:]

    # the outputs: a dry run of the same study finds nothing left to do
    dry = subprocess.run([*SNAKEMAKE, "-n", "--cores", "1", "--configfile", "config/test.yaml"],
                         cwd=wd, capture_output=True, text=True, timeout=600)
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout
    for name in ("evaluation/metrics.csv", "evaluation/table.md", "landscape/landscape.h5",
                 "optimization/pareto.csv", "figures/landscape.png"):
        assert (wd / "results" / name).stat().st_size > 0, name

    # the jobs: which rules ran where
    local = re.findall(r"^localrule (\w+):$", log, flags=re.M)
    remote = re.findall(r"^rule (\w+):$", log, flags=re.M)
    assert {"all", "metrics", "figures", "landscape"} <= set(local), local  # quick: localrules
    assert {"optimize", "smm", "landscape_shard", "pso_run"} <= set(remote), remote
    submitted = SUBMITTED.findall(log)
    assert len(submitted) == len(remote), (len(submitted), len(remote))
    slurm_ids = [int(slurm_id) for _, slurm_id, _ in submitted]
    assert len(set(slurm_ids)) == len(slurm_ids)
    for _, slurm_id, path in submitted:  # slurmd wrote each job's log, under its SLURM id
        job_log = Path(path)
        assert job_log.name == f"{slurm_id}.log" and job_log.is_file(), path
        assert "Finished jobid" in job_log.read_text(errors="replace"), path
    # nothing of this run is left in the queue
    queue = subprocess.run(["squeue", "-h", "-o", "%i", "-t", "PENDING,RUNNING"],
                           capture_output=True, text=True, timeout=30)
    left = {int(i) for i in queue.stdout.split()} & set(slurm_ids)
    assert queue.returncode == 0 and not left, left

