"""Compiled (numba) per-target-pair parts of the arm–arm check around the pair kernel
(arm_arm_kernel.py): the capsule ends of the samples, the near-rigid test that drops samples
touching the other arm's near-rigid capsules in all its samples, the sums of the pair values,
and one loop over every target pair of a design (arm_arm.py, capsules alone).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.environment.segment_distance_kernel import segment_distance_scalar
from smmdesign.smm.pairing.arm_arm_kernel import BOUND_SLACK, pair_kernel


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
            dev[c] = math.sqrt(far) + BOUND_SLACK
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
