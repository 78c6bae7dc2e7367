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
from smmdesign.plots import covariance_ellipse, plot_convergence, plot_metric_boxplot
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
    assert _size(out["scatter"]) == (round(7.8 * DPI), round(4.2 * DPI))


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


# --- the look: one colour-blind-safe colour per method, equal designs drawn once -------------

# Machado, Oliveira & Fernandes (2009) dichromacy matrices (severity 1) on linear RGB.
_CVD = {"normal": np.eye(3),
        "deuteranopia": np.array([[0.367322, 0.860646, -0.227968],
                                  [0.280085, 0.672501, 0.047413],
                                  [-0.011820, 0.042940, 0.968881]]),
        "protanopia": np.array([[0.152286, 1.052583, -0.204868],
                                [0.114503, 0.786281, 0.099216],
                                [-0.003882, -0.048116, 1.051998]]),
        "tritanopia": np.array([[1.255528, -0.076749, -0.178779],
                                [-0.078411, 0.930809, 0.147602],
                                [0.004733, 0.691367, 0.303900]])}


def _lab(rgb: np.ndarray) -> np.ndarray:
    """sRGB-linear (3,) -> CIELAB (D65)."""
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722],
                    [0.0193, 0.1192, 0.9505]]) @ rgb / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16 / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def test_every_method_has_its_own_colour_blind_safe_colour() -> None:
    from matplotlib.colors import to_rgb

    from smmdesign.evaluate.metrics import METHOD_ORDER
    from smmdesign.plots.style import palette

    colours = palette(list(METHOD_ORDER))
    assert set(colours) == set(METHOD_ORDER)
    for vision, matrix in _CVD.items():
        lab = {}
        for m, c in colours.items():
            srgb = np.asarray(to_rgb(c))
            linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
            lab[m] = _lab(np.clip(matrix @ linear, 0, 1))
        for i, a in enumerate(METHOD_ORDER):
            for b in METHOD_ORDER[i + 1:]:
                assert np.linalg.norm(lab[a] - lab[b]) >= 15.0, (vision, a, b)
    # The same colour whatever else is drawn; other names get colours of their own.
    rng = np.random.default_rng(5)
    for _ in range(50):
        subset = list(rng.choice(METHOD_ORDER, rng.integers(1, 9), replace=False))
        extra = [f"X{k}" for k in range(rng.integers(0, 4))]
        got = palette(subset + extra)
        assert all(got[m] == colours[m] for m in subset)
        assert len(set(got.values())) == len(got)


def test_merge_equal_against_first_occurrence() -> None:
    from smmdesign.evaluate.metrics import METHOD_ORDER
    from smmdesign.plots.style import merge_equal, method_order

    rng = np.random.default_rng(7)
    for _ in range(200):
        names = list(rng.choice(METHOD_ORDER, rng.integers(1, 9), replace=False))
        pool = rng.normal(size=(rng.integers(1, 4), 5))
        values = {m: pool[rng.integers(len(pool))].copy() for m in names}
        got = merge_equal(values)
        ordered = method_order(names)
        expected = {}
        for m in ordered:  # reference: group by exact equality, first in the paper's order
            first = next(k for k in ordered if np.array_equal(values[k], values[m]))
            expected.setdefault(first, []).append(m)
        assert list(got) == list(expected)
        for k, group in expected.items():
            assert got[k] == (k if len(group) == 1 else f"{k} (= {', '.join(group[1:])})")
    assert merge_equal({"B-t": [1.0, np.nan], "B": [1.0, np.nan]}) == {"B": "B (= B-t)"}
    assert merge_equal({"B-t": [1.0, 2.0], "B": [1.0, 2.5]}) == {"B": "B", "B-t": "B-t"}


@pytest.fixture
def captured(monkeypatch: pytest.MonkeyPatch) -> list:
    """The figures the plot functions would save (kept open for inspection)."""
    import smmdesign.plots.boxplots as boxplots
    import smmdesign.plots.scatter as scatter
    import smmdesign.plots.study as study_plots

    figs: list = []
    for module in (boxplots, scatter, study_plots):
        monkeypatch.setattr(module, "save", lambda fig, path: figs.append(fig))
    yield figs
    import matplotlib.pyplot as plt

    plt.close("all")


def _with_twin(metrics: pd.DataFrame, equal: bool) -> pd.DataFrame:
    twin = metrics[metrics["method"] == "B"].assign(method="B-t")
    if not equal:
        twin = twin.assign(md=twin["md"] + 0.001)
    return metrics_frame(pd.concat([metrics, twin]).to_dict("records"))


@pytest.mark.parametrize("equal", [True, False])
def test_md_vs_sr_draws_b_t_only_where_it_differs(captured: list, equal: bool) -> None:
    from smmdesign.plots import plot_md_vs_sr

    plot_md_vs_sr(_with_twin(_metrics(), equal), "unused.png")
    (fig,) = captured
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    if equal:
        assert "B (MMC baseline) (= B-t)" in labels
        assert not any(lab.startswith("B-t") for lab in labels)
    else:
        assert "B (MMC baseline)" in labels and "B-t (MMC, equal time)" in labels
    n_methods = 4 if equal else 5
    assert len(labels) == n_methods + 1  # + the training-set marker
    fig.canvas.draw()  # the legend sits beside the axes, over no data
    legend = ax.get_legend().get_window_extent()
    assert legend.x0 >= ax.get_window_extent().x1


def test_box_plot_merges_equal_designs(captured: list) -> None:
    plot_metric_boxplot(_with_twin(_metrics(), True), "success_rate", "SR [%]", "unused.png")
    ticks = [t.get_text() for t in captured[0].axes[0].get_xticklabels()]
    assert ticks == ["MD", "M", "E", "B (= B-t)"]


