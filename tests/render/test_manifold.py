"""The SMM figure and the ghost render: curve order, spread, pair choice, the written pictures."""

from __future__ import annotations

import matplotlib.image as mpimg
import numpy as np
import pytest

from smmdesign.errors import ConfigError
from smmdesign.render.manifold import (
    arm_manifold,
    curve_order,
    ghost_colors,
    ghost_figure,
    pick_cache_pair,
    spread_configurations,
    write_ghost_render,
    write_smm_figure,
)
from smmdesign.smm import read_smm_cache


@pytest.fixture(scope="module")
def tiny(tiny_smm_cache):
    """The shared tiny SMM cache (conftest)."""
    folder, _, _, ev = tiny_smm_cache
    return folder, ev


def _circle(n: int, radius: float, centre_q1: float) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    q = np.zeros((n, 7))
    q[:, 1] = radius * np.cos(t)
    q[:, 0] = (centre_q1 + radius * np.sin(t) + np.pi) % (2 * np.pi) - np.pi  # wraps for q1
    return q


def test_curve_order_chains_branch_pieces_into_the_closed_curve():
    n, radius = 400, 0.5
    q = _circle(n, radius, centre_q1=np.pi - 0.2)  # q1 crosses ±π: compared modulo 2π
    # Stored as the cache does: by branch, each branch in its own parameter order, here two
    # halves of the circle, the second stored backwards.
    branch = np.repeat([0, 1], n // 2)
    stored = np.concatenate([q[: n // 2], q[n // 2:][::-1]])
    order, s = curve_order(stored, branch)
    assert sorted(order.tolist()) == list(range(n))
    # Arc length of the chain: the circumference less one sample spacing (the open end),
    # chord vs arc error of a 400-gon is < 1e-5 relative.
    np.testing.assert_allclose(s[-1], 2 * np.pi * radius * (n - 1) / n, rtol=1e-4)
    steps = np.diff(s)
    assert steps.max() < 1.01 * 2 * np.pi * radius / n  # no jump across the circle


def test_spread_picks_feasible_samples_evenly_in_arc_length():
    s = np.linspace(0.0, 9.0, 91)
    feasible = s < 6.0  # U = [0, 6) in steps of 0.1
    man = {"s": s, "feasible": feasible}
    picks = spread_configurations(man, 4)
    np.testing.assert_allclose(s[picks], [0.0, 2.0, 3.9, 5.9], atol=0.051)
    assert feasible[picks].all()
    assert spread_configurations({"s": s, "feasible": np.zeros(91, bool)}, 4).size == 0


def test_pick_cache_pair_prefers_the_best_successful_pair():
    cache = {"pairs": {"success": np.array([True, False, True]),
                       "md": np.array([0.02, 0.09, 0.03])},
             "arm0": {"target": np.array([1, 1]), "feasible": np.array([True, True])},
             "arm1": {"target": np.array([1]), "feasible": np.array([True])}}
    assert pick_cache_pair(cache) == 2
    cache["pairs"]["success"][:] = False
    assert pick_cache_pair(cache) == 1  # most samples in U


def test_smm_figure_and_ghosts_from_a_real_cache(tiny, tmp_path):
    folder, ev = tiny
    cache = read_smm_cache(folder / "smm.h5")
    success = np.asarray(ev.reachable, bool).all(axis=1)
    assert success.any()
    expected = int(np.argmax(np.where(success, ev.pair_md, -np.inf)))
    pair = write_smm_figure(tmp_path / "smm.png", folder / "smm.h5", title="tiny")
    assert pair == expected
    img = mpimg.imread(tmp_path / "smm.png")[..., :3]
    assert img.shape[0] > 1000 and img.shape[1] > 1000
    grey = (np.ptp(img, axis=2) < 0.02) & (img.mean(axis=2) < 0.9) & (img.mean(axis=2) > 0.2)
    assert grey.sum() > 100  # Filter-removed samples and text
    assert (np.ptp(img, axis=2) > 0.3).sum() > 2000  # μ-coloured samples
    man = arm_manifold(cache, 0, pair)
    assert man["s"].size == int((cache["arm0"]["target"] == pair).sum())
    assert np.all(np.diff(man["s"]) >= 0)
    with pytest.raises(ConfigError, match="pair 7"):
        write_smm_figure(tmp_path / "x.png", folder / "smm.h5", pair=7)
    w, h = 240, 180
    write_ghost_render(tmp_path / "ghost.png", folder / "smm.h5", folder / "train.h5", n=6,
                       width=w, height=h)
    ghost = (mpimg.imread(tmp_path / "ghost.png")[..., :3] * 255).astype(int)
    assert ghost.shape[0] > h and ghost.shape[1] >= w  # the render, framed
    r, g, b = ghost[..., 0], ghost[..., 1], ghost[..., 2]
    violet = (b > g + 20) & (r > g + 10)  # the low-μ end of viridis, translucent
    assert violet.sum() > 10


def test_ghost_colours_are_distinct_and_ordered_by_mu():
    import matplotlib

    rng = np.random.default_rng(3)
    for _ in range(50):
        mu = rng.random(rng.integers(1, 33))
        rgb, order = ghost_colors(mu)
        np.testing.assert_array_equal(mu[order], np.sort(mu))
        assert len({tuple(c) for c in np.round(rgb, 6)}) == mu.size  # one colour per ghost
        # Reference: viridis at equal steps in the order of μ (the lowest μ at 0).
        ranks = np.argsort(np.argsort(mu, kind="stable"), kind="stable")
        levels = ranks / max(mu.size - 1, 1)
        np.testing.assert_allclose(rgb, matplotlib.colormaps["viridis"](levels)[:, :3])


def test_ghost_figure_has_title_legend_and_each_ghosts_mu():
    import matplotlib.pyplot as plt

    mu = np.array([0.031, 0.012, 0.020])
    fig = ghost_figure(np.zeros((90, 120, 3), np.uint8), mu, "MD: arm 0 along its SMM", arm=0,
                       reaches="P")
    image_ax, bar_ax = fig.axes
    assert image_ax.get_title() == "MD: arm 0 along its SMM"
    (legend,) = fig.legends
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels[0] == "arm 0: 3 configurations of its SMM (translucent), all reaching the " \
                        "pepper P"
    assert "arm 1 at its best configuration" in labels
    assert [t.get_text() for t in bar_ax.get_xticklabels()] == ["0.012", "0.020", "0.031"]
    assert "μ" in bar_ax.get_xlabel()
    plt.close(fig)
