"""Figures of the optimizer study: anytime curves, the Pareto front and landscape slices."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
import seaborn as sns

from smmdesign.plots.style import palette, save

PAPER_EVALUATIONS = 300  # 30 particles x 10 iterations


def plot_anytime(histories: pd.DataFrame, path: str | Path) -> None:
    """Best objective against evaluations, mean ± sd over seeds, one panel per metric.

    Args:
        histories: Rows metric, budget, seed, evaluations (particle evaluations so far),
            best_objective; the longest budget per (metric, seed) draws the curve.
        path: Output PNG.
    """
    import matplotlib.pyplot as plt

    metrics = list(dict.fromkeys(histories["metric"]))
    sns.set_theme(style="whitegrid", context="paper", font_scale=1.0)
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.4), squeeze=False)
    colors = palette(metrics)
    for ax, metric in zip(axes[0], metrics, strict=True):
        part = histories[histories["metric"] == metric]
        longest = part.loc[part.groupby("seed")["evaluations"].transform("max")
                           == part["evaluations"].max()]
        curve = longest.groupby("evaluations")["best_objective"].agg(["mean", "std"]).fillna(0)
        x = curve.index.to_numpy()
        ax.plot(x, curve["mean"], color=colors[metric], lw=1.8, label="mean over seeds")
        ax.fill_between(x, curve["mean"] - curve["std"], curve["mean"] + curve["std"],
                        color=colors[metric], alpha=0.25, lw=0, label="± sd")
        for _, run in longest.groupby("seed"):
            ax.plot(run["evaluations"], run["best_objective"], color=colors[metric], lw=0.5,
                    alpha=0.5)
        ax.axvline(PAPER_EVALUATIONS, color="k", ls="--", lw=1, label="the paper's budget")
        ax.set_title(f"PSO on {metric} ({longest['seed'].nunique()} seeds)")
        ax.set_xlabel("objective evaluations (particles × iterations)")
        ax.set_ylabel(f"best {metric} so far")
        ax.legend(fontsize=7, loc="lower right")
    save(fig, path)


def plot_pareto(frame: pd.DataFrame, methods: pd.DataFrame, path: str | Path) -> None:
    """Success rate against MD of every evaluated design, the non-dominated front, the methods.

    Args:
        frame: Rows success_rate, md, non_dominated (pareto.csv).
        methods: Rows method, success_rate, md (each method's design on the training set).
        path: Output PNG.
    """
    import matplotlib.pyplot as plt

    sns.set_theme(style="whitegrid", context="paper", font_scale=1.0)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    rng = np.random.default_rng(0)  # jitter only for the eye: success rates are k/N
    jitter = rng.uniform(-0.4, 0.4, len(frame)) * _sr_step(frame["success_rate"])
    ax.scatter(frame["md"], 100 * (frame["success_rate"] + jitter), s=4, color="#bbbbbb",
               label=f"evaluated designs ({len(frame)})", rasterized=True)
    front = frame[frame["non_dominated"]].sort_values("md")
    ax.step(front["md"], 100 * front["success_rate"], where="post", color="k", lw=1.2)
    ax.scatter(front["md"], 100 * front["success_rate"], s=22, color="k",
               label=f"non-dominated ({len(front)})", zorder=3)
    colors = palette(list(methods["method"]))
    for _, row in methods.iterrows():
        ax.scatter(row["md"], 100 * row["success_rate"], s=70, marker="*", zorder=4,
                   color=colors[row["method"]], edgecolor="k", lw=0.5, label=row["method"])
    ax.set_xlabel("MD on the training set (τ_MD / N)")
    ax.set_ylabel("success rate on the training set [%]")
    ax.legend(fontsize=7, loc="lower left", ncol=2)
    save(fig, path)


def _sr_step(sr: pd.Series) -> float:
    values = np.unique(sr.to_numpy())
    return float(np.min(np.diff(values))) if values.size > 1 else 0.05


SLICES = (("x", "z"), ("y", "z"), ("pitch_deg", "camber_deg"))  # of the paper's fields


def plot_landscape_slices(rho: np.ndarray, values: np.ndarray, best: np.ndarray,
                          methods: Mapping[str, np.ndarray], label: str,
                          path: str | Path, *, fields: Sequence[str],
                          slices: Sequence[tuple[str, str]] | None = None) -> None:
    """Heat maps of `values` on 2-D slices of the swept grid through the best design.

    Args:
        rho: (n, d) swept designs over `fields`.
        values: (n,) the objective shown.
        best: (5,) the slice point (the best swept design).
        methods: method -> design (5,), marked where it lies near the slice plane.
        label: Colour-bar label.
        path: Output PNG.
        fields: The design fields (columns of rho): the parameterization's.
        slices: Pairs of design fields, one panel each; None = SLICES where `fields` has
            all of theirs (the paper's parameterization), else consecutive pairs of `fields`.
    """
    fields = list(fields)
    if slices is None:
        slices = SLICES if {f for pair in SLICES for f in pair} <= set(fields) else [
            (fields[j], fields[j + 1]) for j in range(0, len(fields) - 1, 2)]
    import matplotlib.pyplot as plt

    sns.set_theme(style="white", context="paper", font_scale=1.0)
    fig, axes = plt.subplots(1, len(slices), figsize=(4.3 * len(slices), 3.6), squeeze=False)
    vmax = float(np.nanmax(values)) if values.size else 1.0
    for ax, (fx, fy) in zip(axes[0], slices, strict=True):
        jx, jy = fields.index(fx), fields.index(fy)
        others = [j for j in range(len(fields)) if j not in (jx, jy)]
        on = np.all(np.isclose(rho[:, others], best[others], atol=1e-9), axis=1)
        xs, ys = np.unique(rho[on, jx]), np.unique(rho[on, jy])
        grid = np.full((ys.size, xs.size), np.nan)
        grid[np.searchsorted(ys, rho[on, jy]), np.searchsorted(xs, rho[on, jx])] = values[on]
        mesh = ax.pcolormesh(_edges(xs), _edges(ys), grid, cmap="viridis", vmin=0, vmax=vmax,
                             shading="flat")
        ax.plot(best[jx], best[jy], marker="*", ms=14, color="w", mec="k", label="best swept")
        for name, design in methods.items():
            ax.plot(design[jx], design[jy], marker="o", ms=6, mfc="none", mec="r")
            ax.annotate(name, (design[jx], design[jy]), fontsize=7, color="r",
                        xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel(fx)
        ax.set_ylabel(fy)
        fixed = ", ".join(f"{fields[j]}={best[j]:g}" for j in others)
        ax.set_title(f"through the best: {fixed}", fontsize=8)
        fig.colorbar(mesh, ax=ax, label=label)
    save(fig, path)


def _edges(centres: np.ndarray) -> np.ndarray:
    if centres.size == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate([[2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]])
