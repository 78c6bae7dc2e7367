"""The task set T = {(P_i, C_i)}: pepper frames P_i and peduncle cutting frames C_i."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from smmdesign.environment.transforms import se3_defect

SE3_TOL = 1e-9  # tolerance of the SE(3) check (orthonormality, det, last row)


@dataclass(frozen=True, eq=False)
class TaskSet:
    """Target pairs in the world frame.

    Attributes:
        P: Pepper frames reached by arm 0, (N, 4, 4) homogeneous.
        C: Peduncle cutting frames reached by arm 1, (N, 4, 4) homogeneous.
        attrs: Generator settings and seed (HDF5 attributes of the task-set file).
    """

    P: np.ndarray
    C: np.ndarray
    attrs: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.P.shape[0])


def taskset_problem(P: np.ndarray, C: np.ndarray) -> str | None:
    """Why (P, C) is not a valid task set, or None if it is.

    Checks: shapes (N, 4, 4) equal for P and C, N >= 1, finite entries, SE(3) to SE3_TOL.
    """
    for name, frames in (("P", P), ("C", C)):
        if frames.ndim != 3 or frames.shape[1:] != (4, 4):
            return f"dataset {name} has shape {frames.shape}, expected (N, 4, 4)"
    if P.shape != C.shape:
        return f"datasets P {P.shape} and C {C.shape} have different shapes"
    if P.shape[0] == 0:
        return "the task set is empty (N = 0), expected N >= 1"
    for name, frames in (("P", P), ("C", C)):
        bad = ~np.isfinite(frames).all(axis=(1, 2))
        if bad.any():
            first = np.flatnonzero(bad)[:5].tolist()
            return f"dataset {name} has NaN/inf entries in frames {first}"
        defect = se3_defect(frames)
        if (defect > SE3_TOL).any():
            worst = int(np.argmax(defect))
            return (f"dataset {name} frame {worst} is not in SE(3): defect {defect[worst]:.3g} > "
                    f"{SE3_TOL:g} (orthonormal rotation, det +1, last row 0 0 0 1)")
    return None
