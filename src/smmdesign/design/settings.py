"""The config section `design`: which parameterization, its search grid and the expert design."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from smmdesign.design.parameterization import DualArmMount, Parameterization
from smmdesign.design.space import SearchSpace
from smmdesign.design.table_mount import TableMount
from smmdesign.errors import ConfigError

PARAMETERIZATIONS: dict[str, type[Parameterization]] = {
    cls.name: cls for cls in (DualArmMount, TableMount)}


def make_parameterization(name: str) -> Parameterization:
    """The parameterization registered under `name` (config `design.parameterization`)."""
    if name not in PARAMETERIZATIONS:
        raise ConfigError(f"config field 'design.parameterization': got {name!r}; allowed: "
                          f"{', '.join(PARAMETERIZATIONS)}")
    return PARAMETERIZATIONS[name]()


@dataclass(frozen=True)
class DesignSettings:
    """What a design is, where the optimizers search and what the expert chose.

    Attributes:
        parameterization: Fields, arms, targets and base poses of a design.
        space: The discretized search space over the parameterization's fields.
        expert: The expert design E, (n_fields,).
    """

    parameterization: Parameterization
    space: SearchSpace
    expert: np.ndarray

    @classmethod
    def from_config(cls, section: Mapping[str, Any] | None) -> DesignSettings:
        """From the config section `design`; a field missing from `space` or `expert` takes the
        parameterization's default."""
        section = {} if section is None else dict(section)
        unknown = sorted(set(section) - {"parameterization", "space", "expert"})
        if unknown:
            raise ConfigError(f"design has unknown keys {unknown}; allowed: expert, "
                              "parameterization, space")
        param = make_parameterization(section.get("parameterization", DualArmMount.name))
        space = SearchSpace.from_config(section.get("space") or {}, param)
        expert_map = {**param.default_expert, **(section.get("expert") or {})}
        try:
            expert = param.from_dict(expert_map)
        except ConfigError as exc:
            raise ConfigError(f"config field 'design.expert': {exc}") from exc
        return cls(parameterization=param, space=space, expert=expert)
