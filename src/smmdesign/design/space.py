"""The discretized design search space (paper Sec. III, search-space table): a box and a step.

Grid point k of coordinate j is lower_j + k_j * step_j, k_j = 0 .. n_j - 1, rounded to 12
decimals so that a snapped design has exact decimal values (0.175, not 0.17500000000000002) and
the same design always gets the same grid index, the key of the design cache.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from smmdesign.design.parameterization import (
    DESIGN_FIELDS,
    DualArmMount,
    Parameterization,
    as_rho,
)
from smmdesign.errors import ConfigError

_DECIMALS = 12  # snapped values are rounded to this many decimals
DIVIDE_RTOL = 1e-9  # step must divide (max - min) to this relative tolerance

# The paper's search-space table: x, y, z [m], pitch, camber [deg].
PAPER_SPACE_CONFIG: dict[str, dict[str, float]] = {
    k: dict(v) for k, v in DualArmMount.default_space.items()}


@dataclass(frozen=True, eq=False)
class SearchSpace:
    """A box [lower, upper] in design space with grid step `step` per coordinate.

    Attributes:
        lower: (d,) lowest grid value per coordinate (the paper's: x, y, z [m], pitch, camber
            [deg]).
        upper: (d,) highest grid value per coordinate.
        step: (d,) grid step per coordinate, dividing upper - lower.
        fields: The d coordinate names (a Parameterization's fields).
    """

    lower: np.ndarray
    upper: np.ndarray
    step: np.ndarray
    fields: tuple[str, ...] = field(default=DESIGN_FIELDS)

    def __post_init__(self) -> None:
        object.__setattr__(self, "fields", tuple(self.fields))
        arrays = {}
        d = len(self.fields)
        for attr in ("lower", "upper", "step"):
            value = np.asarray(getattr(self, attr), dtype=float)
            if value.shape != (d,) or not np.all(np.isfinite(value)):
                raise ConfigError(f"design.space {attr} must be {d} finite numbers "
                                  f"{self.fields}, got {getattr(self, attr)!r}")
            value = value.copy()
            value.setflags(write=False)
            arrays[attr] = value
        lo, hi, st = arrays["lower"], arrays["upper"], arrays["step"]
        for j, name in enumerate(self.fields):
            if not st[j] > 0:
                raise ConfigError(f"design.space.{name}.step = {st[j]} must be > 0")
            if not lo[j] < hi[j]:
                raise ConfigError(f"config field 'design.space.{name}': min {lo[j]} >= max "
                                  f"{hi[j]}; expected min < max")
            n = (hi[j] - lo[j]) / st[j]
            if abs(n - round(n)) > DIVIDE_RTOL * max(1.0, abs(n)):
                raise ConfigError(
                    f"config field 'design.space.{name}.step': {st[j]} does not divide the "
                    f"range [{lo[j]}, {hi[j]}] (width {hi[j] - lo[j]:g}); expected a step with "
                    "(max - min) / step an integer")
        for attr, value in arrays.items():
            object.__setattr__(self, attr, value)

    # ---- construction ------------------------------------------------------------------------
    @classmethod
    def from_config(cls, d: Mapping[str, Any],
                    parameterization: Parameterization | None = None) -> SearchSpace:
        """Build from {field: {min, max, step}} over a parameterization's fields (the paper's
        dual-arm mount by default); a missing field takes the parameterization's default grid."""
        param = parameterization if parameterization is not None else DualArmMount()
        fields = param.fields
        if not isinstance(d, Mapping):
            raise ConfigError(f"design.space must be a mapping of {fields}, got {d!r}")
        unknown = [k for k in d if k not in fields]
        if unknown:
            raise ConfigError(f"design.space has unknown keys {unknown}; the {param.name!r} "
                              f"parameterization has fields {list(fields)}")
        table = np.zeros((3, len(fields)))
        for j, name in enumerate(fields):
            entry = d.get(name, param.default_space[name])
            if not isinstance(entry, Mapping):
                raise ConfigError(f"design.space.{name} must be a mapping with min, max, step; "
                                  f"got {entry!r}")
            for i, key in enumerate(("min", "max", "step")):
                if key not in entry:
                    raise ConfigError(f"design.space.{name}.{key} is missing")
                value = entry[key]
                if isinstance(value, bool) or not isinstance(value, int | float):
                    raise ConfigError(f"design.space.{name}.{key} must be a number, got {value!r}")
                table[i, j] = float(value)
        return cls(lower=table[0], upper=table[1], step=table[2], fields=fields)

    @classmethod
    def paper(cls) -> SearchSpace:
        """The search space of the paper's experiment (its search-space table)."""
        return cls.from_config(PAPER_SPACE_CONFIG)

    def to_config(self) -> dict[str, dict[str, float]]:
        """The inverse of from_config (plain floats)."""
        return {name: {"min": float(self.lower[j]), "max": float(self.upper[j]),
                       "step": float(self.step[j])} for j, name in enumerate(self.fields)}

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SearchSpace):
            return NotImplemented
        return self.fields == other.fields and all(
            np.array_equal(getattr(self, a), getattr(other, a)) for a in ("lower", "upper", "step"))

    def __hash__(self) -> int:
        return hash((self.fields, self.lower.tobytes(), self.upper.tobytes(),
                     self.step.tobytes()))

    @property
    def dim(self) -> int:
        """Number of design coordinates d."""
        return len(self.fields)

    # ---- grid --------------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, ...]:
        """Number of grid values per coordinate, (d,) as a tuple."""
        n = np.rint((self.upper - self.lower) / self.step).astype(int) + 1
        return tuple(int(v) for v in n)

    @property
    def n_points(self) -> int:
        """Total number of grid designs."""
        return int(np.prod(self.shape, dtype=np.int64))

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) copies, the form pyswarms takes."""
        return self.lower.copy(), self.upper.copy()

    def _nearest_index(self, rho: np.ndarray) -> np.ndarray:
        k = np.rint((as_rho(rho, self.fields) - self.lower) / self.step)
        return np.clip(k, 0, np.asarray(self.shape) - 1).astype(np.int64)

    def value(self, index: np.ndarray | tuple[int, ...]) -> np.ndarray:
        """Grid design(s) of grid index (..., d) int -> (..., d) exact decimal values."""
        k = np.asarray(index)
        if k.shape[-1:] != (self.dim,) or not np.issubdtype(k.dtype, np.integer):
            raise ConfigError(f"grid index must be integers of shape (..., {self.dim}), got "
                              f"{k!r}")
        if np.any(k < 0) or np.any(k >= np.asarray(self.shape)):
            top = np.subtract(self.shape, 1).tolist()
            raise ConfigError(f"grid index {k.tolist()} out of range 0 .. {top}")
        return np.round(self.lower + k * self.step, _DECIMALS) + 0.0  # + 0.0 drops -0.0

    def snap(self, rho: np.ndarray) -> np.ndarray:
        """Nearest grid design(s), clipped to the box, (..., d) -> (..., d)."""
        return self.value(self._nearest_index(rho))

    def index(self, rho: np.ndarray) -> tuple[int, ...] | np.ndarray:
        """Grid index of the nearest grid design: a tuple for one design (d,), else (..., d)."""
        k = self._nearest_index(rho)
        return tuple(int(v) for v in k) if k.ndim == 1 else k

    def contains(self, rho: np.ndarray, tol: float = 1e-9) -> bool | np.ndarray:
        """True where a design is a grid point of the box to `tol` (units of each coordinate).

        Returns:
            A bool for one design (d,), else (...,) bool.
        """
        arr = as_rho(rho, self.fields)
        inside = np.all((arr >= self.lower - tol) & (arr <= self.upper + tol), axis=-1)
        on_grid = np.all(np.abs(arr - self.snap(arr)) <= tol, axis=-1)
        out = inside & on_grid
        return bool(out) if out.ndim == 0 else out

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """n grid designs drawn uniformly over the grid, (n, d)."""
        k = rng.integers(0, np.asarray(self.shape), size=(n, self.dim))
        return self.value(k)
