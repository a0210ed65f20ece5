#!/usr/bin/env python3
r"""Generate ``tests/data/tension_reference.tsv``: equilibria under high tension whose
resultant is within ``1e-6 .. 1e-12`` of ``beta = pi`` (the strip pulled nearly straight
between almost parallel clamps), solved with mpmath at 50 digits.  Run from the
repository root::

    python3 tests/data/generate_tension_reference.py

The output is byte-for-byte reproducible (fixed states, no timestamps); the run takes a
few seconds.  ``tests/test_tension_reference.py`` reads it.

What is solved
==============
The end-condition system of the inflectional family (paper eqn ``sistPOSnoflex``),
``A_m(l) = d cos beta``, ``B_m(l) = d sin beta``, for the unknowns ``(beta, v)``,
``eta = tanh v`` (``eta' = 1/cosh v``), with ``theta(s) = beta + 2 asin(eta sn(u))``
(eqn ``rotasol``), the end amplitudes ``omega_0 = asin(sin(chi_0)/eta)``,
``omega_l = (-1)^m asin(sin(chi_l)/eta) + m pi`` (the sign of ``asin`` flipped for
``p = 1``, ``m > 0``), ``chi = (theta_end - beta)/2`` and

    gamma l = F(omega_l) - F(omega_0),
    A_m(l) = 2 (E(omega_l) - E(omega_0)) / (gamma l) - 1,
    B_m(l) = 2 eta (cos omega_l - cos omega_0) / (gamma l).

The reaction is ``R_y = (gamma l)^2 sin beta`` (eqn ``eptSP``), in ``B/l^2``; the end
moments ``M = theta'`` at the ends are ``2 eta gamma cos(omega)`` (``B/l``).  Every
input ``d, theta_0, theta_l`` is a double, converted exactly (``mpmath.mpf(x)``).

The elliptic integrals
======================
For ``v <= V_DIRECT`` mpmath's own ``ellipf``/``ellipe`` at ``m = tanh(v)^2`` with the
working precision raised by ``2 v / ln 10`` digits (so that ``1 - m = eta'^2`` is
resolved), the amplitude reduced as ``phi = n pi + r``, ``F = 2 n K + F(r)``,
``E = 2 n E(k) + E(r)``.  Beyond, the ``eta -> 1`` forms ``K = ln(4 cosh v)``,
``F(r) = atanh(sin r)``, ``E(r) = sin r``, ``E(k) = 1``, whose errors are ``O(eta'^2 K)``,
below ``1e-250`` there; the script checks the two against each other at
``V_DIRECT - 20`` and stops if they differ by more than ``1e-45``.

The states
==========
Each row gives the ends and a seed ``(beta, gamma l)`` (from one run of
``snaprs.equilibria``; the seed only starts mpmath's Newton iteration, the root is
mpmath's).  The seed ``v`` is found from ``gamma l`` with ``beta`` fixed, then
``a Newton iteration (central-difference Jacobian) solves both equations to 48 digits; the row is dropped (and the
script fails) unless the residual is below ``1e-45`` and the root within ``1e-6`` of the
seed in ``beta``.

Columns: ``d theta_0 theta_l m p gamma_l beta_minus_pi R_y M_0 M_l`` (repr of the
inputs, 25 significant digits for the outputs).
"""

from __future__ import annotations

import sys
from pathlib import Path

import mpmath as mp

DPS = 50
V_DIRECT = 360

