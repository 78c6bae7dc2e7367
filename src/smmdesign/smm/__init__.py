"""Self-motion manifolds: Generate (a closed form where the arm's structure has one,
closed_form/, or numerical continuation for any 7-revolute chain, continuation/), the Filter
stage (filter/), arm–arm pairing (pairing/), SMM caches; shared here: the Generator interface
(generate.py), the SMM and its computation (compute.py), the backend (backend.py), angles and
segment distances."""

from smmdesign.smm.backend import BACKENDS, Backend, default_backend, select_backend
from smmdesign.smm.cache import SmmCacheArm, read_smm_cache, write_smm_cache
from smmdesign.smm.compute import SMM, compute_smm, compute_smm_batch
from smmdesign.smm.continuation.tracer import ContinuationSettings
from smmdesign.smm.generate import METHODS, Generator, LinkedSamples, make_generator
from smmdesign.smm.settings import SmmSettings

__all__ = ["BACKENDS", "METHODS", "SMM", "Backend", "ContinuationSettings", "Generator",
           "LinkedSamples", "SmmCacheArm", "SmmSettings", "compute_smm", "compute_smm_batch",
           "default_backend", "make_generator", "read_smm_cache", "select_backend",
           "write_smm_cache"]
