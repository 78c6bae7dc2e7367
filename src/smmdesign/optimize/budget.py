"""The compute budget of baseline B's restart search (config `baseline.budget`).

The paper gave B "the computation time of one PSO run"; our default gives it the same number
of design evaluations instead. Both are budgets of the same restart loop:

- ``evaluations`` with value None: exactly `restarts` restarts of `max_evals_per_restart`
  evaluations each (restarts × max_evals_per_restart, the default);
- ``evaluations`` with a value N: restarts of at most `max_evals_per_restart` evaluations each,
  drawn from the same seeded stream, until N evaluations are assigned;
- ``seconds`` with a value T: restarts drawn from the same stream until T seconds of wall time
  have passed since the search began; the evaluation running at that moment is the last of
  its restart (so the search overshoots by at most one evaluation per worker). Value None
  means "the PSO run's measured seconds" and must be resolved before the search
  (`BaselineBudget.resolved`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from smmdesign.errors import ConfigError
from smmdesign.schema import check_range, schema_default

KINDS = ("evaluations", "seconds")


@dataclass(frozen=True)
class BaselineBudget:
    """Total budget of the baseline's restart search.

    Attributes:
        kind: "evaluations" or "seconds".
        value: Total evaluations (integer ≥ 1) or wall time [s] (> 0); None = the default
            (restarts × max_evals_per_restart) or, for seconds, still to be resolved.
    """

    kind: str = schema_default("baseline.budget.kind")
    value: float | None = schema_default("baseline.budget.value")

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ConfigError(f"baseline.budget.kind must be one of {list(KINDS)}, got "
                              f"{self.kind!r}")
        v = check_range("baseline.budget.value", self.value)
        if v is None:
            return
        if self.kind == "evaluations" and float(v) != int(v):
            raise ConfigError(f"baseline.budget.value must be a whole number of evaluations "
                              f"for kind evaluations, got {v!r}")

    @classmethod
    def from_config(cls, section: Mapping[str, Any] | None) -> BaselineBudget:
        """From the `baseline.budget` section (missing keys: equal evaluations)."""
        section = {} if section is None else dict(section)
        unknown = sorted(set(section) - {"kind", "value"})
        if unknown:
            raise ConfigError(f"baseline.budget has unknown keys {unknown}; allowed keys: "
                              f"['kind', 'value']")
        return cls(**section)

    @property
    def is_default(self) -> bool:
        """True for restarts × max_evals_per_restart (the original search)."""
        return self.kind == "evaluations" and self.value is None

    def resolved(self, pso_seconds: float) -> BaselineBudget:
        """This budget with a null `seconds` value replaced by the PSO run's time [s]."""
        if self.kind == "seconds" and self.value is None:
            return BaselineBudget("seconds", float(pso_seconds))
        return self

    def total_evaluations(self, restarts: int, max_evals_per_restart: int) -> int | None:
        """Evaluations the search may assign in total; None for a time budget."""
        if self.kind == "seconds":
            return None
        return restarts * max_evals_per_restart if self.value is None else int(self.value)

    def deadline_seconds(self) -> float | None:
        """Wall-time budget [s], None for an evaluation budget.

        Raises:
            ConfigError: For an unresolved seconds budget (value None).
        """
        if self.kind != "seconds":
            return None
        if self.value is None:
            raise ConfigError("baseline.budget: kind seconds with value null must be resolved "
                              "with the PSO run's seconds (BaselineBudget.resolved) first")
        return float(self.value)
