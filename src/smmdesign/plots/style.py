"""Shared look of the figures: method colours and order, saving atomically."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: figures are files

import matplotlib.pyplot as plt  # noqa: E402
import seaborn as sns  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from smmdesign.artifacts import atomic_path  # noqa: E402
from smmdesign.evaluate.metrics import METHOD_ORDER  # noqa: E402

METHOD_COLORS: dict[str, str] = {"MD": "#1b9e77", "M": "#7570b3", "E": "#d95f02", "B": "#e7298a",
                                 "B-t": "#f4a6c8", "SR-MD": "#66a61e", "MD-E": "#1f78b4",
                                 "M-E": "#a6761d"}
METHOD_LABELS: dict[str, str] = {"MD": "MD (PSO, density)", "M": "M (PSO, max)",
                                 "E": "E (expert)", "B": "B (MMC baseline)",
                                 "B-t": "B-t (MMC, equal time)", "SR-MD": "SR-MD (reach first)",
                                 "MD-E": "MD-E (Eq. 6)", "M-E": "M-E (Eq. 6)"}
TRAIN_MARKER = "X"  # the training task set, as the paper's crossed circle
DPI = 150


def method_order(methods: list[str]) -> list[str]:
    """The methods present, in the paper's order (MD, M, E, B), others after."""
    known = [m for m in METHOD_ORDER if m in methods]
    return known + sorted(m for m in set(methods) if m not in METHOD_ORDER)


def palette(methods: list[str]) -> dict[str, str]:
    """Colour per method; methods outside MD/M/E/B get seaborn's default colours."""
    extra = sns.color_palette("tab10", len(methods))
    return {m: METHOD_COLORS.get(m, extra[i]) for i, m in enumerate(methods)}


def new_figure(width: float, height: float) -> tuple[Figure, Axes]:
    """A figure in the study's seaborn style."""
    sns.set_theme(style="whitegrid", context="paper", font_scale=1.1)
    return plt.subplots(figsize=(width, height))


def save(fig: Figure, path: str | Path) -> None:
    """Save as PNG atomically and close the figure."""
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI)
    plt.close(fig)
