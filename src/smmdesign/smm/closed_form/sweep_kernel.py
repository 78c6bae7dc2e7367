"""Compiled (numba) adaptive sweep: sweep.breadth_first_sweep for all targets in one kernel.

Per target: the q7 grid, the island search (golden section on a branch's existence margin),
then depth-first bisection of every interval with the split test of sweep.py. Each interval is
split exactly when the breadth-first numpy reference splits it, so both give the same samples;
tests hold them equal.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.angles import gap_at
from smmdesign.smm.closed_form.ik_kernel import _ik_row, _ik_row_inline

_RATIO = (math.sqrt(5.0) - 1.0) / 2.0
_GOLDEN_STEPS = 40  # as sweep._island_q7
_TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always", error_model="numpy")
def _end_gap(q: np.ndarray, v: np.ndarray, i: int, b: int) -> float:  # pragma: no cover
    """Distance of sample i, branch b to the nearer valid fold partner (sweep._fold_gap)."""
    best = math.inf
    for flip in (4, 2):
        p = b ^ flip
        if v[i, p]:
            g = gap_at(q, i, b, i, p)
            if g < best:
                best = g
    return best


@njit(cache=True, inline="always", error_model="numpy")
def _split(q: np.ndarray, v: np.ndarray, i: int, j: int,
           max_gap: float) -> bool:  # pragma: no cover - compiled
    """sweep._split_needed for the interval between samples i and j."""
    for b in range(8):
        if v[i, b] and v[j, b]:
            if gap_at(q, i, b, j, b) > max_gap:
                return True
        elif v[i, b]:
            if _end_gap(q, v, i, b) > max_gap:
                return True
        elif v[j, b]:
            if _end_gap(q, v, j, b) > max_gap:
                return True
    return False


@njit(cache=True, error_model="numpy")
def _grow(q7: np.ndarray, q: np.ndarray, v: np.ndarray, need: int
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    cap = max(2 * q7.shape[0], need)
    q7n, qn, vn = np.empty(cap), np.empty((cap, 8, 7)), np.empty((cap, 8), dtype=np.bool_)
    n = q7.shape[0]
    q7n[:n], qn[:n], vn[:n] = q7, q, v
    return q7n, qn, vn


@njit(cache=True, error_model="numpy")
def _sweep_into(fl: np.ndarray, grid: np.ndarray, max_gap: float, min_width: float,
                consts: np.ndarray, g_q: np.ndarray, g_m: np.ndarray, cand_x: np.ndarray,
                l_q7: np.ndarray, l_q: np.ndarray, l_v: np.ndarray, st_l: np.ndarray,
                st_r: np.ndarray, st_w: np.ndarray, st_d: np.ndarray
                ) -> int:  # pragma: no cover - compiled
    """The sweep of one flange pose fl into the local store (l_q7, l_q, l_v), in creation
    order: the number of samples, or -1 where the store is too small (the store is never
    replaced here: an array variable reassigned in a loop costs atomic reference counts in
    it). g_q, g_m, cand_x: scratch of the grid's size; st_*: the bisection stack
    (max_levels + 2)."""
    n0 = grid.shape[0]
    max_levels = st_l.shape[0] - 2
    step = grid[1] - grid[0]
    row_q, row_m = np.empty((1, 8, 7)), np.empty((1, 8))
    for k in range(n0):
        _ik_row_inline(fl, grid[k], g_q, k, g_m, k, consts, -1)
    # Islands: branch pieces shorter than the grid step (sweep._island_q7).
    n_cand = 0
    for k in range(n0):
        kp, kn = (k - 1) % n0, (k + 1) % n0
        for b in range(8):
            mg, prev, nxt = g_m[k, b], g_m[kp, b], g_m[kn, b]
            curv = prev - 2 * mg + nxt
            predicted = mg - (nxt - prev) ** 2 / (8 * curv)
            if not (mg > 0 and math.isfinite(mg) and mg <= prev and mg <= nxt
                    and (mg < 1e-2 or (curv > 0 and predicted <= 0))):
                continue
            lo, hi = grid[k] - step, grid[k] + step
            c, d = hi - _RATIO * (hi - lo), lo + _RATIO * (hi - lo)
            _ik_row(fl, c, row_q, 0, row_m, 0, consts, b)
            fc = row_m[0, b]
            _ik_row(fl, d, row_q, 0, row_m, 0, consts, b)
            fd = row_m[0, b]
            best_x, best_f = (c, fc) if fc < fd else (d, fd)
            for _ in range(_GOLDEN_STEPS):
                left = fc < fd  # minimum lies in [lo, d]
                if left:
                    hi = d
                    new_c, new_d = hi - _RATIO * (hi - lo), c
                    x_new = new_c
                else:
                    lo = c
                    new_c, new_d = d, lo + _RATIO * (hi - lo)
                    x_new = new_d
                _ik_row(fl, x_new, row_q, 0, row_m, 0, consts, b)
                fx = row_m[0, b]
                if left:
                    fc, fd = fx, fc
                else:
                    fc, fd = fd, fx
                c, d = new_c, new_d
                if fx < best_f:
                    best_x, best_f = x_new, fx
            if best_f <= 0.0:
                cand_x[n_cand] = (best_x + math.pi) % _TWO_PI - math.pi
                n_cand += 1
    islands = np.unique(cand_x[:n_cand])
    # Grid and islands merged in q7 order (grid first on ties), as the stable lexsort.
    s = n0 + islands.shape[0]
    if s > l_q7.shape[0]:
        return -1
    gi, ii = 0, 0
    for n in range(s):
        if ii >= islands.shape[0] or (gi < n0 and grid[gi] <= islands[ii]):
            l_q7[n] = grid[gi]
            for b in range(8):
                for j in range(7):
                    l_q[n, b, j] = g_q[gi, b, j]
            for b in range(8):
                l_v[n, b] = g_m[gi, b] <= 0.0
            gi += 1
        else:
            l_q7[n] = islands[ii]
            _ik_row(fl, islands[ii], l_q, n, row_m, 0, consts, -1)
            for b in range(8):
                l_v[n, b] = row_m[0, b] <= 0.0
            ii += 1
    # Depth-first bisection of each interval (the last one wraps around).
    n_loc = s
    for i in range(s):
        j = i + 1 if i + 1 < s else 0
        width = (l_q7[j] - l_q7[i]) % _TWO_PI
        if width == 0.0:
            width = _TWO_PI
        st_l[0], st_r[0], st_w[0], st_d[0] = i, j, width, 0
        top = 1
        while top > 0:
            top -= 1
            a, bb, w, dep = st_l[top], st_r[top], st_w[top], st_d[top]
            if dep >= max_levels or not w > min_width:
                continue
            if not _split(l_q, l_v, a, bb, max_gap):
                continue
            w = w / 2
            mid = l_q7[a] + w
            if mid >= math.pi:
                mid -= _TWO_PI
            if n_loc + 1 > l_q7.shape[0]:
                return -1
            l_q7[n_loc] = mid
            _ik_row_inline(fl, mid, l_q, n_loc, row_m, 0, consts, -1)
            for b in range(8):
                l_v[n_loc, b] = row_m[0, b] <= 0.0
            st_l[top], st_r[top], st_w[top], st_d[top] = n_loc, bb, w, dep + 1
            st_l[top + 1], st_r[top + 1], st_w[top + 1], st_d[top + 1] = a, n_loc, w, dep + 1
            top += 2
            n_loc += 1
    return n_loc


@njit(cache=True, error_model="numpy")
def _sweep_target(fl: np.ndarray, grid: np.ndarray, max_gap: float, min_width: float,
                  consts: np.ndarray, g_q: np.ndarray, g_m: np.ndarray, cand_x: np.ndarray,
                  l_q7: np.ndarray, l_q: np.ndarray, l_v: np.ndarray, st_l: np.ndarray,
                  st_r: np.ndarray, st_w: np.ndarray, st_d: np.ndarray
                  ) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover
    """_sweep_into with the store (l_q7, l_q, l_v) doubled until the target's samples fit
    (the target swept again, the same samples): (n, l_q7, l_q, l_v)."""
    while True:
        n = _sweep_into(fl, grid, max_gap, min_width, consts, g_q, g_m, cand_x, l_q7, l_q, l_v,
                        st_l, st_r, st_w, st_d)
        if n >= 0:
            return n, l_q7, l_q, l_v
        cap = 2 * l_q7.shape[0]
        l_q7, l_q, l_v = np.empty(cap), np.empty((cap, 8, 7)), np.empty((cap, 8), np.bool_)


@njit(cache=True, error_model="numpy")
def sweep_kernel(flange: np.ndarray, grid: np.ndarray, max_gap: float, min_width: float,
                 max_levels: int, consts: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                               np.ndarray, np.ndarray
                                                               ]:  # pragma: no cover - compiled
    """(tid, q7, q (S, 8, 7), valid (S, 8)) of all targets, sorted by (tid, q7)."""
    m, n0 = flange.shape[0], grid.shape[0]
    g_q, g_m = np.empty((n0, 8, 7)), np.empty((n0, 8))
    cand_x = np.empty(8 * n0)
    # Local (one target) sample store, in creation order.
    l_q7, l_q, l_v = np.empty(4 * n0), np.empty((4 * n0, 8, 7)), np.empty((4 * n0, 8), np.bool_)
    # Output store.
    cap = 2 * n0 * m
    o_tid = np.empty(cap, dtype=np.int64)
    o_q7, o_q, o_v = np.empty(cap), np.empty((cap, 8, 7)), np.empty((cap, 8), np.bool_)
    n_out = 0
    st_l = np.empty(max_levels + 2, dtype=np.int64)
    st_r = np.empty(max_levels + 2, dtype=np.int64)
    st_w = np.empty(max_levels + 2)
    st_d = np.empty(max_levels + 2, dtype=np.int64)
    for t in range(m):
        n_loc, l_q7, l_q, l_v = _sweep_target(flange[t], grid, max_gap, min_width, consts,
                                              g_q, g_m, cand_x, l_q7, l_q, l_v, st_l, st_r,
                                              st_w, st_d)
        order = np.argsort(l_q7[:n_loc], kind="mergesort")
        if n_out + n_loc > o_q7.shape[0]:
            need = n_out + n_loc
            o_q7, o_q, o_v = _grow(o_q7[:n_out], o_q[:n_out], o_v[:n_out],
                                   max(need, 2 * o_q7.shape[0]))
            o_tid2 = np.empty(o_q7.shape[0], dtype=np.int64)
            o_tid2[:n_out] = o_tid[:n_out]
            o_tid = o_tid2
        for n in range(n_loc):
            src = order[n]
            o_tid[n_out + n] = t
            o_q7[n_out + n] = l_q7[src]
            o_q[n_out + n] = l_q[src]
            o_v[n_out + n] = l_v[src]
        n_out += n_loc
    return o_tid[:n_out], o_q7[:n_out], o_q[:n_out], o_v[:n_out]
