"""Figures: files of the right size from tiny tables; the 2-sigma ellipse against hand math."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest

from smmdesign import study
from smmdesign.errors import ArtifactError
from smmdesign.evaluate import metrics_frame, write_metrics_csv
from smmdesign.plots import covariance_ellipse, plot_convergence
from smmdesign.plots.style import DPI


def _metrics(n_heldout: int = 10) -> pd.DataFrame:
    rng = np.random.default_rng(1)
    rows = []
    for method, (sr, md) in {"MD": (0.8, 0.03), "M": (0.8, 0.027), "E": (0.6, 0.02),
                             "B": (0.6, 0.03)}.items():
        for ts in ["train"] + [f"heldout_{k:02d}" for k in range(n_heldout)]:
            rows.append({"method": method, "taskset": ts, "n_targets": 20,
                         "success_rate": float(np.clip(sr + rng.normal(0, 0.1), 0, 1)),
                         "md": float(abs(md + rng.normal(0, 0.004))), "m": 0.05})
    return metrics_frame(rows)


def _size(path: Path) -> tuple[int, int]:
    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[2] in (3, 4)
    assert img[..., :3].std() > 0.05  # not a blank canvas
    return img.shape[1], img.shape[0]


def test_figures_rule(tmp_path: Path) -> None:
    write_metrics_csv(_metrics(), tmp_path / "metrics.csv")
    out = {k: tmp_path / f"{k}.png" for k in ("sr", "md", "scatter")}
    study.figures(tmp_path / "metrics.csv", out["sr"], out["md"], out["scatter"])
    assert _size(out["sr"]) == (round(4.8 * DPI), round(3.8 * DPI))
    assert _size(out["md"]) == (round(4.8 * DPI), round(3.8 * DPI))
    assert _size(out["scatter"]) == (round(6.0 * DPI), round(4.2 * DPI))


def test_figures_with_one_heldout_set(tmp_path: Path) -> None:
    """One held-out set: no ellipse can be drawn, the figure still is."""
    write_metrics_csv(_metrics(1), tmp_path / "metrics.csv")
    study.figures(tmp_path / "metrics.csv", tmp_path / "a.png", tmp_path / "b.png",
                  tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 0


def test_convergence_rule(tmp_path: Path) -> None:
    paths = {}
    for metric, scale in (("MD", 0.03), ("M", 0.06)):
        hist = pd.DataFrame({"iteration": range(5),
                             "best_objective": scale * np.array([0.5, 0.7, 0.7, 0.9, 1.0]),
                             "mean_objective": scale * np.array([0.2, 0.3, 0.5, 0.6, 0.6])})
        paths[metric] = tmp_path / f"{metric}_history.csv"
        hist.to_csv(paths[metric], index=False)
    study.convergence(paths, tmp_path / "convergence.png")
    assert _size(tmp_path / "convergence.png") == (round(8.4 * DPI), round(3.4 * DPI))


def test_convergence_refuses_bad_history(tmp_path: Path) -> None:
    with pytest.raises(ArtifactError, match="lacks columns"):
        plot_convergence({"MD": pd.DataFrame({"iteration": [0]})}, tmp_path / "x.png")
    with pytest.raises(ArtifactError, match="at least one"):
        plot_convergence({}, tmp_path / "x.png")


def test_covariance_ellipse_axis_aligned() -> None:
    # Points (±a, 0), (0, ±b): covariance diag(a²/2, b²/2) with ddof=1 over 4 points -> 2a²/3.
    a, b = 3.0, 1.0
    pts = np.array([[a, 0], [-a, 0], [0, b], [0, -b]], float) + [10.0, 5.0]
    centre, width, height, angle = covariance_ellipse(pts, n_sigma=2.0)
    np.testing.assert_allclose(centre, [10.0, 5.0])
    assert width == pytest.approx(4 * np.sqrt(2 * a**2 / 3))
    assert height == pytest.approx(4 * np.sqrt(2 * b**2 / 3))
    assert abs(np.sin(np.radians(angle))) < 1e-12  # major axis along x


def test_covariance_ellipse_rotated_contains_two_sigma_mass() -> None:
    rng = np.random.default_rng(0)
    cov = np.array([[2.0, 1.2], [1.2, 1.0]])
    pts = rng.multivariate_normal([0, 0], cov, size=20000)
    centre, width, height, angle = covariance_ellipse(pts)
    t = np.radians(angle)
    rot = np.array([[np.cos(t), np.sin(t)], [-np.sin(t), np.cos(t)]])
    local = (pts - centre) @ rot.T
    inside = (local[:, 0] / (width / 2)) ** 2 + (local[:, 1] / (height / 2)) ** 2 <= 1
    assert inside.mean() == pytest.approx(1 - np.exp(-2), abs=0.01)  # chi² (2 dof) at 4
    assert covariance_ellipse(pts[:1]) is None
