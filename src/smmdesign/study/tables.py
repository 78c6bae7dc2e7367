"""Rule metrics: every summary -> metrics.csv and the paper's Table 1 (table.md)."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from smmdesign.design import DualArmMount, Parameterization, read_design_json
from smmdesign.evaluate import metrics_frame, paper_table, write_metrics_csv, write_table
from smmdesign.study.common import PathLike
from smmdesign.study.rule_log import log


def metrics(designs: Sequence[PathLike], summaries: Sequence[PathLike], csv: PathLike,
            table: PathLike) -> None:
    """One row per (method, task set) -> `csv`; Table 1 of the paper's layout -> `table`."""
    frame = metrics_frame(json.loads(Path(p).read_text()) for p in summaries)
    write_metrics_csv(frame, csv)
    rhos: dict[str, dict[str, float]] = {}
    param: Parameterization = DualArmMount()  # the header's fields when there is no design
    for path in designs:
        d = read_design_json(path)
        rhos[d["method"]] = d["rho_dict"]
        param = d["parameterization"]
    write_table(table, paper_table(frame, rhos, param))
    log.info("metrics: %d rows -> %s, %s", len(frame), csv, table)
