"""Self-motion manifolds of the xArm7: closed-form sweep, Filter stage, SMM caches."""

from smmdesign.smm.sweep import SMM, compute_smm, compute_smm_batch

__all__ = ["SMM", "compute_smm", "compute_smm_batch"]
