"""Self-motion manifolds of the xArm7: closed-form sweep, Filter stage, SMM caches."""

from smmdesign.smm.cache import read_smm_cache, write_smm_cache
from smmdesign.smm.sweep import SMM, compute_smm, compute_smm_batch, default_backend

__all__ = ["SMM", "compute_smm", "compute_smm_batch", "default_backend", "read_smm_cache",
           "write_smm_cache"]
