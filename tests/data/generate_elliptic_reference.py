#!/usr/bin/env python3
r"""Generate ``tests/data/elliptic_reference.tsv``: a reference table of Legendre
elliptic integrals and Jacobi elliptic functions, computed with mpmath at high
precision.  Run from the repository root::

    python3 tests/data/generate_elliptic_reference.py

The output is byte-for-byte reproducible: all sample points come from one
``random.Random(20261214)`` stream drawn in a fixed order (and, for the rows next to
k = 1 appended after all others, ``random.Random(20261217)``), and no timestamps or
host information are written.  With pure-Python mpmath (no gmpy) the run takes
about 4 minutes of CPU.  It prints a summary (rows per function and region, points
dropped, the largest dps-60 vs dps-80 discrepancy and the run time).

Conventions
===========
Every function takes the MODULUS ``k`` (paper convention), NOT mpmath's
parameter ``m = k**2``.  All inputs are IEEE doubles; each one is converted
exactly with ``mpmath.mpf(x)``, and ``m = mpf(k)**2`` is formed in high
precision (we never square in floating point).  ``k'^2 = 1 - k^2``.

``F``   incomplete first kind, ``F(phi, k) = mpmath.ellipf(phi, m)``.
        Real domain: any phi for ``|k| < 1``; ``|phi| < pi/2`` for ``k = 1``
        (``F(phi, 1) = asinh(tan(phi))``); ``|phi| <= asin(1/k)`` for ``k > 1``
        (checked in mpmath as ``1 - k^2 sin^2 phi >= 0`` for the double phi;
        the real part is taken, the imaginary part asserted negligible).
``E``   incomplete second kind, ``E(phi, k) = mpmath.ellipe(phi, m)``; same
        domains, except that for ``k = 1`` any phi is fine (E is quasi-periodic:
        ``E(phi + n pi, 1) = E(phi, 1) + 2n``).
``K``   complete first kind ``mpmath.ellipk(m)``, ``0 <= k <= 1``; ``K(1) = inf``.
``Ec``  complete second kind ``mpmath.ellipe(m)``, ``0 <= k <= 1``; ``Ec(1) = 1``.
``sn``, ``cn``, ``dn``  Jacobi functions of (u, k).
        ``0 < k < 1``: the argument is reduced in high precision,
        ``r = u - 4K round(u / 4K)`` (period 4K of sn and cn; dn has period 2K),
        then ``mpmath.ellipfun(kind, r, m=m)``.
        ``k = 0``: sin, cos, 1.   ``k = 1``: tanh, sech, sech.
        ``k > 1``: reciprocal-modulus transformation with ``k1 = 1/k`` and
        ``v = k u`` (both in mpmath):  ``sn(u,k) = sn(v,k1)/k``,
        ``cn(u,k) = dn(v,k1)``, ``dn(u,k) = cn(v,k1)``.
``am``  amplitude.  ``0 < k < 1``: ``n = round(u / 2K)``, ``r = u - 2nK``
        (``|r| <= K``), ``am = n pi + atan2(sn(r), cn(r))``.  ``k = 0``: u.
        ``k = 1``: ``gd(u) = atan(sinh u)``.  ``k > 1``:
        ``am = atan2(sn(u,k), cn(u,k))`` (there cn > 0, so am stays in
        ``[-asin(1/k), asin(1/k)]``).
``eps`` Jacobi epsilon ``eps(u,k) = int_0^u dn(t,k)^2 dt``.  ``0 <= k <= 1``:
        ``E(am(u,k), k)`` via ``mpmath.ellipe(am, m)`` (``k = 1``: tanh u,
        ``k = 0``: u).  ``k > 1``: ``eps(u,k) = (1/k) int_0^{ku} cn(t,k1)^2 dt``
        with ``k1 = 1/k`` and
        ``int_0^v cn(t,k1)^2 dt = (eps(v,k1) - (1 - k1^2) v) / k1^2``.

Precision and verification
==========================
``mpmath.mp.dps = 60`` is the base precision.  Each value is evaluated at
``60 + G`` digits, where the guard ``G`` (>= 25 digits) is chosen per point
from the known cancellation sources: ``log10(1 + |x|)`` (argument reduction),
``-log10(k'^2)`` (nome close to 1 / ``1 - m sin^2`` close to 0),
``-log10(1 - k^2 sin^2 phi)`` for F and E (mpmath forms ``1 - m sin^2 phi`` at
working precision), and ``log10(cond)`` (recomputed with a larger G when the
condition number found on the first pass calls for it).  Then:

* every row is recomputed at ``80 + G`` digits and the two values must agree to
  1e-40 relative (or 1e-300 absolute for tiny values);
* the Jacobi rows must satisfy ``sn^2 + cn^2 = 1`` and ``dn^2 + k^2 sn^2 = 1``;
* independent closed forms: ``F(phi,0) = E(phi,0) = phi``,
  ``F(phi,1) = asinh(tan phi)``, ``E(phi,1) = 2n + sin(phi - n pi)``, and for
  ``k > 1`` the reciprocal-modulus formulas ``F(phi,k) = F(b,1/k)/k``,
  ``E(phi,k) = k (E(b,1/k) - (1 - 1/k^2) F(b,1/k))`` with ``sin b = k sin phi``;
* for the ``am`` rows with ``0 < k < 1``: ``F(am(u,k), k) = u``;
* a handful of ``eps`` values (``k <= 1`` and ``k > 1``) are compared with
  ``mpmath.quad`` of ``dn^2`` over ``[0, u]`` split at multiples of the quarter
  period;
* after writing, the TSV is re-read, every field is parsed with ``float()``, no
  NaN may appear, and ``ref_hi + ref_lo`` must reproduce the mpmath value to
  1e-30 relative (1e-300 absolute for tiny values).

Condition numbers (column ``cond``)
===================================
Relative condition number with respect to the argument (absolute values,
computed in mpmath, stored as doubles, capped at 1e300; 1 when the value is 0):

* F: ``|phi / (Delta F)|`` with ``Delta = sqrt(1 - k^2 sin^2 phi)``
* E: ``|phi Delta / E|``
* K, Ec: 1
* sn: ``|u cn dn / sn|``, cn: ``|u sn dn / cn|``, dn: ``|u k^2 sn cn / dn|``
* am: ``|u dn / am|``, eps: ``|u dn^2 / eps|``   (sn, cn, dn at (u, k)).

Output format
=============
Three ``#`` comment lines, one header line, then one tab-separated row per point::

    func  region  x  k  ref_hi  ref_lo  cond

* ``func``: F E K Ec sn cn dn am eps.
* ``region``: ASCII tag of the hard region (see below).
* ``x``: phi (F, E) or u (Jacobi functions, eps); 0.0 for K, Ec.
* ``k``: the modulus.
* ``ref_hi``: the reference correctly rounded to the nearest double (``inf``
  for K(1)); ``ref_lo = double(ref - ref_hi)`` evaluated in high precision
  (0.0 when ref_hi is inf), so ``ref ~= ref_hi + ref_lo`` (double-double).
* ``cond``: condition number as above.

All numbers are written with Python's ``repr(float)`` (shortest round-trip
form, e.g. ``1e-300``, ``1.5e+20``, ``inf``), which parses exactly with both
Rust's ``str::parse::<f64>`` and Python's ``float``.  mpf -> double conversion
is done exactly (correctly rounded, including subnormals) via integer division.

Coverage
========
``KS_LOW = [0, 1e-8, 0.5, 0.9, 0.99, 1-1e-6, 1-1e-12, 1]`` (``1-1e-6`` is the
double ``1.0 - 1e-6``), ``KS_HIGH = [1+1e-9, 1.0001, 1.5, 3, 10]``.
``random-k`` moduli: half uniform in ``[0, 1)``, half ``k = 1 - d`` with ``d``
log-uniform in ``[1e-16, 1]`` (kept strictly below 1).  "fl(y)" below is the
double nearest the exact real ``y`` (computed in mpmath).  N = 20.

F and E, for each k in KS_LOW:
  ``phi-small``        |phi| log-uniform in [1e-300, 1e-4], alternating signs.
  ``phi-moderate``     phi uniform in [-pi/2, pi/2].
  ``phi-large``        phi uniform in [-100 pi, 100 pi] (not for F at k = 1).
  ``phi-near-halfpi``  phi = fl(j pi/2 + delta), j = +-1 forced for the first
                       four points, otherwise uniform in -200..200 (j != 0);
                       delta log-uniform in [1e-14, 1e-6] with random sign.
                       For F at k = 1 only phi = +-fl(pi/2 - |delta|).  Plus the
                       doubles fl(pi/2), -fl(pi/2), fl(3pi/2), fl(100 pi) where
                       they are in the domain.
For each k in KS_HIGH:
  ``k-gt-1``           phi uniform in (-asin(1/k), asin(1/k)).
  ``turning-point``    phi = +-fl(asin(1/k) (1 - delta)), delta log-uniform in
                       [1e-15, 1e-3]; points with 1 - k^2 sin^2 phi < 0 (in
                       mpmath) would be dropped.
  ``phi-small``        as above.
  ``random-k``         60 points, phi uniform in [-10, 10].
  ``random-k-halfpi``  100 points, phi = j pi/2 + U(-0.5, 0.5), j in {-3,-1,1,3}
                       (where 2 n K - F(r) nearly cancels: K must be exact).
K and Ec:
  ``k-fixed``          every k in KS_LOW (K(1) = inf, Ec(1) = 1).
  ``k-near-1``         1 - k log-uniform in [1e-16, 1e-1] (60 points).
  ``k-small``          k log-uniform in [1e-300, 1e-2] (30 points).
  ``random-k``         60 points.
sn, cn, dn, am, eps, for each k in KS_LOW:
  ``u-small``          |u| log-uniform in [1e-300, 1e-4], alternating signs.
  ``u-moderate``       u uniform in [-4K, 4K] ([-20, 20] for k = 1).
  ``u-large``          |u| log-uniform in [K, 1e4 K], alternating signs; for
                       k = 1: |u| log-uniform in [1, 1e4] plus N/2 points with
                       |u| uniform in [700, 800] (sech underflows there).
  ``u-near-K``         (k < 1) u = fl(j K + delta), j = 1, 2 forced, otherwise
                       uniform in -50..50 (j != 0), delta log-uniform in
                       [1e-14, 1e-6] with random sign; plus u = fl(jK) for
                       j = 1, 2, 3, 4, -1, -2.
For each k in KS_HIGH (quarter period Kh = K(1/k)/k):
  ``u-small``          N/2 points as above.
  ``k-gt-1``           u uniform in [-4 Kh, 4 Kh].
  ``u-large``          |u| log-uniform in [Kh, 1e4 Kh], alternating signs.
  ``u-near-K``         as above with Kh.
  ``random-k``         60 points, u uniform in [-50, 50].
  ``random-k-near-K``  100 points, u = (j + U(-0.5, 0.5)) K(k), |j| in 1..6.
Next to k = 1, for sn, cn, dn, am, eps (issue 15), from a second stream
``random.Random(SEED_NEAR_ONE)`` drawn after all of the above, so that the rows above
stay byte for byte as they were: the moduli ``1 - 1e-12``, ``1 + 1e-4`` and
``2 * NM_NEAR_ONE`` more, ``k = 1 -+ d`` alternately with ``d`` log-uniform in
``[1e-16, 1e-3]`` (kept strictly on its side of 1); for each, with ``Kq`` its quarter
period (``K(1/k)/k`` for ``k > 1``), the same points for all five functions:
  ``k-near-1``         8 points u uniform in [-12 Kq, 12 Kq] (three periods each side)
                       and 4 with |u| log-uniform in [1e-3, Kq], alternating signs.
  ``k-near-1-K``       2 points u = fl(j Kq + delta), |j| in 1..6 with random sign,
                       delta log-uniform in [1e-12, 1e-2] with random sign.
  ``k-near-1``         4 more with |u| uniform in [1, Kq], alternating signs (the
                       first quarter, where the doublings lose most).
Duplicate (func, x, k) points are removed (first occurrence kept).
"""

