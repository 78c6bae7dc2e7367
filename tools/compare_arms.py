"""One table comparing the studies of several arms (dev script; docs/arms.md).

For each results folder (a full run of config/config.yaml, config/panda.yaml, config/iiwa.yaml):
- the optimizer study's MD runs at its largest budget (results/optimization/runs.csv, scored in
  the study's model: `study.model`, the full model for the xArm7's default config, the paper's
  for the Panda's and the iiwa's configs): the best run's design and its train and held-out
  numbers, and the held-out SR* and MD* as mean ± sd over the seeds;
- the main table (results/evaluation/metrics.csv and the test set's scores, the full model:
  arm-arm check on; the xArm7 with its tool models, the others with point tools): held-out SR*
  and MD* and the test SR of the MD, M and SR-MD designs and of the expert's E.

Run: python tools/compare_arms.py results results/panda results/iiwa > docs/arms.md
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import h5py
import pandas as pd

from smmdesign.evaluate.table import summarize


def _robot_name(folder: Path) -> str:
    """The arm (and the mount, if not the paper's) of a results folder, from an SMM cache."""
    with h5py.File(folder / "smm" / "MD" / "train.h5", "r") as f:
        name = str(f.attrs.get("robot_name", "xarm7"))
        mount = str(f.attrs.get("parameterization", "dual_arm"))
    return name if mount == "dual_arm" else f"{name} ({mount})"


def _study_model(folder: Path) -> str:
    """The study's model: the main runs' ('own', sharing their design caches) or a
    `study.model` overlay (caches of its own under optimization/)."""
    return "overlay" if any((folder / "optimization").glob("*_cache.h5")) else "own"


def _study_row(folder: Path) -> dict[str, str]:
    runs = pd.read_csv(folder / "optimization" / "runs.csv")
    md = runs[runs["metric"] == "MD"]
    budgets = sorted(md["budget"].unique(),
                     key=lambda b: int(b.split("x")[0]) * int(b.split("x")[1]))
    top = md[md["budget"] == budgets[-1]]
    best = top.loc[top["objective"].idxmax()]
    fields = [c for c in runs.columns[6:] if not c.startswith(("train_", "heldout_"))]
    rho = ", ".join(f"{best[f]:g}" for f in fields)
    return {
        "study": f"{budgets[-1]}, {len(top)} seeds",
        "rho": f"({rho})",
        "train": f"({best['train_md']:.4f}, {100 * best['train_success_rate']:.0f})",
        "heldout_best": f"({best['heldout_md']:.4f}, {100 * best['heldout_success_rate']:.1f})",
        "heldout_seeds": (f"{top['heldout_md'].mean():.4f} ± {top['heldout_md'].std(ddof=1):.4f}, "
                          f"{100 * top['heldout_success_rate'].mean():.1f} ± "
                          f"{100 * top['heldout_success_rate'].std(ddof=1):.1f}"),
    }


def _main_table(folder: Path) -> dict[str, str]:
    summary = summarize(pd.read_csv(folder / "evaluation" / "metrics.csv"))
    out = {}
    for method in MAIN_METHODS:
        if method in summary.index:
            row = summary.loc[method]
            test = json.loads((folder / "evaluation" / method / "test.json").read_text())
            out[method] = (f"({row.md_heldout:.4f}, {100 * row.sr_heldout:.1f}), "
                           f"{100 * test['success_rate']:.1f}")
    return out


MAIN_METHODS = ("MD", "M", "SR-MD", "E")


def compare(folders: list[Path]) -> str:
    """The Markdown tables for the given results folders."""
    lines = ["| arm | optimizer study (model) | best MD design ρ* | (MD, SR) train "
             "| (MD*, SR*) held-out | MD*, SR* over seeds |", "|---|---|---|---|---|---|"]
    main = ["| arm | " + " | ".join(f"{m} (MD*, SR*), test SR" for m in MAIN_METHODS) + " |",
            "|---|" + "---|" * len(MAIN_METHODS)]
    for folder in folders:
        name = _robot_name(folder)
        s = _study_row(folder)
        lines.append(f"| {name} | {s['study']} ({_study_model(folder)}) | {s['rho']} | "
                     f"{s['train']} | {s['heldout_best']} | {s['heldout_seeds']} |")
        m = _main_table(folder)
        main.append(f"| {name} | " + " | ".join(m.get(k, "–") for k in MAIN_METHODS) + " |")
    return "\n".join(lines + [""] + main) + "\n"


if __name__ == "__main__":
    sys.stdout.write(compare([Path(p) for p in sys.argv[1:]]))
