"""Manipulability density against success rate per method, with 2-sigma covariance ellipses."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.patches import Ellipse

from smmdesign.plots.style import (
    METHOD_LABELS,
    TRAIN_MARKER,
    merge_equal,
    method_order,
    method_scores,
    new_figure,
    palette,
    save,
)


def covariance_ellipse(points: np.ndarray, n_sigma: float = 2.0
                       ) -> tuple[np.ndarray, float, float, float] | None:
    """The n-sigma ellipse of 2-D points from their sample covariance.

    Args:
        points: (K, 2) points.
        n_sigma: Number of standard deviations along each principal axis.

    Returns:
        (centre (2,), width, height, angle_deg) of the ellipse for matplotlib (full axis
        lengths, rotation of the width axis from x), or None with fewer than two points.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
        return None
    centre = pts.mean(axis=0)
    cov = np.cov(pts, rowvar=False)
    evals, evecs = np.linalg.eigh(cov)  # ascending
    evals = np.clip(evals, 0.0, None)
    major = evecs[:, 1]
    angle = float(np.degrees(np.arctan2(major[1], major[0])))
    width = 2.0 * n_sigma * float(np.sqrt(evals[1]))
    height = 2.0 * n_sigma * float(np.sqrt(evals[0]))
    return centre, width, height, angle


def plot_md_vs_sr(metrics: pd.DataFrame, path: str | Path) -> None:
    """Scatter of (success rate [%], MD) per method and task set, as the paper's Fig. 5(c).

    Held-out sets are dots with their 2-sigma ellipse (sample covariance over the held-out
    sets); the training set is a cross. A method with the same scores on every task set as an
    earlier one (B-t that found B's design) is drawn once, labelled e.g. "B (= B-t)".

    Args:
        metrics: The metrics table (method, taskset, split, success_rate, md).
        path: Output PNG (results/figures/md_vs_sr.png).
    """
    present = method_order(list(metrics["method"].unique()))
    labels = merge_equal({m: method_scores(metrics, m) for m in present})  # B-t drawn unless = B
    colors = palette(present)
    fig, ax = new_figure(7.8, 4.2)
    for method, label in labels.items():
        rows = metrics[metrics["method"] == method]
        held = rows[rows["split"] == "heldout"]
        train = rows[rows["split"] == "train"]
        pts = np.stack([100.0 * held["success_rate"].to_numpy(float),
                        held["md"].to_numpy(float)], axis=1)
        color = colors[method]
        ax.scatter(pts[:, 0], pts[:, 1], s=22, color=color, edgecolors="black", linewidths=0.4,
                   alpha=0.85, label=METHOD_LABELS.get(method, method) + label[len(method):])
        ax.scatter(100.0 * train["success_rate"], train["md"], marker=TRAIN_MARKER, s=110,
                   color=color, edgecolors="black", linewidths=0.8, zorder=5)
        ell = covariance_ellipse(pts)
        if ell is not None:
            centre, width, height, angle = ell
            ax.add_patch(Ellipse(tuple(centre), width, height, angle=angle, facecolor=color,
                                 alpha=0.15, edgecolor=color, linewidth=1.5))
    ax.scatter([], [], marker=TRAIN_MARKER, s=80, c="grey", edgecolors="black",
               label="training task set")
    ax.set_xlabel("success rate [%]")
    ax.set_ylabel("manipulability density MD")
    ax.autoscale_view()
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8,
              frameon=True)  # beside the axes: covers no data
    save(fig, path)

