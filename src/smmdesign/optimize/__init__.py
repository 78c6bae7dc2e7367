"""Optimizers (paper element (iv)): PSO over the design grid with a persistent design cache, and
the expert design. The baseline (manipulability-maximising controller) lives in its own modules."""

from smmdesign.optimize.cache import DesignCache, cache_path, check_record, meta_hash
from smmdesign.optimize.expert import EXPERT_RHO, expert_design, write_expert_design
from smmdesign.optimize.pso import IterationInfo, PSOResult, run_pso

__all__ = [
    "EXPERT_RHO",
    "DesignCache",
    "IterationInfo",
    "PSOResult",
    "cache_path",
    "check_record",
    "expert_design",
    "meta_hash",
    "run_pso",
    "write_expert_design",
]
