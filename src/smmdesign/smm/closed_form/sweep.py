"""Generate: the adaptive q7 sweep of the closed form over many targets.

An interval of q7 is bisected while two consecutive samples of a branch are farther apart than
`max_gap` (max-norm over joints), or, where a branch ends at a fold, while the branch is farther
than that from the branch it meets; branch pieces shorter than the grid step are found by a 1-D
search on the branch's existence margin.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from smmdesign.smm.angles import angle_diff
from smmdesign.smm.closed_form.ik import N_BRANCHES, ArmGeometry

MAX_DEPTH = 30  # bisection levels below the grid step
# The closed form of one backend: (geometry, flange (n, 4, 4), q7 (n,) [rad]) -> q (n, 8, 7)
# [rad] and margin (n, 8) (<= 0 where the branch exists).
IkMargin = Callable[[ArmGeometry, np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


def _ik(ik_margin: IkMargin, geom: ArmGeometry, flange: np.ndarray, q7: np.ndarray
        ) -> tuple[np.ndarray, np.ndarray]:
    q, margin = ik_margin(geom, flange, q7)
    return q, margin <= 0.0


_FLIP_S4, _FLIP_S6 = 4, 2  # branch index bits: b = 4*s4 + 2*s6 + s2


def _gap(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    return np.abs(angle_diff(qa, qb)).max(axis=-1)


def _fold_gap(q: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Per (sample, branch): distance to the nearer valid fold partner (flip s4 or s6), (n, 8)."""
    branches = np.arange(N_BRANCHES)
    out = np.full(valid.shape, np.inf)
    for flip in (_FLIP_S4, _FLIP_S6):
        partner = branches ^ flip
        g = np.where(valid[:, partner], _gap(q, q[:, partner]), np.inf)
        out = np.minimum(out, g)
    return out


def _split_needed(qa: np.ndarray, va: np.ndarray, qb: np.ndarray, vb: np.ndarray,
                  max_gap: float) -> np.ndarray:
    both = va & vb
    steep = both & (_gap(qa, qb) > max_gap)
    end_a = va & ~vb & (_fold_gap(qa, va) > max_gap)
    end_b = vb & ~va & (_fold_gap(qb, vb) > max_gap)
    return (steep | end_a | end_b).any(axis=1)