import math
import os
import random
import sys
import time

import mpmath
from mpmath import mp, mpf

SEED = 20261214
SEED_NEAR_ONE = 20261217
NM_NEAR_ONE = 20
DPS = 60
DPS_CHECK = 80
BASE_GUARD = 25
N = 20
COND_CAP = 1e300
TINY_ABS = 1e-300

FUNCS = ["F", "E", "K", "Ec", "sn", "cn", "dn", "am", "eps"]
KS_LOW = [0.0, 1e-8, 0.5, 0.9, 0.99, 1.0 - 1e-6, 1.0 - 1e-12, 1.0]
KS_HIGH = [1.0 + 1e-9, 1.0001, 1.5, 3.0, 10.0]

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, "elliptic_reference.tsv")
SCRIPT_REL = "tests/data/generate_elliptic_reference.py"

mp.dps = DPS


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def to_double(v):
    """Correctly rounded conversion of a real mpf to a double (subnormals too)."""
    if mpmath.isinf(v):
        return math.inf if v > 0 else -math.inf
    if mpmath.isnan(v):
        raise ValueError("nan")
    if v == 0:
        return 0.0
    sign, man, exp, _bc = v._mpf_
    try:
        if exp >= 0:
            f = float(man << exp)
        else:
            f = man / (1 << -exp)  # int / int is correctly rounded in CPython
    except OverflowError:
        f = math.inf
    return -f if sign else f


