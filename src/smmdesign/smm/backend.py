"""The backend of an SMM's per-sample work, chosen once per computation (select_backend).

Two namespaces with the same operations: 'numba' (the compiled kernels, the fast path) and
'numpy' (the array reference the tests compare against). compute_smm_batch selects one and
hands it down; Generate and the Filter call its operations instead of testing a name:

- ik_margin: the closed form's 8 branches per q7 and their existence margins;
- sweep: the closed form's adaptive q7 sweep (compiled depth first, or the breadth-first
  reference on the numpy closed form; both give the same samples);
- linked_sweep: the sweep linked into curves (compiled: target by target in one kernel;
  numpy: sweep, then the linking kernel; the same nodes);
- filter: pose error, the Filter stages and μ of the samples.

Curve linking and the continuation tracer are compiled for both (they have no numpy twin).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from smmdesign.errors import SmmDesignError
from smmdesign.robot.model import Robot
from smmdesign.smm.closed_form.ik import ArmGeometry, ik_fixed_q7_margin
from smmdesign.smm.closed_form.sweep import MAX_DEPTH, breadth_first_sweep, q7_grid
from smmdesign.smm.filter.clearance import Obstacle
from smmdesign.smm.filter.stage import FilterVerdicts, filter_compiled, filter_reference

BACKENDS = ("numba", "numpy")
SweepSamples = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
LinkedNodes = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


class Backend(Protocol):
    """The per-sample operations of one backend (see the module docstring)."""

    @property
    def name(self) -> str:
        """'numba' or 'numpy'."""
        ...

    def ik_margin(self, geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
        """q (n, 8, 7) [rad] and existence margin (n, 8) for flange poses (n, 4, 4), q7 (n,)."""
        ...

    def sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float, max_gap: float
              ) -> SweepSamples:
        """The adaptive q7 sweep of flange poses (M, 4, 4): (tid, q7, q, valid)."""
        ...

    def linked_sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float,
                     max_gap: float) -> LinkedNodes:
        """The sweep linked into curves: link_kernel's (q, target, branch, component,
        arc weight) of the kept nodes."""
        ...

    def filter(self, robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
               obstacles: list[Obstacle], mesh_decisions: bool = False) -> FilterVerdicts:
        """Pose error, within limits, self-collision free, obstacle free and μ per sample
        (rejections within the capsules' slack decided on the meshes with mesh_decisions)."""
        ...


@dataclass(frozen=True)
class NumbaBackend:
    """The compiled kernels (numba)."""

    name: str = "numba"

    def ik_margin(self, geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
        """closed_form/ik_kernel.py's ik_kernel."""
        from smmdesign.smm.closed_form.ik_kernel import ik_kernel

        return ik_kernel(np.ascontiguousarray(flange), np.ascontiguousarray(q7), geom.packed)

    def sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float, max_gap: float
              ) -> SweepSamples:
        """The whole sweep in one compiled kernel (depth first)."""
        from smmdesign.smm.closed_form.sweep_kernel import sweep_kernel

        grid, min_width = q7_grid(step_deg)
        return sweep_kernel(np.ascontiguousarray(flange), grid, max_gap, min_width,
                            MAX_DEPTH + 8, geom.packed)

    def linked_sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float,
                     max_gap: float) -> LinkedNodes:
        """Sweep and linking target by target in one kernel (sweep_link_kernel.py)."""
        from smmdesign.smm.closed_form.sweep_link_kernel import sweep_link_kernel

        grid, min_width = q7_grid(step_deg)
        # Room for 6 nodes per grid value (the paper's task and the test set: 3-4 per target;
        # the kernel grows them when short), from numpy (huge pages); the pages never written
        # stay virtual.
        cap = max(6 * grid.size * len(flange), 1)
        out = (np.empty((cap, 7)), np.empty(cap, np.int64), np.empty(cap, np.int64),
               np.empty(cap, np.int64), np.empty(cap))
        q, target, branch, label, weight, n = sweep_link_kernel(
            np.ascontiguousarray(flange), grid, max_gap, min_width, MAX_DEPTH + 8, geom.packed,
            *out)
        return q[:n], target[:n], branch[:n], label[:n], weight[:n]

    def filter(self, robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
               obstacles: list[Obstacle], mesh_decisions: bool = False) -> FilterVerdicts:
        """The compiled Filter kernel (filter/stage.py's filter_compiled)."""
        return filter_compiled(robot, q, target, flange, obstacles, mesh_decisions)


@dataclass(frozen=True)
class NumpyBackend:
    """The numpy reference."""

    name: str = "numpy"

    def ik_margin(self, geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
        """closed_form/ik.py's ik_fixed_q7_margin."""
        return ik_fixed_q7_margin(geom, flange, q7)

    def sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float, max_gap: float
              ) -> SweepSamples:
        """The breadth-first reference sweep on the numpy closed form."""
        return breadth_first_sweep(geom, flange, step_deg, max_gap, self.ik_margin)

    def linked_sweep(self, geom: ArmGeometry, flange: np.ndarray, step_deg: float,
                     max_gap: float) -> LinkedNodes:
        """The reference sweep, then the linking kernel (it has no numpy twin)."""
        from smmdesign.smm.closed_form.link_kernel import link_kernel

        tid, _, q, valid = self.sweep(geom, flange, step_deg, max_gap)
        return link_kernel(tid, q, valid, max_gap)

    def filter(self, robot: Robot, q: np.ndarray, target: np.ndarray, flange: np.ndarray,
               obstacles: list[Obstacle], mesh_decisions: bool = False) -> FilterVerdicts:
        """The numpy Filter (filter/stage.py's filter_reference)."""
        return filter_reference(robot, q, target, flange, obstacles, mesh_decisions)


_BY_NAME: dict[str, Backend] = {"numba": NumbaBackend(), "numpy": NumpyBackend()}


def default_backend() -> str:
    """'numba' when numba imports (compiled fast path), else 'numpy' (reference path)."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is in environment.txt
        return "numpy"
    return "numba"


def select_backend(backend: str | Backend | None = None) -> Backend:
    """The backend named `backend` ('numba' or 'numpy'; default_backend() when None); a
    Backend passes through unchanged.

    Raises:
        SmmDesignError: For any other name.
    """
    if backend is None:
        backend = default_backend()
    if not isinstance(backend, str):
        return backend
    if backend not in _BY_NAME:
        raise SmmDesignError(f"backend must be one of {BACKENDS}, got {backend!r}")
    return _BY_NAME[backend]
