"""How many successes survive the arm–arm check: per-arm against paired success rate."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from smmdesign.plots.style import (
    merge_equal,
    method_order,
    method_scores,
    new_figure,
    palette,
    save,
)


def plot_arm_arm(frame: pd.DataFrame, path: str | Path) -> None:
    """Held-out mean success rate per method: each arm alone (light) and paired (dark); a
    method with the same scores as an earlier one (B-t = B) shares its bar ("B (= B-t)").

    Args:
        frame: The metrics table with `success_rate` and `success_rate_per_arm`.
        path: Output PNG (results/figures/arm_arm.png).
    """
    held = frame[frame["split"] == "heldout"]
    present = method_order(list(held["method"].unique()))
    labels = merge_equal({m: method_scores(frame, m) for m in present})  # B-t unless = B
    methods = list(labels)
    means = held.groupby("method")[["success_rate_per_arm", "success_rate"]].mean()
    colors = palette(present)
    fig, ax = new_figure(1.0 + 0.8 * len(methods), 3.6)
    for i, m in enumerate(methods):
        per_arm, paired = 100 * means.loc[m]
        ax.bar(i, per_arm, color=colors[m], alpha=0.35, width=0.7,
               label="each arm alone" if i == 0 else None)
        ax.bar(i, paired, color=colors[m], width=0.45,
               label="both arms, no arm–arm contact" if i == 0 else None)
        ax.text(i, per_arm + 1, f"{paired:.0f}/{per_arm:.0f}", ha="center", fontsize=7)
    ax.set_xticks(range(len(methods)), [labels[m] for m in methods])
    ax.set_ylabel("held-out success rate [%]")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=2,
              borderaxespad=0.0)  # above the axes: covers no bar
    save(fig, path)
