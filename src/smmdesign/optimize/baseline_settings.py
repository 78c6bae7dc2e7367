"""Typed settings of baseline B (config section `baseline`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from smmdesign.errors import ConfigError
from smmdesign.optimize.baseline import METHODS
from smmdesign.optimize.budget import BaselineBudget
from smmdesign.optimize.mmc import MMCSettings
from smmdesign.schema import check_range, schema_default

_KEYS = {"restarts", "max_evals_per_restart", "seed", "method", "budget", "controller",
         "equal_time"}


@dataclass(frozen=True)
class BaselineSettings:
    """The restart search and its inner controller (defaults and ranges: the config schema's).

    Attributes:
        restarts: Random initial designs N (≥ 1) of the default budget.
        max_evals_per_restart: Evaluations per restart (≥ 1).
        seed: Seed of the initial designs (≥ 0).
        method: scipy local optimizer, one of METHODS.
        budget: Total budget of the search.
        controller: The MMC controller's settings.
    """

    restarts: int = schema_default("baseline.restarts")
    max_evals_per_restart: int = schema_default("baseline.max_evals_per_restart")
    seed: int = schema_default("baseline.seed")
    method: str = schema_default("baseline.method")
    budget: BaselineBudget = field(default_factory=BaselineBudget)
    controller: MMCSettings = field(default_factory=MMCSettings)

    def __post_init__(self) -> None:
        for name in ("restarts", "max_evals_per_restart", "seed"):  # the schema's ranges
            check_range(f"baseline.{name}", getattr(self, name))
        if self.method not in METHODS:
            raise ConfigError(f"baseline.method must be one of {list(METHODS)}, got "
                              f"{self.method!r}")

    @classmethod
    def from_config(cls, section: Mapping[str, Any] | None) -> BaselineSettings:
        """From the validated `baseline` section (missing keys take the defaults)."""
        section = {} if section is None else dict(section)
        unknown = sorted(set(section) - _KEYS)
        if unknown:
            raise ConfigError(f"baseline has unknown keys {unknown}; allowed keys: "
                              f"{sorted(_KEYS)}")
        ctrl: dict[str, Any] = {k: (tuple(v) if isinstance(v, list) else v)
                for k, v in dict(section.pop("controller", None) or {}).items()}
        section.pop("equal_time", None)  # whether the workflow also runs B-t: not this search's
        budget = BaselineBudget.from_config(section.pop("budget", None))
        try:
            controller = MMCSettings(**ctrl)
        except TypeError as exc:
            raise ConfigError(f"baseline.controller: {exc}") from None
        return cls(**section, budget=budget, controller=controller)
