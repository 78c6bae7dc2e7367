"""Compiled (numba) samples at the joint limits: where a traced edge crosses a limit, the
crossing configuration on the manifold, so that every in-limit arc has its two ends sampled.

A bounded joint (range < 2π; its representative interval is [lo, lo + 2π), generate.wrap_low_of)
is inside its limits where the wrapped angle is in [lo, hi]; along an unwrapped edge qa → qb the
limits are the levels lo + 2πk and hi + 2πk. Each level strictly between the edge's ends gives
one sample, found by Newton on the bordered system [J; e_mᵀ] Δq = [e; c - q_m] (the tracer's
corrector with the joint as border) from the chord's point at the level: the pose reaches the
target to the tracer's tolerance and q_m = c, the level moved `LIMIT_MARGIN` inside.
An arc that enters and leaves through the same limit between two samples on the same side of
it (a dip shorter than one edge, both ends outside) is not seen: its ends do not differ in side.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.angles import adiff
from smmdesign.smm.continuation.chain_kernel import bordered_solve, fk_jacobian, pose_error

LIMIT_MARGIN = 1e-10  # [rad] inserted samples lie this far inside the limit they sit at
_TWO_PI = 2.0 * math.pi
_ITERS = 20


@njit(cache=True, error_model="numpy")
def bounded_joints(limits: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """(7,) bool: joints that can leave their limits (7, 2) [rad]: the representative interval
    [w, w + 2π) of generate.wrap_low_of is not inside [lo, hi] (for these, w = lo)."""
    out = np.zeros(7, dtype=np.bool_)
    for m in range(7):
        lo, hi = limits[m, 0], limits[m, 1]
        w = -math.pi if (lo <= -math.pi and hi >= math.pi) else lo
        out[m] = not (lo <= w and hi >= w + _TWO_PI)
    return out


@njit(cache=True, error_model="numpy")
def midpoint_inside(qa: np.ndarray, qb: np.ndarray, limits: np.ndarray, bounded: np.ndarray
                    ) -> bool:  # pragma: no cover - compiled
    """True where the chord midpoint of qa and qb (mod 2π) is within the limits (7, 2) on every
    bounded joint (the wrapped angle lo + (x - lo) mod 2π at most hi)."""
    for m in range(7):
        if bounded[m]:
            x = qa[m] + 0.5 * adiff(qb[m], qa[m])
            lo = limits[m, 0]
            if lo + (x - lo) % _TWO_PI > limits[m, 1]:
                return False
    return True


@njit(cache=True, error_model="numpy")
def _project(frames: np.ndarray, target: np.ndarray, q: np.ndarray, m: int, c: float,
             tol: float, rot: np.ndarray, pos: np.ndarray, jac: np.ndarray, ws: np.ndarray,
             a: np.ndarray, err: np.ndarray, dq: np.ndarray, border: np.ndarray
             ) -> bool:  # pragma: no cover - compiled
    """Newton on [J; e_mᵀ] Δq = [e; c - q_m] from q (in place) until the pose error is ≤ tol
    and q_m = c; False where it does not converge (e.g. the curve is tangent to the level)."""
    for k in range(7):
        border[k] = 0.0
    border[m] = 1.0
    for _ in range(_ITERS):
        fk_jacobian(frames, q, rot, pos, jac, ws)
        if pose_error(rot, pos, target, err) <= tol and abs(q[m] - c) <= 1e-13:
            q[m] = c
            return True
        if bordered_solve(jac, border, err, c - q[m], a, dq) == 0.0:
            return False
        big = 0.0
        for k in range(7):
            q[k] += dq[k]
            big = max(big, abs(dq[k]))
        if big > 1.0:  # runs away
            return False
    q[m] = c
    fk_jacobian(frames, q, rot, pos, jac, ws)
    return pose_error(rot, pos, target, err) <= tol


@njit(cache=True, error_model="numpy")
def limit_crossings(frames: np.ndarray, target: np.ndarray, qa: np.ndarray, qb: np.ndarray,
                    limits: np.ndarray, bounded: np.ndarray, tol: float, out_q: np.ndarray,
                    out_s: np.ndarray) -> int:  # pragma: no cover - compiled
    """Samples on the manifold where the edge qa → qb (consecutive samples of a curve, qb
    taken mod 2π next to qa) crosses a joint limit.

    Args:
        frames: The chain (7, 4, 4); target: the flange pose (4, 4).
        limits: Joint limits (7, 2) [rad]; bounded: bounded_joints(limits).
        tol: Pose tolerance of the samples (the tracer's newton_tol).
        out_q: (cap, 7) receives the crossings [rad], unwrapped next to qa, ordered along the
            edge; out_s: (cap,) their fractions along the chord in [0, 1], non-decreasing.

    Returns:
        The number of crossings written (at most cap; a crossing Newton cannot place, or one
        that lands off the edge, is left out).
    """
    rot, pos = np.empty((3, 3)), np.empty(3)
    jac, ws, a = np.empty((6, 7)), np.empty((7, 6)), np.empty((7, 8))
    err, dq, border, d, q = np.empty(6), np.empty(7), np.empty(7), np.empty(7), np.empty(7)
    dd, span = 0.0, 0.0
    for k in range(7):
        d[k] = adiff(qb[k], qa[k])
        dd += d[k] * d[k]
        span = max(span, abs(d[k]))
    if dd == 0.0:
        return 0
    n = 0
    for m in range(7):
        if not bounded[m]:
            continue
        x0, x1 = qa[m], qa[m] + d[m]
        lo_x, hi_x = min(x0, x1), max(x0, x1)
        for side in range(2):
            level = limits[m, side]
            inward = LIMIT_MARGIN if side == 0 else -LIMIT_MARGIN
            k0 = math.ceil((lo_x - level) / _TWO_PI)
            k1 = math.floor((hi_x - level) / _TWO_PI)
            for kk in range(k0, k1 + 1):
                c = level + _TWO_PI * kk + inward
                if not (lo_x < c < hi_x) or n >= out_s.shape[0]:
                    continue
                f = (c - x0) / d[m]
                for k in range(7):
                    q[k] = qa[k] + f * d[k]
                if not _project(frames, target, q, m, c, tol, rot, pos, jac, ws, a, err, dq,
                                border):
                    continue
                # On this edge: within the edge's max-norm span of both ends.
                ga, gb, s = 0.0, 0.0, 0.0
                for k in range(7):
                    ga = max(ga, abs(q[k] - qa[k]))
                    gb = max(gb, abs(q[k] - qa[k] - d[k]))
                    s += (q[k] - qa[k]) * d[k]
                if ga > 1.5 * span or gb > 1.5 * span:
                    continue
                s = min(max(s / dd, 0.0), 1.0)
                j = n  # insertion sort by s
                while j > 0 and out_s[j - 1] > s:
                    out_s[j] = out_s[j - 1]
                    out_q[j] = out_q[j - 1]
                    j -= 1
                out_s[j] = s
                out_q[j] = q
                n += 1
    return n
