"""Compiled (numba) closed form: the 8 IK branches per q7 (ik.py's formulas). Tests hold them
equal to the numpy reference; the sweep is in sweep_kernel.py, the linking in link_kernel.py,
the joint-space distances they share in smm/angles.py.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always", error_model="numpy")
def _wrap_near(q: float, low: float) -> float:
    """q mapped into [low, low + 2π): one turn added or removed (the usual case), else `%`."""
    if q < low:
        q += _TWO_PI
        if q < low:
            return low + (q - low) % _TWO_PI
    elif q >= low + _TWO_PI:
        q -= _TWO_PI
        if q >= low + _TWO_PI:
            return low + (q - low) % _TWO_PI
    return q


@njit(cache=True, error_model="numpy")
def _ik_row(fl: np.ndarray, q7k: float, qout: np.ndarray, qi: int, mout: np.ndarray, mi: int,
            consts: np.ndarray, only: int = -1) -> None:  # pragma: no cover - compiled
    """The 8 closed-form branches at one q7: qout[qi] (8, 7) and margins mout[mi] (8,) of
    flange fl (rows by index: a view per call would cost atomic reference counts).

    With only = b in 0..7, just branch b is computed (the other entries are left unset).

    Same formulas as ik.ik_fixed_q7_margin, arranged for speed (one
    compiled function, not inlined, so that the kernels calling it at several sites compile fast):
    - constants are read into scalars first: an array read inside a loop costs an atomic
      reference-count increment and decrement on every call;
    - cos/sin of q6 and q5 without trig calls: q6 = phi ∓ acos(x) with cos phi = alpha / r,
      sin phi = beta / r, cos(acos x) = x, sin(acos x) = sqrt((1 - x)(1 + x)); q5 is the
      angle from (m0, m1) to (u0, u1), one atan2 of their cross and dot products;
    - only the entries of R0_3 that the ZYZ angles use; angles wrapped by adding one turn;
    - a q4 root with m6 > 0 (its four branches do not exist) gets margin max(m4, m6) and
      q = 0, as for m4 > 0, without further work.
    q4, m4, m6 and hence all margins are computed as in the reference (to the bit); the rest
    agrees to rounding (ill-conditioned only where the angles are: q2 near 0, folds).
    """
    # Constants as scalars (layout of ik.ArmGeometry.packed).
    r4_00, r4_01, r4_02 = consts[0], consts[1], consts[2]
    r4_10, r4_11, r4_12 = consts[3], consts[4], consts[5]
    r4_20, r4_21, r4_22 = consts[6], consts[7], consts[8]
    r5_00, r5_01, r5_02 = consts[9], consts[10], consts[11]
    r5_10, r5_11, r5_12 = consts[12], consts[13], consts[14]
    r5_20, r5_21, r5_22 = consts[15], consts[16], consts[17]
    f00, f01, f02 = consts[18], consts[19], consts[20]
    f10, f11, f12 = consts[21], consts[22], consts[23]
    f20, f21, f22 = consts[24], consts[25], consts[26]
    r7_00, r7_01, r7_02 = consts[27], consts[28], consts[29]
    r7_10, r7_11, r7_12 = consts[30], consts[31], consts[32]
    r7_20, r7_21, r7_22 = consts[33], consts[34], consts[35]
    p5_0, p5_1, p5_2 = consts[36], consts[37], consts[38]
    p7_0, p7_1, p7_2 = consts[39], consts[40], consts[41]
    c0_0, c0_1, c0_2 = consts[42], consts[43], consts[44]
    h0, h1, h2 = consts[45], consts[46], consts[47]
    kk, bq, cq = consts[48], consts[49], consts[50]
    sh0, sh1, sh2 = consts[51], consts[52], consts[53]
    lo1, lo2, lo3 = consts[54], consts[55], consts[56]
    lo4, lo5, lo6 = consts[57], consts[58], consts[59]
    lo7 = consts[60]
    c7, s7 = math.cos(q7k), math.sin(q7k)
    # a = R_fl Rz(q7)ᵀ; R6 = a R7ᵀ (rows g*, k*, z*); d = W - S with W = o_fl - R6 p7.
    a00, a01, a02 = c7 * fl[0, 0] - s7 * fl[0, 1], s7 * fl[0, 0] + c7 * fl[0, 1], fl[0, 2]
    a10, a11, a12 = c7 * fl[1, 0] - s7 * fl[1, 1], s7 * fl[1, 0] + c7 * fl[1, 1], fl[1, 2]
    a20, a21, a22 = c7 * fl[2, 0] - s7 * fl[2, 1], s7 * fl[2, 0] + c7 * fl[2, 1], fl[2, 2]
    g0 = a00 * r7_00 + a01 * r7_01 + a02 * r7_02
    g1 = a00 * r7_10 + a01 * r7_11 + a02 * r7_12
    g2 = a00 * r7_20 + a01 * r7_21 + a02 * r7_22
    k0 = a10 * r7_00 + a11 * r7_01 + a12 * r7_02
    k1 = a10 * r7_10 + a11 * r7_11 + a12 * r7_12
    k2 = a10 * r7_20 + a11 * r7_21 + a12 * r7_22
    z0 = a20 * r7_00 + a21 * r7_01 + a22 * r7_02
    z1 = a20 * r7_10 + a21 * r7_11 + a22 * r7_12
    z2 = a20 * r7_20 + a21 * r7_21 + a22 * r7_22
    d0 = fl[0, 3] - (g0 * p7_0 + g1 * p7_1 + g2 * p7_2) - sh0
    d1 = fl[1, 3] - (k0 * p7_0 + k1 * p7_1 + k2 * p7_2) - sh1
    d2 = fl[2, 3] - (z0 * p7_0 + z1 * p7_1 + z2 * p7_2) - sh2
    # q4: B cos q4 + C sin q4 = |d|² - K.
    r4n = math.hypot(bq, cq)
    gam4 = d0 * d0 + d1 * d1 + d2 * d2 - kk
    m4 = abs(gam4) / r4n - 1.0 if r4n > 1e-12 else math.inf
    if m4 > 0.0:  # wrist out of reach: no branch exists
        for b in range(8):
            for j in range(7):
                qout[qi, b, j] = 0.0
            mout[mi, b] = m4
        return
    ratio4 = min(1.0, max(-1.0, gam4 / r4n if m4 <= 0.0 else 0.0))
    phi4 = math.atan2(cq, bq)
    delta4 = math.acos(ratio4)
    qw7 = _wrap_near(q7k, lo7)
    # w = R6ᵀ d; q6: alpha cos q6 + beta sin q6 = gamma(q4).
    w0 = g0 * d0 + k0 * d1 + z0 * d2
    w1 = g1 * d0 + k1 * d1 + z1 * d2
    w2 = g2 * d0 + k2 * d1 + z2 * d2
    alpha = h0 * w0 + h1 * w1
    beta = h1 * w0 - h0 * w1
    r6n = math.hypot(alpha, beta)
    if r6n > 1e-12:
        phi6 = math.atan2(beta, alpha)
        cf6, sf6 = alpha / r6n, beta / r6n
    else:
        phi6, cf6, sf6 = 0.0, 0.0, 0.0
    for s4 in range(2):
        if only >= 0 and s4 != only >> 2:
            continue
        q4 = phi4 - delta4 if s4 == 0 else phi4 + delta4
        # cos/sin of the rounded q4 (not from ratio4 as for q6): q6, q5 depend on it steeply
        # near folds, and this keeps u, m6 and the margins equal to the reference's.
        c4, sn4 = math.cos(q4), math.sin(q4)
        rp0, rp1, rp2 = c4 * p5_0 - sn4 * p5_1, sn4 * p5_0 + c4 * p5_1, p5_2
        v0 = c0_0 + r4_00 * rp0 + r4_01 * rp1 + r4_02 * rp2
        v1 = c0_1 + r4_10 * rp0 + r4_11 * rp1 + r4_12 * rp2
        v2 = c0_2 + r4_20 * rp0 + r4_21 * rp1 + r4_22 * rp2
        x0 = r4_00 * v0 + r4_10 * v1 + r4_20 * v2
        x1 = r4_01 * v0 + r4_11 * v1 + r4_21 * v2
        x2 = r4_02 * v0 + r4_12 * v1 + r4_22 * v2
        y0, y1, y2 = c4 * x0 + sn4 * x1, -sn4 * x0 + c4 * x1, x2
        u0 = r5_00 * y0 + r5_10 * y1 + r5_20 * y2
        u1 = r5_01 * y0 + r5_11 * y1 + r5_21 * y2
        u2 = r5_02 * y0 + r5_12 * y1 + r5_22 * y2
        gam6 = u2 - h2 * w2
        base = 4 * s4
        if not r6n > 1e-12:  # degenerate pointing problem: margin inf, no branch
            for b in range(base, base + 4):
                for j in range(7):
                    qout[qi, b, j] = 0.0
                mout[mi, b] = math.inf
            continue
        m6 = abs(gam6) / r6n - 1.0
        mm = max(m4, m6)
        if m6 > 0.0:  # wrist direction out of reach: these four branches do not exist
            for b in range(base, base + 4):
                for j in range(7):
                    qout[qi, b, j] = 0.0
                mout[mi, b] = mm
            continue
        ratio6 = min(1.0, max(-1.0, gam6 / r6n))
        delta6 = math.acos(ratio6)
        sd6 = math.sqrt((1.0 - ratio6) * (1.0 + ratio6))
        qw4 = _wrap_near(q4, lo4)
        # a = R4 Rz(q4) R5 (the flange-based a above is no longer needed).
        t00, t01 = c4 * r4_00 + sn4 * r4_01, -sn4 * r4_00 + c4 * r4_01
        t10, t11 = c4 * r4_10 + sn4 * r4_11, -sn4 * r4_10 + c4 * r4_11
        t20, t21 = c4 * r4_20 + sn4 * r4_21, -sn4 * r4_20 + c4 * r4_21
        t02, t12, t22 = r4_02, r4_12, r4_22
        a00 = t00 * r5_00 + t01 * r5_10 + t02 * r5_20
        a01 = t00 * r5_01 + t01 * r5_11 + t02 * r5_21
        a02 = t00 * r5_02 + t01 * r5_12 + t02 * r5_22
        a10 = t10 * r5_00 + t11 * r5_10 + t12 * r5_20
        a11 = t10 * r5_01 + t11 * r5_11 + t12 * r5_21
        a12 = t10 * r5_02 + t11 * r5_12 + t12 * r5_22
        a20 = t20 * r5_00 + t21 * r5_10 + t22 * r5_20
        a21 = t20 * r5_01 + t21 * r5_11 + t22 * r5_21
        a22 = t20 * r5_02 + t21 * r5_12 + t22 * r5_22
        nu2 = u0 * u0 + u1 * u1
        for s6 in range(2):
            if only >= 0 and s6 != (only >> 1) & 1:
                continue
            if s6 == 0:
                q6 = phi6 - delta6
                c6, sn6 = cf6 * ratio6 + sf6 * sd6, sf6 * ratio6 - cf6 * sd6
            else:
                q6 = phi6 + delta6
                c6, sn6 = cf6 * ratio6 - sf6 * sd6, sf6 * ratio6 + cf6 * sd6
            rw0, rw1, rw2 = c6 * w0 - sn6 * w1, sn6 * w0 + c6 * w1, w2
            m0 = f00 * rw0 + f01 * rw1 + f02 * rw2
            m1 = f10 * rw0 + f11 * rw1 + f12 * rw2
            # q5 = atan2(u1, u0) - atan2(m1, m0), the angle from (m0, m1) to (u0, u1).
            dot, crs = u0 * m0 + u1 * m1, u1 * m0 - u0 * m1
            nn = nu2 * (m0 * m0 + m1 * m1)
            if nn > 1e-200:
                q5 = math.atan2(crs, dot)
                inv = 1.0 / math.sqrt(nn)
                c5, sn5 = dot * inv, crs * inv
            else:  # (u0, u1) or (m0, m1) (nearly) zero: as the reference does
                q5 = math.atan2(u1, u0) - math.atan2(m1, m0)
                c5, sn5 = math.cos(q5), math.sin(q5)
            # R3_6 = a Rz(q5) R6f Rz(q6); R0_3 = R6 R3_6ᵀ. Row 2 of R3_6 gives e02, e12, e22;
            # R3_6 z (z = row 2 of R6) gives e20, e21.
            p0, p1 = c5 * a20 + sn5 * a21, -sn5 * a20 + c5 * a21
            o0 = p0 * f00 + p1 * f10 + a22 * f20
            o1 = p0 * f01 + p1 * f11 + a22 * f21
            o2 = p0 * f02 + p1 * f12 + a22 * f22
            f0, f1, f2 = c6 * o0 + sn6 * o1, -sn6 * o0 + c6 * o1, o2
            e02 = g0 * f0 + g1 * f1 + g2 * f2
            e12 = k0 * f0 + k1 * f1 + k2 * f2
            sb = math.sqrt(e02 * e02 + e12 * e12)
            b0 = base + 2 * s6
            e22 = z0 * f0 + z1 * f1 + z2 * f2
            l0, l1 = c6 * z0 - sn6 * z1, sn6 * z0 + c6 * z1
            n0 = f00 * l0 + f01 * l1 + f02 * z2
            n1 = f10 * l0 + f11 * l1 + f12 * z2
            n2 = f20 * l0 + f21 * l1 + f22 * z2
            j0, j1 = c5 * n0 - sn5 * n1, sn5 * n0 + c5 * n1
            e20 = a00 * j0 + a01 * j1 + a02 * n2
            e21 = a10 * j0 + a11 * j1 + a12 * n2
            margin = mm if sb > 1e-12 else math.inf
            # ZYZ roots: (q1, q2, q3) and (q1 + π, -q2, q3 + π), i.e. atan2 of negated pairs.
            q1 = math.atan2(e12, e02)
            q2 = math.atan2(sb, e22)
            q3 = math.atan2(e21, -e20)
            qw5 = _wrap_near(q5, lo5)
            qw6 = _wrap_near(q6, lo6)
            qout[qi, b0, 0] = _wrap_near(q1, lo1)
            qout[qi, b0, 1] = _wrap_near(q2, lo2)
            qout[qi, b0, 2] = _wrap_near(q3, lo3)
            qout[qi, b0 + 1, 0] = _wrap_near(q1 + math.pi, lo1)
            qout[qi, b0 + 1, 1] = _wrap_near(-q2, lo2)
            qout[qi, b0 + 1, 2] = _wrap_near(q3 + math.pi, lo3)
            for b in range(b0, b0 + 2):
                qout[qi, b, 3] = qw4
                qout[qi, b, 4] = qw5
                qout[qi, b, 5] = qw6
                qout[qi, b, 6] = qw7
                mout[mi, b] = margin


# The same function inlined, for the sweep's two hottest call sites (grid and bisection): the
# call's reference counts of its array arguments go; inlined at every site it would compile
# much slower.
_ik_row_inline = njit(inline="always", error_model="numpy")(_ik_row.py_func)


@njit(cache=True, error_model="numpy")
def ik_kernel(flange: np.ndarray, q7: np.ndarray, consts: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Same as ik.ik_fixed_q7_margin: q (n, 8, 7) and margin (n, 8); consts = geom.packed."""
    n = q7.shape[0]
    q_out = np.empty((n, 8, 7))
    m_out = np.empty((n, 8))
    for k in range(n):
        _ik_row(flange[k], q7[k], q_out, k, m_out, k, consts, -1)
    return q_out, m_out
