"""Design (paper element (iv)): the parameterization (the paper's dual-arm mount B0(rho), B1(rho),
or a single arm on a table), the discretized search space and shoulder feasibility."""

from smmdesign.design.io import read_design_json, write_design_json
from smmdesign.design.parameterization import (
    DESIGN_FIELDS,
    DESIGN_UNITS,
    N_DESIGN,
    TARGETS,
    DualArmMount,
    Parameterization,
    as_rho,
    base_poses,
    rho_from_dict,
    rho_to_dict,
)
from smmdesign.design.settings import PARAMETERIZATIONS, DesignSettings, make_parameterization
from smmdesign.design.shoulder import (
    immobile_capsules,
    immobile_capsules_in_world,
    segment_distance,
    shoulder_clearances,
    shoulder_feasible,
)
from smmdesign.design.space import PAPER_SPACE_CONFIG, SearchSpace
from smmdesign.design.table_mount import TableMount

__all__ = [
    "DESIGN_FIELDS",
    "DESIGN_UNITS",
    "N_DESIGN",
    "PAPER_SPACE_CONFIG",
    "PARAMETERIZATIONS",
    "TARGETS",
    "DesignSettings",
    "DualArmMount",
    "Parameterization",
    "SearchSpace",
    "TableMount",
    "as_rho",
    "base_poses",
    "immobile_capsules",
    "immobile_capsules_in_world",
    "make_parameterization",
    "read_design_json",
    "rho_from_dict",
    "rho_to_dict",
    "segment_distance",
    "shoulder_clearances",
    "shoulder_feasible",
    "write_design_json",
]
