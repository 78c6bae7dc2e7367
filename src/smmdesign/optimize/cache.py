"""A persistent memo of design evaluations in one small HDF5 file, keyed by grid index.

Layout (one row per evaluated grid design, in evaluation order):
    index (n, 5) int64     grid index of the snapped design in the search space
    rho (n, 5) float64     the snapped design (x, y, z [m], pitch, camber [deg])
    objective (n,)         the maximised objective
    <column> (n,)          every other number the objective returned (success_rate, md, m, ...)
    seconds (n,)           wall time of the evaluation [s]
attrs: schema_version, package_version, space_json, meta_json (plus meta.<key> for reading),
columns_json, meta_hash, complete (True, written last).

Every put rewrites the whole file into a temporary file and renames it (the file holds at most a
few thousand rows), so a SIGKILL at any moment leaves the old or the new file, never a broken one.

Several processes may share one cache (the PSO runs of one metric over budgets and seeds): a put
takes an exclusive `flock` on `<file>.lock`, merges the rows other processes wrote since this one
last read the file, and writes the union; a get that misses re-reads the file when it changed.
So a design another job has stored is never evaluated again; two jobs that evaluate the same new
design at the same moment both store the same (deterministic) record.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import math
import os
import warnings
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any, Literal

import h5py
import numpy as np
import pandas as pd

import smmdesign
from smmdesign.artifacts import SCHEMA_VERSION, atomic_path
from smmdesign.design.space import SearchSpace
from smmdesign.errors import ArtifactError, ConfigError

_FIXED = ("index", "rho", "objective", "seconds")


def canonical_json(value: Any) -> str:
    """Deterministic JSON text of a JSON-serializable value (sorted keys, no spaces)."""
    try:
        return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"design-cache meta must be JSON-serializable and finite: {exc}") from exc


def meta_hash(meta: Mapping[str, Any]) -> str:
    """16 hex digits identifying a cache's meta (metric, task set, robot, resolution, ...)."""
    return hashlib.sha256(canonical_json(dict(meta)).encode()).hexdigest()[:16]


def cache_path(directory: str | Path, stem: str, meta: Mapping[str, Any],
               space: SearchSpace) -> Path:
    """A cache file name that changes whenever the meta or the space does: {stem}-{hash}.h5."""
    key = meta_hash({"meta": dict(meta), "space": space.to_config()})
    return Path(directory) / f"{stem}-{key}.h5"


def check_record(record: Mapping[str, Any]) -> dict[str, float]:
    """Validate an evaluation record: plain names mapped to numbers, with a finite objective."""
    if not isinstance(record, Mapping) or "objective" not in record:
        raise ConfigError(f"a design record must be a mapping with key 'objective', got {record!r}")
    out: dict[str, float] = {}
    for key, value in record.items():
        if key in ("index", "rho") or not isinstance(key, str) or "/" in key:
            raise ConfigError(f"design record key {key!r} is reserved or not a plain name")
        if isinstance(value, bool | np.bool_):
            value = float(value)
        if not isinstance(value, int | float | np.integer | np.floating):
            raise ConfigError(f"design record {key} must be a number, got {value!r}")
        out[key] = float(value)
    if not math.isfinite(out["objective"]):
        raise ConfigError(f"design record objective must be finite, got {out['objective']}")
    return out


