"""The Generate stage: target poses → linked samples of their self-motion manifolds.

Every implementation returns the same structure (LinkedSamples: configurations with target,
branch (curve) and component labels and joint-space arc weights) so that one Filter and one
Criterion apply to all (compute.compute_smm_batch). Two implementations:

- ClosedFormGenerator: the xArm7's closed form swept over q7 (closed_form/sweep.py,
  sweep_kernel.py) and linked into curves (closed_form/link_kernel.py); needs the xArm7
  structure (closed_form.ik.ArmGeometry.from_robot).
- ContinuationGenerator: numerical continuation for any serial 7-revolute chain
  (continuation/tracer.py).

make_generator picks one by method "auto" (the closed form where the structure allows it),
"closed_form" or "continuation".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from smmdesign.errors import ConfigError, RobotModelError
from smmdesign.robot.model import Robot
from smmdesign.schema import schema_default
from smmdesign.smm.angles import wrap_angles
from smmdesign.smm.backend import Backend
from smmdesign.smm.closed_form.ik import ArmGeometry
from smmdesign.smm.continuation.tracer import ContinuationSettings, trace_smm

METHODS = ("auto", "closed_form", "continuation")


@dataclass(frozen=True)
class LinkedSamples:
    """Generate's output for M targets (K samples), before the Filter.

    Attributes:
        q: Configurations [rad], (K, 7), each joint in [wrap_low, wrap_low + 2π).
        target: Target index per sample, (K,).
        branch: Curve label per sample (closed form: branch 0..7; continuation: the trace
            number within the target), (K,).
        component: Connected component (distinct SMM) per target, numbered from 0, (K,).
        arc_weight: Joint-space arc length [rad] each sample stands for, (K,).
    """

    q: np.ndarray
    target: np.ndarray
    branch: np.ndarray
    component: np.ndarray
    arc_weight: np.ndarray


class Generator(Protocol):
    """A Generate implementation: flange poses (M, 4, 4) in the base frame → LinkedSamples,
    consecutive samples of a curve ≤ max_gap_rad apart (max-norm, angles mod 2π)."""

    @property
    def name(self) -> str:
        """The method's name ('closed_form', 'continuation', ...)."""
        ...

    def generate(self, flange_in_base: np.ndarray, max_gap_rad: float,
                 backend: Backend) -> LinkedSamples:
        """Linked samples of the flange poses (M, 4, 4), the per-sample work by `backend`."""
        ...


@dataclass(frozen=True)
class ClosedFormGenerator:
    """The xArm7 closed form on a q7 grid of step_deg [deg], refined adaptively."""

    geometry: ArmGeometry
    step_deg: float = schema_default("smm.step_deg")
    name: str = "closed_form"

    def generate(self, flange_in_base: np.ndarray, max_gap_rad: float,
                 backend: Backend) -> LinkedSamples:
        """Sweep (by `backend`) and link (compiled for both backends)."""
        qk, target, node_branch, label, weight = backend.linked_sweep(
            self.geometry, flange_in_base, self.step_deg, max_gap_rad)
        return LinkedSamples(q=qk, target=target, branch=node_branch.astype(np.int8),
                             component=label, arc_weight=weight)


@dataclass(frozen=True)
class ContinuationGenerator:
    """Numerical continuation of the chain parent_to_joint (7, 4, 4) (continuation/tracer.py)."""

    parent_to_joint: np.ndarray
    wrap_low: np.ndarray  # (7,) lower end of each joint's representative interval
    settings: ContinuationSettings = ContinuationSettings()
    name: str = "continuation"
    joint_limits: np.ndarray | None = None  # (7, 2) [rad]: crossings become samples

    @staticmethod
    def from_robot(robot: Robot, settings: ContinuationSettings | None = None
                   ) -> ContinuationGenerator:
        """The tracer of `robot`'s chain, angles wrapped as wrap_low_of(joint_limits), a
        sample wherever a curve crosses a joint limit."""
        return ContinuationGenerator(robot.parent_to_joint.copy(),
                                     wrap_low_of(robot.joint_limits),
                                     settings if settings is not None else ContinuationSettings(),
                                     joint_limits=robot.joint_limits.copy())

    def generate(self, flange_in_base: np.ndarray, max_gap_rad: float,
                 backend: Backend) -> LinkedSamples:
        """Trace (compiled for both backends: the tracer has no numpy twin)."""
        res = trace_smm(self.parent_to_joint, flange_in_base, max_gap_rad, self.settings,
                        self.joint_limits)
        return LinkedSamples(q=wrap_angles(res.q, self.wrap_low), target=res.target,
                             branch=np.minimum(res.curve, 127).astype(np.int8),
                             component=res.component, arc_weight=res.arc_weight)


def wrap_low_of(joint_limits: np.ndarray) -> np.ndarray:
    """Representative interval [low, low + 2π) per joint: low = -π where [-π, π) lies within
    the limits (joints with ≥ 2π ranges centred on 0, e.g. 4π joints), else the
    lower limit; then a sample is within a joint's limits iff some angle ≡ it mod 2π is."""
    lo, hi = joint_limits[:, 0], joint_limits[:, 1]
    return np.where((lo <= -np.pi) & (hi >= np.pi), -np.pi, lo)


def closed_form_applies(robot: Robot) -> bool:
    """True where the closed form applies: the robot has the structure the closed form needs
    (ik.ArmGeometry) and its description, if any, does not rule it out. The structure is checked
    even where the description says yes: a robot changed after loading (e.g. by
    dataclasses.replace) keeps its description but may have lost the structure."""
    if _ruled_out(robot):
        return False
    try:
        ArmGeometry.from_robot(robot)
    except RobotModelError:
        return False
    return True


def _ruled_out(robot: Robot) -> bool:
    """True where the robot's description says the closed form does not apply."""
    return robot.description is not None and robot.description.closed_form is False


def make_generator(robot: Robot, method: str = "auto",
                   step_deg: float = schema_default("smm.step_deg"),
                   geometry: ArmGeometry | None = None,
                   continuation: ContinuationSettings | None = None) -> Generator:
    """The Generate implementation of `method` for `robot`.

    Args:
        robot: The arm.
        method: 'auto' (closed form where it applies: closed_form_applies, else continuation),
            'closed_form' (raises RobotModelError for other structures) or 'continuation'.
        step_deg: q7 grid step of the closed form [deg].
        geometry: Precomputed closed-form constants of `robot`.
        continuation: Tracer settings (defaults when None).
    """
    if method not in METHODS:
        raise ConfigError(f"smm.method must be one of {METHODS}, got {method!r}")
    if method == "continuation" or (method == "auto" and _ruled_out(robot)):
        return ContinuationGenerator.from_robot(robot, continuation)
    if geometry is None:
        try:
            geometry = ArmGeometry.from_robot(robot)
        except RobotModelError:
            if method == "closed_form":
                raise
            return ContinuationGenerator.from_robot(robot, continuation)
    return ClosedFormGenerator(geometry, step_deg)
