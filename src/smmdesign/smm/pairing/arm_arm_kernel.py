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

_SLACK = 1e-12  # [m] added to internal nodes' deviation bounds: rounding of the bounds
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
                dev[k, c] = max(dev[k, c], dev[ch, c] + math.sqrt(max(da, db)) + _SLACK)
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


@njit(cache=True, error_model="numpy")
def touch_rigid(a: np.ndarray, b: np.ndarray, r: np.ndarray, a_o: np.ndarray, b_o: np.ndarray,
                r_o: np.ndarray, rigid_o: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover
    """Samples of one arm that touch the other arm's rigid capsules in every one of its samples.

    The other arm's capsules marked `rigid_o` (those that move little within one target's
    SMM: base, flange, tool, the last link) are taken at its sample 0 with e = the largest
    distance of their ends in any other sample; sample k of this arm surely touches all of the
    other's samples when clearance + e <= 0, and surely clears them when clearance - e > 0
    (sound tests whatever `rigid_o` says).

    Args:
        a, b: This arm's capsule ends (n, C, 3) [m]; r radii (C,).
        a_o, b_o: The other arm's (m, C', 3) [m]; r_o (C',); rigid_o (C',) bool.

    Returns:
        dead (n,) bool: sample k is incompatible with every sample of the other arm;
        apart (n,) bool: sample k surely clears the other's rigid capsules in all its samples
        (after the first live sample that does not, the rest are False without a test).
    """
    n, n_cap = a.shape[0], a.shape[1]
    m, n_o = a_o.shape[0], a_o.shape[1]
    dev = np.zeros(n_o)
    for c in range(n_o):
        if not rigid_o[c]:
            continue
        far = 0.0
        for s in range(1, m):
            da = ((a_o[s, c, 0] - a_o[0, c, 0]) ** 2 + (a_o[s, c, 1] - a_o[0, c, 1]) ** 2
                  + (a_o[s, c, 2] - a_o[0, c, 2]) ** 2)
            db = ((b_o[s, c, 0] - b_o[0, c, 0]) ** 2 + (b_o[s, c, 1] - b_o[0, c, 1]) ** 2
                  + (b_o[s, c, 2] - b_o[0, c, 2]) ** 2)
            far = max(far, da, db)
        if m > 1:
            dev[c] = math.sqrt(far) + _SLACK
    half = np.empty(n_cap)  # half lengths, for a bounding-sphere shortcut
    for d in range(n_cap):
        half[d] = 0.5 * math.sqrt((b[0, d, 0] - a[0, d, 0]) ** 2 + (b[0, d, 1] - a[0, d, 1]) ** 2
                                  + (b[0, d, 2] - a[0, d, 2]) ** 2) + 1e-9
    rigid = np.flatnonzero(rigid_o)
    mid_o = np.empty((rigid.size, 3))
    reach = np.empty((rigid.size, n_cap))  # squared: midpoints farther apart are apart
    reach_dead = np.empty((rigid.size, n_cap))  # squared: farther apart cannot surely touch
    for ic in range(rigid.size):
        c = rigid[ic]
        half_o = 0.5 * math.sqrt((b_o[0, c, 0] - a_o[0, c, 0]) ** 2
                                 + (b_o[0, c, 1] - a_o[0, c, 1]) ** 2
                                 + (b_o[0, c, 2] - a_o[0, c, 2]) ** 2) + 1e-9
        for r_ in range(3):
            mid_o[ic, r_] = 0.5 * (a_o[0, c, r_] + b_o[0, c, r_])
        for d in range(n_cap):
            reach[ic, d] = (half[d] + half_o + r[d] + r_o[c] + dev[c]) ** 2
            depth = r[d] + r_o[c] - dev[c]  # a sure touch needs the segments this close
            reach_dead[ic, d] = (half[d] + half_o + depth) ** 2 if depth >= 0.0 else -1.0
    dead = np.zeros(n, dtype=np.bool_)
    apart = np.ones(n, dtype=np.bool_)
    all_apart = True  # every live sample so far clears the rigid capsules
    mid = np.empty((n_cap, 3))
    hot_c, hot_d = -1, 0  # the capsule pair that last proved a sample dead: tried first
    for k in range(n):
        if not all_apart:
            apart[k] = False  # no longer asked: only whether every live sample is apart is used
        if hot_c >= 0:
            c = rigid[hot_c]
            g = segment_distance_scalar(
                a[k, hot_d, 0], a[k, hot_d, 1], a[k, hot_d, 2],
                b[k, hot_d, 0], b[k, hot_d, 1], b[k, hot_d, 2],
                a_o[0, c, 0], a_o[0, c, 1], a_o[0, c, 2],
                b_o[0, c, 0], b_o[0, c, 1], b_o[0, c, 2]) - (r[hot_d] + r_o[c])
            if g + dev[c] <= 0.0:
                dead[k], apart[k] = True, False
                continue
        for d in range(n_cap):
            for r_ in range(3):
                mid[d, r_] = 0.5 * (a[k, d, r_] + b[k, d, r_])
        for ic in range(rigid.size):
            c = rigid[ic]
            for d in range(n_cap):
                mx = mid[d, 0] - mid_o[ic, 0]
                my = mid[d, 1] - mid_o[ic, 1]
                mz = mid[d, 2] - mid_o[ic, 2]
                if mx * mx + my * my + mz * mz > (reach[ic, d] if apart[k] else reach_dead[ic, d]):
                    continue  # apart (or, once apart is moot, not surely touching)
                g = segment_distance_scalar(
                    a[k, d, 0], a[k, d, 1], a[k, d, 2], b[k, d, 0], b[k, d, 1], b[k, d, 2],
                    a_o[0, c, 0], a_o[0, c, 1], a_o[0, c, 2],
                    b_o[0, c, 0], b_o[0, c, 1], b_o[0, c, 2]) - (r[d] + r_o[c])
                if g - dev[c] <= 0.0:
                    apart[k] = False
                if g + dev[c] <= 0.0:
                    dead[k] = True
                    hot_c, hot_d = ic, d
                    break
            if dead[k]:
                break
        if not dead[k] and not apart[k]:
            all_apart = False
    return dead, apart


@njit(cache=True, error_model="numpy", inline="always")
def _rotate_row(x: float, y: float, z: float, f: np.ndarray, cq: float, sq: float
                ) -> tuple[float, float, float]:  # pragma: no cover
    """Row (x, y, z) of R times F (3 x 3 block of f) times Rz(q), as robot.link_poses."""
    t0 = x * f[0, 0] + y * f[1, 0] + z * f[2, 0]
    t1 = x * f[0, 1] + y * f[1, 1] + z * f[2, 1]
    t2 = x * f[0, 2] + y * f[1, 2] + z * f[2, 2]
    return cq * t0 + sq * t1, -sq * t0 + cq * t1, t2


@njit(cache=True, error_model="numpy")
def capsule_ends(q: np.ndarray, fixed: np.ndarray, base: np.ndarray, cap_link: np.ndarray,
                 cap_a: np.ndarray, cap_b: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover
    """World capsule ends of configurations q (n, 7): FK as robot.link_poses (p += R t,
    R = (R F) Rz(q_i)) from the base pose (4, 4), then a = R_L a_L + p_L; (n, C, 3) each.
    The frame is carried in scalars and each link's capsules placed as soon as it is known."""
    n, n_cap = q.shape[0], cap_link.shape[0]
    a = np.empty((n, n_cap, 3))
    b = np.empty((n, n_cap, 3))
    order = np.argsort(cap_link, kind="mergesort")
    for k in range(n):
        r00, r01, r02, p0 = base[0, 0], base[0, 1], base[0, 2], base[0, 3]
        r10, r11, r12, p1 = base[1, 0], base[1, 1], base[1, 2], base[1, 3]
        r20, r21, r22, p2 = base[2, 0], base[2, 1], base[2, 2], base[2, 3]
        j = 0
        for link in range(8):
            if link > 0:
                f = fixed[link - 1]
                p0 = p0 + (r00 * f[0, 3] + r01 * f[1, 3] + r02 * f[2, 3])
                p1 = p1 + (r10 * f[0, 3] + r11 * f[1, 3] + r12 * f[2, 3])
                p2 = p2 + (r20 * f[0, 3] + r21 * f[1, 3] + r22 * f[2, 3])
                cq, sq = math.cos(q[k, link - 1]), math.sin(q[k, link - 1])
                r00, r01, r02 = _rotate_row(r00, r01, r02, f, cq, sq)
                r10, r11, r12 = _rotate_row(r10, r11, r12, f, cq, sq)
                r20, r21, r22 = _rotate_row(r20, r21, r22, f, cq, sq)
            while j < n_cap and cap_link[order[j]] == link:
                c = order[j]
                x, y, z = cap_a[c, 0], cap_a[c, 1], cap_a[c, 2]
                a[k, c, 0] = r00 * x + r01 * y + r02 * z + p0
                a[k, c, 1] = r10 * x + r11 * y + r12 * z + p1
                a[k, c, 2] = r20 * x + r21 * y + r22 * z + p2
                x, y, z = cap_b[c, 0], cap_b[c, 1], cap_b[c, 2]
                b[k, c, 0] = r00 * x + r01 * y + r02 * z + p0
                b[k, c, 1] = r10 * x + r11 * y + r12 * z + p1
                b[k, c, 2] = r20 * x + r21 * y + r22 * z + p2
                j += 1
    return a, b


@njit(cache=True, error_model="numpy")
def pair_values(s: np.ndarray, t: np.ndarray, s_count: np.ndarray, t_count: np.ndarray,
                w0: np.ndarray, w1: np.ndarray, mu0: np.ndarray, mu1: np.ndarray
                ) -> tuple[float, float, float, bool]:  # pragma: no cover
    """Compatible fraction, MD_arm0, MD_arm1 of one target pair from the kernel's sums over
    all samples (w0, w1 the weights, unit ones for a set of zero length), and whether every
    sample pair is compatible (then the paper's values apply, the other three unused)."""
    n0, n1 = s.size, t.size
    if s_count.sum() == n0 * n1:
        return 1.0, 0.0, 0.0, True
    compat = np.dot(w0, s)  # BLAS, as numpy's w0 @ s
    frac = compat / (_pairwise_sum(w0) * _pairwise_sum(w1))
    if compat <= 0.0:  # only zero-weight samples are compatible: unit weights instead
        w0, w1, s, t = np.ones(n0), np.ones(n1), s_count, t_count
    num0, den0 = np.dot(w0 * mu0, s), np.dot(w0, s)
    num1, den1 = np.dot(w1 * mu1, t), np.dot(w1, t)
    return frac, num0 / den0, num1 / den1, False


@njit(cache=True, error_model="numpy")
def _pairwise_sum(x: np.ndarray) -> float:  # pragma: no cover
    """Sum of x (1-D) by numpy's pairwise summation (blocks of 8 lanes below 128 elements)."""
    n = x.size
    if n < 8:
        total = 0.0
        for k in range(n):
            total += x[k]
        return total
    if n <= 128:
        r = np.empty(8)
        for j in range(8):
            r[j] = x[j]
        for k in range(8, n - n % 8, 8):
            for j in range(8):
                r[j] += x[k + j]
        total = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
        for k in range(n - n % 8, n):
            total += x[k]
        return total
    half = (n // 2) - (n // 2) % 8
    return _pairwise_sum(x[:half]) + _pairwise_sum(x[half:])


@njit(cache=True, error_model="numpy")
def _rows(x: np.ndarray, keep: np.ndarray) -> np.ndarray:  # pragma: no cover
    """x[keep] for a (n, C, 3) array and a (k,) index array."""
    out = np.empty((keep.size, x.shape[1], 3))
    for k in range(keep.size):
        out[k] = x[keep[k]]
    return out


@njit(cache=True, error_model="numpy")
def all_pairs_kernel(q0: np.ndarray, q1: np.ndarray, order0: np.ndarray, start0: np.ndarray,
                     order1: np.ndarray, start1: np.ndarray, arc0: np.ndarray,
                     arc1: np.ndarray, mu0_all: np.ndarray, mu1_all: np.ndarray,
                     fixed0: np.ndarray, base0: np.ndarray, link0: np.ndarray, ca0: np.ndarray,
                     cb0: np.ndarray, r0: np.ndarray, rigid0: np.ndarray, fixed1: np.ndarray,
                     base1: np.ndarray, link1: np.ndarray, ca1: np.ndarray, cb1: np.ndarray,
                     r1: np.ndarray, rigid1: np.ndarray, best_only: bool
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                np.ndarray, np.ndarray]:  # pragma: no cover
    """The capsule arm–arm check of every target pair in one compiled loop (arm_arm.py's
    pair_compatibility without mesh decisions): per pair capsule ends, touch_rigid both ways,
    pair_kernel on the live samples and pair_values.

    Returns:
        out (N, 5): feasible (0/1), compatible fraction, M_pair, MD_arm0, MD_arm1 (the last
        two NaN where every pair is compatible: the paper's values apply, frac 1);
        best (N, 2) int64: the best pair's sample indices (-1 where none); visited (N,).
    """
    n = start0.size - 1
    out = np.zeros((n, 5))
    best_ij = np.full((n, 2), -1, dtype=np.int64)
    visited = np.zeros(n, dtype=np.int64)
    c0, c1 = r0.size, r1.size
    band = np.zeros((c0, c1))
    for i in range(n):
        lo0, hi0, lo1, hi1 = start0[i], start0[i + 1], start1[i], start1[i + 1]
        if hi0 == lo0 or hi1 == lo1:
            continue
        idx0, idx1 = order0[lo0:hi0], order1[lo1:hi1]
        m0, m1 = idx0.size, idx1.size
        qa, qb = np.empty((m0, 7)), np.empty((m1, 7))
        w0, w1 = np.empty(m0), np.empty(m1)
        mu0, mu1 = np.empty(m0), np.empty(m1)
        for k in range(m0):
            qa[k] = q0[idx0[k]]
            w0[k], mu0[k] = arc0[idx0[k]], mu0_all[idx0[k]]
        for k in range(m1):
            qb[k] = q1[idx1[k]]
            w1[k], mu1[k] = arc1[idx1[k]], mu1_all[idx1[k]]
        if not w0.sum() > 0:
            w0 = np.ones(m0)
        if not w1.sum() > 0:
            w1 = np.ones(m1)
        a0, b0 = capsule_ends(qa, fixed0, base0, link0, ca0, cb0)
        a1, b1 = capsule_ends(qb, fixed1, base1, link1, ca1, cb1)
        dead0, apart0 = touch_rigid(a0, b0, r0, a1, b1, r1, rigid1)
        live0 = np.flatnonzero(~dead0)
        if live0.size == 0:  # no compatible pair: arm 1's test is not needed
            continue
        dead1, apart1 = touch_rigid(a1, b1, r1, a0, b0, r0, rigid0)
        live1 = np.flatnonzero(~dead1)
        if live1.size == 0:
            continue
        skip = np.zeros((c0, c1), dtype=np.bool_)
        if apart0[live0].all():
            for d in range(c1):
                if rigid1[d]:
                    skip[:, d] = True
        if apart1[live1].all():
            for c in range(c0):
                if rigid0[c]:
                    skip[c, :] = True
        sl, tl, scl, tcl, best, bi, bj, visited[i], _, _ = pair_kernel(
            _rows(a0, live0), _rows(b0, live0), r0, w0[live0], mu0[live0], _rows(a1, live1),
            _rows(b1, live1), r1, w1[live1], mu1[live1], skip, best_only, band)
        if bi < 0:
            continue
        out[i, 0] = 1.0
        out[i, 2] = best
        best_ij[i, 0], best_ij[i, 1] = idx0[live0[bi]], idx1[live1[bj]]
        if best_only:
            continue
        s, t, sc, tc = np.zeros(m0), np.zeros(m1), np.zeros(m0), np.zeros(m1)
        s[live0], sc[live0], t[live1], tc[live1] = sl, scl, tl, tcl
        frac, md0, md1, every = pair_values(s, t, sc, tc, w0, w1, mu0, mu1)
        out[i, 1] = frac
        out[i, 3], out[i, 4] = (np.nan, np.nan) if every else (md0, md1)
    return out, best_ij, visited
