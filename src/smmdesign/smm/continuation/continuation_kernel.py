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
from smmdesign.smm.continuation.limit_kernel import (
    bounded_joints,
    limit_crossings,
    midpoint_inside,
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
def _reserve(out_q: np.ndarray, out_i: np.ndarray, out_w: np.ndarray, k: int, need: int
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """The output buffers with room for k + need rows (grown by doubling, first k kept)."""
    if k + need <= out_w.shape[0]:
        return out_q, out_i, out_w
    cap = max(2 * out_w.shape[0], k + need)
    q2, i2, w2 = np.empty((cap, 7)), np.empty((cap, 3), dtype=np.int64), np.empty(cap)
    q2[:k], i2[:k], w2[:k] = out_q[:k], out_i[:k], out_w[:k]
    return q2, i2, w2


@njit(cache=True, error_model="numpy")
def continuation_kernel(flange: np.ndarray, frames: np.ndarray, seeds: np.ndarray,
                        max_gap: float, params: np.ndarray, limits: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                   np.ndarray]:  # pragma: no cover - compiled
    """Traced SMMs of flange poses (m, 4, 4) of the chain `frames` (7, 4, 4).

    Args:
        seeds: Starting configurations of the IK rounds, (rounds, per_round, 7), the same
            for every target.
        params: continuation.ContinuationSettings.packed.
        limits: Joint limits (7, 2) [rad]: where an edge of a curve crosses one, the crossing
            is inserted as a sample (limit_kernel.py); rows [-π, π] insert nothing.

    Returns:
        q (K, 7) (unwrapped), target (K,), curve (K,) and component (K,) per target, in
        trace order, arc weight (K,): half the lengths of the incident edges (an edge split
        by inserted samples in proportion to their chord fractions, a piece outside the
        limits next to an inserted sample given wholly to its other end; a curve's weights
        sum to the length of its traced polygon), and the per-target statistics (m, 5)
        (columns S_*).
    """
    m = flange.shape[0]
    bounded = bounded_joints(limits)
    stats = np.zeros((m, 5), dtype=np.int64)
    out_q = np.empty((4096, 7))
    out_i = np.empty((4096, 3), dtype=np.int64)
    out_w = np.empty(4096)
    cross_q, cross_s = np.empty((16, 7)), np.empty(16)
    k = 0
    for t in range(m):
        sq, c_start, c_closed, c_comp, n = _trace_target(frames, flange[t], seeds, max_gap,
                                                         params, stats[t])
        for c in range(c_closed.shape[0]):
            lo, hi = c_start[c], c_start[c + 1]
            out_q, out_i, out_w = _reserve(out_q, out_i, out_w, k, 1)
            first = k
            out_q[k] = sq[lo]
            out_i[k, 0], out_i[k, 1], out_i[k, 2] = t, c, c_comp[c]
            out_w[k] = 0.0
            k += 1
            last = hi - lo if c_closed[c] and hi - lo > 1 else hi - lo - 1
            for e in range(last):  # edge sq[i] -> sq[j] (the closing edge last)
                i = lo + e
                j = i + 1 if i + 1 < hi else lo
                length = _edge(sq, i, j)
                nc = limit_crossings(frames, flange[t], sq[i], sq[j], limits, bounded,
                                     params[P_TOL], cross_q, cross_s)
                out_q, out_i, out_w = _reserve(out_q, out_i, out_w, k, nc + 1)
                prev, s_prev, prev_cross = k - 1, 0.0, False
                for x in range(nc + 1):
                    s = cross_s[x] if x < nc else 1.0
                    if x < nc or j != lo:  # a new sample: a crossing, or sq[j]
                        out_q[k] = cross_q[x] if x < nc else sq[j]
                        out_i[k, 0], out_i[k, 1], out_i[k, 2] = t, c, c_comp[c]
                        out_w[k] = 0.0
                        nxt = k
                        k += 1
                    else:  # the closing edge ends at the curve's first sample
                        nxt = first
                    piece = (s - s_prev) * length
                    cross = x < nc
                    # A piece outside the limits next to a crossing goes to its other end, so
                    # that the in-limit samples stand for the in-limit length only.
                    if prev_cross != cross and not midpoint_inside(out_q[prev], out_q[nxt],
                                                                   limits, bounded):
                        out_w[nxt if prev_cross else prev] += piece
                    else:
                        out_w[prev] += 0.5 * piece
                        out_w[nxt] += 0.5 * piece
                    prev, s_prev, prev_cross = nxt, s, cross
    return out_q[:k], out_i[:k, 0].copy(), out_i[:k, 1].copy(), out_i[:k, 2].copy(), \
        out_w[:k], stats
