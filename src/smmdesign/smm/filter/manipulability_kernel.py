"""Compiled (numba) manipulability μ = sqrt(det(J Jᵀ)) of the tool point for a block of lanes
of the Filter kernel (filter_kernel.py), from the link poses it has computed.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from smmdesign.smm.filter.lanes import _N_LINK, _ROW, _TIP


@njit(cache=True, error_model="numpy")
def _manipulability(lp: np.ndarray, acc: np.ndarray, mu: np.ndarray,
                    nb: np.uint64) -> None:  # pragma: no cover
    """μ = sqrt(det(J Jᵀ)) of the tool point's geometric Jacobian for nb lanes: J Jᵀ by its
    upper triangle (21 rows of acc), det by an unpivoted LDLᵀ.

    J Jᵀ is symmetric positive semi-definite, which LDLᵀ needs no pivoting for: det is the
    product of the pivots, and a pivot <= 0 means singular to working precision, so μ = 0
    (as det <= 0 gives in the reference; never NaN).
    """
    r = _ROW
    for s in range(21):
        so = np.uint64(s) * r[1]
        for b in range(nb):
            acc[so + b] = 0.0
    tip = np.uint64(_TIP) * r[1]
    for i in range(1, _N_LINK):
        zo = np.uint64(12 * i) * r[1]
        for b in range(nb):
            x, t = zo + b, tip + b
            z0, z1, z2 = lp[x + r[2]], lp[x + r[5]], lp[x + r[8]]
            dx0 = lp[t] - lp[x + r[9]]
            dx1 = lp[t + r[1]] - lp[x + r[10]]
            dx2 = lp[t + r[2]] - lp[x + r[11]]
            v0 = z1 * dx2 - z2 * dx1
            v1 = z2 * dx0 - z0 * dx2
            v2 = z0 * dx1 - z1 * dx0
            acc[b] += v0 * v0
            acc[b + r[1]] += v0 * v1
            acc[b + r[2]] += v0 * v2
            acc[b + r[3]] += v0 * z0
            acc[b + r[4]] += v0 * z1
            acc[b + r[5]] += v0 * z2
            acc[b + r[6]] += v1 * v1
            acc[b + r[7]] += v1 * v2
            acc[b + r[8]] += v1 * z0
            acc[b + r[9]] += v1 * z1
            acc[b + r[10]] += v1 * z2
            acc[b + r[11]] += v2 * v2
            acc[b + r[12]] += v2 * z0
            acc[b + r[13]] += v2 * z1
            acc[b + r[14]] += v2 * z2
            acc[b + r[15]] += z0 * z0
            acc[b + r[16]] += z0 * z1
            acc[b + r[17]] += z0 * z2
            acc[b + r[18]] += z1 * z1
            acc[b + r[19]] += z1 * z2
            acc[b + r[20]] += z2 * z2
    for b in range(nb):
        a00, a01, a02, a03, a04, a05 = (acc[b], acc[b + r[1]], acc[b + r[2]], acc[b + r[3]],
                                        acc[b + r[4]], acc[b + r[5]])
        a11, a12, a13, a14, a15 = (acc[b + r[6]], acc[b + r[7]], acc[b + r[8]], acc[b + r[9]],
                                   acc[b + r[10]])
        a22, a23, a24, a25 = acc[b + r[11]], acc[b + r[12]], acc[b + r[13]], acc[b + r[14]]
        a33, a34, a35 = acc[b + r[15]], acc[b + r[16]], acc[b + r[17]]
        a44, a45, a55 = acc[b + r[18]], acc[b + r[19]], acc[b + r[20]]
        d0 = a00
        l10, l20, l30, l40, l50 = a01 / d0, a02 / d0, a03 / d0, a04 / d0, a05 / d0
        b11 = a11 - l10 * a01
        b12 = a12 - l10 * a02
        b13 = a13 - l10 * a03
        b14 = a14 - l10 * a04
        b15 = a15 - l10 * a05
        b22 = a22 - l20 * a02
        b23 = a23 - l20 * a03
        b24 = a24 - l20 * a04
        b25 = a25 - l20 * a05
        b33 = a33 - l30 * a03
        b34 = a34 - l30 * a04
        b35 = a35 - l30 * a05
        b44 = a44 - l40 * a04
        b45 = a45 - l40 * a05
        b55 = a55 - l50 * a05
        d1 = b11
        l21, l31, l41, l51 = b12 / d1, b13 / d1, b14 / d1, b15 / d1
        c22 = b22 - l21 * b12
        c23 = b23 - l21 * b13
        c24 = b24 - l21 * b14
        c25 = b25 - l21 * b15
        c33 = b33 - l31 * b13
        c34 = b34 - l31 * b14
        c35 = b35 - l31 * b15
        c44 = b44 - l41 * b14
        c45 = b45 - l41 * b15
        c55 = b55 - l51 * b15
        d2 = c22
        l32, l42, l52 = c23 / d2, c24 / d2, c25 / d2
        e33 = c33 - l32 * c23
        e34 = c34 - l32 * c24
        e35 = c35 - l32 * c25
        e44 = c44 - l42 * c24
        e45 = c45 - l42 * c25
        e55 = c55 - l52 * c25
        d3 = e33
        l43, l53 = e34 / d3, e35 / d3
        f44 = e44 - l43 * e34
        f45 = e45 - l43 * e35
        f55 = e55 - l53 * e35
        d4 = f44
        d5 = f55 - (f45 / d4) * f45
        ok = (d0 > 0.0) & (d1 > 0.0) & (d2 > 0.0) & (d3 > 0.0) & (d4 > 0.0) & (d5 > 0.0)
        mu[b] = math.sqrt(d0 * d1 * d2 * d3 * d4 * d5) if ok else 0.0
