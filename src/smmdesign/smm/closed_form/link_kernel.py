"""Compiled (numba) curve linking of the sampled manifold: consecutive samples of a branch,
greedy thinning to the max_gap spacing, fold joins of curve ends, arc weights and connected
components (union-find), in the output order of compute_smm_batch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.angles import adiff, gap_at


@njit(cache=True, inline="always", error_model="numpy")
def _dist(q: np.ndarray, i: int, j: int, b: int) -> float:  # pragma: no cover - compiled
    """Euclidean norm of adiff(q[j, b], q[i, b]), summed in joint order."""
    acc = 0.0
    for m in range(7):
        d = q[j, b, m] - q[i, b, m]
        acc += d * d
    if acc < math.pi * math.pi:  # every |difference| < π: adiff(x, y) == x - y
        return math.sqrt(acc)
    acc = 0.0
    for m in range(7):
        dlt = adiff(q[j, b, m], q[i, b, m])
        acc += dlt * dlt
    return math.sqrt(acc)


@njit(cache=True, error_model="numpy")
def edge_kernel(q: np.ndarray, v: np.ndarray, start: int, stop: int, max_gap: float,
                linked: np.ndarray) -> None:  # pragma: no cover - compiled
    """One target (samples start..stop-1): linked[i * 8 + b] = sample start + i and its cyclic
    successor are both valid on branch b and within max_gap (max-norm)."""
    for k in range(start, stop):
        j = k + 1 if k + 1 < stop else start
        for b in range(8):
            ok = False
            if j != k and v[k, b] and v[j, b]:
                ok = gap_at(q, k, b, j, b) <= max_gap
            linked[(k - start) * 8 + b] = ok


@njit(cache=True, error_model="numpy")
def thin_kernel(q: np.ndarray, v: np.ndarray, start: int, stop: int, b: int, max_gap: float,
                linked: np.ndarray, kept: np.ndarray, length: np.ndarray, n_kept: int
                ) -> int:  # pragma: no cover - compiled
    """Thin the curves of branch b of one target (samples start..stop-1): walk each chain of
    linked consecutive samples (open, or closed around the q7 circle) and keep only the
    samples needed to bound the spacing of kept samples by max_gap (greedy from the chain's
    start; a closed loop starts at sample `start`).

    Appends the kept samples to kept[n_kept:] in walk order (q7 order, rotated so that no
    open chain wraps around) as (sample * 8 + b) * 4 + flags (1: first of a chain, 2: the
    chain is closed), and to length[n_kept:] the length of the edge from the previous kept
    sample (for the first of a closed chain: from the last one). Returns the new n_kept.
    """
    n = stop - start
    r = 0  # walk order: i = r, r + 1, ... cyclically
    closed = False
    if linked[(n - 1) * 8 + b]:  # start at the chain through the q7 wrap-around, if any
        c = n - 1
        while c > 0 and linked[(c - 1) * 8 + b]:
            c -= 1
        closed = c == 0
        r = c
    p = 0  # walk position of sample i = (r + p) mod n
    while p < n:
        i = r + p if r + p < n else r + p - n
        if v[start + i, b]:  # chain start: keep it and walk the chain
            head = n_kept
            kept[n_kept] = ((start + i) * 8 + b) * 4 + (3 if closed else 1)
            n_kept += 1
            last = i
            cur = i
            while linked[cur * 8 + b]:
                p += 1
                if p == n:  # closed loop: back at its start
                    length[head] = _dist(q, start + last, start + i, b)
                    break
                cur = cur + 1 if cur + 1 < n else 0
                if linked[cur * 8 + b]:  # drop cur if its successor is within max_gap of last
                    succ = cur + 1 if cur + 1 < n else 0
                    if gap_at(q, start + last, b, start + succ, b) <= max_gap:
                        continue
                kept[n_kept] = ((start + cur) * 8 + b) * 4
                length[n_kept] = _dist(q, start + last, start + cur, b)
                n_kept += 1
                last = cur
        p += 1
    return n_kept


@njit(cache=True, error_model="numpy")
def nearest_end_kernel(q: np.ndarray, start: int, ends: np.ndarray, max_gap: float
                       ) -> np.ndarray:  # pragma: no cover - compiled
    """For the ends of one target, as sorted local slots (k - start) * 8 + b: index of the
    nearest other end within max_gap (max-norm, angles mod 2π; the first of equal ones),
    or -1."""
    e = ends.shape[0]
    eq = np.empty((e, 7))  # the ends' joint angles, q7 (which tells most ends apart) first
    for i in range(e):
        for m in range(7):
            eq[i, m] = q[start + ends[i] // 8, ends[i] % 8, 6 - m]
    out = np.full(e, -1, dtype=np.int64)
    for i in range(e):
        best = math.inf
        for j in range(e):
            if i == j:
                continue
            g = 0.0  # _gap, stopped once j can no longer be the nearest within max_gap
            for m in range(7):
                dlt = abs(adiff(eq[i, m], eq[j, m]))
                if dlt > g:
                    g = dlt
                    if g > max_gap or g >= best:
                        break
            if g < best and g <= max_gap:
                best = g
                out[i] = j
    return out


@njit(cache=True, error_model="numpy")
def _root(parent: np.ndarray, i: int) -> int:  # pragma: no cover - compiled
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True, error_model="numpy")
def link_outputs(q: np.ndarray, start: int, target: int, kept: np.ndarray, length: np.ndarray,
                 t0: int, t1: int, max_gap: float, size: int, scratch: np.ndarray,
                 labels: np.ndarray,
                 o0: int, out_q: np.ndarray, out_t: np.ndarray, out_b: np.ndarray,
                 out_c: np.ndarray, out_w: np.ndarray) -> None:  # pragma: no cover - compiled
    """Pass 2 of link_kernel for one target (its samples from `start` in q, its kept nodes
    kept[t0:t1] from thin_kernel): the outputs at o0 + offset (offset: the node's index in
    kept[t0:t1] with each branch's walk order rotated back to q7 order), edges, end joins,
    components. scratch (2, size) float and labels (4, size) int64: work space, size ≥ the
    target's samples × 8."""
    # By node offset in the target: summed lengths of the edges of which the node is the
    # first (wa) and second (wb) node, chain number; by chain: union-find parent, label.
    wa, wb = scratch[0], scratch[1]
    chain, parent, label = labels[0], labels[1], labels[2]
    ends = labels[3]  # local slot * size + node offset
    n_chain = 0
    n_end = 0
    lo = t0
    while lo < t1:  # one branch: kept[lo:hi]
        b = (kept[lo] >> 2) & 7
        hi = lo + 1
        while hi < t1 and (kept[hi] >> 2) & 7 == b:
            hi += 1
        split = lo + 1  # kept[lo:hi] is in q7 order rotated: find where it wraps
        while split < hi and kept[split] > kept[split - 1]:
            split += 1
        first_o = first_k = first_p = last_o = last_k = 0
        closed = False
        for p in range(lo, hi):
            o = lo - t0 + (p - split if p >= split else p - split + hi - lo)
            k = kept[p] >> 5
            wa[o] = 0.0
            wb[o] = 0.0
            if kept[p] & 1:  # first of a chain
                first_o, first_k, first_p = o, k, p
                closed = kept[p] & 2 != 0
                n_chain += 1
            else:  # edge from the previous kept node
                wa[last_o] += length[p]
                wb[o] += length[p]
            chain[o] = n_chain - 1
            for m in range(7):
                out_q[o0 + o, m] = q[k, b, m]
            out_t[o0 + o], out_b[o0 + o] = target, b
            last_o, last_k = o, k
            if p + 1 == hi or kept[p + 1] & 1:  # last of its chain
                if closed:  # edge back to the loop's start
                    wa[last_o] += length[first_p]
                    wb[first_o] += length[first_p]
                else:  # open chain: its ends have degree < 2
                    ends[n_end] = ((first_k - start) * 8 + b) * size + first_o
                    n_end += 1
                    if last_o != first_o:
                        ends[n_end] = ((last_k - start) * 8 + b) * size + last_o
                        n_end += 1
        lo = hi
    for c in range(n_chain):
        parent[c] = c
        label[c] = -1
    # Ends joined to the nearest other end within max_gap, in (min, max) node order.
    if n_end > 1:
        e = np.sort(ends[:n_end])
        nearest = nearest_end_kernel(q, start, e // size, max_gap)
        key = np.empty(n_end, dtype=np.int64)
        n_key = 0
        for i in range(n_end):
            if nearest[i] >= 0:
                key[n_key] = min(i, nearest[i]) * n_end + max(i, nearest[i])
                n_key += 1
        key = np.sort(key[:n_key])
        for p in range(n_key):
            if p > 0 and key[p] == key[p - 1]:
                continue
            xu, ou = divmod(e[key[p] // n_end], size)
            xw, ow = divmod(e[key[p] % n_end], size)
            ku, bu, kw, bw = start + xu // 8, xu % 8, start + xw // 8, xw % 8
            acc = 0.0
            for j in range(7):
                dlt = adiff(q[ku, bu, j], q[kw, bw, j])
                acc += dlt * dlt
            d = math.sqrt(acc)
            wa[ou] += d
            wb[ow] += d
            ru, rw = _root(parent, chain[ou]), _root(parent, chain[ow])
            if ru != rw:
                parent[max(ru, rw)] = min(ru, rw)
    # Components numbered in order of first appearance; arc weights.
    n_comp = 0
    c, lab = -1, -1
    for o in range(t1 - t0):
        if chain[o] != c:  # a chain's nodes are (mostly) consecutive here
            c = chain[o]
            r = _root(parent, c)
            if label[r] < 0:
                label[r] = n_comp
                n_comp += 1
            lab = label[r]
        out_c[o0 + o] = lab
        out_w[o0 + o] = 0.5 * (wa[o] + wb[o])


@njit(cache=True, error_model="numpy")
def link_kernel(tid: np.ndarray, q: np.ndarray, valid: np.ndarray, max_gap: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray
                           ]:  # pragma: no cover - compiled
    """Curves through the valid (sample, branch) nodes of samples sorted by (tid, q7).

    Per target and branch, consecutive samples (cyclic in q7) within max_gap are linked into
    chains, which are thinned (kept spacing ≤ max_gap); chain ends are joined to the nearest
    other end of the same target within max_gap. Arc weight: half the length of each
    incident edge.

    Returns, for the kept nodes ordered by (target, branch, q7): q (K, 7), target, branch,
    component (numbered from 0 per target in order of first appearance) and arc weight.
    """
    s = tid.shape[0]
    n_valid = 0
    longest = 0
    n_tgt = 0
    start = 0
    for k in range(s):
        if k + 1 == s or tid[k + 1] != tid[k]:
            longest = max(longest, k + 1 - start)
            n_tgt += 1
            start = k + 1
        for b in range(8):
            n_valid += valid[k, b]
    size = longest * 8
    # Pass 1, per target: link and thin; kept nodes in (target, branch, walk) order.
    linked = np.empty(size, dtype=np.bool_)
    kept = np.empty(n_valid, dtype=np.int64)
    length = np.empty(n_valid)
    tgt = np.empty(n_tgt + 1, dtype=np.int64)  # first sample of each target
    tkept = np.empty(n_tgt + 1, dtype=np.int64)  # first kept node of each target
    n_kept = 0
    t = 0
    start = 0
    while start < s:
        stop = start + 1
        while stop < s and tid[stop] == tid[start]:
            stop += 1
        tgt[t], tkept[t] = start, n_kept
        edge_kernel(q, valid, start, stop, max_gap, linked)
        for b in range(8):
            n_kept = thin_kernel(q, valid, start, stop, b, max_gap, linked, kept, length,
                                 n_kept)
        t += 1
        start = stop
    tgt[t], tkept[t] = s, n_kept
    # Pass 2, per target: outputs, edges, end joins, components (link_outputs).
    out_q = np.empty((n_kept, 7))
    out_t = np.empty(n_kept, dtype=np.int64)
    out_b = np.empty(n_kept, dtype=np.int64)
    out_c = np.empty(n_kept, dtype=np.int64)
    out_w = np.empty(n_kept)
    scratch = np.empty((2, size))
    labels = np.empty((4, size), dtype=np.int64)
    for t in range(n_tgt):
        start, t0, t1 = tgt[t], tkept[t], tkept[t + 1]
        link_outputs(q, start, tid[start], kept, length, t0, t1, max_gap, size, scratch,
                     labels, t0, out_q, out_t, out_b, out_c, out_w)
    return out_q, out_t, out_b, out_c, out_w
