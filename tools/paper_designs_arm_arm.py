"""The paper's Table-1 designs on a finished study's held-out sets, three models side by side.

Run in the workflow's folder after `snakemake --cores 2`: held-out SR in the paper's model (each
arm alone, point tools), with our tools, and with tools and the arm-arm check (our default);
MD* in the paper's model and in ours.
"""

import dataclasses

import numpy as np

from smmdesign.config import default_config
from smmdesign.study.common import read_tasks
from smmdesign.study_model import StudyModel

PAPER = {"MD": (0.3, 0.2, 0.5, 90, 25), "M": (0.275, 0.25, 0.65, 90, 25),
         "E": (0.175, 0.35, 0.4, 0, 0), "B": (0.65, 0.44, 0.39, 132, -1)}


def main() -> None:
    ours = StudyModel.from_config(default_config())
    paper = dataclasses.replace(ours, metric=dataclasses.replace(ours.metric, arm_arm=False),
                                robot=dataclasses.replace(ours.robot, tools=None))
    sets = [read_tasks(f"results/tasks/heldout_{k:02d}.h5") for k in range(10)]
    print("| design | held-out SR, paper model | + tools | + tools + arm-arm (ours) "
          "| MD* paper model | MD* ours |")
    print("|---|---|---|---|---|---|")
    for name, rho in PAPER.items():
        rows = []
        for tasks in sets:
            design = np.array(rho, float)
            p, o = paper.evaluate(design, tasks), ours.evaluate(design, tasks)
            rows.append((p.success_rate, o.paper_success_rate, o.success_rate, p.md, o.md))
        sr, sr_tools, sr_ours, md, md_ours = np.mean(rows, axis=0)
        print(f"| {name} | {100 * sr:.1f} % | {100 * sr_tools:.1f} % | {100 * sr_ours:.1f} % "
              f"| {md:.4f} | {md_ours:.4f} |")


if __name__ == "__main__":
    main()
