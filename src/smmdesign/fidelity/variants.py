"""Assumption variants: named partial config overrides applied to a validated study config.

`deep_merge` (config.py) is re-exported here for the workflow and older callers.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from smmdesign.config import deep_merge, validate_config
from smmdesign.errors import ConfigError


@dataclass(frozen=True)
class Variant:
    """One reading of the paper's open choices.

    Attributes:
        name: Identifier (`default` = the study's own reading, no override).
        override: Partial config: nested mappings merge key by key, any other value (lists
            included) replaces the study's value.
    """

    name: str
    override: Mapping[str, Any]

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ConfigError(f"fidelity.variants[].name must be a non-empty string, got "
                              f"{self.name!r}")
        if not isinstance(self.override, Mapping):
            raise ConfigError(f"fidelity.variants[{self.name}].override must be a mapping, got "
                              f"{self.override!r}")


def apply_variant(config: Mapping[str, Any], override: Mapping[str, Any],
                  name: str = "variant") -> dict[str, Any]:
    """The study config under a variant: deep-merged and validated again.

    The `fidelity` section of the result is the study's (an override cannot change it).

    Args:
        config: A validated study config (not modified).
        override: The variant's partial config.
        name: The variant's name, for error messages.

    Returns:
        A new validated config with every default filled in.

    Raises:
        ConfigError: Naming the variant and the offending field.
    """
    if not isinstance(override, Mapping):
        raise ConfigError(f"variant {name!r}: override must be a mapping, got {override!r}")
    if "fidelity" in override:
        raise ConfigError(f"variant {name!r}: override may not change the 'fidelity' section")
    merged = deep_merge(config, override)
    try:
        return validate_config(merged)
    except ConfigError as exc:
        raise ConfigError(f"variant {name!r}: {exc}") from None
