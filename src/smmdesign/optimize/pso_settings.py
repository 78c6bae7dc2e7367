"""Typed settings of PSO (config section `optimizer.pso`) and the checks of its arguments."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from smmdesign.errors import ConfigError


def validate_pso(n_particles: int, iterations: int, threads: int, inertia: float, c1: float,
                 c2: float) -> None:
    """Check PSO's arguments (counts >= 1, coefficients finite and >= 0).

    Raises:
        ConfigError: Naming the `optimizer.pso` field and the allowed range.
    """
    for name, value in (("n_particles", n_particles), ("iterations", iterations),
                        ("threads", threads)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
            raise ConfigError(f"optimizer.pso.{name} must be an integer >= 1, got {value!r}")
    for name, coef in (("inertia", inertia), ("c1", c1), ("c2", c2)):
        if not np.isfinite(coef) or coef < 0:
            raise ConfigError(f"optimizer.pso.{name} must be a finite number >= 0, got {coef!r}")


@dataclass(frozen=True)
class PsoSettings:
    """The config section `optimizer.pso`: swarm size, budget, coefficients and seed."""

    n_particles: int = 30
    iterations: int = 10
    inertia: float = 0.5
    c1: float = 2.0
    c2: float = 2.0
    seed: int = 0

    def __post_init__(self) -> None:
        validate_pso(self.n_particles, self.iterations, 1, self.inertia, self.c1, self.c2)

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> PsoSettings:
        """From the validated config section `optimizer.pso`."""
        return cls(**{k: section[k] for k in cls.__dataclass_fields__ if k in section})
