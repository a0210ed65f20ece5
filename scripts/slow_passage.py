"""An independent estimate of the slow-Omega snap delay of Sim. I (paper Sect. 5.2;
docs/dynamics.md): the slow passage through the fold of a one-degree-of-freedom reduction,

    m q'' + c q' = a (lambda - lambda_c) + b q^2,    lambda = theta_S = Omega t,

with the fold ``lambda_c``, the mode, ``a``, ``b``, the modal mass ``m`` and the modal
damping ``c`` all from the **exact** elastica (``snaprs.follow``), not from the rod: near
the fold the stable states are ``theta(s) = theta_c(s) + sigma psi(s) + O(sigma^2)`` with
``sigma = sqrt(lambda_c - lambda)``, so with ``q = -sigma`` on the stable branch
``b = a``; ``a = dG/dsigma`` where ``G = dU/dlambda = M_0 + M_l`` (checked against the
energy); the mode's centreline ``r_psi(s) = int_0^s (-sin theta_c, cos theta_c) psi``,
``m = int |r_psi|^2 ds`` (``rho = 1``), ``c = alpha m + beta int psi'^2 ds`` (Rayleigh with
the Kelvin-Voigt bending term, the paper's ``8.25e-3 / T`` and ``6.06e-3 T``). The
reduction is integrated (scipy ``solve_ivp``, Radau) from ``lambda_c - 0.01`` on the
quasi-static branch; printed: the ``lambda - lambda_c`` (relative to ``lambda_c``) where
the modal kinetic energy ``m q'^2 / 2`` crosses each level, and the overdamped limit's
closed form ``z_0 (c Omega / a)^(2/3)`` (``z_0 = 2.33811``, the first zero of ``Ai(-z)``)
for the blow-up.

    python scripts/slow_passage.py
"""

from __future__ import annotations

import numpy as np
import snaprs
from scipy.integrate import solve_ivp
from snaprs import Path

THETA_A = 0.16 * np.pi
ALPHA, BETA = 8.25e-3, 6.06e-3
LEVELS = (5e-4, 5e-3, 5e-2, 0.5)
Z0 = 2.338107410459767


def reduction(d: float) -> dict[str, float]:
    """The fold and the reduction's coefficients at ``d`` (core units)."""
    b = snaprs.follow(Path.AS([(d, THETA_A, 0.0), (d, THETA_A, np.pi / 2)]), "buckled", p=0)
    lc = next(e.theta_S for e in b.events if e.kind == "snap")
    s = np.linspace(0.0, 1.0, 4001)
    sig = np.array([0.0025, 0.005, 0.01, 0.02])
    th, g = [], []
    for x in sig:
        e = snaprs.follow(Path.AS([(d, THETA_A, 0.0), (d, THETA_A, lc - x * x)]), "buckled",
                          p=0).states[-1]
        th.append(e.theta(s))
        g.append(e.M_0 + e.M_l)
    # theta(s; sigma) and G(sigma) as cubics in sigma: the linear terms
    v = np.vander(sig, 4, increasing=True)
    coef = np.linalg.lstsq(v, np.array(th), rcond=None)[0]
    theta_c, psi = coef[0], coef[1]
    a = float(np.linalg.lstsq(v, np.array(g), rcond=None)[0][1])
    ds = s[1] - s[0]

    def cumtrapz(f: np.ndarray) -> np.ndarray:
        return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * ds)])

    rx, ry = cumtrapz(-np.sin(theta_c) * psi), cumtrapz(np.cos(theta_c) * psi)
    w = np.full(s.size, ds)
    w[[0, -1]] *= 0.5
    m = float(np.sum(w * (rx**2 + ry**2)))
    k_mat = float(np.sum(w * np.gradient(psi, ds) ** 2))
    return {"d": d, "lambda_c": lc, "a": abs(a), "b": abs(a), "m": m, "k_mat": k_mat,
            "c": ALPHA * m + BETA * k_mat, "end_gap": float(np.hypot(rx[-1], ry[-1]))}


def passage(r: dict[str, float], omega: float) -> dict[float, float]:
    """``lambda - lambda_c`` where the modal kinetic energy first crosses each level."""
    m, c, a, b = r["m"], r["c"], r["a"], r["b"]
    lam0 = -0.01
    t0 = lam0 / omega
    q0 = -np.sqrt(-lam0 * a / b)
    v0 = omega * np.sqrt(a / b) / (2 * np.sqrt(-lam0))

    def rhs(t: float, y: np.ndarray) -> list[float]:
        return [y[1], (a * omega * t + b * y[0] ** 2 - c * y[1]) / m]

    out: dict[float, float] = {}
    for level in LEVELS:
        def hit(t: float, y: np.ndarray, level: float = level) -> float:
            return 0.5 * m * y[1] ** 2 - level if y[1] > 0 and t > 0 else -1.0
        hit.terminal = True  # type: ignore[attr-defined]
        hit.direction = 1  # type: ignore[attr-defined]
        sol = solve_ivp(rhs, (t0, 1.0 / omega), [q0, v0], method="Radau", events=hit,
                        rtol=1e-10, atol=1e-12)
        out[level] = float(omega * sol.t_events[0][0]) if sol.t_events[0].size else np.nan
    return out


def main() -> None:
    for d in (0.4, 0.8):
        r = reduction(d)
        print(f"d = {d}: lambda_c = {r['lambda_c']:.10f}, a = b = {r['a']:.4g} B/l, "
              f"m = {r['m']:.4g}, int psi'^2 = {r['k_mat']:.4g}, c = {r['c']:.4g} "
              f"(alpha m = {ALPHA * r['m']:.3g}), |r_psi(l)| = {r['end_gap']:.1e}")
        for om in (0.001, 0.003, 0.01, 0.03, 0.1):
            p = passage(r, om)
            closed = Z0 * (r["c"] * om / r["a"]) ** (2 / 3)
            cells = "  ".join(f"KE>{lv:g}: {p[lv] / r['lambda_c']:+.3%}" for lv in LEVELS)
            print(f"  Omega = {om:<6} {cells}  overdamped blow-up: "
                  f"{closed / r['lambda_c']:+.3%}")


if __name__ == "__main__":
    main()