class DesignCache:
    """Persistent memo of design evaluations (see module docstring for the layout).

    Args:
        path: The HDF5 file; created on the first put.
        space: The search space whose grid indices key the cache.
        meta: Everything that must match for a cached value to be valid (metric name, task-set
            hash, robot hash, SMM resolution, ...); JSON-serializable.
        on_mismatch: What to do when `path` exists but holds another meta, another space, another
            schema or is unreadable: "raise" an ArtifactError, or "fresh": warn and start empty
            (the old file is replaced on the first put). Prefer `cache_path` file names, which
            make a mismatch impossible.
    """

    def __init__(self, path: str | Path, space: SearchSpace, meta: Mapping[str, Any],
                 on_mismatch: Literal["raise", "fresh"] = "raise") -> None:
        if on_mismatch not in ("raise", "fresh"):
            raise ConfigError(f"on_mismatch must be 'raise' or 'fresh', got {on_mismatch!r}")
        self.path = Path(path)
        self.space = space
        self.meta = dict(meta)
        self._meta_json = canonical_json(self.meta)
        self._space_json = canonical_json(space.to_config())
        self._rows: dict[tuple[int, ...], dict[str, float]] = {}
        self._columns: list[str] = []  # extra columns, first-seen order
        self._seen: tuple[int, int] | None = None  # (mtime_ns, size) of the file last read
        if self.path.exists():
            try:
                self._load()
            except ArtifactError as exc:
                if on_mismatch == "raise":
                    raise
                warnings.warn(f"ignoring design cache: {exc}; starting a fresh cache",
                              stacklevel=2)
                self._rows, self._columns = {}, []
                self._seen = self._stamp()  # replace, never merge, this file

    def _stamp(self) -> tuple[int, int] | None:
        try:
            st = os.stat(self.path)
        except FileNotFoundError:
            return None
        return st.st_mtime_ns, st.st_size

    def _refresh(self) -> None:
        """Merge rows another process stored since the last read (a foreign file is ignored)."""
        stamp = self._stamp()
        if stamp is None or stamp == self._seen:
            return
        mine, columns = self._rows, self._columns
        try:
            self._load()
        except ArtifactError:
            self._rows, self._columns, self._seen = mine, columns, stamp
            return
        for name in columns:
            if name not in self._columns:
                self._columns.append(name)
        for key, row in mine.items():
            self._rows.setdefault(key, row)

    # ---- file I/O ----------------------------------------------------------------------------
    def _load(self) -> None:
        where = f"design cache {str(self.path)!r}"
        try:
            with h5py.File(self.path, "r") as f:
                attrs = dict(f.attrs)
                if not bool(attrs.get("complete", False)):
                    raise ArtifactError(f"{where} is incomplete (attr complete is not True)")
                if attrs.get("schema_version") != SCHEMA_VERSION:
                    raise ArtifactError(f"{where} has schema_version "
                                        f"{attrs.get('schema_version')}, expected {SCHEMA_VERSION}")
                if attrs.get("space_json") != self._space_json:
                    raise ArtifactError(f"{where} was written for another search space "
                                        f"{attrs.get('space_json')}")
                if attrs.get("meta_json") != self._meta_json:
                    raise ArtifactError(f"{where} has meta {attrs.get('meta_json')}, "
                                        f"expected {self._meta_json}")
                columns = json.loads(attrs.get("columns_json", "[]"))
                data = {name: f[name][()] for name in (*_FIXED, *columns)}
        except (OSError, KeyError, ValueError) as exc:
            raise ArtifactError(f"{where} is unreadable: {exc}") from exc
        self._columns = list(columns)
        self._rows = {}
        index = data["index"].astype(np.int64).reshape(-1, self.space.dim)
        for i, key in enumerate(map(tuple, index.tolist())):
            row = {"objective": float(data["objective"][i]), "seconds": float(data["seconds"][i])}
            for name in self._columns:
                value = float(data[name][i])
                if not math.isnan(value):
                    row[name] = value
            self._rows[key] = row
        self._seen = self._stamp()

    def _write(self) -> None:
        keys = list(self._rows)
        index = np.array(keys, dtype=np.int64).reshape(-1, self.space.dim)
        rho = self.space.value(index) if len(keys) else np.zeros((0, self.space.dim))
        with atomic_path(self.path) as tmp, h5py.File(tmp, "w") as f:
            f.attrs["complete"] = False
            f.create_dataset("index", data=index)
            f.create_dataset("rho", data=rho)
            for name in ("objective", "seconds", *self._columns):
                f.create_dataset(name, data=np.array(
                    [self._rows[k].get(name, np.nan) for k in keys], dtype=float))
            f.attrs["kind"] = "design_cache"
            f.attrs["schema_version"] = SCHEMA_VERSION
            f.attrs["package_version"] = smmdesign.__version__
            f.attrs["design_fields"] = json.dumps(list(self.space.fields))
            f.attrs["space_json"] = self._space_json
            f.attrs["meta_json"] = self._meta_json
            f.attrs["meta_hash"] = meta_hash(self.meta)
            for key, value in self.meta.items():
                f.attrs[f"meta.{key}"] = canonical_json(value)
            f.attrs["columns_json"] = json.dumps(self._columns)
            f.attrs["complete"] = True
        self._seen = self._stamp()

    # ---- mapping interface ---------------------------------------------------------------------
    def key(self, rho: np.ndarray) -> tuple[int, ...]:
        """Grid index of the design nearest to rho (5,), the cache key."""
        key = self.space.index(np.asarray(rho, dtype=float))
        if not isinstance(key, tuple):
            raise ConfigError(f"one design of shape (5,) expected, got shape {np.shape(rho)}")
        return key

    def get(self, rho: np.ndarray) -> dict[str, float] | None:
        """The record of the grid design nearest to rho (5,), or None when not evaluated yet."""
        key = self.key(rho)
        if key not in self._rows:
            self._refresh()
        row = self._rows.get(key)
        return None if row is None else dict(row)

    def put(self, rho: np.ndarray, record: Mapping[str, Any]) -> None:
        """Store the record of the grid design nearest to rho and rewrite the file atomically.

        Args:
            rho: Design (5,); snapped to the grid.
            record: {"objective": float, ...numbers...}; "seconds" [s] defaults to NaN.
        """
        row = check_record(record)
        for name in row:
            if name not in ("objective", "seconds") and name not in self._columns:
                self._columns.append(name)
        row.setdefault("seconds", float("nan"))
        key = self.key(rho)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(f"{self.path}.lock", "a") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
            self._refresh()
            self._rows[key] = row
            self._write()

    def __contains__(self, rho: object) -> bool:
        return self.key(np.asarray(rho, dtype=float)) in self._rows

    def __len__(self) -> int:
        return len(self._rows)

    def __iter__(self) -> Iterator[tuple[int, ...]]:
        return iter(list(self._rows))

    def records(self) -> pd.DataFrame:
        """One row per cached design in evaluation order: the design fields, grid index
        columns `k_<field>`, objective, the extra columns and seconds."""
        keys = list(self._rows)
        index = np.array(keys, dtype=np.int64).reshape(-1, self.space.dim)
        rho = self.space.value(index) if keys else np.zeros((0, self.space.dim))
        table: dict[str, Any] = {name: rho[:, j] for j, name in enumerate(self.space.fields)}
        table.update({f"k_{name}": index[:, j] for j, name in enumerate(self.space.fields)})
        for name in ("objective", *self._columns, "seconds"):
            table[name] = np.array([self._rows[k].get(name, np.nan) for k in keys], dtype=float)
        return pd.DataFrame(table)


def cache_records(path: str | Path) -> pd.DataFrame:
    """Every record of a design-cache file, whatever its meta: the design fields, objective,
    the extra columns and seconds (for reading a study's caches, not for memoizing).

    Raises:
        ArtifactError: If the file is incomplete or of another schema version.
    """
    where = f"design cache {str(path)!r}"
    try:
        with h5py.File(path, "r") as f:
            if not bool(f.attrs.get("complete", False)):
                raise ArtifactError(f"{where} is incomplete")
            if f.attrs.get("schema_version") != SCHEMA_VERSION:
                raise ArtifactError(f"{where} has another schema version")
            columns = json.loads(f.attrs.get("columns_json", "[]"))
            fields = json.loads(f.attrs["design_fields"])
            rho = f["rho"][()].reshape(-1, len(fields))
            table: dict[str, Any] = {name: rho[:, j] for j, name in enumerate(fields)}
            for name in ("objective", *columns, "seconds"):
                table[name] = f[name][()]
    except OSError as exc:
        raise ArtifactError(f"{where} is unreadable: {exc}") from exc
    return pd.DataFrame(table)