def mlog10(v):
    """log10 of |v| as a float (-inf for 0)."""
    v = abs(v)
    if v == 0:
        return -math.inf
    if mpmath.isinf(v):
        return math.inf
    return float(mpmath.log10(v))


def real_part(v):
    if isinstance(v, mpmath.mpc):
        assert abs(v.imag) <= mpf(10) ** (-(mp.dps - 5)) * max(abs(v.real), 1), v
        return v.real
    return v


def kprime2_guard(kf):
    """Digits lost because k'^2 (or 1 - 1/k^2) is small."""
    if kf == 0.0 or kf == 1.0:
        return 0
    with mp.workdps(40):
        k = mpf(kf)
        t = 1 - k * k if kf < 1 else 1 - 1 / (k * k)
        return max(0, math.ceil(-mlog10(t)))


def delta2_exact(phif, kf):
    """1 - k^2 sin^2 phi for the double phi, evaluated at 150 digits."""
    with mp.workdps(150):
        p = mpf(phif)
        return 1 - mpf(kf) ** 2 * mpmath.sin(p) ** 2


# --------------------------------------------------------------------------
# the functions (evaluated at the current mp precision)
# --------------------------------------------------------------------------
def _jac_lt1(u, k):
    """(sn, cn, dn)(u, k) for mpf 0 < k < 1 with explicit reduction mod 4K."""
    m = k * k
    K = mpmath.ellipk(m)
    r = u - 4 * K * mpmath.nint(u / (4 * K))
    return (mpmath.ellipfun("sn", r, m=m),
            mpmath.ellipfun("cn", r, m=m),
            mpmath.ellipfun("dn", r, m=m))


