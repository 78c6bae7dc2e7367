"""Compiled (numba) Generate stage by continuation: seeds, components and arc weights of many
targets (the stopping rule of the seed rounds is in tracer.py's ContinuationSettings).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.angles import adiff
from smmdesign.smm.continuation.curve_kernel import (
    P_MIN_ROUNDS,
    P_PATIENCE,
    P_TOL,
    S_BRANCH_POINTS,
    S_CONVERGED,
    S_CURVES,
    S_OPEN,
    S_ROUNDS,
    _near,
    _newton,
    dls_ik,
    trace_curve,
)

_MAX_SPAWN = 64  # starting points queued next to branch points, per component


@njit(cache=True, error_model="numpy")
def _edge(sq: np.ndarray, i: int, j: int) -> float:  # pragma: no cover - compiled
    acc = 0.0
    for m in range(7):
        d = adiff(sq[j, m], sq[i, m])
        acc += d * d
    return math.sqrt(acc)


@njit(cache=True, error_model="numpy")
def _trace_target(frames: np.ndarray, target: np.ndarray, seeds: np.ndarray, max_gap: float,
                  params: np.ndarray, stats: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int
                             ]:  # pragma: no cover - compiled
    """Samples (n, 7), curve start indices (c + 1,), closed flags (c,), component of each
    curve (c,) and n of one target, stats (5,) filled (columns S_*)."""
    rot, pos = np.empty((3, 3)), np.empty(3)
    jac, ws, a = np.empty((6, 7)), np.empty((7, 6)), np.empty((7, 8))
    err, dq, q = np.empty(6), np.empty(7), np.empty(7)
    sq = np.empty((1024, 7))
    n = 0
    c_start = np.empty(65, dtype=np.int64)
    c_closed = np.empty(64, dtype=np.bool_)
    c_comp = np.empty(64, dtype=np.int64)
    n_curve = 0
    n_comp = 0
    spawn = np.empty((_MAX_SPAWN, 7))
    rounds, quiet = seeds.shape[0], 0
    min_rounds, patience = int(params[P_MIN_ROUNDS]), int(params[P_PATIENCE])
    for r in range(rounds):
        new = 0
        for s in range(seeds.shape[1]):
            q[:] = seeds[r, s]
            if not dls_ik(frames, target, q, params, rot, pos, jac, ws, a, err, dq):
                continue
            stats[S_CONVERGED] += 1
            if _near(sq, n, q, max_gap):
                continue
            n_spawn, p = 0, -1
            first = n_curve
            while p < n_spawn:  # the seed, then the starts queued at branch points
                if p >= 0:
                    q[:] = spawn[p]
                    if not _newton(frames, target, q, params[P_TOL], 20, rot, pos, jac, ws, a,
                                   err, dq) or _near(sq, n, q, max_gap):
                        p += 1
                        continue
                p += 1
                if n_curve + 1 > c_closed.shape[0]:
                    cap = 2 * c_closed.shape[0]
                    c_start2, c_closed2, c_comp2 = (np.empty(cap + 1, dtype=np.int64),
                                                    np.empty(cap, dtype=np.bool_),
                                                    np.empty(cap, dtype=np.int64))
                    c_start2[:n_curve + 1] = c_start[:n_curve + 1]
                    c_closed2[:n_curve] = c_closed[:n_curve]
                    c_comp2[:n_curve] = c_comp[:n_curve]
                    c_start, c_closed, c_comp = c_start2, c_closed2, c_comp2
                c_start[n_curve] = n
                sq, n, closed, n_spawn, nb = trace_curve(frames, target, q, max_gap, params,
                                                         sq, n, spawn, n_spawn)
                if n == c_start[n_curve]:  # nothing traced (rank-deficient start)
                    continue
                stats[S_BRANCH_POINTS] += nb
                stats[S_OPEN] += not closed
                c_closed[n_curve] = closed
                c_comp[n_curve] = n_comp
                n_curve += 1
                c_start[n_curve] = n
            if n_curve > first:  # a new component (not a rank-deficient start)
                n_comp += 1
                new += 1
        quiet = quiet + 1 if new == 0 else 0
        if (r + 1 >= min_rounds and quiet >= patience) or stats[S_CONVERGED] == 0:
            rounds = r + 1
            break
    stats[S_ROUNDS] = rounds
    stats[S_CURVES] = n_curve
    c_start[n_curve] = n
    return sq[:n], c_start[:n_curve + 1], c_closed[:n_curve], c_comp[:n_curve], n


@njit(cache=True, error_model="numpy")
def continuation_kernel(flange: np.ndarray, frames: np.ndarray, seeds: np.ndarray,
                        max_gap: float, params: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                   np.ndarray]:  # pragma: no cover - compiled
    """Traced SMMs of flange poses (m, 4, 4) of the chain `frames` (7, 4, 4).

    Args:
        seeds: Starting configurations of the IK rounds, (rounds, per_round, 7), the same
            for every target.
        params: continuation.ContinuationSettings.packed.

    Returns:
        q (K, 7) (unwrapped), target (K,), curve (K,) and component (K,) per target, in
        trace order, arc weight (K,): half the lengths of the incident edges, and the
        per-target statistics (m, 5) (columns S_*).
    """
    m = flange.shape[0]
    stats = np.zeros((m, 5), dtype=np.int64)
    out_q = np.empty((4096, 7))
    out_i = np.empty((4096, 3), dtype=np.int64)
    out_w = np.empty(4096)
    k = 0
    for t in range(m):
        sq, c_start, c_closed, c_comp, n = _trace_target(frames, flange[t], seeds, max_gap,
                                                         params, stats[t])
        if k + n > out_w.shape[0]:
            cap = max(2 * out_w.shape[0], k + n)
            q2, i2, w2 = np.empty((cap, 7)), np.empty((cap, 3), dtype=np.int64), np.empty(cap)
            q2[:k], i2[:k], w2[:k] = out_q[:k], out_i[:k], out_w[:k]
            out_q, out_i, out_w = q2, i2, w2
        for c in range(c_closed.shape[0]):
            lo, hi = c_start[c], c_start[c + 1]
            for i in range(lo, hi):
                out_q[k + i] = sq[i]
                out_i[k + i, 0], out_i[k + i, 1], out_i[k + i, 2] = t, c, c_comp[c]
                out_w[k + i] = 0.0
            for i in range(lo, hi - 1):
                d = 0.5 * _edge(sq, i, i + 1)
                out_w[k + i] += d
                out_w[k + i + 1] += d
            if c_closed[c] and hi - lo > 1:
                d = 0.5 * _edge(sq, hi - 1, lo)
                out_w[k + hi - 1] += d
                out_w[k + lo] += d
        k += n
    return out_q[:k], out_i[:k, 0].copy(), out_i[:k, 1].copy(), out_i[:k, 2].copy(), \
        out_w[:k], stats
