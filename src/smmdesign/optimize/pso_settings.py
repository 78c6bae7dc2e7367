"""Typed settings of PSO (config section `optimizer.pso`) and the checks of its arguments."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from smmdesign.errors import ConfigError
from smmdesign.schema import check_range, schema_default


def validate_pso(n_particles: int, iterations: int, threads: int, inertia: float, c1: float,
                 c2: float) -> None:
    """Check PSO's arguments against the config schema's ranges of `optimizer.pso` (counts
    >= 1, coefficients finite and >= 0) and the thread count (>= 1).

    Raises:
        ConfigError: Naming the `optimizer.pso` field and the allowed range.
    """
    for name, value in (("n_particles", n_particles), ("iterations", iterations),
                        ("inertia", inertia), ("c1", c1), ("c2", c2)):
        check_range(f"optimizer.pso.{name}", value)
    if isinstance(threads, bool) or not isinstance(threads, int | np.integer) or threads < 1:
        raise ConfigError(f"PSO threads must be an integer >= 1, got {threads!r}")


@dataclass(frozen=True)
class PsoSettings:
    """The config section `optimizer.pso`: swarm size, budget, coefficients and seed."""

    n_particles: int = schema_default("optimizer.pso.n_particles")
    iterations: int = schema_default("optimizer.pso.iterations")
    inertia: float = schema_default("optimizer.pso.inertia")
    c1: float = schema_default("optimizer.pso.c1")
    c2: float = schema_default("optimizer.pso.c2")
    seed: int = schema_default("optimizer.pso.seed")

    def __post_init__(self) -> None:
        validate_pso(self.n_particles, self.iterations, 1, self.inertia, self.c1, self.c2)
        check_range("optimizer.pso.seed", self.seed)

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> PsoSettings:
        """From the validated config section `optimizer.pso`."""
        return cls(**{k: section[k] for k in cls.__dataclass_fields__ if k in section})