def _histories(rng: np.random.Generator) -> pd.DataFrame:
    parts = []
    for budget, (n, iterations) in {"4x3": (4, 3), "4x6": (4, 6)}.items():
        for seed in range(3):
            best = np.maximum.accumulate(rng.uniform(0.0, 0.05, iterations))
            parts.append(pd.DataFrame({"metric": "MD", "budget": budget, "seed": seed,
                                       "evaluations": (np.arange(iterations) + 1) * n,
                                       "best_objective": best}))
    return pd.concat(parts, ignore_index=True)


def test_anytime_draws_steps_of_the_longest_runs_and_clips_the_band(captured: list) -> None:
    from matplotlib.collections import PolyCollection

    from smmdesign.plots.study import plot_anytime

    rng = np.random.default_rng(11)
    for _ in range(10):
        hist = _histories(rng)
        hist.loc[hist["evaluations"] == 4, "best_objective"] = [0.0, 0.0, 0.04] * 2  # sd > mean
        plot_anytime(hist, "unused.png")
        ax = captured.pop().axes[0]
        steps = [ln for ln in ax.get_lines() if ln.get_drawstyle() == "steps-post"]
        assert len(steps) == 3 + 1  # one per seed (its longest run) and the mean
        longest = hist[hist["budget"] == "4x6"]
        for seed, line in zip(range(3), steps[:3], strict=True):
            run = longest[longest["seed"] == seed]
            np.testing.assert_array_equal(line.get_xdata(), run["evaluations"])
            np.testing.assert_array_equal(line.get_ydata(), run["best_objective"])
        mean = longest.groupby("evaluations")["best_objective"].mean().to_numpy()
        np.testing.assert_allclose(steps[3].get_ydata(), mean, rtol=1e-12)
        (band,) = [c for c in ax.collections if isinstance(c, PolyCollection)]
        ys = np.concatenate([p.vertices[:, 1] for p in band.get_paths()])
        sd = longest.groupby("evaluations")["best_objective"].std().to_numpy()
        assert ys.min() == pytest.approx(max(0.0, float(np.min(mean - sd))), abs=1e-12)
        assert ys.min() >= 0.0


def test_pareto_points_are_where_they_are(captured: list) -> None:
    from smmdesign.optimize.pareto import pareto_frame
    from smmdesign.plots.study import plot_pareto

    rng = np.random.default_rng(2)
    n = 300
    frame = pareto_frame(pd.DataFrame({"x": rng.random(n), "md": rng.uniform(0, 0.04, n),
                                       "success_rate": rng.integers(0, 15, n) / 20,
                                       "m": rng.random(n), "source": "landscape"}))
    methods = pd.DataFrame({"method": ["MD", "B", "B-t"], "x": [0.1, 0.5, 0.5],
                            "success_rate": [0.5, 0.6, 0.6], "md": [0.02, 0.03, 0.03]})
    plot_pareto(frame, methods, "unused.png")
    ax = captured[0].axes[0]
    cloud = ax.collections[0].get_offsets()
    np.testing.assert_array_equal(cloud[:, 1], 100 * frame["success_rate"].to_numpy())
    np.testing.assert_array_equal(cloud[:, 0], frame["md"].to_numpy())
    assert cloud[:, 1].max() <= 100 * frame["success_rate"].max()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[2:] == ["MD", "B (= B-t)"]


def test_landscape_marks_methods_only_on_their_slices(captured: list) -> None:
    from smmdesign.plots.study import field_label, plot_landscape_slices

    fields = ["x", "y", "z", "pitch_deg", "camber_deg"]
    axes_values = [np.arange(0.0, 0.76, 0.25), np.array([0.2, 0.5]), np.arange(0.2, 1.01, 0.4),
                   np.arange(-90, 91, 90.0), np.arange(-90, 91, 90.0)]
    rho = np.stack(np.meshgrid(*axes_values, indexing="ij"), -1).reshape(-1, 5)
    half = np.array([0.125, 0.15, 0.2, 45.0, 45.0])
    rng = np.random.default_rng(4)
    seen = {True: 0, False: 0}  # marks expected / not expected: both cases are exercised
    for _ in range(10):
        values = rng.random(len(rho))
        best = rho[int(np.argmax(values))]
        methods = {}
        for name in ("MD", "M", "E", "SR-MD", "MD-E"):
            methods[name] = best + rng.uniform(-1.6, 1.6, 5) * half  # on some slices, off others
        methods["B"] = methods["B-t"] = methods["E"] + 0.01
        plot_landscape_slices(rho, values, best, methods, "MD", "unused.png", fields=fields)
        fig = captured.pop()
        panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
        assert len(panels) == 3 and len(fig.axes) == 4  # one colour bar for all
        for ax, (fx, fy) in zip(panels, [("x", "z"), ("y", "z"), ("pitch_deg", "camber_deg")],
                                strict=True):
            assert (ax.get_xlabel(), ax.get_ylabel()) == (field_label(fx), field_label(fy))
            fixed = [j for j, f in enumerate(fields) if f not in (fx, fy)]
            marked = {t.get_text() for t in ax.texts if t.get_text() in ("MD", "M", "E",
                                                                          "SR-MD", "MD-E",
                                                                          "B (= B-t)")}
            expected = {("B (= B-t)" if name == "B" else name) for name, d in methods.items()
                        if name != "B-t" and np.all(np.abs(d[fixed] - best[fixed])
                                                    <= half[fixed])}
            assert marked == expected
            seen[True] += len(expected)
            seen[False] += 6 - len(expected)
        assert field_label("x") == "x [m]" and field_label("pitch_deg") == "pitch [°]"
    assert seen[True] > 10 and seen[False] > 10
