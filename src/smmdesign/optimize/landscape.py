"""The design landscape: every design of a sub-grid of the search space, scored, in shards.

The sub-grid keeps the search space's box and takes a coarser step per field (a multiple of the
space's step, so that every swept design is a grid design the optimizers can reach). The sweep
is split into shards of consecutive designs (C order over the d fields of the parameterization);
each shard is one job, and the merged file holds every design once, in sweep order.

Layout of a shard or the merged file (HDF5, kind `landscape` / `landscape_shard`):
    index (n, d) int64   grid index of the design in the search space
    rho (n, d)           the design (the paper's: x, y, z [m], pitch, camber [deg])
    md, m, sr_md (n,)    objective per optimizer metric (τ_MD/N, τ_M/N, SR + SR_TIE·MD)
    success_rate (n,)    fraction of reachable pairs
    shoulders_feasible (n,) bool
attrs: kind, schema_version, package_version, complete, design_fields (JSON list), space_json,
step_json, n_designs (of
the whole sweep), shard, n_shards (shards only), meta_json (what the values depend on).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np

import smmdesign
from smmdesign.artifacts import SCHEMA_VERSION, atomic_path
from smmdesign.design.space import DIVIDE_RTOL, SearchSpace
from smmdesign.errors import ArtifactError, ConfigError
from smmdesign.schema import check_range, schema_default

COLUMNS = ("md", "m", "sr_md", "success_rate")


@dataclass(frozen=True)
class LandscapeSettings:
    """Config section `landscape`.

    Attributes:
        step: Sub-grid step per design field, as (field, step) pairs (units of the field).
        shards: Number of shard jobs (>= 1).
    """

    step: tuple[tuple[str, float], ...]
    shards: int = schema_default("landscape.shards")

    def __post_init__(self) -> None:
        check_range("landscape.shards", self.shards)

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> LandscapeSettings:
        """From the validated config section `landscape`."""
        step = section["step"]
        if not isinstance(step, Mapping):
            raise ConfigError(f"config field 'landscape.step': got {step!r}; expected a mapping "
                              "{field: step}")
        return cls(step=tuple((str(k), float(v)) for k, v in step.items()),
                   shards=int(section.get("shards", schema_default("landscape.shards"))))

    def resolved(self, defaults: Mapping[str, float]) -> LandscapeSettings:
        """These settings with the steps of `defaults` (a parameterization's
        default_landscape_step) for the fields they leave out."""
        steps = {**{str(k): float(v) for k, v in defaults.items()}, **dict(self.step)}
        return LandscapeSettings(step=tuple(steps.items()), shards=self.shards)

    def step_for(self, space: SearchSpace) -> np.ndarray:
        """The steps (d,) in the order of `space.fields`.

        Raises:
            ConfigError: If a field of the space has no step, or a step names no field.
        """
        steps = dict(self.step)
        missing = [f for f in space.fields if f not in steps]
        extra = [f for f in steps if f not in space.fields]
        if missing or extra:
            raise ConfigError(f"config field 'landscape.step': needs exactly the design fields "
                              f"{list(space.fields)}; missing {missing}, unknown {extra}")
        return np.array([steps[f] for f in space.fields])

    def subgrid(self, space: SearchSpace) -> SearchSpace:
        """The swept grid: the space's box with this step.

        Raises:
            ConfigError: If a step is not a multiple of the space's step or does not divide
                the field's range.
        """
        step = self.step_for(space)
        for j, name in enumerate(space.fields):
            k = step[j] / space.step[j]
            if not (k >= 1.0 - DIVIDE_RTOL and abs(k - round(k)) <= DIVIDE_RTOL * max(1.0, k)):
                raise ConfigError(
                    f"config field 'landscape.step.{name}': {step[j]:g} is not a multiple "
                    f"of design.space.{name}.step = {space.step[j]:g}")
        try:
            return SearchSpace(space.lower, space.upper, step, space.fields)
        except ConfigError as exc:
            raise ConfigError(f"config field 'landscape.step': {exc}") from None

    def shard_designs(self, space: SearchSpace, shard: int) -> np.ndarray:
        """The designs (n, d) of shard `shard` (0 .. shards-1), consecutive in sweep order."""
        if not 0 <= shard < self.shards:
            raise ConfigError(f"landscape shard {shard} outside 0..{self.shards - 1}")
        sub = self.subgrid(space)
        flat = np.array_split(np.arange(sub.n_points), self.shards)[shard]
        index = np.stack(np.unravel_index(flat, sub.shape), axis=1)
        return space.snap(sub.value(index))


def sweep_shard(score: Callable[[np.ndarray], Mapping[str, float]],
                designs: np.ndarray,
                on_design: Callable[[int, int], None] | None = None) -> dict[str, np.ndarray]:
    """Score every design (n, d) -> COLUMNS and shoulders_feasible, one row per design.

    `score(rho)` returns success_rate, md, m and shoulders_feasible (a DesignObjective does);
    `on_design(done, total)`, when given, is called after each design (progress reports).
    """
    from smmdesign.optimize.objective import objective_of

    out = {name: np.zeros(len(designs)) for name in COLUMNS}
    ok = np.zeros(len(designs), dtype=bool)
    for i, rho in enumerate(designs):
        record = dict(score(rho))
        record["sr_md"] = objective_of("SR-MD", record)
        for name in COLUMNS:
            out[name][i] = float(record[name])
        ok[i] = bool(record["shoulders_feasible"])
        if on_design is not None:
            on_design(i + 1, len(designs))
    return {**out, "shoulders_feasible": ok}


def write_landscape(path: str | Path, space: SearchSpace, step: Sequence[float],
                    designs: np.ndarray, values: Mapping[str, np.ndarray],
                    meta: Mapping[str, Any], n_designs: int, shard: int | None = None,
                    n_shards: int | None = None) -> None:
    """Write a shard (shard given) or the merged landscape atomically."""
    designs = np.asarray(designs, dtype=float).reshape(-1, space.dim)
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs["complete"] = False
        f["index"] = np.asarray(space.index(designs), dtype=np.int64).reshape(-1, space.dim)
        f["rho"] = designs
        for name in (*COLUMNS, "shoulders_feasible"):
            f[name] = np.asarray(values[name])
        f.attrs["kind"] = "landscape" if shard is None else "landscape_shard"
        f.attrs["schema_version"] = SCHEMA_VERSION
        f.attrs["package_version"] = smmdesign.__version__
        f.attrs["design_fields"] = json.dumps(list(space.fields))
        f.attrs["space_json"] = json.dumps(space.to_config(), sort_keys=True)
        f.attrs["step_json"] = json.dumps([float(v) for v in step])
        f.attrs["meta_json"] = json.dumps(dict(meta), sort_keys=True)
        f.attrs["n_designs"] = int(n_designs)
        if shard is not None:
            f.attrs["shard"], f.attrs["n_shards"] = int(shard), int(n_shards or 0)
        f.attrs["complete"] = True


def read_landscape(path: str | Path) -> dict[str, Any]:
    """Datasets and attributes of a landscape or shard file.

    Raises:
        ArtifactError: If the file is incomplete, of another schema, or not a landscape.
    """
    where = f"landscape {str(path)!r}"
    try:
        with h5py.File(path, "r") as f:
            attrs = dict(f.attrs)
            if not bool(attrs.get("complete", False)):
                raise ArtifactError(f"{where} is incomplete")
            if attrs.get("schema_version") != SCHEMA_VERSION or attrs.get("kind") not in (
                    "landscape", "landscape_shard"):
                raise ArtifactError(f"{where} is not a landscape of schema {SCHEMA_VERSION}")
            data = {name: f[name][()] for name in ("index", "rho", *COLUMNS,
                                                    "shoulders_feasible")}
    except OSError as exc:
        raise ArtifactError(f"{where} is unreadable: {exc}") from exc
    fields = json.loads(attrs["design_fields"]) if "design_fields" in attrs else []
    return {**data, "attrs": attrs, "fields": tuple(fields)}


def merge_shards(paths: Sequence[str | Path]) -> dict[str, Any]:
    """The shards' rows in shard order, checked to be one whole sweep.

    Raises:
        ArtifactError: If shards are missing, repeated, or from different sweeps.
    """
    parts = sorted((read_landscape(p) for p in paths), key=lambda d: int(d["attrs"]["shard"]))
    if not parts:
        raise ArtifactError("no landscape shards to merge")
    first = parts[0]["attrs"]
    keys = ("space_json", "step_json", "meta_json", "n_designs", "n_shards")
    for part in parts:
        if any(part["attrs"][k] != first[k] for k in keys):
            raise ArtifactError("landscape shards come from different sweeps")
    if [int(p["attrs"]["shard"]) for p in parts] != list(range(int(first["n_shards"]))):
        raise ArtifactError(f"landscape shards {[int(p['attrs']['shard']) for p in parts]} are "
                            f"not 0..{int(first['n_shards']) - 1}")
    merged = {name: np.concatenate([p[name] for p in parts]) for name in (
        "index", "rho", *COLUMNS, "shoulders_feasible")}
    if len(merged["rho"]) != int(first["n_designs"]):
        raise ArtifactError(f"landscape shards hold {len(merged['rho'])} designs, expected "
                            f"{int(first['n_designs'])}")
    return {**merged, "attrs": first, "fields": parts[0]["fields"]}
