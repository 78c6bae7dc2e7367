"""Compiled (numba) Filter stage and manipulability: FK, joint limits, capsule self-collision,
half-space obstacles and μ per sample, with exactly the formulas of clearance.py,
smm/segment_distance.py and robot/model.py but μ's determinant (LDLᵀ, not LU, in
manipulability_kernel.py); tests hold them equal to that reference and to PyBullet.

The samples within the limits are processed in blocks of `_LANES`: per sample only the limits
and cos/sin, then each stage as a loop over the block's lanes that LLVM vectorises (no fastmath:
the same IEEE operations as per sample, in the same order). Those loops index flat buffers, row
r of lane b at r * _LANES + b, with unsigned offsets: numba then adds no negative-index
wrap-around, and LLVM sees constant distances between the rows of one buffer.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.environment.segment_distance_kernel import segment_distance_scalar
from smmdesign.smm.filter.lanes import _HULL_PREFIX, _LANES, _ROW, _TIP
from smmdesign.smm.filter.manipulability_kernel import _manipulability


@njit(cache=True, inline="always", error_model="numpy")
def _segment_distance(ca: np.ndarray, cb: np.ndarray, i: int, j: int) -> float:
    """Distance between segments ca[i]-cb[i] and ca[j]-cb[j] (same steps as segment_distance.py)."""
    return segment_distance_scalar(ca[i, 0], ca[i, 1], ca[i, 2], cb[i, 0], cb[i, 1], cb[i, 2],
                                   ca[j, 0], ca[j, 1], ca[j, 2], cb[j, 0], cb[j, 1], cb[j, 2])


@njit(cache=True, error_model="numpy")
def _forward(lp: np.ndarray, trig: np.ndarray, fixed: np.ndarray,
             nb: np.uint64) -> None:  # pragma: no cover
    """FK of nb lanes into lp (link 0 preset): p += R t, R = (R F) Rz(q_i) per joint, with
    fixed[i] = [F t] and cos, sin of q_i in rows i, 7 + i of trig."""
    r = _ROW
    for i in range(7):
        f00, f01, f02, f03 = fixed[i, 0, 0], fixed[i, 0, 1], fixed[i, 0, 2], fixed[i, 0, 3]
        f10, f11, f12, f13 = fixed[i, 1, 0], fixed[i, 1, 1], fixed[i, 1, 2], fixed[i, 1, 3]
        f20, f21, f22, f23 = fixed[i, 2, 0], fixed[i, 2, 1], fixed[i, 2, 2], fixed[i, 2, 3]
        io = np.uint64(12 * i) * r[1]
        co = np.uint64(i) * r[1]
        for b in range(nb):
            x, y = io + b, io + r[12] + b
            r00, r01, r02 = lp[x], lp[x + r[1]], lp[x + r[2]]
            r10, r11, r12 = lp[x + r[3]], lp[x + r[4]], lp[x + r[5]]
            r20, r21, r22 = lp[x + r[6]], lp[x + r[7]], lp[x + r[8]]
            lp[y + r[9]] = ((lp[x + r[9]] + r00 * f03) + r01 * f13) + r02 * f23
            lp[y + r[10]] = ((lp[x + r[10]] + r10 * f03) + r11 * f13) + r12 * f23
            lp[y + r[11]] = ((lp[x + r[11]] + r20 * f03) + r21 * f13) + r22 * f23
            t00 = r00 * f00 + r01 * f10 + r02 * f20
            t01 = r00 * f01 + r01 * f11 + r02 * f21
            t02 = r00 * f02 + r01 * f12 + r02 * f22
            t10 = r10 * f00 + r11 * f10 + r12 * f20
            t11 = r10 * f01 + r11 * f11 + r12 * f21
            t12 = r10 * f02 + r11 * f12 + r12 * f22
            t20 = r20 * f00 + r21 * f10 + r22 * f20
            t21 = r20 * f01 + r21 * f11 + r22 * f21
            t22 = r20 * f02 + r21 * f12 + r22 * f22
            c, s = trig[co + b], trig[co + r[7] + b]
            lp[y], lp[y + r[1]], lp[y + r[2]] = c * t00 + s * t01, -s * t00 + c * t01, t02
            lp[y + r[3]], lp[y + r[4]], lp[y + r[5]] = c * t10 + s * t11, -s * t10 + c * t11, t12
            lp[y + r[6]], lp[y + r[7]], lp[y + r[8]] = c * t20 + s * t21, -s * t20 + c * t21, t22


@njit(cache=True, error_model="numpy")
def _centres(lp: np.ndarray, cap_row: np.ndarray, mid: np.ndarray, cen: np.ndarray,
             nb: np.uint64) -> None:  # pragma: no cover
    """Bounding-sphere centres (rows 3c..3c+2 of cen) of the capsules, from their link-frame
    midpoints, for nb lanes."""
    r = _ROW
    for c_ in range(mid.shape[0]):
        lo = cap_row[c_]
        co = np.uint64(3 * c_) * r[1]
        m0, m1, m2 = mid[c_, 0], mid[c_, 1], mid[c_, 2]
        for b in range(nb):
            x, y = lo + b, co + b
            cen[y] = lp[x] * m0 + lp[x + r[1]] * m1 + lp[x + r[2]] * m2 + lp[x + r[9]]
            cen[y + r[1]] = (lp[x + r[3]] * m0 + lp[x + r[4]] * m1 + lp[x + r[5]] * m2
                             + lp[x + r[10]])
            cen[y + r[2]] = (lp[x + r[6]] * m0 + lp[x + r[7]] * m1 + lp[x + r[8]] * m2
                             + lp[x + r[11]])


@njit(cache=True, error_model="numpy")
def _sphere_pairs(cen: np.ndarray, pair_i: np.ndarray, pair_j: np.ndarray, reach: np.ndarray,
                  best: np.ndarray, touch: np.ndarray, n_touch: np.ndarray, first: np.ndarray,
                  nb: np.uint64) -> None:  # pragma: no cover
    """Bounding-sphere test of every capsule pair for nb lanes: best = min clearance of the
    spheres that are apart (a lower bound on their capsules'), touch (row p) = 1 where the
    spheres of pair p overlap, n_touch = their count, first = the first such p (inf if none)."""
    r = _ROW
    for b in range(nb):
        best[b] = math.inf
        n_touch[b] = 0.0
        first[b] = math.inf
    for p in range(pair_i.shape[0]):
        io = np.uint64(3 * pair_i[p]) * r[1]
        jo = np.uint64(3 * pair_j[p]) * r[1]
        po = np.uint64(p) * r[1]
        rr = reach[p]
        r2 = rr * rr
        fp = float(p)
        for b in range(nb):
            x, y = io + b, jo + b
            sx = cen[x] - cen[y]
            sy = cen[x + r[1]] - cen[y + r[1]]
            sz = cen[x + r[2]] - cen[y + r[2]]
            c2 = sx * sx + sy * sy + sz * sz
            apart = c2 > r2
            best[b] = min(best[b], math.sqrt(c2) - rr if apart else math.inf)
            hit = 0.0 if apart else 1.0
            touch[po + b] = hit
            n_touch[b] += hit
            first[b] = min(first[b], fp if hit != 0.0 else math.inf)


@njit(cache=True, error_model="numpy")
def _halfspaces(lp: np.ndarray, cap_row: np.ndarray, cap_a: np.ndarray, cap_b: np.ndarray,
                cap_r: np.ndarray, moving: np.ndarray, hs_normal: np.ndarray,
                hs_offset: np.ndarray, cap_part: np.ndarray, part_slack: np.ndarray,
                hull: np.ndarray, hull_n: np.ndarray, hull_r: np.ndarray, gpart: np.ndarray,
                hbest: np.ndarray, nb: np.uint64) -> None:  # pragma: no cover
    """Minimum clearance of the moving capsules from the half-spaces n·x <= offset for nb
    lanes (inf without half-spaces), from the endpoints as in the reference, per part (row p
    of gpart); a part whose capsules touch by less than its slack part_slack[p] gets the
    clearance of its mesh instead: the lowest of its hull vertices hull[p, :hull_n[p]] (the
    first _HULL_PREFIX decide when one of them is in the solid, or when all are farther than
    hull_r[p], the distance within which they lie of every vertex; else all are scanned)."""
    r = _ROW
    for b in range(nb):
        hbest[b] = math.inf
    n_part = part_slack.shape[0]
    for h in range(hs_offset.shape[0]):
        n0, n1, n2 = hs_normal[h, 0], hs_normal[h, 1], hs_normal[h, 2]
        off = hs_offset[h]
        for p in range(n_part):
            po = np.uint64(p) * r[1]
            for b in range(nb):
                gpart[po + b] = math.inf
        for c_ in range(cap_row.shape[0]):
            if not moving[c_]:
                continue
            lo = cap_row[c_]
            po = np.uint64(cap_part[c_]) * r[1]
            a0, a1, a2 = cap_a[c_, 0], cap_a[c_, 1], cap_a[c_, 2]
            e0, e1, e2 = cap_b[c_, 0], cap_b[c_, 1], cap_b[c_, 2]
            rad = cap_r[c_]
            for b in range(nb):
                x = lo + b
                g00, g01, g02 = lp[x], lp[x + r[1]], lp[x + r[2]]
                g10, g11, g12 = lp[x + r[3]], lp[x + r[4]], lp[x + r[5]]
                g20, g21, g22 = lp[x + r[6]], lp[x + r[7]], lp[x + r[8]]
                t0, t1, t2 = lp[x + r[9]], lp[x + r[10]], lp[x + r[11]]
                da = ((g00 * a0 + g01 * a1 + g02 * a2 + t0) * n0
                      + (g10 * a0 + g11 * a1 + g12 * a2 + t1) * n1
                      + (g20 * a0 + g21 * a1 + g22 * a2 + t2) * n2)
                db = ((g00 * e0 + g01 * e1 + g02 * e2 + t0) * n0
                      + (g10 * e0 + g11 * e1 + g12 * e2 + t1) * n1
                      + (g20 * e0 + g21 * e1 + g22 * e2 + t2) * n2)
                gpart[po + b] = min(gpart[po + b], min(da, db) - off - rad)
        for p in range(n_part):
            po = np.uint64(p) * r[1]
            slack = part_slack[p]
            lo = np.uint64(12 * p) * r[1]  # parts 0..7 with slack are links 0..7
            for b in range(nb):
                g = gpart[po + b]
                if slack > 0.0 and -slack < g <= 0.0:  # within the slack: the mesh decides
                    x = lo + b
                    u0 = lp[x] * n0 + lp[x + r[3]] * n1 + lp[x + r[6]] * n2  # R^T n
                    u1 = lp[x + r[1]] * n0 + lp[x + r[4]] * n1 + lp[x + r[7]] * n2
                    u2 = lp[x + r[2]] * n0 + lp[x + r[5]] * n1 + lp[x + r[8]] * n2
                    at = (lp[x + r[9]] * n0 + lp[x + r[10]] * n1 + lp[x + r[11]] * n2) - off
                    low = math.inf
                    head = min(hull_n[p], _HULL_PREFIX)
                    for v in range(head):
                        low = min(low, hull[p, v, 0] * u0 + hull[p, v, 1] * u1
                                  + hull[p, v, 2] * u2)
                    if low + at > 0.0 and low + at - hull_r[p] <= 0.0:
                        for v in range(head, hull_n[p]):
                            low = min(low, hull[p, v, 0] * u0 + hull[p, v, 1] * u1
                                      + hull[p, v, 2] * u2)
                        g = low + at
                    elif low + at > 0.0:
                        g = low + at - hull_r[p]  # a lower bound, > 0: apart
                    else:
                        g = low + at
                hbest[b] = min(hbest[b], g)


@njit(cache=True, error_model="numpy")
def filter_kernel(q: np.ndarray, target: np.ndarray, flange_targets: np.ndarray,
                  fixed: np.ndarray, tool: np.ndarray, limits: np.ndarray, cap_link: np.ndarray,
                  cap_a: np.ndarray, cap_b: np.ndarray, cap_r: np.ndarray, pair_i: np.ndarray,
                  pair_j: np.ndarray, moving: np.ndarray, hs_normal: np.ndarray,
                  hs_offset: np.ndarray, cap_part: np.ndarray, part_slack: np.ndarray,
                  hull: np.ndarray, hull_n: np.ndarray, hull_r: np.ndarray,
                  out: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                             np.ndarray] | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                             np.ndarray]:  # pragma: no cover
    """Per sample: flange pose error, within limits, self clearance, half-space clearance, μ.

    Samples outside the joint limits get no FK (error 0, μ 0). Clearances are only computed
    where the earlier stages passed (NaN otherwise); the self clearance has the exact sign (the
    verdict) but is a bound where it is not the minimum (a lower bound where positive).
    The half-space clearance is per part (cap_part (C,): link, or a tool capsule's own part):
    a part with part_slack > 0 touching by less than it is decided on its hull vertices
    (hull (P, V, 3), hull_n (P,), hull_r (P,); part_slack all 0: the capsules alone).
    out: the five (n,) arrays to write (self_cl and hs_cl filled with NaN), else new ones:
    numpy's allocation comes in huge pages where the system allows, numba's in 4 kB pages, a
    page fault each.
    """
    n = q.shape[0]
    n_cap = cap_link.shape[0]
    n_pair = pair_i.shape[0]
    if out is None:
        err, within, mu = np.empty(n), np.empty(n, dtype=np.bool_), np.empty(n)
        self_cl, hs_cl = np.full(n, np.nan), np.full(n, np.nan)
    else:
        err, within, self_cl, hs_cl, mu = out
    # Capsule bounding spheres about the midpoints, and per pair the sum of their radii.
    mid = 0.5 * (cap_a + cap_b)
    bound = np.empty(n_cap)
    for c_ in range(n_cap):
        half = 0.0
        for r_ in range(3):
            half += (cap_b[c_, r_] - cap_a[c_, r_]) ** 2
        bound[c_] = 0.5 * math.sqrt(half) + cap_r[c_]
    reach = np.empty(n_pair)
    for p in range(n_pair):
        reach[p] = bound[pair_i[p]] + bound[pair_j[p]]
    cap_row = np.empty(n_cap, dtype=np.uint64)  # first row of the capsule's link pose
    for c_ in range(n_cap):
        cap_row[c_] = np.uint64(12 * cap_link[c_] * _LANES)
    # Block buffers (rows of _LANES): link poses and tool point, cos/sin, capsule centres,
    # the pair stage, μ accumulators; lane_k = sample of each lane.
    lp = np.zeros((_TIP + 3) * _LANES)
    for b in range(_LANES):  # the base frame
        lp[b] = lp[4 * _LANES + b] = lp[8 * _LANES + b] = 1.0
    trig = np.empty(14 * _LANES)
    cen = np.empty(3 * n_cap * _LANES)
    best = np.empty(_LANES)
    touch = np.empty(max(n_pair, 1) * _LANES)
    n_touch = np.empty(_LANES)
    first = np.empty(_LANES)
    hbest = np.empty(_LANES)
    gpart = np.empty(max(part_slack.shape[0], 1) * _LANES)
    acc = np.empty(21 * _LANES)
    mub = np.empty(_LANES)
    lane_k = np.empty(_LANES, dtype=np.int64)
    ca = np.empty((n_cap, 3))
    cb = np.empty((n_cap, 3))
    stamp = np.full(n_cap, -1)  # == k: endpoints of the capsule computed for sample k
    k = 0
    while k < n:
        nb = 0
        while k < n and nb < _LANES:  # fill a block with the next samples within the limits
            ok = True
            for j in range(7):
                if q[k, j] < limits[j, 0] or q[k, j] > limits[j, 1]:
                    ok = False
            within[k] = ok
            if not ok:  # not a configuration of the robot: no FK, μ = 0
                err[k] = 0.0
                mu[k] = 0.0
                k += 1
                continue
            for i in range(7):
                qi = q[k, i]
                c, s = math.cos(qi), math.sin(qi)  # one sincos call (a single load of q)
                trig[i * _LANES + nb] = c
                trig[(7 + i) * _LANES + nb] = s
            lane_k[nb] = k
            nb += 1
            k += 1
        if nb == 0:
            continue
        nbu = np.uint64(nb)
        _forward(lp, trig, fixed, nbu)
        for b in range(nb):  # flange pose error and tool point
            kk = lane_k[b]
            t = target[kk]
            o = 12 * 7 * _LANES + b
            e = 0.0
            for r_ in range(3):
                for c_ in range(3):
                    e = max(e, abs(lp[o + (3 * r_ + c_) * _LANES] - flange_targets[t, r_, c_]))
                e = max(e, abs(lp[o + (9 + r_) * _LANES] - flange_targets[t, r_, 3]))
            err[kk] = e
            for r_ in range(3):
                lp[(_TIP + r_) * _LANES + b] = (lp[o + 3 * r_ * _LANES] * tool[0]
                                                + lp[o + (3 * r_ + 1) * _LANES] * tool[1]
                                                + lp[o + (3 * r_ + 2) * _LANES] * tool[2]
                                                + lp[o + (9 + r_) * _LANES])
        # Self collision. Verdict-exact shortcut: pairs whose bounding spheres are apart cannot
        # touch (their clearance is bounded by the spheres'), the others get the exact segment
        # distance until the first touching pair decides; `best` is then a bound, not the min.
        _centres(lp, cap_row, mid, cen, nbu)
        _sphere_pairs(cen, pair_i, pair_j, reach, best, touch, n_touch, first, nbu)
        for b in range(nb):  # exact distances of the pairs with overlapping spheres
            left = n_touch[b]
            if left == 0.0:
                continue
            kk = lane_k[b]
            p = int(first[b])
            while left > 0.0 and best[b] > 0.0:
                if touch[p * _LANES + b] != 0.0:
                    left -= 1.0
                    i, j = pair_i[p], pair_j[p]
                    for c_ in (i, j):  # capsule endpoints, once per sample
                        if stamp[c_] != kk:
                            stamp[c_] = kk
                            o = 12 * cap_link[c_] * _LANES + b
                            for r_ in range(3):
                                x = o + 3 * r_ * _LANES
                                g0, g1, g2 = lp[x], lp[x + _LANES], lp[x + 2 * _LANES]
                                tr = lp[o + (9 + r_) * _LANES]
                                ca[c_, r_] = (g0 * cap_a[c_, 0] + g1 * cap_a[c_, 1]
                                              + g2 * cap_a[c_, 2] + tr)
                                cb[c_, r_] = (g0 * cap_b[c_, 0] + g1 * cap_b[c_, 1]
                                              + g2 * cap_b[c_, 2] + tr)
                    dist = _segment_distance(ca, cb, i, j) - (cap_r[i] + cap_r[j])
                    best[b] = min(best[b], dist)
                p += 1
        # Half-spaces (kept where self collision passed) and μ.
        _halfspaces(lp, cap_row, cap_a, cap_b, cap_r, moving, hs_normal, hs_offset, cap_part,
                    part_slack, hull, hull_n, hull_r, gpart, hbest, nbu)
        _manipulability(lp, acc, mub, nbu)
        for b in range(nb):
            kk = lane_k[b]
            self_cl[kk] = best[b]
            if best[b] > 0.0:
                hs_cl[kk] = hbest[b]
            mu[kk] = mub[b]
    return err, within, self_cl, hs_cl, mu
