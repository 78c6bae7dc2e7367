"""Compiled (numba) continuation tracer of self-motion manifolds (tracer.py drives it).

Per target pose: rounds of many-start damped least-squares IK give points on the manifold; a
point farther than `max_gap` from every traced sample starts a new component, traced along the
null vector of J with a predictor–corrector (bordered Newton [J; tᵀ] Δq = [e; 0]) until the
trace returns to its start. Branch points are detected by a sign change of det([J; tᵀ]); the
other curve through one is traced as part of the same component.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.angles import adiff
from smmdesign.smm.continuation.chain_kernel import (
    bordered_solve,
    damped_step,
    fk_jacobian,
    pose_error,
)

# Layout of the `params` vector (continuation.ContinuationSettings.packed).
P_TOL, P_DAMPING, P_DLS_ITERS, P_MIN_ROUNDS, P_PATIENCE, P_MAX_STEPS, P_COS_TURN = range(7)
# Columns of the per-target statistics.
S_ROUNDS, S_CONVERGED, S_CURVES, S_BRANCH_POINTS, S_OPEN = range(5)


@njit(cache=True, inline="always", error_model="numpy")
def _gap(a: np.ndarray, b: np.ndarray) -> float:  # pragma: no cover - compiled
    """Max-norm of a - b with every difference wrapped to [-π, π)."""
    g = 0.0
    for m in range(7):
        d = abs(adiff(a[m], b[m]))
        if d > g:
            g = d
    return g


@njit(cache=True, error_model="numpy")
def _newton(frames: np.ndarray, target: np.ndarray, q: np.ndarray, tol: float, iters: int,
            rot: np.ndarray, pos: np.ndarray, jac: np.ndarray, ws: np.ndarray, a: np.ndarray,
            err: np.ndarray, dq: np.ndarray) -> bool:  # pragma: no cover - compiled
    """Minimum-norm Newton q ← q + J⁺ e in place until max|e| ≤ tol; jac is then J(q)."""
    for _ in range(iters):
        fk_jacobian(frames, q, rot, pos, jac, ws)
        if pose_error(rot, pos, target, err) <= tol:
            return True
        if not damped_step(jac, err, 0.0, a, dq):
            return False
        for k in range(7):
            q[k] += dq[k]
    fk_jacobian(frames, q, rot, pos, jac, ws)
    return pose_error(rot, pos, target, err) <= tol


@njit(cache=True, error_model="numpy")
def dls_ik(frames: np.ndarray, target: np.ndarray, q: np.ndarray, params: np.ndarray,
           rot: np.ndarray, pos: np.ndarray, jac: np.ndarray, ws: np.ndarray, a: np.ndarray,
           err: np.ndarray, dq: np.ndarray) -> bool:  # pragma: no cover - compiled
    """Damped least-squares IK from q (7,) in place, then Newton to params[P_TOL]; True where
    q reaches the target pose.

    Levenberg–Marquardt damping: a step (clamped to 0.5 rad max-norm) that lowers |e| is
    taken and the damping halved (down to 1e-4 λ), else the damping is quadrupled; a start
    still farther than 1e-2 from the pose after 40 iterations is given up (a local minimum).
    """
    lam0 = params[P_DAMPING]
    lam = lam0
    q_try, e_try = np.empty(7), np.empty(6)
    fk_jacobian(frames, q, rot, pos, jac, ws)
    e_inf = pose_error(rot, pos, target, err)
    e2 = 0.0
    for k in range(6):
        e2 += err[k] * err[k]
    for it in range(int(params[P_DLS_ITERS])):
        if e_inf <= 1e-6:
            return _newton(frames, target, q, params[P_TOL], 8, rot, pos, jac, ws, a, err, dq)
        if it >= 40 and e_inf > 1e-2:  # stalled far from the pose: a local minimum
            return False
        if not damped_step(jac, err, lam, a, dq):
            return False
        big = 0.0
        for k in range(7):
            big = max(big, abs(dq[k]))
        scale = 0.5 / big if big > 0.5 else 1.0
        for k in range(7):
            q_try[k] = q[k] + scale * dq[k]
        fk_jacobian(frames, q_try, rot, pos, jac, ws)
        t_inf = pose_error(rot, pos, target, e_try)
        t2 = 0.0
        for k in range(6):
            t2 += e_try[k] * e_try[k]
        if t2 < e2:  # accept; jac is J(q_try)
            q[:] = q_try
            err[:] = e_try
            e2, e_inf = t2, t_inf
            lam = max(0.5 * lam, 1e-4 * lam0)
        else:
            lam *= 4.0
            if lam > 1e3 * lam0:
                return False
            fk_jacobian(frames, q, rot, pos, jac, ws)
    return False


@njit(cache=True, error_model="numpy")
def _near(sq: np.ndarray, n: int, q: np.ndarray, tol: float) -> bool:  # pragma: no cover
    """True where one of the samples sq[:n] lies within tol of q (max-norm, mod 2π)."""
    for i in range(n):
        ok = True
        for m in range(7):
            if abs(adiff(sq[i, m], q[m])) > tol:
                ok = False
                break
        if ok:
            return True
    return False


@njit(cache=True, error_model="numpy")
def _unit_tangent(jac: np.ndarray, t: np.ndarray, a: np.ndarray, x: np.ndarray,
                  zero6: np.ndarray) -> float:  # pragma: no cover - compiled
    """Unit null vector x of J with t·x > 0, from [J; tᵀ] x = [0; 1]; returns det([J; tᵀ])."""
    det = bordered_solve(jac, t, zero6, 1.0, a, x)
    if det == 0.0:
        return 0.0
    s = 0.0
    for k in range(7):
        s += x[k] * x[k]
    s = 1.0 / math.sqrt(s)
    for k in range(7):
        x[k] *= s
    return det


@njit(cache=True, error_model="numpy")
def _grow(sq: np.ndarray, need: int) -> np.ndarray:  # pragma: no cover - compiled
    out = np.empty((max(2 * sq.shape[0], need), 7))
    out[:sq.shape[0]] = sq
    return out


@njit(cache=True, error_model="numpy")
def trace_curve(frames: np.ndarray, target: np.ndarray, q0: np.ndarray, max_gap: float,
                params: np.ndarray, sq: np.ndarray, n: int, spawn: np.ndarray, n_spawn: int
                ) -> tuple[np.ndarray, int, bool, int, int]:  # pragma: no cover - compiled
    """Trace the curve through q0 (on the manifold) until it returns to q0.

    Appends the samples to sq[n:] (grown as needed; consecutive ones, and the last and the
    first of a closed curve, ≤ max_gap apart in max-norm) and the configurations next to any
    branch point crossed to spawn[n_spawn:] (at most spawn.shape[0]).

    Returns (sq, new n, closed, new n_spawn, branch points crossed).
    """
    tol, cos_turn = params[P_TOL], params[P_COS_TURN]
    max_steps = int(params[P_MAX_STEPS])
    rot, pos = np.empty((3, 3)), np.empty(3)
    jac, ws, a = np.empty((6, 7)), np.empty((7, 6)), np.empty((7, 8))
    err, dq, zero6 = np.empty(6), np.empty(7), np.zeros(6)
    t, t_new, t0, qc, qp, start = (np.empty(7), np.empty(7), np.empty(7), np.empty(7),
                                   np.empty(7), np.empty(7))
    qc[:] = q0
    start[:] = q0
    fk_jacobian(frames, qc, rot, pos, jac, ws)
    # Initial direction: the border e_k giving the best-conditioned bordered system.
    best = 0.0
    for k in range(7):
        for j in range(7):
            t_new[j] = 0.0
        t_new[k] = 1.0
        det = bordered_solve(jac, t_new, zero6, 1.0, a, dq)
        if abs(det) > best:
            best = abs(det)
            t[:] = t_new
    det_c = _unit_tangent(jac, t, a, t_new, zero6)
    if det_c == 0.0:  # J rank-deficient at q0: leave it to other seeds
        return sq, n, False, n_spawn, 0
    t[:] = t_new
    det_c = _unit_tangent(jac, t, a, t_new, zero6)
    t0[:] = t
    h_max = 0.95 * max_gap
    h_min = 1e-6 * max_gap
    h = h_max
    if n + 1 > sq.shape[0]:
        sq = _grow(sq, n + 1)
    sq[n] = qc
    n += 1
    count = 1
    closed = False
    branch_points = 0
    for _ in range(max_steps):
        if count >= 3 and _gap(qc, start) <= max_gap:  # closure: start ahead, same direction
            ahead, align = 0.0, 0.0
            for k in range(7):
                ahead += adiff(start[k], qc[k]) * t[k]
                align += t[k] * t0[k]
            if ahead > 0.0 and align > 0.5:
                closed = True
                break
        tinf = 0.0
        for k in range(7):
            tinf = max(tinf, abs(t[k]))
        accepted = False
        first_try = True
        while not accepted:
            for k in range(7):
                qp[k] = qc[k] + h * t[k] / tinf
            ok = False
            iters = 0
            for it in range(8):  # corrector on the hyperplane t·(q - q_pred) = 0
                iters = it
                fk_jacobian(frames, qp, rot, pos, jac, ws)
                if pose_error(rot, pos, target, err) <= tol:
                    ok = True
                    break
                if bordered_solve(jac, t, err, 0.0, a, dq) == 0.0:
                    break
                big = 0.0
                for k in range(7):
                    qp[k] += dq[k]
                    big = max(big, abs(dq[k]))
                if big > h:  # the correction runs away: step too long
                    break
            if ok:
                det_n = _unit_tangent(jac, t, a, t_new, zero6)
                turn = 0.0
                for k in range(7):
                    turn += t[k] * t_new[k]
                if det_n != 0.0 and _gap(qp, qc) <= max_gap and turn >= cos_turn:
                    accepted = True
                    break
            first_try = False
            h *= 0.5
            if h < h_min:
                break
        if not accepted:
            break
        if (det_n > 0.0) != (det_c > 0.0):  # the null vector flipped: a branch point between
            branch_points += 1
            if n_spawn + 2 <= spawn.shape[0]:
                _spawn_other(frames, qc, qp, t, max_gap, spawn, n_spawn)
                n_spawn += 2
        if n + 1 > sq.shape[0]:
            sq = _grow(sq, n + 1)
        sq[n] = qp
        n += 1
        count += 1
        qc[:] = qp
        t[:] = t_new
        det_c = det_n
        if first_try and iters <= 2:
            h = min(2.0 * h, h_max)
    return sq, n, closed, n_spawn, branch_points


@njit(cache=True, error_model="numpy")
def _spawn_other(frames: np.ndarray, qa: np.ndarray, qb: np.ndarray, t: np.ndarray,
                 max_gap: float, spawn: np.ndarray, at: int) -> None:  # pragma: no cover
    """Two starting points ±2·max_gap off the branch point between qa and qb, along the null
    direction of J there that is orthogonal to the traced tangent t (the other curve)."""
    rot, pos, jac, ws = np.empty((3, 3)), np.empty(3), np.empty((6, 7)), np.empty((7, 6))
    mid = 0.5 * (qa + qb)
    fk_jacobian(frames, mid, rot, pos, jac, ws)
    _, _, vh = np.linalg.svd(jac)
    best, w = -1.0, np.zeros(7)
    for r in (5, 6):
        v = vh[r].copy()
        v -= np.dot(v, t) * t
        nv = math.sqrt(np.dot(v, v))
        if nv > best:
            best, w = nv, v / max(nv, 1e-300)
    spawn[at] = mid + 2.0 * max_gap * w
    spawn[at + 1] = mid - 2.0 * max_gap * w
