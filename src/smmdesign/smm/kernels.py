"""Compiled (numba) fast path of the closed form, the refinement test and the curve linking.

Each kernel computes, per sample, exactly the formulas of the numpy reference in ik.py and
refine.py; tests hold them equal to that reference. The Filter kernel is in filter_kernel.py.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always", error_model="numpy")
def _two_roots(alpha: float, beta: float, gamma: float) -> tuple[float, float, float]:
    r = math.hypot(alpha, beta)
    if r > 1e-12:
        margin = abs(gamma) / r - 1.0
        ratio = gamma / r if margin <= 0.0 else 0.0
    else:
        margin = math.inf
        ratio = 0.0
    phi = math.atan2(beta, alpha)
    delta = math.acos(min(1.0, max(-1.0, ratio)))
    return phi - delta, phi + delta, margin


@njit(cache=True, inline="always", error_model="numpy")
def _wrap(q: float, low: float) -> float:
    """q mapped into [low, low + 2π) (q is within a few turns of it)."""
    if low <= q < low + _TWO_PI:
        return q
    return low + (q - low) % _TWO_PI


@njit(cache=True, inline="always", error_model="numpy")
def _adiff(a: float, b: float) -> float:
    """a - b wrapped to [-π, π)."""
    d = a - b
    if -math.pi <= d < math.pi:
        return d
    return (d + math.pi) % _TWO_PI - math.pi


@njit(cache=True, inline="always", error_model="numpy")
def _mat_rz(m: np.ndarray, out: np.ndarray, c: float, s: float) -> None:
    """out = m @ Rz with Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]."""
    for i in range(3):
        out[i, 0] = c * m[i, 0] + s * m[i, 1]
        out[i, 1] = -s * m[i, 0] + c * m[i, 1]
        out[i, 2] = m[i, 2]


@njit(cache=True, inline="always", error_model="numpy")
def _matmul3(x: np.ndarray, y: np.ndarray, out: np.ndarray) -> None:
    for i in range(3):
        for j in range(3):
            out[i, j] = x[i, 0] * y[0, j] + x[i, 1] * y[1, j] + x[i, 2] * y[2, j]


@njit(cache=True, inline="always", error_model="numpy")
def _ik_row(fl: np.ndarray, q7k: float, qrow: np.ndarray, mrow: np.ndarray, r4: np.ndarray,
            r5: np.ndarray, r6f: np.ndarray, r7: np.ndarray, p5: np.ndarray, p7: np.ndarray,
            c0: np.ndarray, h: np.ndarray, kbc: np.ndarray, shoulder: np.ndarray,
            wrap_low: np.ndarray, scratch: np.ndarray) -> None:  # pragma: no cover - compiled
    """The 8 closed-form branches at one q7: qrow (8, 7) and margins mrow (8,) of flange fl."""
    a, r6, t1, t2 = scratch[0], scratch[1], scratch[2], scratch[3]
    d, w = scratch[4, 0], scratch[4, 1]
    c7, s7 = math.cos(q7k), math.sin(q7k)
    for i in range(3):
        a[i, 0] = c7 * fl[i, 0] - s7 * fl[i, 1]
        a[i, 1] = s7 * fl[i, 0] + c7 * fl[i, 1]
        a[i, 2] = fl[i, 2]
    for i in range(3):
        for j in range(3):
            r6[i, j] = a[i, 0] * r7[j, 0] + a[i, 1] * r7[j, 1] + a[i, 2] * r7[j, 2]
    for i in range(3):
        wi = fl[i, 3] - (r6[i, 0] * p7[0] + r6[i, 1] * p7[1] + r6[i, 2] * p7[2])
        d[i] = wi - shoulder[i]
    dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    q4m, q4p, m4 = _two_roots(kbc[1], kbc[2], dd - kbc[0])
    if m4 > 0.0:  # wrist out of reach: no branch exists
        qrow[:, :] = 0.0
        mrow[:] = m4
        return
    for i in range(3):
        w[i] = r6[0, i] * d[0] + r6[1, i] * d[1] + r6[2, i] * d[2]
    for s4 in range(2):
        q4 = q4m if s4 == 0 else q4p
        c4, sn4 = math.cos(q4), math.sin(q4)
        rp0, rp1, rp2 = c4 * p5[0] - sn4 * p5[1], sn4 * p5[0] + c4 * p5[1], p5[2]
        v0 = c0[0] + r4[0, 0] * rp0 + r4[0, 1] * rp1 + r4[0, 2] * rp2
        v1 = c0[1] + r4[1, 0] * rp0 + r4[1, 1] * rp1 + r4[1, 2] * rp2
        v2 = c0[2] + r4[2, 0] * rp0 + r4[2, 1] * rp1 + r4[2, 2] * rp2
        x0 = r4[0, 0] * v0 + r4[1, 0] * v1 + r4[2, 0] * v2
        x1 = r4[0, 1] * v0 + r4[1, 1] * v1 + r4[2, 1] * v2
        x2 = r4[0, 2] * v0 + r4[1, 2] * v1 + r4[2, 2] * v2
        y0, y1, y2 = c4 * x0 + sn4 * x1, -sn4 * x0 + c4 * x1, x2
        u0 = r5[0, 0] * y0 + r5[1, 0] * y1 + r5[2, 0] * y2
        u1 = r5[0, 1] * y0 + r5[1, 1] * y1 + r5[2, 1] * y2
        u2 = r5[0, 2] * y0 + r5[1, 2] * y1 + r5[2, 2] * y2
        alpha = h[0] * w[0] + h[1] * w[1]
        beta = h[1] * w[0] - h[0] * w[1]
        gamma = u2 - h[2] * w[2]
        q6m, q6p, m6 = _two_roots(alpha, beta, gamma)
        phi_u = math.atan2(u1, u0)
        _mat_rz(r4, t1, c4, sn4)
        _matmul3(t1, r5, a)  # a = r4 Rz(q4) r5
        for s6 in range(2):
            q6 = q6m if s6 == 0 else q6p
            c6, sn6 = math.cos(q6), math.sin(q6)
            rw0, rw1, rw2 = c6 * w[0] - sn6 * w[1], sn6 * w[0] + c6 * w[1], w[2]
            m0 = r6f[0, 0] * rw0 + r6f[0, 1] * rw1 + r6f[0, 2] * rw2
            m1 = r6f[1, 0] * rw0 + r6f[1, 1] * rw1 + r6f[1, 2] * rw2
            q5 = phi_u - math.atan2(m1, m0)
            _mat_rz(a, t1, math.cos(q5), math.sin(q5))
            _matmul3(t1, r6f, t2)
            _mat_rz(t2, t1, c6, sn6)  # t1 = R3_6
            # R0_3 = R6 R3_6ᵀ: only entries (0,2), (1,2), (2,0), (2,1), (2,2) are needed.
            e02 = r6[0, 0] * t1[2, 0] + r6[0, 1] * t1[2, 1] + r6[0, 2] * t1[2, 2]
            e12 = r6[1, 0] * t1[2, 0] + r6[1, 1] * t1[2, 1] + r6[1, 2] * t1[2, 2]
            e20 = r6[2, 0] * t1[0, 0] + r6[2, 1] * t1[0, 1] + r6[2, 2] * t1[0, 2]
            e21 = r6[2, 0] * t1[1, 0] + r6[2, 1] * t1[1, 1] + r6[2, 2] * t1[1, 2]
            e22 = r6[2, 0] * t1[2, 0] + r6[2, 1] * t1[2, 1] + r6[2, 2] * t1[2, 2]
            sb = math.hypot(e02, e12)
            margin = max(m4, m6) if sb > 1e-12 else math.inf
            # ZYZ roots: (q1, q2, q3) and (q1 + π, -q2, q3 + π), i.e. atan2 of negated pairs.
            q1 = math.atan2(e12, e02)
            q2 = math.atan2(sb, e22)
            q3 = math.atan2(e21, -e20)
            for s2 in range(2):
                b = 4 * s4 + 2 * s6 + s2
                if s2 == 0:
                    qrow[b, 0] = _wrap(q1, wrap_low[0])
                    qrow[b, 1] = _wrap(q2, wrap_low[1])
                    qrow[b, 2] = _wrap(q3, wrap_low[2])
                else:
                    qrow[b, 0] = _wrap(q1 + math.pi, wrap_low[0])
                    qrow[b, 1] = _wrap(-q2, wrap_low[1])
                    qrow[b, 2] = _wrap(q3 + math.pi, wrap_low[2])
                qrow[b, 3] = _wrap(q4, wrap_low[3])
                qrow[b, 4] = _wrap(q5, wrap_low[4])
                qrow[b, 5] = _wrap(q6, wrap_low[5])
                qrow[b, 6] = _wrap(q7k, wrap_low[6])
                mrow[b] = margin


@njit(cache=True, error_model="numpy")
def ik_kernel(flange: np.ndarray, q7: np.ndarray, r4: np.ndarray, r5: np.ndarray,
              r6f: np.ndarray, r7: np.ndarray, p5: np.ndarray, p7: np.ndarray, c0: np.ndarray,
              h: np.ndarray, kbc: np.ndarray, shoulder: np.ndarray, wrap_low: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Same as ik.ik_fixed_q7_margin: q (n, 8, 7) and margin (n, 8)."""
    n = q7.shape[0]
    q_out = np.empty((n, 8, 7))
    m_out = np.empty((n, 8))
    scratch = np.empty((5, 3, 3))
    for k in range(n):
        _ik_row(flange[k], q7[k], q_out[k], m_out[k], r4, r5, r6f, r7, p5, p7, c0, h, kbc,
                shoulder, wrap_low, scratch)
    return q_out, m_out


@njit(cache=True, inline="always", error_model="numpy")
def _gap(qa: np.ndarray, qb: np.ndarray) -> float:
    g = 0.0
    for j in range(qa.shape[0]):
        dlt = abs(_adiff(qa[j], qb[j]))
        if dlt > g:
            g = dlt
    return g


@njit(cache=True, inline="always", error_model="numpy")
def _fold_gap(q: np.ndarray, v: np.ndarray, b: int) -> float:
    best = math.inf
    for flip in (4, 2):
        p = b ^ flip
        if v[p]:
            g = _gap(q[b], q[p])
            if g < best:
                best = g
    return best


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
