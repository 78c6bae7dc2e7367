"""The paper's figure of the designs: their pictures side by side with ρ and the scores."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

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


def write_designs_panel(output: str | Path, images: Mapping[str, str | Path],
                        rhos: Mapping[str, Mapping[str, float]],
                        scores: Mapping[str, Mapping[str, float]], columns: int = 4,
                        dpi: int = 150) -> None:
    """Compose the designs' pictures into one figure (PNG), like the paper's figure of designs.

    Args:
        output: PNG path (written atomically).
        images: Method -> picture (PNG) of that design, in panel order.
        rhos: Method -> ρ {field: value} (e.g. x, y, z [m], pitch_deg, camber_deg).
        scores: Method -> {'success_rate' (0-1), 'md', 'm'} shown under ρ (any subset).
        columns: Panels per row (>= 1).
        dpi: Resolution of the written figure [dots per inch].
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    methods = list(images)
    if not methods:
        raise ConfigError("designs panel needs at least one design picture")
    if columns < 1:
        raise ConfigError(f"designs panel columns must be >= 1, got {columns!r}")
    missing = [m for m in methods if m not in rhos]
    if missing:
        raise ConfigError(f"designs panel: no rho for {missing}")
    cols = min(columns, len(methods))
    rows = -(-len(methods) // cols)
    pictures = [mpimg.imread(str(images[m])) for m in methods]
    aspect = pictures[0].shape[1] / pictures[0].shape[0]
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, (4.6 / aspect + 0.95) * rows),
                             squeeze=False, layout="constrained")
    for ax in axes.flat:
        ax.axis("off")
    for ax, method, picture in zip(axes.flat, methods, pictures, strict=False):
        ax.imshow(np.asarray(picture))
        ax.set_title(panel_caption(method, rhos[method], scores.get(method, {})), fontsize=11,
                     linespacing=1.3)
    with atomic_path(output) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png", bbox_inches="tight", pad_inches=0.08)
    plt.close(fig)
