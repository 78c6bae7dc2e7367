"""Design (paper element (iv)): the dual-arm parameterization B0(rho), B1(rho), the discretized
search space and shoulder feasibility."""

from smmdesign.design.io import read_design_json, write_design_json
from smmdesign.design.parameterization import (
    DESIGN_FIELDS,
    DESIGN_UNITS,
    N_DESIGN,
    as_rho,
    base_poses,
    rho_from_dict,
    rho_to_dict,
)
from smmdesign.design.shoulder import (
    immobile_capsules,
    immobile_capsules_in_world,
    segment_distance,
    shoulder_clearances,
    shoulder_feasible,
)
from smmdesign.design.space import PAPER_SPACE_CONFIG, SearchSpace

__all__ = [
    "DESIGN_FIELDS",
    "DESIGN_UNITS",
    "N_DESIGN",
    "PAPER_SPACE_CONFIG",
    "SearchSpace",
    "as_rho",
    "base_poses",
    "immobile_capsules",
    "immobile_capsules_in_world",
    "read_design_json",
    "rho_from_dict",
    "rho_to_dict",
    "segment_distance",
    "shoulder_clearances",
    "shoulder_feasible",
    "write_design_json",
]
