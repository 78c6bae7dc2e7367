"""Compiled (numba) curve linking of the sampled manifold: consecutive samples of a branch,
greedy thinning to the max_gap spacing, fold joins of curve ends, arc weights and connected
components (union-find), in the output order of compute_smm_batch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.kernels import _adiff, _gap


@njit(cache=True, error_model="numpy")
def edge_kernel(q: np.ndarray, v: np.ndarray, nxt: np.ndarray, max_gap: float
                ) -> np.ndarray:  # pragma: no cover - compiled
    """Consecutive samples of each branch within max_gap (max-norm): linked (s, 8)."""
    s = q.shape[0]
    linked = np.zeros((s, 8), dtype=np.bool_)
    for k in range(s):
        j = nxt[k]
        if j == k:
            continue
        for b in range(8):
            if v[k, b] and v[j, b]:
                linked[k, b] = _gap(q[k, b], q[j, b]) <= max_gap
    return linked


@njit(cache=True, error_model="numpy")
def nearest_end_kernel(end_tid: np.ndarray, end_q: np.ndarray, max_gap: float
                       ) -> np.ndarray:  # pragma: no cover - compiled
    """For ends sorted by target: index of the nearest other end of the same target within
    max_gap (max-norm, angles mod 2π), or -1."""
    e = end_tid.shape[0]
    out = np.full(e, -1, dtype=np.int64)
    start = 0
    while start < e:
        stop = start
        while stop < e and end_tid[stop] == end_tid[start]:
            stop += 1
        for i in range(start, stop):
            best = math.inf
            for j in range(start, stop):
                if i != j:
                    g = _gap(end_q[i], end_q[j])
                    if g < best:
                        best = g
                        if g <= max_gap:
                            out[i] = j
            if best > max_gap:
                out[i] = -1
        start = stop
    return out


@njit(cache=True, inline="always", error_model="numpy")
def _dist(q: np.ndarray, i: int, j: int, b: int) -> float:
    acc = 0.0
    for m in range(7):
        dlt = _adiff(q[j, b, m], q[i, b, m])
        acc += dlt * dlt
    return math.sqrt(acc)


@njit(cache=True, error_model="numpy")
def thin_kernel(q: np.ndarray, valid: np.ndarray, nxt: np.ndarray, prv: np.ndarray,
                linked: np.ndarray, max_gap: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray
                           ]:  # pragma: no cover - compiled
    """Walk each branch curve (chains of linked consecutive samples, open or closed) and keep
    only the samples needed to bound the spacing of kept samples by max_gap (greedy).

    Returns keep (s, 8) and the edges between consecutive kept samples: (sample_a, sample_b,
    branch, Euclidean length).
    """
    s = q.shape[0]
    keep = np.zeros((s, 8), dtype=np.bool_)
    visited = np.zeros((s, 8), dtype=np.bool_)
    cap = s * 8 + 1
    ea = np.empty(cap, dtype=np.int64)
    eb = np.empty(cap, dtype=np.int64)
    ebr = np.empty(cap, dtype=np.int64)
    el = np.empty(cap)
    ne = 0
    for pass_ in range(2):  # 0: open chains from their start, 1: closed loops
        for b in range(8):
            for k in range(s):
                if not valid[k, b] or visited[k, b]:
                    continue
                if pass_ == 0 and prv[k] != k and linked[prv[k], b]:
                    continue
                start = k
                visited[k, b] = True
                keep[k, b] = True
                last = k
                cur = k
                while linked[cur, b]:
                    nx = nxt[cur]
                    if nx == start:
                        ea[ne], eb[ne], ebr[ne], el[ne] = last, start, b, _dist(q, last, start, b)
                        ne += 1
                        break
                    visited[nx, b] = True
                    drop = False
                    if linked[nx, b]:
                        succ = nxt[nx]
                        drop = _gap(q[last, b], q[succ, b]) <= max_gap
                    if not drop:
                        keep[nx, b] = True
                        ea[ne], eb[ne], ebr[ne], el[ne] = last, nx, b, _dist(q, last, nx, b)
                        ne += 1
                        last = nx
                    cur = nx
    return keep, ea[:ne], eb[:ne], ebr[:ne], el[:ne]


@njit(cache=True, error_model="numpy")
def _root(parent: np.ndarray, i: int) -> int:  # pragma: no cover - compiled
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True, error_model="numpy")
def link_kernel(tid: np.ndarray, q: np.ndarray, valid: np.ndarray, max_gap: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray
                           ]:  # pragma: no cover - compiled
    """Curves through the valid (sample, branch) nodes of samples sorted by (tid, q7).

    Returns, for the kept nodes ordered by (target, branch, q7): q (K, 7), target, branch,
    component (numbered from 0 per target in order of first appearance) and arc weight.
    """
    s = tid.shape[0]
    nxt = np.empty(s, dtype=np.int64)
    prv = np.empty(s, dtype=np.int64)
    first = 0
    for k in range(s):
        if k == 0 or tid[k] != tid[k - 1]:
            first = k
        nxt[k] = first if k + 1 == s or tid[k + 1] != tid[k] else k + 1  # cyclic per target
        prv[nxt[k]] = k
    linked = edge_kernel(q, valid, nxt, max_gap)
    keep, sa, sb, sbr, el = thin_kernel(q, valid, nxt, prv, linked, max_gap)
    node = np.full((s, 8), -1, dtype=np.int64)
    n_nodes = 0
    for k in range(s):
        for b in range(8):
            if keep[k, b]:
                node[k, b] = n_nodes
                n_nodes += 1
    node_sample = np.empty(n_nodes, dtype=np.int64)
    node_branch = np.empty(n_nodes, dtype=np.int64)
    for k in range(s):
        for b in range(8):
            if keep[k, b]:
                node_sample[node[k, b]], node_branch[node[k, b]] = k, b
    n_thin = sa.shape[0]
    ea = np.empty(n_thin + n_nodes, dtype=np.int64)
    eb = np.empty(n_thin + n_nodes, dtype=np.int64)
    length = np.empty(n_thin + n_nodes)
    degree = np.zeros(n_nodes, dtype=np.int64)
    for e in range(n_thin):
        ea[e], eb[e], length[e] = node[sa[e], sbr[e]], node[sb[e], sbr[e]], el[e]
        degree[ea[e]] += 1
        degree[eb[e]] += 1
    n_edges = n_thin
    # Curve ends joined to the nearest other end of the same target within max_gap.
    ends = np.flatnonzero(degree < 2)
    if ends.shape[0] > 1:
        end_tid = tid[node_sample[ends]]
        end_q = np.empty((ends.shape[0], 7))
        for i in range(ends.shape[0]):
            end_q[i] = q[node_sample[ends[i]], node_branch[ends[i]]]
        nearest = nearest_end_kernel(end_tid, end_q, max_gap)
        key = np.empty(ends.shape[0], dtype=np.int64)
        n_key = 0
        for i in range(ends.shape[0]):
            if nearest[i] >= 0:
                u, w = ends[i], ends[nearest[i]]
                key[n_key] = min(u, w) * n_nodes + max(u, w)
                n_key += 1
        key = np.unique(key[:n_key])
        for p in range(key.shape[0]):
            u, w = key[p] // n_nodes, key[p] % n_nodes
            acc = 0.0
            for j in range(7):
                dlt = _adiff(q[node_sample[u], node_branch[u], j],
                             q[node_sample[w], node_branch[w], j])
                acc += dlt * dlt
            ea[n_edges], eb[n_edges], length[n_edges] = u, w, math.sqrt(acc)
            n_edges += 1
    # Arc weights (half of each incident edge) and components (union-find).
    wa = np.zeros(n_nodes)
    wb = np.zeros(n_nodes)
    parent = np.arange(n_nodes)
    for e in range(n_edges):
        wa[ea[e]] += length[e]
        wb[eb[e]] += length[e]
        ra, rb = _root(parent, ea[e]), _root(parent, eb[e])
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    # Output in (target, branch, q7) order.
    out_q = np.empty((n_nodes, 7))
    out_t = np.empty(n_nodes, dtype=np.int64)
    out_b = np.empty(n_nodes, dtype=np.int64)
    out_c = np.empty(n_nodes, dtype=np.int64)
    out_w = np.empty(n_nodes)
    label = np.full(n_nodes, -1, dtype=np.int64)
    n = 0
    start = 0
    while start < s:
        stop = start
        while stop < s and tid[stop] == tid[start]:
            stop += 1
        n_comp = 0
        for b in range(8):
            for k in range(start, stop):
                i = node[k, b]
                if i < 0:
                    continue
                r = _root(parent, i)
                if label[r] < 0:
                    label[r] = n_comp
                    n_comp += 1
                out_q[n] = q[k, b]
                out_t[n], out_b[n], out_c[n] = tid[k], b, label[r]
                out_w[n] = 0.5 * (wa[i] + wb[i])
                n += 1
        start = stop
    return out_q, out_t, out_b, out_c, out_w
