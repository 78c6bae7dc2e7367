"""Figures of the optimizer study: anytime curves, the Pareto front and landscape slices."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
import seaborn as sns

from smmdesign.plots.style import merge_equal, palette, save

PAPER_EVALUATIONS = 300  # 30 particles x 10 iterations


def plot_anytime(histories: pd.DataFrame, path: str | Path) -> None:
    """Best objective against evaluations, mean ± sd over seeds, one panel per metric.

    Best-so-far only changes when an iteration ends, so every curve is a step (held until the
    next iteration's evaluations); the ± sd band is clipped at 0 (the objectives are >= 0).

    Args:
        histories: Rows metric, budget, seed, evaluations (particle evaluations so far),
            best_objective; per (metric, seed) the run of the longest budget draws the curve.
        path: Output PNG.
    """
    import matplotlib.pyplot as plt

    metrics = list(dict.fromkeys(histories["metric"]))
    sns.set_theme(style="whitegrid", context="paper", font_scale=1.0)
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.4), squeeze=False)
    colors = palette(metrics)
    for ax, metric in zip(axes[0], metrics, strict=True):
        longest = longest_runs(histories[histories["metric"] == metric])
        curve = longest.groupby("evaluations")["best_objective"].agg(["mean", "std"]).fillna(0)
        x = curve.index.to_numpy()
        low = np.maximum(curve["mean"] - curve["std"], 0.0)
        ax.fill_between(x, low, curve["mean"] + curve["std"], step="post",
                        color=colors[metric], alpha=0.25, lw=0, label="± sd (clipped at 0)")
        for _, run in longest.groupby("seed"):
            ax.step(run["evaluations"], run["best_objective"], where="post",
                    color=colors[metric], lw=0.5, alpha=0.5)
        ax.step(x, curve["mean"], where="post", color=colors[metric], lw=1.8,
                label="mean over seeds")
        ax.axvline(PAPER_EVALUATIONS, color="k", ls="--", lw=1, label="the paper's budget")
        ax.set_title(f"PSO on {metric} ({longest['seed'].nunique()} seeds)")
        ax.set_xlabel("objective evaluations (particles × iterations)")
        ax.set_ylabel(f"best {metric} so far")
        ax.legend(fontsize=7, loc="lower right")
    save(fig, path)


def longest_runs(part: pd.DataFrame) -> pd.DataFrame:
    """The rows of each seed's longest run (the budget reaching the most evaluations)."""
    reach = part.groupby(["seed", "budget"])["evaluations"].max().reset_index()
    best = reach.sort_values(["seed", "evaluations"]).groupby("seed").tail(1)
    keys = set(zip(best["seed"], best["budget"], strict=True))
    keep = [(s, b) in keys for s, b in zip(part["seed"], part["budget"], strict=True)]
    return part[keep].sort_values(["seed", "evaluations"])


def plot_pareto(frame: pd.DataFrame, methods: pd.DataFrame, path: str | Path) -> None:
    """Success rate against MD of every evaluated design, the non-dominated front, the methods.

    Points are drawn where they are (no jitter): success rates are k/N, so the designs form
    rows, drawn translucent so that their density shows. Methods with the same design are one
    star ("B (= B-t)").

    Args:
        frame: Rows success_rate, md, non_dominated (pareto.csv).
        methods: Rows method, success_rate, md and the design fields (each method's design
            on the training set).
        path: Output PNG.
    """
    import matplotlib.pyplot as plt

    sns.set_theme(style="whitegrid", context="paper", font_scale=1.0)
    fig, ax = plt.subplots(figsize=(8.0, 4.6))
    ax.scatter(frame["md"], 100 * frame["success_rate"], s=5, color="#9a9a9a", alpha=0.25,
               lw=0, label=f"evaluated designs ({len(frame)})", rasterized=True)
    front = frame[frame["non_dominated"]].sort_values("md")
    ax.step(front["md"], 100 * front["success_rate"], where="post", color="k", lw=1.0)
    ax.scatter(front["md"], 100 * front["success_rate"], s=28, marker="s", facecolor="w",
               edgecolor="k", lw=1.0, label=f"non-dominated ({len(front)})", zorder=3)
    rows = {str(r["method"]): r for _, r in methods.iterrows()}
    keys = [c for c in methods.columns if c != "method"]
    labels = merge_equal({m: r[keys].to_numpy(float) for m, r in rows.items()})
    colors = palette(list(rows))
    for method, label in labels.items():
        row = rows[method]
        ax.scatter(row["md"], 100 * row["success_rate"], s=110, marker="*", zorder=4,
                   color=colors[method], edgecolor="k", lw=0.6,
                   label=label)
    ax.set_xlabel("MD on the training set (τ_MD / N)")
    ax.set_ylabel("success rate on the training set [%]")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    save(fig, path)


SLICES = (("x", "z"), ("y", "z"), ("pitch_deg", "camber_deg"))  # of the paper's fields


def plot_landscape_slices(rho: np.ndarray, values: np.ndarray, best: np.ndarray,
                          methods: Mapping[str, np.ndarray], label: str,
                          path: str | Path, *, fields: Sequence[str],
                          slices: Sequence[tuple[str, str]] | None = None) -> None:
    """Heat maps of `values` on 2-D slices of the swept grid through the best design.

    A method is marked on a slice only if it lies in it: within half a grid step of the slice
    point in every field the slice holds fixed; the others are named under the panel. Methods
    with the same design are one mark ("B (= B-t)"). One colour bar serves all panels.

    Args:
        rho: (n, d) swept designs over `fields` (lengths [m], fields ending in _deg [deg]).
        values: (n,) the objective shown.
        best: (d,) the slice point (the best swept design).
        methods: method -> design (d,).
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
    import matplotlib.patheffects as pe
    import matplotlib.pyplot as plt

    halo = [pe.withStroke(linewidth=2.5, foreground="w")]
    labels = merge_equal(dict(methods))
    colors = palette(list(methods))
    half = 0.5 * np.array([_grid_step(rho[:, j]) for j in range(len(fields))])
    sns.set_theme(style="white", context="paper", font_scale=1.0)
    fig, axes = plt.subplots(1, len(slices), figsize=(4.0 * len(slices) + 1.0, 4.0),
                             squeeze=False, layout="constrained")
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
        ax.plot(best[jx], best[jy], marker="*", ms=15, color="w", mec="k", ls="none",
                label="best swept design")
        off = []
        for name, text in labels.items():
            design = np.asarray(methods[name], float)
            if np.any(np.abs(design[others] - best[others]) > half[others] + 1e-9):
                off.append(text)
                continue
            ax.plot(design[jx], design[jy], marker="o", ms=8, ls="none", color=colors[name],
                    mec="w", mew=1.2, label=text)
            ax.annotate(text, (design[jx], design[jy]), fontsize=8, color="k",
                        xytext=(5, 4), textcoords="offset points", path_effects=halo)
        ax.set_xlabel(field_label(fx))
        ax.set_ylabel(field_label(fy))
        fixed = ", ".join(_value_text(fields[j], best[j]) for j in others)
        ax.set_title(f"slice through the best: {fixed}", fontsize=8)
        note = "not on this slice: " + (", ".join(off) if off else "none")
        ax.text(0.0, -0.2, note, transform=ax.transAxes, fontsize=7, va="top", wrap=True)
        ax.legend(fontsize=7, loc="best", framealpha=0.85)
    fig.colorbar(mesh, ax=axes[0].tolist(), label=label, shrink=0.9)
    save(fig, path)


def field_label(field: str) -> str:
    """Axis label of a design field with its unit: 'x [m]', 'pitch [°]' (fields *_deg)."""
    return f"{field.removesuffix('_deg')} [°]" if field.endswith("_deg") else f"{field} [m]"


def _value_text(field: str, value: float) -> str:
    return (f"{field.removesuffix('_deg')} = {value:g}°" if field.endswith("_deg")
            else f"{field} = {value:g} m")


def _grid_step(column: np.ndarray) -> float:
    """The grid step of one swept field (inf for a field swept at one value)."""
    values = np.unique(column)
    return float(np.min(np.diff(values))) if values.size > 1 else np.inf


def _edges(centres: np.ndarray) -> np.ndarray:
    if centres.size == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate([[2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]])