def jacobi(u, kf):
    if kf == 0.0:
        return mpmath.sin(u), mpmath.cos(u), mpf(1)
    if kf == 1.0:
        s = mpmath.sech(u)
        return mpmath.tanh(u), s, s
    if kf < 1.0:
        return _jac_lt1(u, mpf(kf))
    k = mpf(kf)
    k1 = 1 / k
    s1, c1, d1 = _jac_lt1(k * u, k1)
    return s1 / k, d1, c1


def _am_lt1(u, k):
    m = k * k
    K = mpmath.ellipk(m)
    n = mpmath.nint(u / (2 * K))
    r = u - 2 * n * K
    s = mpmath.ellipfun("sn", r, m=m)
    c = mpmath.ellipfun("cn", r, m=m)
    return n * mpmath.pi + mpmath.atan2(s, c)


def amplitude(u, kf):
    if kf == 0.0:
        return +u
    if kf == 1.0:
        return mpmath.atan(mpmath.sinh(u))
    if kf < 1.0:
        return _am_lt1(u, mpf(kf))
    s, c, _d = jacobi(u, kf)
    assert c > 0
    return mpmath.atan2(s, c)


def _eps_lt1(u, k):
    return real_part(mpmath.ellipe(_am_lt1(u, k), k * k))


def jeps(u, kf):
    if kf == 0.0:
        return +u
    if kf == 1.0:
        return mpmath.tanh(u)
    if kf < 1.0:
        return _eps_lt1(u, mpf(kf))
    k = mpf(kf)
    k1 = 1 / k
    v = k * u
    integral_cn2 = (_eps_lt1(v, k1) - (1 - k1 * k1) * v) / (k1 * k1)
    return integral_cn2 / k


def ell_F(phi, kf):
    return real_part(mpmath.ellipf(phi, mpf(kf) ** 2))


def ell_E(phi, kf):
    return real_part(mpmath.ellipe(phi, mpf(kf) ** 2))


def _ratio_cond(num, den):
    if den == 0:
        return mpf(1) if num == 0 else mpf(COND_CAP)
    return abs(num / den)


def _eval(func, x, kf):
    """(value, cond) at the current precision; x is an exact mpf."""
    if func in ("F", "E"):
        y = 1 - mpf(kf) ** 2 * mpmath.sin(x) ** 2
        delta = mpmath.sqrt(y) if y > 0 else mpf(0)
        if func == "F":
            val = ell_F(x, kf)
            cond = mpf(1) if val == 0 else _ratio_cond(x, delta * val)
        else:
            val = ell_E(x, kf)
            cond = mpf(1) if val == 0 else _ratio_cond(x * delta, val)
        return val, cond
    if func == "K":
        return (mpmath.inf if kf == 1.0 else mpmath.ellipk(mpf(kf) ** 2)), mpf(1)
    if func == "Ec":
        return mpmath.ellipe(mpf(kf) ** 2), mpf(1)
    s, c, d = jacobi(x, kf)
    m = mpf(kf) ** 2
    # identity checks
    tol = mpf(10) ** (-(DPS - 15))
    assert abs(s * s + c * c - 1) <= tol, (func, x, kf)
    assert abs(d * d + m * s * s - 1) <= tol, (func, x, kf)
    if func == "sn":
        return s, (mpf(1) if s == 0 else _ratio_cond(x * c * d, s))
    if func == "cn":
        return c, _ratio_cond(x * s * d, c)
    if func == "dn":
        return d, _ratio_cond(x * m * s * c, d)
    if func == "am":
        val = amplitude(x, kf)
        return val, (mpf(1) if val == 0 else _ratio_cond(x * d, val))
    if func == "eps":
        val = jeps(x, kf)
        return val, (mpf(1) if val == 0 else _ratio_cond(x * d * d, val))
    raise KeyError(func)


def base_guard(func, xf, kf):
    g = BASE_GUARD + math.ceil(math.log10(1.0 + abs(xf))) + kprime2_guard(kf)
    if func in ("F", "E"):
        y = delta2_exact(xf, kf)
        if y > 0:
            g += max(0, math.ceil(-mlog10(y)))
    return g


