"""The paper's figure of the designs: their pictures side by side with ρ and the scores."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from smmdesign.artifacts import atomic_path
from smmdesign.errors import ConfigError


def rho_label(rho: Mapping[str, float]) -> str:
    """ρ as text, lengths then angles (fields ending in _deg): 'x=0.300 m  y=...\npitch=90°'."""
    lengths = [f"{k}={float(v):.3f} m" for k, v in rho.items() if not k.endswith("_deg")]
    angles = [f"{k.removesuffix('_deg')}={float(v):.0f}°" for k, v in rho.items()
              if k.endswith("_deg")]
    return "\n".join(part for part in ("  ".join(lengths), "  ".join(angles)) if part)


def panel_caption(method: str, rho: Mapping[str, float], scores: Mapping[str, float]) -> str:
    """Title of one design's panel: method, ρ {field: value} (metres, degrees), SR / MD / M."""
    if not isinstance(rho, Mapping) or not rho:
        raise ConfigError(f"design {method!r}: rho must be a non-empty mapping of its fields, "
                          f"got {rho!r}")
    text = f"{method}\n" + rho_label(rho)
    parts = []
    if "success_rate" in scores:
        parts.append(f"SR {100 * float(scores['success_rate']):.0f} %")
    for key, label in (("md", "MD"), ("m", "M")):
        if key in scores:
            parts.append(f"{label} {float(scores[key]):.4f}")
    return text + ("\n" + "   ".join(parts) if parts else "")


def panel_designs(rhos: Mapping[str, Mapping[str, float]]) -> dict[str, str]:
    """The panels to draw, in the paper's order of the methods, each with its name: a method
    whose ρ equals an earlier one's is not drawn again but named in that panel, "B (= B-t)"."""
    from smmdesign.plots.style import merge_equal

    fields = sorted({k for rho in rhos.values() for k in rho})
    return merge_equal({m: np.array([float(rho.get(k, np.nan)) for k in fields])
                        for m, rho in rhos.items()})


TARGET_NAMES = {"P": "grasps the pepper P", "C": "cuts at the peduncle C"}


def legend_entries(arm_targets: Sequence[str] = ("P", "C")
                   ) -> list[tuple[str, tuple[float, ...], str]]:
    """(label, RGBA, marker) of what the pictures' colours mean: each arm's tinted base, the
    mounting frame, the pair reached, the other peppers and the canopy."""
    from smmdesign.render.scene import (
        ARM_TINT,
        CUT_RGBA,
        FRAME_RGBA,
        OTHER_PEPPER_RGBA,
        PEPPER_RGBA,
        RIDGE_RGBA,
    )

    if len(arm_targets) > len(ARM_TINT):
        raise ConfigError(f"designs panel: {len(arm_targets)} arms, the pictures tint at most "
                          f"{len(ARM_TINT)}")
    arms: list[tuple[str, tuple[float, ...], str]] = [
        (f"arm {k} base ({TARGET_NAMES.get(t, 'reaches ' + t)})", ARM_TINT[k], "s")
        for k, t in enumerate(arm_targets)]
    return arms + [("mounting frame", FRAME_RGBA, "s"),
                   ("pepper P of the pair drawn", PEPPER_RGBA, "o"),
                   ("its cut point C", CUT_RGBA, "o"),
                   ("the other peppers", OTHER_PEPPER_RGBA, "o"),
                   ("canopy", RIDGE_RGBA, "s")]


def write_designs_panel(output: str | Path, images: Mapping[str, str | Path],
                        rhos: Mapping[str, Mapping[str, float]],
                        scores: Mapping[str, Mapping[str, Any]], columns: int = 4,
                        dpi: int = 150) -> None:
    """Write `designs_panel_figure(images, rhos, scores, columns)` as a PNG, atomically.

    Args:
        output: PNG path.
        images: Method -> picture (PNG) of that design.
        rhos: Method -> ρ {field: value}.
        scores: Method -> scores (see `designs_panel_figure`).
        columns: Panels per row (>= 1).
        dpi: Resolution of the written figure [dots per inch].
    """
    import matplotlib.pyplot as plt

    fig = designs_panel_figure(images, rhos, scores, columns)
    with atomic_path(output) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png", bbox_inches="tight", pad_inches=0.08)
    plt.close(fig)


def designs_panel_figure(images: Mapping[str, str | Path],
                         rhos: Mapping[str, Mapping[str, float]],
                         scores: Mapping[str, Mapping[str, Any]], columns: int = 4) -> Any:
    """Compose the designs' pictures into one figure, like the paper's figure of designs.

    Panels follow the paper's order of the methods (MD, M, E, B, B-t, SR-MD, MD-E, M-E, then
    others); a design equal to an earlier one (B-t that found B's) shares its panel, titled
    "B (= B-t)". A legend under the panels says what the colours of the pictures mean.

    Args:
        output: PNG path (written atomically).
        images: Method -> picture (PNG) of that design.
        rhos: Method -> ρ {field: value} (e.g. x, y, z [m], pitch_deg, camber_deg).
        scores: Method -> {'success_rate' (0-1), 'md', 'm'} shown under ρ (any subset), and
            optionally 'arm_targets' (the target each arm reaches, e.g. ["P", "C"]).
        columns: Panels per row (>= 1).

    Returns:
        The matplotlib Figure (the caller saves and closes it).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    if not images:
        raise ConfigError("designs panel needs at least one design picture")
    if columns < 1:
        raise ConfigError(f"designs panel columns must be >= 1, got {columns!r}")
    missing = [m for m in images if m not in rhos]
    if missing:
        raise ConfigError(f"designs panel: no rho for {missing}")
    names = panel_designs({m: rhos[m] for m in images})
    methods = list(names)
    cols = min(columns, len(methods))
    rows = -(-len(methods) // cols)
    pictures = [mpimg.imread(str(images[m])) for m in methods]
    aspect = pictures[0].shape[1] / pictures[0].shape[0]
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, (4.6 / aspect + 0.95) * rows + 0.5),
                             squeeze=False, layout="constrained")
    for ax in axes.flat:
        ax.axis("off")
    for ax, method, picture in zip(axes.flat, methods, pictures, strict=False):
        ax.imshow(np.asarray(picture))
        ax.set_title(panel_caption(names[method], rhos[method], scores.get(method, {})),
                     fontsize=11, linespacing=1.3)
    targets = next((tuple(s["arm_targets"]) for s in scores.values() if "arm_targets" in s),
                   ("P", "C"))
    handles = [Line2D([], [], ls="none", marker=marker, ms=11, mfc=rgba, mec="0.2", label=text)
               for text, rgba, marker in legend_entries(targets)]
    fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 4),
               fontsize=11, frameon=False)
    return fig