def _island_q7(ik_margin: IkMargin, geom: ArmGeometry, flange: np.ndarray, grid: np.ndarray,
               margin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Find branch pieces shorter than the grid step: where a branch's existence margin has a
    small local minimum between grid points, minimise it (golden section); return (tid, q7)
    of the minima that lie inside the branch (margin <= 0)."""
    m, n0, _ = margin.shape
    prev, nxt = np.roll(margin, 1, axis=1), np.roll(margin, -1, axis=1)
    curv = prev - 2 * margin + nxt
    with np.errstate(invalid="ignore", divide="ignore"):
        predicted = margin - (nxt - prev) ** 2 / (8 * curv)
    cand = ((margin > 0) & np.isfinite(margin) & (margin <= prev) & (margin <= nxt)
            & ((margin < 1e-2) | ((curv > 0) & (predicted <= 0))))
    t, k, b = np.nonzero(cand)
    if t.size == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0)
    h = grid[1] - grid[0]
    lo, hi = grid[k] - h, grid[k] + h
    ratio = (np.sqrt(5.0) - 1) / 2
    rows = np.arange(t.size)

    def f(x: np.ndarray) -> np.ndarray:
        return ik_margin(geom, flange[t], x)[1][rows, b]

    c, d = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
    fc, fd = f(c), f(d)
    best_x, best_f = np.where(fc < fd, c, d), np.minimum(fc, fd)
    for _ in range(40):
        left = fc < fd  # minimum lies in [lo, d]
        lo, hi = np.where(left, lo, c), np.where(left, d, hi)
        new_c = np.where(left, hi - ratio * (hi - lo), d)
        new_d = np.where(left, c, lo + ratio * (hi - lo))
        x_new = np.where(left, new_c, new_d)
        fx = f(x_new)
        fc, fd = np.where(left, fx, fd), np.where(left, fc, fx)
        c, d = new_c, new_d
        better = fx < best_f
        best_x, best_f = np.where(better, x_new, best_x), np.where(better, fx, best_f)
    inside = best_f <= 0.0
    x = best_x
    x = np.mod(x[inside] + np.pi, 2 * np.pi) - np.pi
    found = np.unique(np.stack([t[inside].astype(float), x], axis=1), axis=0)
    return found[:, 0].astype(np.int64), found[:, 1]


class _Samples:
    """Growable sample store (amortised doubling) with views of the filled part."""

    def __init__(self, tid: np.ndarray, q7: np.ndarray, q: np.ndarray, valid: np.ndarray) -> None:
        self._n = tid.shape[0]
        cap = max(2 * self._n, 16)
        self._tid = np.empty(cap, dtype=tid.dtype)
        self._q7 = np.empty(cap)
        self._q = np.empty((cap,) + q.shape[1:])
        self._v = np.empty((cap,) + valid.shape[1:], dtype=bool)
        self._put(0, tid, q7, q, valid)

    def _put(self, at: int, tid: np.ndarray, q7: np.ndarray, q: np.ndarray,
             valid: np.ndarray) -> None:
        end = at + tid.shape[0]
        self._tid[at:end], self._q7[at:end], self._q[at:end], self._v[at:end] = tid, q7, q, valid

    def append(self, tid: np.ndarray, q7: np.ndarray, q: np.ndarray, valid: np.ndarray
               ) -> np.ndarray:
        """Append samples; return their indices."""
        start, need = self._n, self._n + tid.shape[0]
        if need > self._tid.shape[0]:
            cap = 2 * need
            self._tid = np.resize(self._tid, cap)
            self._q7 = np.resize(self._q7, cap)
            self._q = np.resize(self._q, (cap,) + self._q.shape[1:])
            self._v = np.resize(self._v, (cap,) + self._v.shape[1:])
        self._put(start, tid, q7, q, valid)
        self._n = need
        return np.arange(start, need)

    @property
    def tid(self) -> np.ndarray:
        return self._tid[:self._n]

    @property
    def q7(self) -> np.ndarray:
        return self._q7[:self._n]

    @property
    def q(self) -> np.ndarray:
        return self._q[:self._n]

    @property
    def valid(self) -> np.ndarray:
        return self._v[:self._n]


def q7_grid(step_deg: float) -> tuple[np.ndarray, float]:
    """The initial q7 grid [rad] of step ~step_deg [deg] on [-π, π) (at least 4 points), and
    the narrowest interval [rad] bisection may produce (MAX_DEPTH levels below the step)."""
    n0 = max(4, int(round(360.0 / step_deg)))
    grid = -np.pi + 2 * np.pi * np.arange(n0) / n0
    return grid, 2 * np.pi / n0 / 2.0**MAX_DEPTH


def breadth_first_sweep(geom: ArmGeometry, flange: np.ndarray, step_deg: float, max_gap: float,
                        ik_margin: IkMargin
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Adaptive q7 sweep over all targets: (tid, q7, q (S,8,7), valid (S,8)) in (tid, q7) order.

    The array-at-a-time reference: every interval of a round is tested and split at once, the
    IK by `ik_margin` (the numpy closed form or its compiled twin). The compiled sweep
    (sweep_kernel.py) splits the same intervals depth first.
    """
    m = flange.shape[0]
    grid, min_width = q7_grid(step_deg)
    n0 = grid.shape[0]
    tid = np.repeat(np.arange(m), n0)
    q7 = np.tile(grid, m)
    q, margin = ik_margin(geom, flange[tid], q7)
    it, iq7 = _island_q7(ik_margin, geom, flange, grid, margin.reshape(m, n0, N_BRANCHES))
    valid = margin <= 0.0
    if it.size:
        iq, iv = _ik(ik_margin, geom, flange[it], iq7)
        tid, q7 = np.r_[tid, it], np.r_[q7, iq7]
        q, valid = np.concatenate([q, iq]), np.concatenate([valid, iv])
        order = np.lexsort((q7, tid))
        tid, q7, q, valid = tid[order], q7[order], q[order], valid[order]
    # Intervals (left, right) as sample indices; the last one of each target wraps around.
    s = tid.shape[0]
    left = np.arange(s)
    right = left + 1
    last = np.r_[tid[1:] != tid[:-1], True]
    first = np.flatnonzero(np.r_[True, tid[1:] != tid[:-1]])
    right[last] = first
    width = np.mod(q7[right] - q7[left], 2 * np.pi)
    width[width == 0] = 2 * np.pi  # a target with a single sample
    buf = _Samples(tid, q7, q, valid)
    for _ in range(MAX_DEPTH + 8):
        split = _split_needed(buf.q[left], buf.valid[left], buf.q[right], buf.valid[right],
                              max_gap)
        split &= width > min_width
        if not split.any():
            break
        left, right, width = left[split], right[split], width[split] / 2
        mid_q7 = buf.q7[left] + width
        mid_q7 = np.where(mid_q7 >= np.pi, mid_q7 - 2 * np.pi, mid_q7)
        mid_tid = buf.tid[left]
        mq, mv = _ik(ik_margin, geom, flange[mid_tid], mid_q7)
        mid = buf.append(mid_tid, mid_q7, mq, mv)
        left, right = np.concatenate([left, mid]), np.concatenate([mid, right])
        width = np.concatenate([width, width])
    all_tid, all_q7, all_q, all_v = buf.tid, buf.q7, buf.q, buf.valid
    order = np.lexsort((all_q7, all_tid))
    return all_tid[order], all_q7[order], all_q[order], all_v[order]