def evaluate(func, xf, kf, dps):
    """Value (mpf carrying dps + guard digits), cond, guard used."""
    x = mpf(xf)  # exact at any precision
    g0 = base_guard(func, xf, kf)
    guard = g0
    for _ in range(4):
        with mp.workdps(dps + guard):
            val, cond = _eval(func, x, kf)
        need = g0 + max(0, math.ceil(mlog10(cond))) if cond != 0 else g0
        need = min(need, g0 + 320)
        if need <= guard:
            break
        guard = need
    return val, cond, guard


def agree(a, b, rtol):
    """|a - b| <= rtol |b| or <= 1e-300 (with inf == inf)."""
    if mpmath.isinf(a) or mpmath.isinf(b):
        return a == b
    with mp.workdps(200):
        d = abs(a - b)
        return d <= mpf(rtol) * abs(b) or d <= mpf(TINY_ABS)


def rel_err(a, b):
    if mpmath.isinf(a) or mpmath.isinf(b):
        return 0.0 if a == b else math.inf
    with mp.workdps(200):
        d = abs(a - b)
        if d == 0:
            return 0.0
        if b == 0:
            return math.inf
        return float(d / abs(b))


# --------------------------------------------------------------------------
# sample points
# --------------------------------------------------------------------------
def logu(rng, lo, hi):
    return 10.0 ** rng.uniform(math.log10(lo), math.log10(hi))


def alt(i):
    return 1.0 if i % 2 == 0 else -1.0


def rsign(rng):
    return 1.0 if rng.random() < 0.5 else -1.0


def below_one(k):
    k = max(k, 0.0)
    return math.nextafter(1.0, 0.0) if k >= 1.0 else k


def random_moduli(rng, n):
    ks = []
    for i in range(n):
        if i % 2 == 0:
            ks.append(below_one(rng.random()))
        else:
            ks.append(below_one(1.0 - logu(rng, 1e-16, 1.0)))
    return ks


def fl(y):
    """Nearest double to the mpf y (evaluated at 60 digits by the caller)."""
    return to_double(y)


def rand_j(rng, lo, hi):
    while True:
        j = rng.randint(lo, hi)
        if j != 0:
            return j


class Points:
    def __init__(self):
        self.rows = []
        self.seen = set()
        self.dropped = []  # (func, region, x, k, reason)
        self.duplicates = 0

    def add(self, func, region, x, k):
        x = float(x)
        k = float(k)
        assert math.isfinite(x) and math.isfinite(k)
        if func in ("F", "E"):
            ok, why = in_domain(func, x, k)
            if not ok:
                self.dropped.append((func, region, x, k, why))
                return
        key = (func, x, k)
        if key in self.seen:
            self.duplicates += 1
            return
        self.seen.add(key)
        self.rows.append((func, region, x, k))


def in_domain(func, phi, kf):
    if kf == 1.0 and func == "F":
        with mp.workdps(60):
            if abs(mpf(phi)) < mpmath.pi / 2:
                return True, ""
        return False, "|phi| >= pi/2 at k=1"
    if kf > 1.0:
        if delta2_exact(phi, kf) >= 0:
            return True, ""
        return False, "1 - k^2 sin^2 phi < 0"
    return True, ""


def complete_K_mp(kf):
    return mpmath.ellipk(mpf(kf) ** 2)


