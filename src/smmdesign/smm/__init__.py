"""Self-motion manifolds: Generate (the closed form where it applies, else numerical continuation
for any 7-revolute chain), the Filter stage, SMM caches."""

from smmdesign.smm.cache import SmmCacheArm, read_smm_cache, write_smm_cache
from smmdesign.smm.continuation import ContinuationSettings
from smmdesign.smm.generate import METHODS, Generator, LinkedSamples, make_generator
from smmdesign.smm.settings import SmmSettings
from smmdesign.smm.sweep import SMM, compute_smm, compute_smm_batch, default_backend

__all__ = ["METHODS", "SMM", "ContinuationSettings", "Generator", "LinkedSamples",
           "SmmCacheArm", "SmmSettings", "compute_smm", "compute_smm_batch", "default_backend",
           "make_generator", "read_smm_cache", "write_smm_cache"]
