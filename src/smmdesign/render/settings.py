"""Settings of the pictures and the viewer (config section `render`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from smmdesign.errors import ConfigError
from smmdesign.schema import check_range, schema_default, schema_node

# key: its type; ranges and defaults are the config schema's
_RANGES: dict[str, type] = {
    key: int if sub["type"] == "integer" else float
    for key, sub in schema_node("render")["properties"].items()}


@dataclass(frozen=True)
class RenderSettings:
    """How the design pictures, ghost renders and viewers are made.

    Attributes:
        width: Picture width [px] (16..4096).
        height: Picture height [px] (16..4096).
        inset: Size of the top-view inset as a fraction of the picture (0.1..0.5).
        ghosts: Configurations drawn along the SMM in the ghost render (1..32).
        viewer_configs: Configurations per arm and pair the viewer's slider visits (2..500).
        mesh_cell: Vertex-clustering cell [m] of the viewer's meshes (0 = full meshes, ..0.02).
    """

    width: int = schema_default("render.width")
    height: int = schema_default("render.height")
    inset: float = schema_default("render.inset")
    ghosts: int = schema_default("render.ghosts")
    viewer_configs: int = schema_default("render.viewer_configs")
    mesh_cell: float = schema_default("render.mesh_cell")

    def __post_init__(self) -> None:
        for key in _RANGES:
            value = getattr(self, key)
            if _RANGES[key] is int and isinstance(value, float) and value.is_integer():
                value = int(value)  # 1600.0 is a width
            check_range(f"render.{key}", value)

    @classmethod
    def from_config(cls, d: Mapping[str, Any] | None) -> RenderSettings:
        """From the config's `render` section; missing keys take the defaults."""
        d = d or {}
        if not isinstance(d, Mapping):
            raise ConfigError(f"render must be a mapping, got {d!r}")
        unknown = sorted(set(d) - set(_RANGES))
        if unknown:
            raise ConfigError(f"render has unknown keys {unknown}; allowed {sorted(_RANGES)}")
        out = cls(**dict(d))
        return cls(**{k: _RANGES[k](getattr(out, k)) for k in _RANGES})
