"""Criterion stage: dexterity of the feasible set U of each target's self-motion manifold.

M(U) = max over U of μ; MD(U) = (1/|U|) ∫_U μ ds with ds the joint-space arc length; both 0
for an empty U.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from smmdesign.smm.compute import SMM


@njit(cache=True)
def _argmax_per_target(target: np.ndarray, mu: np.ndarray, feasible: np.ndarray, n: int
                       ) -> np.ndarray:  # pragma: no cover - compiled
    """Index of the highest-μ feasible sample of each target (the last one on ties), or -1."""
    best = np.full(n, -1, dtype=np.int64)
    for i in range(target.shape[0]):
        if feasible[i]:
            t = target[i]
            if best[t] < 0 or mu[i] >= mu[best[t]]:
                best[t] = i
    return best


def max_manipulability(smm: SMM) -> np.ndarray:
    """M(U_x) per target, (n_targets,); 0 where U is empty."""
    best = _argmax_per_target(smm.target, smm.mu, smm.feasible, smm.n_targets)
    out = np.zeros(smm.n_targets)
    out[best >= 0] = smm.mu[best[best >= 0]]
    return out


def manipulability_density(smm: SMM) -> np.ndarray:
    """MD(U_x) per target, (n_targets,): arc-length weighted mean of μ over U; 0 where empty.

    A feasible set made only of isolated samples (zero total length) falls back to their mean μ.
    """
    sel = smm.feasible
    t, mu, w = smm.target[sel], smm.mu[sel], smm.arc_weight[sel]
    length = np.bincount(t, w, smm.n_targets)
    integral = np.bincount(t, mu * w, smm.n_targets)
    count = np.bincount(t, minlength=smm.n_targets)
    mean = np.bincount(t, mu, smm.n_targets) / np.maximum(count, 1)
    return np.where(length > 0, integral / np.where(length > 0, length, 1.0), mean)


def reachable(smm: SMM) -> np.ndarray:
    """True where the feasible set U of a target is non-empty, (n_targets,)."""
    return np.bincount(smm.target[smm.feasible], minlength=smm.n_targets) > 0


def best_configurations(smm: SMM) -> np.ndarray:
    """Highest-μ feasible configuration of each target, (n_targets, 7); NaN rows where empty."""
    best = _argmax_per_target(smm.target, smm.mu, smm.feasible, smm.n_targets)
    out = np.full((smm.n_targets, 7), np.nan)
    out[best >= 0] = smm.q[best[best >= 0]]
    return out
