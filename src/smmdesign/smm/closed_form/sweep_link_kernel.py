"""Compiled (numba) sweep and linking of each target in turn: sweep_kernel followed by
link_kernel, the same samples, curves, components and weights bit for bit, without the sweep's
output store of all targets (8 branches × 7 joints per sample, hundreds of MB on a thousand
targets, written once and read once): each target's samples stay in a local store that the
linking reads while it is in cache.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from smmdesign.smm.closed_form.link_kernel import edge_kernel, link_outputs, thin_kernel
from smmdesign.smm.closed_form.sweep_kernel import _sweep_target


@njit(cache=True, error_model="numpy")
def _grow_out(out_q: np.ndarray, out_t: np.ndarray, out_b: np.ndarray, out_c: np.ndarray,
              out_w: np.ndarray, n: int, need: int
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                         np.ndarray]:  # pragma: no cover - compiled
    """The outputs with room for `need` nodes, the first n kept."""
    cap = need
    q2, t2, b2 = np.empty((cap, 7)), np.empty(cap, np.int64), np.empty(cap, np.int64)
    c2, w2 = np.empty(cap, np.int64), np.empty(cap)
    q2[:n], t2[:n], b2[:n], c2[:n], w2[:n] = (out_q[:n], out_t[:n], out_b[:n], out_c[:n],
                                              out_w[:n])
    return q2, t2, b2, c2, w2


@njit(cache=True, error_model="numpy")
def sweep_link_kernel(flange: np.ndarray, grid: np.ndarray, max_gap: float, min_width: float,
                      max_levels: int, consts: np.ndarray, out_q: np.ndarray, out_t: np.ndarray,
                      out_b: np.ndarray, out_c: np.ndarray, out_w: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                 int]:  # pragma: no cover - compiled
    """link_kernel(*sweep_kernel(...)) with the q7 column dropped: for the kept nodes ordered
    by (target, branch, q7), q (K, 7), target, branch, component and arc weight, in the
    caller's arrays out_* (any length: numpy's allocation comes in huge pages where the system
    allows, numba's in 4 kB pages, a page fault each) or, where they are too short, in larger
    ones; returns the arrays and K."""
    m, n0 = flange.shape[0], grid.shape[0]
    g_q, g_m = np.empty((n0, 8, 7)), np.empty((n0, 8))
    cand_x = np.empty(8 * n0)
    l_q7, l_q, l_v = np.empty(4 * n0), np.empty((4 * n0, 8, 7)), np.empty((4 * n0, 8), np.bool_)
    st_l = np.empty(max_levels + 2, dtype=np.int64)
    st_r = np.empty(max_levels + 2, dtype=np.int64)
    st_w = np.empty(max_levels + 2)
    st_d = np.empty(max_levels + 2, dtype=np.int64)
    # The target's samples in q7 order, and the linking's work space (grown with them).
    s_q, s_v = np.empty((4 * n0, 8, 7)), np.empty((4 * n0, 8), np.bool_)
    linked = np.empty(4 * n0 * 8, dtype=np.bool_)
    kept = np.empty(4 * n0 * 8, dtype=np.int64)
    length = np.empty(4 * n0 * 8)
    scratch = np.empty((2, 4 * n0 * 8))
    labels = np.empty((4, 4 * n0 * 8), dtype=np.int64)
    # Outputs grown from the mean of the targets so far when short.
    n_out = 0
    for t in range(m):
        n_loc, l_q7, l_q, l_v = _sweep_target(flange[t], grid, max_gap, min_width, consts,
                                              g_q, g_m, cand_x, l_q7, l_q, l_v, st_l, st_r,
                                              st_w, st_d)
        order = np.argsort(l_q7[:n_loc], kind="mergesort")
        if n_loc > s_q.shape[0]:
            s_q, s_v = np.empty((l_q.shape[0], 8, 7)), np.empty((l_q.shape[0], 8), np.bool_)
            size = l_q.shape[0] * 8
            linked, kept, length = (np.empty(size, np.bool_), np.empty(size, np.int64),
                                    np.empty(size))
            scratch, labels = np.empty((2, size)), np.empty((4, size), np.int64)
        for n in range(n_loc):  # by element: a row view costs atomic reference counts
            src = order[n]
            for b in range(8):
                s_v[n, b] = l_v[src, b]
                for j in range(7):
                    s_q[n, b, j] = l_q[src, b, j]
        # link_kernel's two passes on this target alone (its samples 0..n_loc-1).
        n_kept = 0
        edge_kernel(s_q, s_v, 0, n_loc, max_gap, linked)
        for b in range(8):
            n_kept = thin_kernel(s_q, s_v, 0, n_loc, b, max_gap, linked, kept, length, n_kept)
        if n_out + n_kept > out_q.shape[0]:  # room for the rest at the mean so far, + 1/8
            need = n_out + n_kept
            rest = (need * (m - t - 1)) // (t + 1)
            out_q, out_t, out_b, out_c, out_w = _grow_out(out_q, out_t, out_b, out_c, out_w,
                                                          n_out, need + rest + rest // 8)
        link_outputs(s_q, 0, t, kept, length, 0, n_kept, max_gap, n_loc * 8, scratch, labels,
                     n_out, out_q, out_t, out_b, out_c, out_w)
        n_out += n_kept
    return out_q, out_t, out_b, out_c, out_w, n_out
