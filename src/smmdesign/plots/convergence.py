"""PSO convergence: best and mean objective of the swarm per iteration, one panel per metric."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from smmdesign.errors import ArtifactError
from smmdesign.plots.style import METHOD_LABELS, palette, save

_REQUIRED = ("iteration", "best_objective", "mean_objective")


def plot_convergence(histories: Mapping[str, pd.DataFrame], path: str | Path) -> None:
    """Plot each PSO run's history.

    Args:
        histories: metric name (MD, M) -> history table with columns iteration,
            best_objective, mean_objective (one row per iteration).
        path: Output PNG.
    """
    if not histories:
        raise ArtifactError("plot_convergence needs at least one PSO history")
    for name, hist in histories.items():
        missing = [c for c in _REQUIRED if c not in hist.columns]
        if missing:
            raise ArtifactError(f"PSO history {name!r} lacks columns {missing}")
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper", font_scale=1.1)
    names = list(histories)
    colors = palette(names)
    fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.4), squeeze=False)
    for ax, name in zip(axes[0], names, strict=True):
        hist = histories[name]
        it = hist["iteration"].to_numpy() + 1
        ax.plot(it, hist["best_objective"], "-o", color=colors[name], label="best so far")
        ax.plot(it, hist["mean_objective"], "--s", color=colors[name], alpha=0.6,
                label="swarm mean")
        ax.set_title(METHOD_LABELS.get(name, name))
        ax.set_xlabel("PSO iteration")
        ax.set_ylabel(f"objective ({name}, mean over pairs)")
        ax.xaxis.get_major_locator().set_params(integer=True)
        ax.legend(fontsize=8)
    save(fig, path)