def gen_points():
    rng = random.Random(SEED)
    P = Points()
    half_pi = math.pi / 2  # == fl(pi/2) exactly
    with mp.workdps(60):
        exact_halfpi = [fl(mpmath.pi / 2), -fl(mpmath.pi / 2),
                        fl(3 * mpmath.pi / 2), fl(100 * mpmath.pi)]
    assert exact_halfpi[0] == half_pi

    # ---------------- F, E ----------------
    for func in ("F", "E"):
        for kf in KS_LOW:
            for i in range(N):
                P.add(func, "phi-small", alt(i) * logu(rng, 1e-300, 1e-4), kf)
            for _ in range(N):
                P.add(func, "phi-moderate", rng.uniform(-half_pi, half_pi), kf)
            if not (func == "F" and kf == 1.0):
                for _ in range(N):
                    P.add(func, "phi-large", rng.uniform(-100 * math.pi, 100 * math.pi), kf)
            for i in range(N):
                d = rsign(rng) * logu(rng, 1e-14, 1e-6)
                with mp.workdps(60):
                    if func == "F" and kf == 1.0:
                        j = 1 if i % 2 == 0 else -1
                        phi = fl(j * (mpmath.pi / 2 - abs(mpf(d))))
                    else:
                        j = (1, -1, 1, -1)[i] if i < 4 else rand_j(rng, -200, 200)
                        phi = fl(j * mpmath.pi / 2 + mpf(d))
                P.add(func, "phi-near-halfpi", phi, kf)
            for phi in exact_halfpi:
                if func == "F" and kf == 1.0 and abs(phi) > 2:
                    continue  # outside the real domain, skip silently
                P.add(func, "phi-near-halfpi", phi, kf)
        for kf in KS_HIGH:
            a = math.asin(1.0 / kf)
            for _ in range(N):
                P.add(func, "k-gt-1", rng.uniform(-a, a), kf)
            with mp.workdps(60):
                amp = mpmath.asin(1 / mpf(kf))
            for i in range(N):
                d = logu(rng, 1e-15, 1e-3)
                with mp.workdps(60):
                    phi = alt(i) * fl(amp * (1 - mpf(d)))
                P.add(func, "turning-point", phi, kf)
            for i in range(N):
                P.add(func, "phi-small", alt(i) * logu(rng, 1e-300, 1e-4), kf)
        for kf in random_moduli(rng, 3 * N):
            P.add(func, "random-k", rng.uniform(-10.0, 10.0), kf)
        for kf in random_moduli(rng, 5 * N):
            j = rng.choice((-3, -1, 1, 3))
            P.add(func, "random-k-halfpi", j * half_pi + rng.uniform(-0.5, 0.5), kf)

    # ---------------- K, Ec ----------------
    for func in ("K", "Ec"):
        for kf in KS_LOW:
            P.add(func, "k-fixed", 0.0, kf)
        for _ in range(60):
            P.add(func, "k-near-1", 0.0, below_one(1.0 - logu(rng, 1e-16, 1e-1)))
        for _ in range(30):
            P.add(func, "k-small", 0.0, logu(rng, 1e-300, 1e-2))
        for kf in random_moduli(rng, 60):
            P.add(func, "random-k", 0.0, kf)

    # ---------------- Jacobi family ----------------
    for func in ("sn", "cn", "dn", "am", "eps"):
        for kf in KS_LOW:
            with mp.workdps(60):
                Kmp = complete_K_mp(kf) if kf < 1.0 else mpmath.inf
            Kf = to_double(Kmp)
            for i in range(N):
                P.add(func, "u-small", alt(i) * logu(rng, 1e-300, 1e-4), kf)
            for _ in range(N):
                lim = 20.0 if kf == 1.0 else 4.0 * Kf
                P.add(func, "u-moderate", rng.uniform(-lim, lim), kf)
            if kf < 1.0:
                for i in range(N):
                    P.add(func, "u-large", alt(i) * logu(rng, Kf, 1e4 * Kf), kf)
            else:
                for i in range(N):
                    P.add(func, "u-large", alt(i) * logu(rng, 1.0, 1e4), kf)
                for i in range(N // 2):
                    P.add(func, "u-large", alt(i) * rng.uniform(700.0, 800.0), kf)
            if kf < 1.0:
                add_near_K(P, rng, func, kf, Kmp)
        for kf in KS_HIGH:
            with mp.workdps(60):
                k = mpf(kf)
                Kh = mpmath.ellipk(1 / (k * k)) / k
            Khf = to_double(Kh)
            for i in range(N // 2):
                P.add(func, "u-small", alt(i) * logu(rng, 1e-300, 1e-4), kf)
            for _ in range(N):
                P.add(func, "k-gt-1", rng.uniform(-4.0 * Khf, 4.0 * Khf), kf)
            for i in range(N):
                P.add(func, "u-large", alt(i) * logu(rng, Khf, 1e4 * Khf), kf)
            add_near_K(P, rng, func, kf, Kh)
        for kf in random_moduli(rng, 3 * N):
            P.add(func, "random-k", rng.uniform(-50.0, 50.0), kf)
        for kf in random_moduli(rng, 5 * N):
            with mp.workdps(60):
                Kr = to_double(complete_K_mp(kf))
            j = rng.choice((-6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6))
            P.add(func, "random-k-near-K", (j + rng.uniform(-0.5, 0.5)) * Kr, kf)
    add_near_one(P)
    return P


def add_near_one(P):
    """The Jacobi family next to k = 1 on both sides (its own random stream)."""
    rng = random.Random(SEED_NEAR_ONE)
    moduli = [1.0 - 1e-12, 1.0 + 1e-4]
    for i in range(2 * NM_NEAR_ONE):
        d = logu(rng, 1e-16, 1e-3)
        if i % 2 == 0:
            moduli.append(below_one(1.0 - d))
        else:
            k = 1.0 + d
            moduli.append(k if k > 1.0 else math.nextafter(1.0, 2.0))
    points = []
    for kf in moduli:
        with mp.workdps(60):
            k = mpf(kf)
            Kq = complete_K_mp(kf) if kf < 1.0 else mpmath.ellipk(1 / (k * k)) / k
        Kqf = to_double(Kq)
        for _ in range(8):
            points.append(("k-near-1", rng.uniform(-12.0 * Kqf, 12.0 * Kqf), kf))
        for i in range(4):
            points.append(("k-near-1", alt(i) * logu(rng, 1e-3, Kqf), kf))
        for _ in range(2):
            j = rsign(rng) * rng.randint(1, 6)
            d = rsign(rng) * logu(rng, 1e-12, 1e-2)
            with mp.workdps(60):
                u = fl(j * Kq + mpf(d))
            points.append(("k-near-1-K", u, kf))
        for i in range(4):
            points.append(("k-near-1", alt(i) * rng.uniform(1.0, Kqf), kf))
    for func in ("sn", "cn", "dn", "am", "eps"):
        for region, u, kf in points:
            P.add(func, region, u, kf)


def add_near_K(P, rng, func, kf, Kmp):
    for i in range(N):
        j = (1, 2)[i] if i < 2 else rand_j(rng, -50, 50)
        d = rsign(rng) * logu(rng, 1e-14, 1e-6)
        with mp.workdps(60):
            u = fl(j * Kmp + mpf(d))
        P.add(func, "u-near-K", u, kf)
    for j in (1, 2, 3, 4, -1, -2):
        with mp.workdps(60):
            u = fl(j * Kmp)
        P.add(func, "u-near-K", u, kf)


# --------------------------------------------------------------------------
# independent cross-checks
# --------------------------------------------------------------------------
def closed_form_check(func, xf, kf, val, guard):
    """Independent formulas for some F/E/am rows; returns the rel. error or None."""
    x = mpf(xf)
    with mp.workdps(DPS + guard):
        if func in ("F", "E") and kf == 0.0:
            other = +x
        elif func == "F" and kf == 1.0:
            other = mpmath.asinh(mpmath.tan(x))
        elif func == "E" and kf == 1.0:
            n = mpmath.nint(x / mpmath.pi)
            other = 2 * n + mpmath.sin(x - n * mpmath.pi)
        elif func in ("F", "E") and kf > 1.0:
            k = mpf(kf)
            k1 = 1 / k
            b = mpmath.asin(k * mpmath.sin(x))
            Fb = real_part(mpmath.ellipf(b, k1 * k1))
            if func == "F":
                other = Fb / k
            else:
                Eb = real_part(mpmath.ellipe(b, k1 * k1))
                other = k * (Eb - (1 - k1 * k1) * Fb)
        elif func == "am" and 0.0 < kf < 1.0:
            other = +x  # F(am(u, k), k) == u
            val = real_part(mpmath.ellipf(val, mpf(kf) ** 2))
        else:
            return None
    return other, val


def quad_eps_checks():
    """Compare eps(u,k) with mpmath.quad of dn^2 (a few points, k <= 1 and k > 1)."""
    cases = [(0.7, 0.5), (5.3, 0.9), (-12.0, 0.99), (30.0, 1.0 - 1e-6),
             (3.0, 1.0), (2.0, 0.0), (0.4, 1.5), (2.5, 3.0), (-1.1, 10.0),
             (7.0, 1.0001)]
    worst = 0.0
    with mp.workdps(30):
        for uf, kf in cases:
            u = mpf(uf)
            if kf == 1.0:
                q = None
            elif kf < 1.0:
                q = mpmath.ellipk(mpf(kf) ** 2)
            else:
                k = mpf(kf)
                q = mpmath.ellipk(1 / (k * k)) / k
            pts = [mpf(0)]
            if q is not None:
                j = 1
                while j * q < abs(u):
                    pts.append(mpmath.sign(u) * j * q)
                    j += 1
            else:
                j = 1
                while 2 * j < abs(u):
                    pts.append(mpmath.sign(u) * 2 * j)
                    j += 1
            pts.append(u)
            integral = mpmath.quad(lambda t, kf=kf: jacobi(t, kf)[2] ** 2, pts)
            with mp.workdps(60):
                ref = jeps(u, kf)
            e = rel_err(integral, ref)
            assert e < 1e-25, ("eps quad check failed", uf, kf, e)
            worst = max(worst, e)
    return len(cases), worst


# --------------------------------------------------------------------------
# main
# --------------------------------------------------------------------------
def fmt(v):
    s = repr(float(v))
    assert "nan" not in s.lower()
    return s


def main():
    t0 = time.time()
    P = gen_points()
    rows = P.rows
    out_lines = []
    refs = []
    max_check = 0.0
    max_closed = 0.0
    n_closed = 0
    max_guard = 0
    for _idx, (func, region, xf, kf) in enumerate(rows):
        val, cond, guard = evaluate(func, xf, kf, DPS)
        max_guard = max(max_guard, guard)
        val80, _c80, _g80 = evaluate(func, xf, kf, DPS_CHECK)
        if not agree(val, val80, "1e-40"):
            raise AssertionError("dps %d vs %d mismatch: %s %s x=%r k=%r rel=%g"
                                 % (DPS, DPS_CHECK, func, region, xf, kf,
                                    rel_err(val, val80)))
        max_check = max(max_check, rel_err(val, val80)
                        if abs(val80) > TINY_ABS else 0.0)
        cc = closed_form_check(func, xf, kf, val, guard)
        if cc is not None:
            other, mine = cc
            if not agree(mine, other, "1e-40"):
                raise AssertionError(f"closed-form mismatch: {func} {region} x={xf!r} k={kf!r} rel={rel_err(mine, other):g}")
            n_closed += 1
            if abs(other) > TINY_ABS:
                max_closed = max(max_closed, rel_err(mine, other))
        hi = to_double(val)
        if math.isinf(hi):
            lo = 0.0
        else:
            with mp.workdps(DPS + guard + 20):
                lo = to_double(val - mpf(hi))
        with mp.workdps(DPS):
            c = to_double(min(abs(cond), mpf(COND_CAP)))
        out_lines.append("\t".join([func, region, fmt(xf), fmt(kf), fmt(hi),
                                    fmt(lo), fmt(c)]))
        refs.append(val)
    t_eval = time.time() - t0

    n_quad, worst_quad = quad_eps_checks()

    header = [
        "# Reference values of elliptic integrals F E K Ec and Jacobi functions sn cn dn am eps; modulus k (m = k^2).",
        "# Generated by %s with mpmath %s at mp.dps=%d (+guard digits), every row re-checked at dps=%d." % (
            SCRIPT_REL, mpmath.__version__, DPS, DPS_CHECK),
        "# ref = ref_hi + ref_lo (double-double); cond = relative condition number; numbers are Python repr(float).",
        "\t".join(["func", "region", "x", "k", "ref_hi", "ref_lo", "cond"]),
    ]
    text = "\n".join(header + out_lines) + "\n"
    with open(OUT_PATH, "w", encoding="ascii", newline="\n") as fh:
        fh.write(text)

    # ---------------- validate the written file ----------------
    with open(OUT_PATH, encoding="ascii") as fh:
        lines = fh.read().split("\n")
    assert lines[-1] == ""
    lines = lines[:-1]
    comments = [ln for ln in lines if ln.startswith("#")]
    body = [ln for ln in lines if not ln.startswith("#")]
    assert len(comments) == 3
    assert body[0].split("\t") == ["func", "region", "x", "k", "ref_hi", "ref_lo", "cond"]
    data = body[1:]
    assert len(data) == len(rows) == len(refs)
    worst_dd = 0.0
    for line, (func, region, xf, kf), ref in zip(data, rows, refs, strict=False):
        f = line.split("\t")
        assert len(f) == 7, line
        assert f[0] == func and f[1] == region and f[0] in FUNCS
        assert " " not in f[1] and f[1].isascii()
        vals = [float(s) for s in f[2:]]
        assert not any(math.isnan(v) for v in vals), line
        assert "nan" not in line.lower()
        x, k, hi, lo, c = vals
        assert x == xf and k == kf
        assert math.isfinite(c) and c >= 0
        assert math.isfinite(lo)
        if math.isinf(hi):
            assert mpmath.isinf(ref) and (hi > 0) == (ref > 0) and lo == 0.0
            continue
        with mp.workdps(DPS + 20):
            dd = mpf(hi) + mpf(lo)
        if not agree(dd, ref, "1e-30"):
            raise AssertionError("double-double mismatch: " + line)
        if abs(ref) > 1e-290:
            worst_dd = max(worst_dd, rel_err(dd, ref))

    elapsed = time.time() - t0

    # ---------------- summary ----------------
    counts = {}
    for func, region, _x, _k in rows:
        counts.setdefault(func, {}).setdefault(region, 0)
        counts[func][region] += 1
    print("wrote %s: %d rows (mpmath %s, dps %d, check dps %d)"
          % (os.path.relpath(OUT_PATH), len(rows), mpmath.__version__, DPS, DPS_CHECK))
    for func in FUNCS:
        regs = counts.get(func, {})
        print("  %-4s %5d  " % (func, sum(regs.values()))
              + "  ".join("%s=%d" % (r, n) for r, n in regs.items()))
    print("dropped points: %d, duplicate points removed: %d" % (len(P.dropped), P.duplicates))
    for d in P.dropped:
        print("  dropped {} {} x={!r} k={!r}: {}".format(*d))
    print("max rel diff dps%d vs dps%d: %.3g; closed-form checks: %d (max rel %.3g); "
          "eps quad checks: %d (max rel %.3g); max double-double rel err %.3g; max guard %d digits"
          % (DPS, DPS_CHECK, max_check, n_closed, max_closed, n_quad, worst_quad,
             worst_dd, max_guard))
    print(f"time: {elapsed:.1f} s (evaluation {t_eval:.1f} s)")


if __name__ == "__main__":
    sys.exit(main())
