"""Box plots of a metric over all task sets per method, with the training set marked."""

from __future__ import annotations

import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
import seaborn as sns

from smmdesign.errors import ArtifactError
from smmdesign.plots.style import (
    TRAIN_MARKER,
    merge_equal,
    method_order,
    method_scores,
    new_figure,
    palette,
    save,
)

_SCALE = {"success_rate": 100.0}  # plotted in percent


def plot_metric_boxplot(metrics: pd.DataFrame, column: str, ylabel: str,
                        path: str | Path) -> None:
    """One box per method over every task set (train and held-out) of `column`.

    Held-out sets are drawn as dots, the training set as a large cross, like the paper's
    Fig. 5(a, b). A method with the same scores as an earlier one (B-t that found B's design)
    gets no box of its own; the tick says "B (= B-t)".

    Args:
        metrics: The metrics table (method, taskset, split, success_rate, md, m, ...).
        column: The column to plot, e.g. "success_rate" (shown in percent) or "md".
        ylabel: Axis label.
        path: Output PNG.
    """
    if column not in metrics.columns:
        raise ArtifactError(f"metrics have no column {column!r}; columns {list(metrics.columns)}")
    present = method_order(list(metrics["method"].unique()))
    labels = merge_equal({m: method_scores(metrics, m) for m in present})  # B-t unless = B
    data = metrics[metrics["method"].isin(list(labels))]
    data = data.assign(value=data[column].astype(float) * _SCALE.get(column, 1.0))
    order = list(labels)
    colors = palette(present)
    fig, ax = new_figure(4.8, 3.8)
    with warnings.catch_warnings():  # seaborn 0.13 passes matplotlib's deprecated `vert`
        warnings.simplefilter("ignore", DeprecationWarning)
        sns.boxplot(data=data, x="method", y="value", order=order, hue="method",
                    hue_order=order, palette=colors, width=0.55, fliersize=0,
                    boxprops={"alpha": 0.45}, ax=ax, legend=False)
    held = data[data["split"] == "heldout"]
    sns.stripplot(data=held, x="method", y="value", order=order, hue="method",
                  hue_order=order, palette=colors, size=4, jitter=0.12, edgecolor="black",
                  linewidth=0.4, ax=ax, legend=False)
    train = data[data["split"] == "train"]
    xpos = {m: i for i, m in enumerate(order)}
    ax.scatter([xpos[m] for m in train["method"]], train["value"], marker=TRAIN_MARKER, s=110,
               c="black", edgecolors="white", linewidths=0.8, zorder=5,
               label="training task set")
    ax.scatter([], [], marker="o", s=16, c="grey", edgecolors="black", linewidths=0.4,
               label="held-out task sets")
    ax.set_xticks(range(len(order)), [labels[m] for m in order])
    ax.set_xlabel("design")
    ax.set_ylabel(ylabel)
    if column == "success_rate":
        ax.set_ylim(-3, 103)
    ax.legend(loc="best", fontsize=8, frameon=True)
    save(fig, path)
    plt.close("all")