# (d, theta_0, theta_l, m, p, seed beta, seed gamma l)
STATES: list[tuple[float, float, float, int, int, float, float]] = [
    (0.99, 0.5, 0.501, 2, 0, 3.141591430331727, 800.0247646177038),
    (0.99, 0.5, 0.501, 2, 1, 3.1415938769239777, 799.9752353822946),
    (0.99, 0.5, 0.500001, 2, 0, 3.1415926523664193, 800.0000247404195),
    (0.99, 0.5, 0.500001, 2, 1, 3.1415926548131674, 799.9999752595794),
    (0.99, 0.5, 0.50000001, 2, 0, 3.1415926535775593, 800.0000002474031),
    (0.99, 0.5, 0.50000001, 2, 1, 3.141592653602027, 799.9999997525954),
    (0.998, 0.5, 0.501, 2, 0, 3.141592410899285, 4000.123823088519),
    (0.998, 0.5, 0.501, 2, 1, 3.1415928962953426, 3999.876176911473),
    (0.998, 0.5, 0.500001, 2, 0, 3.1415926533470797, 4000.0001237020974),
    (0.998, 0.5, 0.500001, 2, 1, 3.141592653832507, 3999.999876297896),
    (0.998, 0.5, 0.50000001, 2, 0, 3.141592653587366, 4000.0000012370165),
    (0.998, 0.5, 0.50000001, 2, 1, 3.1415926535922205, 3999.9999987629767),
    (0.9998, 0.5, 0.501, 2, 0, 3.141592629364435, 40001.23823088964),
    (0.9998, 0.5, 0.501, 2, 1, 3.141592677816652, 39998.76176911918),
    (0.9998, 0.5, 0.500001, 2, 0, 3.1415926535655654, 40000.00123702541),
    (0.9998, 0.5, 0.500001, 2, 1, 3.141592653614021, 39999.9987629834),
    (0.9998, 0.5, 0.50000001, 2, 0, 3.141592653589551, 40000.00001237461),
    (0.9998, 0.5, 0.50000001, 2, 1, 3.1415926535900356, 39999.999987634204),
    (0.99998, 0.5, 0.501, 2, 0, 3.1415926511676933, 400012.3823084522),
    (0.99998, 0.5, 0.501, 2, 1, 3.141592656012043, 399987.61769074766),
    (0.99998, 0.5, 0.500001, 2, 0, 3.141592653587371, 400000.0123698101),
    (0.99998, 0.5, 0.500001, 2, 1, 3.1415926535922156, 399999.9876293899),
    (0.99998, 0.5, 0.50000001, 2, 0, 3.141592653589769, 400000.00012330187),
    (0.99998, 0.5, 0.50000001, 2, 1, 3.1415926535898175, 399999.999875898),
]


def _k_parts(v: mp.mpf) -> tuple[mp.mpf, mp.mpf]:
    return mp.tanh(v), 1 / mp.cosh(v)


def _fe(phi: mp.mpf, v: mp.mpf) -> tuple[mp.mpf, mp.mpf]:
    """``(F(phi, eta), E(phi, eta))`` for any real amplitude, ``eta = tanh v``."""
    n = mp.nint(phi / mp.pi)
    r = phi - n * mp.pi
    if v <= V_DIRECT:
        with mp.workdps(DPS + 20 + int(2 * float(v) / 2.302585) + 1):
            m = mp.tanh(v) ** 2
            f = 2 * n * mp.ellipk(m) + mp.ellipf(r, m)
            e = 2 * n * mp.ellipe(m) + mp.ellipe(r, m)
        return +f, +e
    big_k = mp.log(4 * mp.cosh(v))
    return 2 * n * big_k + mp.atanh(mp.sin(r)), 2 * n + mp.sin(r)


def _amplitudes(beta: mp.mpf, v: mp.mpf, t0: mp.mpf, tl: mp.mpf, m: int, p: int):
    eta, _ = _k_parts(v)
    chi0, chil = (t0 - beta) / 2, (tl - beta) / 2
    w0 = mp.asin(mp.sin(chi0) / eta)
    wl = mp.asin(mp.sin(chil) / eta)
    sign_m = 1 if m % 2 == 0 else -1
    sign_p = 1 if m == 0 or p == 0 else -1
    return eta, w0, sign_m * wl + sign_p * m * mp.pi


def _system(beta: mp.mpf, v: mp.mpf, d: mp.mpf, t0: mp.mpf, tl: mp.mpf, m: int, p: int):
    eta, a0, al = _amplitudes(beta, v, t0, tl, m, p)
    f0, e0 = _fe(a0, v)
    fl, el = _fe(al, v)
    length = fl - f0
    a_l = 2 * (el - e0) / length - 1
    b_l = 2 * eta * (mp.cos(al) - mp.cos(a0)) / length
    return a_l - d * mp.cos(beta), b_l - d * mp.sin(beta), length, (eta, a0, al)


