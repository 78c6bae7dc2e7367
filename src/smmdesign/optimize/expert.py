"""The expert design E (paper Sec. IV-E): the hand-made mounting the optimizers are compared to."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from smmdesign.design.io import write_design_json
from smmdesign.design.parameterization import as_rho

EXPERT_RHO = (0.175, 0.35, 0.4, 0.0, 0.0)  # x, y, z [m], pitch, camber [deg]


def expert_design() -> np.ndarray:
    """The expert's design rho = (0.175, 0.35, 0.4, 0 deg, 0 deg), (5,)."""
    return np.array(EXPERT_RHO, dtype=float)


def write_expert_design(path: str | Path,
                        objective: Callable[[np.ndarray], Mapping[str, Any]],
                        rho: np.ndarray | None = None, **extra: Any) -> dict[str, float]:
    """Evaluate the expert design once and write its design file (e.g. results/designs/E.json).

    Args:
        path: Output JSON path.
        objective: The same objective the optimizers maximise: rho (5,) -> {"objective": float,
            ...other numbers (success_rate, md, m)...}; the other numbers become extra keys.
        rho: The design to write; the paper's expert design when None.
        **extra: Further keys for the file (e.g. metric="md").

    Returns:
        The objective's record.
    """
    design = expert_design() if rho is None else as_rho(rho)
    start = time.perf_counter()
    record = dict(objective(design.copy()))
    seconds = time.perf_counter() - start
    value = float(record.pop("objective"))
    record.pop("seconds", None)
    write_design_json(path, "E", design, objective=value, evaluations=1, seconds=seconds,
                      **record, **extra)
    return {"objective": value, **record}
