"""The paper's Table-1 designs and values, and the settings of the fidelity study."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from smmdesign.design.parameterization import DualArmMount
from smmdesign.errors import ConfigError
from smmdesign.fidelity.variants import Variant, apply_variant

DEFAULT_VARIANT = "default"  # the study's own reading


@dataclass(frozen=True)
class PaperDesign:
    """One row of the paper's Table 1.

    Attributes:
        name: Method (MD, M, E, B).
        rho: Design (x, y, z [m], pitch_deg, camber_deg).
        train_md: The paper's MD on its training set.
        train_success_rate: The paper's SR on its training set (0-1).
        heldout_md: The paper's MD* averaged over its held-out sets.
        heldout_success_rate: The paper's SR* averaged over its held-out sets (0-1).
    """

    name: str
    rho: tuple[float, float, float, float, float]
    train_md: float
    train_success_rate: float
    heldout_md: float
    heldout_success_rate: float

    @property
    def rho_array(self) -> np.ndarray:
        """rho as a float array (5,)."""
        return np.asarray(self.rho, dtype=float)


@dataclass(frozen=True)
class FidelitySettings:
    """Config section `fidelity`: the paper's designs and the assumption variants.

    Attributes:
        paper_designs: The paper's Table-1 rows.
        variants: The readings scored (`default` = the study's own).
        base: The literal reading every other variant starts from (partial config).
        paper_model: Switches applied to every variant that make the model the paper's.
    """

    paper_designs: tuple[PaperDesign, ...]
    variants: tuple[Variant, ...]
    base: Mapping[str, Any] = field(default_factory=dict)
    paper_model: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for kind, items in (("paper_designs", self.paper_designs), ("variants", self.variants)):
            names = [item.name for item in items]
            if not names:
                raise ConfigError(f"fidelity.{kind} must not be empty")
            dupes = sorted({n for n in names if names.count(n) > 1})
            if dupes:
                raise ConfigError(f"fidelity.{kind}: names {dupes} occur more than once")

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> FidelitySettings:
        """From the validated `fidelity` section."""
        designs = tuple(_paper_design(d, i) for i, d in enumerate(section["paper_designs"]))
        variants = tuple(Variant(str(v["name"]), v.get("override") or {})
                         for v in section["variants"])
        return cls(designs, variants, dict(section.get("base") or {}),
                   dict(section.get("paper_model") or {}))

    def config_of(self, config: Mapping[str, Any], variant: Variant) -> dict[str, Any]:
        """The validated config a variant is scored under: study config (+ base + override,
        except for `default`) + paper_model."""
        cfg = dict(config)
        if variant.name != DEFAULT_VARIANT:
            cfg = apply_variant(cfg, self.base, f"{variant.name} (fidelity.base)")
            cfg = apply_variant(cfg, variant.override, variant.name)
        return apply_variant(cfg, self.paper_model, f"{variant.name} (fidelity.paper_model)")

    def check_variants(self, config: Mapping[str, Any]) -> None:
        """Validate the config of every variant, as the fidelity jobs build it, so that a bad
        override stops the workflow at its start rather than inside a job.

        Raises:
            ConfigError: Listing every variant whose config is invalid, with its problems.
        """
        problems = []
        for variant in self.variants:
            try:
                self.config_of(config, variant)
            except ConfigError as exc:
                problems.append(str(exc))
        if problems:
            raise ConfigError("invalid fidelity variants:\n  " + "\n  ".join(problems))

    def design(self, name: str) -> PaperDesign:
        """The paper design called `name`."""
        return _by_name(self.paper_designs, name, "fidelity.paper_designs")

    def variant(self, name: str) -> Variant:
        """The variant called `name`."""
        return _by_name(self.variants, name, "fidelity.variants")


def _by_name(items: Sequence[Any], name: str, where: str) -> Any:
    for item in items:
        if item.name == name:
            return item
    raise ConfigError(f"{where} has no entry {name!r}; names: {[i.name for i in items]}")


def _paper_design(d: Mapping[str, Any], index: int) -> PaperDesign:
    where = f"fidelity.paper_designs[{index}]"
    try:
        x, y, z, pitch, camber = (float(v) for v in DualArmMount().from_dict(d["rho"]))
        return PaperDesign(str(d["name"]), (x, y, z, pitch, camber), float(d["train"]["md"]),
                           float(d["train"]["success_rate"]), float(d["heldout"]["md"]),
                           float(d["heldout"]["success_rate"]))
    except (KeyError, TypeError) as exc:
        raise ConfigError(f"{where}: missing or malformed field {exc}") from None
    except ConfigError as exc:
        raise ConfigError(f"{where}.rho: {exc}") from None
