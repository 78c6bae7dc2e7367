"""Held-out evaluation: the per-(method, task set) metrics table and the paper's Table 1."""

from smmdesign.evaluate.metrics import (
    METHOD_ORDER,
    METRIC_COLUMNS,
    metrics_frame,
    read_metrics_csv,
    split_of,
    write_metrics_csv,
)
from smmdesign.evaluate.table import paper_table, summarize, write_table

__all__ = ["METHOD_ORDER", "METRIC_COLUMNS", "metrics_frame", "paper_table", "read_metrics_csv",
           "split_of", "summarize", "write_metrics_csv", "write_table"]