def _check_forms() -> None:
    v = mp.mpf(V_DIRECT - 20)
    for phi in (mp.mpf("0.3"), mp.mpf("-1.2"), mp.mpf("4.0")):
        direct = _fe(phi, v)
        n = mp.nint(phi / mp.pi)
        r = phi - n * mp.pi
        big_k = mp.log(4 * mp.cosh(v))
        limit = (2 * n * big_k + mp.atanh(mp.sin(r)), 2 * n + mp.sin(r))
        for a, b in zip(direct, limit, strict=True):
            if not abs(a - b) <= mp.mpf("1e-45") * (1 + abs(a)):
                sys.exit(f"separatrix forms off at phi={phi}: {a} vs {b}")


def solve(state):
    d, t0, tl, m, p, beta_seed, gl_seed = state
    md, m0, ml = mp.mpf(d), mp.mpf(t0), mp.mpf(tl)
    beta0 = mp.mpf(beta_seed)
    # the seed v: gamma l = length at the seed beta
    v0 = mp.findroot(lambda v: abs(_system(beta0, v, md, m0, ml, m, p)[2]) - gl_seed,
                     mp.mpf(gl_seed) / (2 * max(m, 1)))
    beta, v = beta0, v0
    h = mp.mpf("1e-22")
    for _ in range(40):
        r = _system(beta, v, md, m0, ml, m, p)[:2]
        if max(abs(r[0]), abs(r[1])) < mp.mpf(10) ** (-DPS + 2):
            break
        # Newton with a central-difference Jacobian (h^2 = 1e-44 relative)
        jb = [(x - y) / (2 * h) for x, y in zip(_system(beta + h, v, md, m0, ml, m, p)[:2],
                                                 _system(beta - h, v, md, m0, ml, m, p)[:2], strict=True)]
        jv = [(x - y) / (2 * h) for x, y in zip(_system(beta, v + h, md, m0, ml, m, p)[:2],
                                                 _system(beta, v - h, md, m0, ml, m, p)[:2], strict=True)]
        det = jb[0] * jv[1] - jv[0] * jb[1]
        beta -= (jv[1] * r[0] - jv[0] * r[1]) / det
        v -= (-jb[1] * r[0] + jb[0] * r[1]) / det
    r0, r1, length, (eta, a0, al) = _system(beta, v, md, m0, ml, m, p)
    if not (max(abs(r0), abs(r1)) <= mp.mpf("1e-45") and abs(beta - beta0) <= 1e-6):
        sys.exit(f"no root next to the seed for {state}: r = {r0}, {r1}")
    gl = abs(length)
    # theta' = 2 eta cn(u) (u_l - u_0), cn = cos(omega) at the ends
    m_0 = 2 * eta * length * mp.cos(a0)
    m_l = 2 * eta * length * mp.cos(al)
    r_y = gl**2 * mp.sin(beta)
    # the balance of moments, M_l - M_0 = d R_y: a check of the formulas
    if not abs(m_l - m_0 - md * r_y) <= mp.mpf("1e-40") * (abs(m_0) + abs(m_l)):
        sys.exit(f"moments out of balance for {state}")
    return gl, beta - mp.pi, r_y, m_0, m_l


def main() -> None:
    mp.mp.dps = DPS
    _check_forms()
    out = ["# d\ttheta_0\ttheta_l\tm\tp\tgamma_l\tbeta_minus_pi\tR_y\tM_0\tM_l"]
    for state in STATES:
        gl, delta, r_y, m_0, m_l = solve(state)
        d, t0, tl, m, p = state[:5]
        cols = [repr(d), repr(t0), repr(tl), str(m), str(p)]
        cols += [mp.nstr(x, 25, min_fixed=1, max_fixed=0) for x in (gl, delta, r_y, m_0, m_l)]
        out.append("\t".join(cols))
    path = Path(__file__).with_name("tension_reference.tsv")
    path.write_text("\n".join(out) + "\n")
    print(f"{len(STATES)} states -> {path}")


if __name__ == "__main__":
    main()
