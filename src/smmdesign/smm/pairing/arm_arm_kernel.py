"""Compiled (numba) arm–arm compatibility of two sampled feasible sets (arm_arm.py).

Each arm's samples (in SMM order, so that neighbours are close in joint space) get a binary
tree over index ranges, split at curve ends where a range holds one. A node stands for its
representative sample `rep` (the middle one) and bounds, per capsule, how far any of its
samples' capsule ends lie from the representative's (`dev`). The clearance of capsule c
(arm 0) and d (arm 1) is 1-Lipschitz in the segment ends (max-norm over the two ends), so for
a node pair (I, J) with representative clearance
g = dist(c, d) - r_c - r_d and e = dev0[I, c] + dev1[J, d]:
g - e > 0 ⇒ every sample pair of I × J is apart on (c, d); g + e <= 0 ⇒ every one touches.
The traversal descends node pairs depth first, carrying the capsule pairs not yet proven apart
(the "active" list, which shrinks as boxes get tighter); a block is compatible when the list
empties, incompatible at the first capsule pair that surely touches (early exit). Leaves hold
one sample (dev = 0), where both tests are exact: the verdicts are exact over the sampled sets.
The node split next is the one that deviates more on the capsule pairs still undecided.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.environment.segment_distance_kernel import segment_distance_scalar

BOUND_SLACK = 1e-12  # [m] added to internal nodes' deviation bounds: rounding of the bounds
_SPLIT_JUMP = 4.0  # a node splits at a move of consecutive samples this many times their rms


@njit(cache=True, error_model="numpy")
def build_tree(a: np.ndarray, b: np.ndarray, w: np.ndarray, mu: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                          np.ndarray, np.ndarray, int]:  # pragma: no cover
    """Binary tree over samples 0..n-1 (n >= 1) with capsule ends a, b (n, C, 3).

    Returns:
        node (M, 5) int64: lo, hi, rep, left, right (-1 for leaves); dev (M, C) [m];
        wsum (M,) weight of the node's samples; mumax (M,), muarg (M,) int64: the highest μ
        of the node and its sample (the first on ties); parent (M,) int64 (-1 at the root);
        depth: the deepest node's level (0 at the root). Nodes are split at the largest
        move of consecutive samples where it is over _SPLIT_JUMP times their root-mean-square
        move (the end of a curve), else in the middle; parents get smaller ids than their
        children.
    """
    n, n_cap = a.shape[0], a.shape[1]
    m = 2 * n - 1
    # Largest capsule-end move between consecutive samples: large at curve ends.
    jump = np.zeros(max(n - 1, 1))
    for k in range(n - 1):
        for c in range(n_cap):
            da = ((a[k + 1, c, 0] - a[k, c, 0]) ** 2 + (a[k + 1, c, 1] - a[k, c, 1]) ** 2
                  + (a[k + 1, c, 2] - a[k, c, 2]) ** 2)
            db = ((b[k + 1, c, 0] - b[k, c, 0]) ** 2 + (b[k + 1, c, 1] - b[k, c, 1]) ** 2
                  + (b[k + 1, c, 2] - b[k, c, 2]) ** 2)
            jump[k] = max(jump[k], da, db)  # squared
    node = np.full((m, 5), -1, dtype=np.int64)
    parent = np.full(m, -1, dtype=np.int64)
    level = np.zeros(m, dtype=np.int64)
    node[0, 0], node[0, 1] = 0, n
    count = 1
    k = 0
    while k < count:  # breadth first: parents get smaller ids than their children
        lo, hi = node[k, 0], node[k, 1]
        node[k, 2] = (lo + hi) // 2
        if hi - lo > 1:
            # Split at the largest jump when it stands out (a curve end), else in the middle.
            mid, top, total, cut = (lo + hi) // 2, -1.0, 0.0, (lo + hi) // 2
            for j in range(lo, hi - 1):
                total += jump[j]
                if jump[j] > top:
                    top, cut = jump[j], j + 1
            if top > _SPLIT_JUMP ** 2 * total / (hi - lo - 1):
                mid = cut
            for c_lo, c_hi in ((lo, mid), (mid, hi)):
                node[count, 0], node[count, 1] = c_lo, c_hi
                parent[count] = k
                level[count] = level[k] + 1
                count += 1
            node[k, 3], node[k, 4] = count - 2, count - 1
        k += 1
    dev = np.zeros((m, n_cap))
    wsum = np.zeros(m)
    mumax = np.full(m, -np.inf)
    muarg = np.zeros(m, dtype=np.int64)
    for k in range(m - 1, -1, -1):  # children before parents
        left, right = node[k, 3], node[k, 4]
        if left < 0:
            s = node[k, 0]
            wsum[k] = w[s]
            mumax[k] = mu[s]
            muarg[k] = s
            continue
        rep = node[k, 2]
        wsum[k] = wsum[left] + wsum[right]
        for ch in (left, right):
            if mu[muarg[ch]] > mumax[k] or (mu[muarg[ch]] == mumax[k] and muarg[ch] < muarg[k]):
                mumax[k] = mumax[ch]
                muarg[k] = muarg[ch]
            cr = node[ch, 2]
            for c in range(n_cap):
                da = ((a[cr, c, 0] - a[rep, c, 0]) ** 2 + (a[cr, c, 1] - a[rep, c, 1]) ** 2
                      + (a[cr, c, 2] - a[rep, c, 2]) ** 2)
                db = ((b[cr, c, 0] - b[rep, c, 0]) ** 2 + (b[cr, c, 1] - b[rep, c, 1]) ** 2
                      + (b[cr, c, 2] - b[rep, c, 2]) ** 2)
                dev[k, c] = max(dev[k, c], dev[ch, c] + math.sqrt(max(da, db)) + BOUND_SLACK)
    return node, dev, wsum, mumax, muarg, parent, level.max()


@njit(cache=True, error_model="numpy")
def pair_kernel(a0: np.ndarray, b0: np.ndarray, r0: np.ndarray, w0: np.ndarray,
                mu0: np.ndarray, a1: np.ndarray, b1: np.ndarray, r1: np.ndarray,
                w1: np.ndarray, mu1: np.ndarray, skip: np.ndarray, best_only: bool,
                band: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float, int, int,
                           int, np.ndarray, np.ndarray]:  # pragma: no cover
    """Compatibility of every sample pair of two arms' feasible sets of one target pair.

    Args:
        a0, b0: Arm 0's capsule ends in the world, (n0, C0, 3) [m]; r0 radii (C0,) [m];
            w0 weights (n0,); mu0 manipulabilities (n0,). Same for arm 1 (n1 >= 1 each).
        skip: (C0, C1) bool, capsule pairs known to be apart in every sample pair (left out).
        best_only: Only the best pair matters (M_pair, pair_feasible, best_q): node pairs
            are visited in μ-sorted order (the child with the higher max μ first) and those
            whose min(max μ0, max μ1) cannot beat the best compatible pair found are skipped;
            the sums are then partial.
        band: (C0, C1) [m] (zeros: the capsules' verdicts): a capsule pair surely touches
            only when its clearance is <= -band (the parts' slack over their meshes); a sample
            pair with a capsule pair in (-band, 0] and none surely touching is undecided.

    Returns:
        s (n0,): Σ_j c_ij w1_j; t (n1,): Σ_i c_ij w0_i; s_count (n0,), t_count (n1,): the
        same with unit weights; best min(μ0_i, μ1_j) over compatible pairs (-inf if none),
        its i and j (-1 if none), the number of node pairs visited, the undecided sample
        pairs (not counted in the sums): (U + 1, 3) with i, j in rows 0..U-1 and in column 2
        where each one's open capsule pairs (p = c * C1 + d, in the last array) start (row u)
        and end (row u + 1).
    """
    undecided = np.zeros((64, 3), dtype=np.int64)  # i, j; column 2: end of its open pairs
    open_caps = np.empty(256, dtype=np.int64)
    n_und = 0
    n_open = 0
    node0, dev0, ws0, mx0, am0, par0, depth0 = build_tree(a0, b0, w0, mu0)
    node1, dev1, ws1, mx1, am1, par1, depth1 = build_tree(a1, b1, w1, mu1)
    c0, c1 = a0.shape[1], a1.shape[1]
    # Half lengths of the capsules (rigid: the same in every sample), for the sphere test.
    h0 = np.empty(c0)
    for c in range(c0):
        h0[c] = 0.5 * math.sqrt((b0[0, c, 0] - a0[0, c, 0]) ** 2 + (b0[0, c, 1] - a0[0, c, 1]) ** 2
                                + (b0[0, c, 2] - a0[0, c, 2]) ** 2) + 1e-9
    h1 = np.empty(c1)
    for c in range(c1):
        h1[c] = 0.5 * math.sqrt((b1[0, c, 0] - a1[0, c, 0]) ** 2 + (b1[0, c, 1] - a1[0, c, 1]) ** 2
                                + (b1[0, c, 2] - a1[0, c, 2]) ** 2) + 1e-9
    # Per node and capsule, a sphere holding the capsule in every sample of the node: the
    # representative's segment midpoint, radius half length + capsule radius + deviation.
    sph0 = _node_spheres(node0, dev0, a0, b0, h0 + r0)
    sph1 = _node_spheres(node1, dev1, a1, b1, h1 + r1)
    n_pairs = c0 * c1
    depth = depth0 + depth1 + 2  # the depth-first stack never holds more pairs than this
    buf = np.empty(n_pairs * (depth + 2), dtype=np.int64)
    n_init = 0
    for p in range(n_pairs):
        if not skip[p // c1, p % c1]:
            buf[n_init] = p
            n_init += 1
    st_i = np.empty(depth + 2, dtype=np.int64)
    st_j = np.empty(depth + 2, dtype=np.int64)
    st_s = np.empty(depth + 2, dtype=np.int64)
    st_n = np.empty(depth + 2, dtype=np.int64)
    acc0 = np.zeros(node0.shape[0])
    acc1 = np.zeros(node1.shape[0])
    cnt0 = np.zeros(node0.shape[0])
    cnt1 = np.zeros(node1.shape[0])
    best, bi, bj = -math.inf, -1, -1
    visited = 0
    hot = 0
    sp = 0
    st_i[0], st_j[0], st_s[0], st_n[0] = 0, 0, 0, n_init
    sp = 1
    while sp > 0:
        sp -= 1
        ni, nj, seg, nseg = st_i[sp], st_j[sp], st_s[sp], st_n[sp]
        if best_only and min(mx0[ni], mx1[nj]) <= best:
            continue  # branch and bound: no pair of this block can improve the best
        visited += 1
        ri, rj = node0[ni, 2], node1[nj, 2]
        top = seg + nseg
        out = top
        # The capsule pair that last proved a block incompatible is tried first (a sound
        # test for any pair, listed or not): most blocks touch, and mostly on the same pair.
        c = hot // c1
        d = hot - c * c1
        hot_g = math.nan  # the hot pair's clearance at this node pair, once computed
        if _may_touch(sph0, sph1, dev0, dev1, r0, r1, h0, h1, ni, nj, c, d):
            hot_g = g = segment_distance_scalar(a0[ri, c, 0], a0[ri, c, 1], a0[ri, c, 2],
                                        b0[ri, c, 0], b0[ri, c, 1], b0[ri, c, 2],
                                        a1[rj, d, 0], a1[rj, d, 1], a1[rj, d, 2],
                                        b1[rj, d, 0], b1[rj, d, 1], b1[rj, d, 2]) - (r0[c] + r1[d])
            if g + (dev0[ni, c] + dev1[nj, d]) <= -band[c, d]:
                continue
        e0, e1 = 0.0, 0.0  # the largest deviations of the capsule pairs left undecided
        touch = False
        for k in range(seg, seg + nseg):
            p = buf[k]
            c = p // c1
            d = p - c * c1
            mx = sph0[ni, c, 0] - sph1[nj, d, 0]
            my = sph0[ni, c, 1] - sph1[nj, d, 1]
            mz = sph0[ni, c, 2] - sph1[nj, d, 2]
            big = sph0[ni, c, 3] + sph1[nj, d, 3]
            if mx * mx + my * my + mz * mz > big * big:
                continue  # bounding spheres apart: this capsule pair is done for the block
            e = dev0[ni, c] + dev1[nj, d]
            rr = r0[c] + r1[d]
            if e >= rr and e >= 0.5 * (h0[c] + h1[d]):
                # Loose bounds: a touch needs g + e <= 0 and g >= -rr; keep the pair listed
                # (always sound) rather than pay for its exact distance at this level.
                buf[out] = p
                out += 1
                e0, e1 = max(e0, dev0[ni, c]), max(e1, dev1[nj, d])
                continue
            if p == hot and not math.isnan(hot_g):
                g = hot_g  # computed by the hot test above (the same operations)
            else:
                g = segment_distance_scalar(a0[ri, c, 0], a0[ri, c, 1], a0[ri, c, 2],
                                            b0[ri, c, 0], b0[ri, c, 1], b0[ri, c, 2],
                                            a1[rj, d, 0], a1[rj, d, 1], a1[rj, d, 2],
                                            b1[rj, d, 0], b1[rj, d, 1], b1[rj, d, 2]) - rr
            if g - e > 0.0:
                continue
            if g + e <= -band[c, d]:
                touch = True
                hot = p
                break
            buf[out] = p
            out += 1
            e0, e1 = max(e0, dev0[ni, c]), max(e1, dev1[nj, d])
        if touch:
            continue
        if out == top:  # every capsule pair apart: the whole block is compatible
            acc0[ni] += ws1[nj]
            acc1[nj] += ws0[ni]
            size0 = float(node0[ni, 1] - node0[ni, 0])
            size1 = float(node1[nj, 1] - node1[nj, 0])
            cnt0[ni] += size1
            cnt1[nj] += size0
            v = min(mx0[ni], mx1[nj])
            if v > best:
                best, bi, bj = v, am0[ni], am1[nj]
            continue
        if node0[ni, 3] < 0 and node1[nj, 3] < 0:  # a sample pair within the band: undecided
            if n_und + 1 == undecided.shape[0]:
                grown = np.empty((2 * n_und + 2, 3), dtype=np.int64)
                grown[:n_und + 1] = undecided[:n_und + 1]
                undecided = grown
            while n_open + (out - top) > open_caps.shape[0]:
                more = np.empty(2 * open_caps.shape[0], dtype=np.int64)
                more[:n_open] = open_caps[:n_open]
                open_caps = more
            undecided[n_und, 0], undecided[n_und, 1] = ri, rj
            open_caps[n_open:n_open + out - top] = buf[top:out]
            n_open += out - top
            n_und += 1
            undecided[n_und, 2] = n_open
            continue
        # Undecided: split the node that deviates more on the undecided capsule pairs (leaves
        # have dev 0: only a band keeps a leaf pair).
        if node1[nj, 3] < 0 or (node0[ni, 3] >= 0 and e0 >= e1):
            kids = (node0[ni, 4], node0[ni, 3])
            if best_only and mx0[kids[0]] > mx0[kids[1]]:  # the higher-μ child is popped first
                kids = (kids[1], kids[0])
            for kid in kids:
                st_i[sp], st_j[sp], st_s[sp], st_n[sp] = kid, nj, top, out - top
                sp += 1
        else:
            kids = (node1[nj, 4], node1[nj, 3])
            if best_only and mx1[kids[0]] > mx1[kids[1]]:
                kids = (kids[1], kids[0])
            for kid in kids:
                st_i[sp], st_j[sp], st_s[sp], st_n[sp] = ni, kid, top, out - top
                sp += 1
    s = _push_down(node0, par0, acc0)
    t = _push_down(node1, par1, acc1)
    s_count = _push_down(node0, par0, cnt0)
    t_count = _push_down(node1, par1, cnt1)
    return (s, t, s_count, t_count, best, bi, bj, visited, undecided[:n_und + 1].copy(),
            open_caps[:n_open].copy())


@njit(cache=True, error_model="numpy", inline="always")
def _may_touch(sph0: np.ndarray, sph1: np.ndarray, dev0: np.ndarray, dev1: np.ndarray,
               r0: np.ndarray, r1: np.ndarray, h0: np.ndarray, h1: np.ndarray, ni: int, nj: int,
               c: int, d: int) -> bool:  # pragma: no cover
    """False when capsule pair (c, d) is surely apart in every sample pair of node pair
    (ni, nj) (bounding spheres apart), or cannot surely touch in all of them (deviation
    beyond the radii and the half lengths: a touch of all needs g + e <= 0 with g >= -rr)."""
    mx = sph0[ni, c, 0] - sph1[nj, d, 0]
    my = sph0[ni, c, 1] - sph1[nj, d, 1]
    mz = sph0[ni, c, 2] - sph1[nj, d, 2]
    big = sph0[ni, c, 3] + sph1[nj, d, 3]
    if mx * mx + my * my + mz * mz > big * big:
        return False
    e = dev0[ni, c] + dev1[nj, d]
    return not (e >= r0[c] + r1[d] and e >= 0.5 * (h0[c] + h1[d]))


@njit(cache=True, error_model="numpy")
def _node_spheres(node: np.ndarray, dev: np.ndarray, a: np.ndarray, b: np.ndarray,
                  reach: np.ndarray) -> np.ndarray:  # pragma: no cover
    """(M, C, 4): centre (the representative's segment midpoint) and radius (reach + dev)
    of a sphere around capsule c in every sample of node k; reach = half length + radius."""
    m, n_cap = node.shape[0], a.shape[1]
    out = np.empty((m, n_cap, 4))
    for k in range(m):
        rep = node[k, 2]
        for c in range(n_cap):
            for r in range(3):
                out[k, c, r] = 0.5 * (a[rep, c, r] + b[rep, c, r])
            out[k, c, 3] = reach[c] + dev[k, c]
    return out


@njit(cache=True, error_model="numpy")
def _push_down(node: np.ndarray, parent: np.ndarray,
               acc: np.ndarray) -> np.ndarray:  # pragma: no cover
    """Per sample, the sum of `acc` over its leaf and the leaf's ancestors."""
    total = acc.copy()
    for k in range(1, node.shape[0]):  # parents have smaller ids (breadth-first build)
        total[k] += total[parent[k]]
    n = node[0, 1]
    out = np.zeros(n)
    for k in range(node.shape[0]):
        if node[k, 3] < 0:
            out[node[k, 0]] = total[k]
    return out
