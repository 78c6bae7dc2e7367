"""Design files `results/designs/{method}.json` (docs/layouts.md): written atomically, read
validated.

Keys: `method`, `rho` = {field: value} over the fields of the design's parameterization (the
paper's: x, y, z [m], pitch_deg, camber_deg [deg]), `parameterization` (its name; files without
it are the paper's dual-arm mount), `objective`, `evaluations`, `seconds`, plus `schema_version`,
`package_version` and any extra keys the writer adds.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

import smmdesign
from smmdesign.artifacts import SCHEMA_VERSION, write_json
from smmdesign.design.parameterization import DualArmMount, Parameterization
from smmdesign.design.settings import make_parameterization
from smmdesign.errors import ArtifactError, ConfigError

REQUIRED_KEYS: tuple[str, ...] = ("method", "rho", "objective", "evaluations", "seconds")


def _plain(value: Any) -> Any:
    """numpy scalars and arrays -> JSON-friendly Python values."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def write_design_json(path: str | Path, method: str, rho: np.ndarray, objective: float,
                      evaluations: int, seconds: float,
                      parameterization: Parameterization | None = None, **extra: Any) -> None:
    """Write one design file atomically.

    Args:
        path: Output path, e.g. results/designs/MD.json.
        method: Method name (MD, M, E, B).
        rho: Design (n_fields,) of `parameterization` (the paper's x, y, z [m], pitch, camber
            [deg] by default).
        objective: Objective value of the design (the metric the method maximised).
        evaluations: Number of objective evaluations the method spent.
        seconds: Wall time the method spent [s].
        parameterization: What rho means; the paper's dual-arm mount when None.
        **extra: Further JSON-serializable keys (e.g. success_rate, metric, history).
    """
    param = parameterization if parameterization is not None else DualArmMount()
    clash = [k for k in extra if k in REQUIRED_KEYS]
    if clash:
        raise ConfigError(f"extra keys {clash} clash with the required design-file keys")
    data: dict[str, Any] = {
        "method": str(method),
        "rho": param.to_dict(np.asarray(rho, dtype=float)),
        "parameterization": param.name,
        "objective": float(objective),
        "evaluations": int(evaluations),
        "seconds": float(seconds),
        "schema_version": SCHEMA_VERSION,
        "package_version": smmdesign.__version__,
    }
    data.update({k: _plain(v) for k, v in extra.items()})
    write_json(path, data)


def read_design_json(path: str | Path) -> dict[str, Any]:
    """Read and validate a design file.

    Returns:
        The file's dictionary with `rho` replaced by the design array (n_fields,), the original
        mapping kept under `rho_dict`, and `parameterization` replaced by the Parameterization.

    Raises:
        ArtifactError: The file is missing, not JSON, of another schema or lacks a key.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError as exc:
        raise ArtifactError(f"design file {str(path)!r} does not exist") from exc
    except (OSError, json.JSONDecodeError) as exc:
        raise ArtifactError(f"design file {str(path)!r} is not valid JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise ArtifactError(f"design file {str(path)!r} must hold a JSON object")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise ArtifactError(f"design file {str(path)!r} lacks keys {missing}; "
                            f"required {list(REQUIRED_KEYS)}")
    version = data.get("schema_version", SCHEMA_VERSION)
    if version != SCHEMA_VERSION:
        raise ArtifactError(f"design file {str(path)!r} has schema_version {version}, "
                            f"this package reads {SCHEMA_VERSION}")
    try:
        param = make_parameterization(data.get("parameterization", DualArmMount.name))
        rho = param.from_dict(data["rho"])
    except ConfigError as exc:
        raise ArtifactError(f"design file {str(path)!r}: {exc}") from exc
    for key, kind in (("objective", float), ("seconds", float), ("evaluations", int)):
        value = data[key]
        number = isinstance(value, int | float) and not isinstance(value, bool)
        if not number or not math.isfinite(value):
            raise ArtifactError(f"design file {str(path)!r}: {key} must be a finite number, "
                                f"got {value!r}")
        data[key] = kind(value)
    if not isinstance(data["method"], str) or not data["method"]:
        raise ArtifactError(f"design file {str(path)!r}: method must be a non-empty string")
    data["rho_dict"] = data["rho"]
    data["rho"] = rho
    data["parameterization"] = param
    return data
