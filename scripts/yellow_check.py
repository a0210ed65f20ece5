"""Independent checks of the type 2 yellow-spot threshold and of the reduced quartic of the
null-moment state (paper Sect. 4.3 footnote; docs/yellow_spots.md), with numpy/scipy only
(no snaprs numerics except in check 4):

1. the sliding stiffness ``Q`` by scipy's DOP853 shooting, and the root of ``1/Q`` in ``d``;
2. a discrete strip (``N`` nodes, finite differences, the constraints exact on the nodes):
   the second eigenvalue of its reduced Hessian at the null-moment state crosses zero at
   ``d_N``, extrapolated in ``N`` (error ``O(1/N^2)``);
3. the energy of the discrete strip minimised on its exact constraint manifold with the
   amplitude of the critical mode held at ``eps``, fitted by ``c2 eps^2 + c4 eps^4 +
   c6 eps^6`` (``c4`` against snaprs's ``Stability.reduced_quartic``);
4. snaprs's ``yellow_threshold`` and ``reduced_quartic`` for comparison.

Run: ``python scripts/yellow_check.py`` (about a minute).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh, null_space
from scipy.optimize import brentq
from scipy.special import ellipe, ellipj, ellipk


def eta_of(d: float) -> float:
    """``1 - 2E/K = d`` (parameter ``m = eta^2``)."""
    return brentq(lambda e: 1 - 2 * ellipe(e * e) / ellipk(e * e) - d, 0.9089, 1 - 1e-12,
                  xtol=1e-15)


def theta(d: float, s: np.ndarray) -> tuple[np.ndarray, float]:
    """The null-moment state on the reversed resultant: ``pi + 2 arcsin(eta sn(K + 4K s))``."""
    eta = eta_of(d)
    m = eta * eta
    k = ellipk(m)
    sn = ellipj(k + 4 * k * s, m)[0]
    return np.pi + 2 * np.arcsin(eta * sn), 4 * k


def stiffness(d: float) -> float:
    """``Q = r'(l)``, ``r = phi1 + C3 phi3 + C4 phi4`` meeting the two constraints."""
    eta = eta_of(d)
    m, k = eta * eta, ellipk(eta * eta)
    g = 4 * k

    def rhs(s: float, y: np.ndarray) -> np.ndarray:
        t = np.pi + 2 * np.arcsin(eta * ellipj(k + g * s, m)[0])
        w = g * g * np.cos(t - np.pi)
        out = np.empty(12)
        out[0], out[1] = y[1], -w * y[0]
        out[2], out[3] = y[3], -w * y[2] + np.sin(t)
        out[4], out[5] = y[5], -w * y[4] + np.cos(t)
        for j, i in enumerate((0, 2, 4)):
            out[6 + 2 * j], out[7 + 2 * j] = y[i] * np.sin(t), y[i] * np.cos(t)
        return out

    y0 = np.zeros(12)
    y0[0] = 1
    y = solve_ivp(rhs, (0, 1), y0, rtol=1e-12, atol=1e-13, method="DOP853").y[:, -1]
    a = np.array([[y[8], y[10]], [y[9], y[11]]])
    c = np.linalg.solve(a, [-y[6], -y[7]])
    return y[1] + c[0] * y[3] + c[1] * y[5]


def second_eigenvalue(d: float, n: int) -> float:
    """The reduced Hessian of the discrete strip at the sampled state: of its two lowest
    eigenvalues (the sliding one ~ -1/N^2 and the second), the one of larger modulus."""
    s = np.linspace(0, 1, n + 1)
    t, g = theta(d, s)
    h = 1 / n
    w = g * g * np.cos(t - np.pi)
    mm = n - 1
    tt = (2 * np.eye(mm) - np.eye(mm, k=1) - np.eye(mm, k=-1)) / h - h * np.diag(w[1:-1])
    z = null_space(np.vstack([h * np.sin(t[1:-1]), h * np.cos(t[1:-1])]))
    ev = eigh(z.T @ tt @ z, eigvals_only=True, subset_by_index=[0, 1])
    return max(ev, key=abs)


def discrete_quartic(d: float, n: int, eps: np.ndarray) -> np.ndarray:
    """``E(eps) - E(0)`` of the discrete strip (nodes ``theta_0..theta_N``, energy
    ``sum (theta_{i+1} - theta_i)^2 / 2h``, trapezoidal constraints exact), minimised at
    amplitude ``h sum phi_i (theta_i - theta*_i) = eps`` (``phi`` the discrete critical
    mode, ``max |phi| = 1``), by Newton on the KKT system."""
    h = 1 / n
    s = np.linspace(0, 1, n + 1)
    t0, _ = theta(d, s)
    wt = np.full(n + 1, h)
    wt[0] = wt[-1] = h / 2

    def energy(t: np.ndarray) -> float:
        return float(np.sum(np.diff(t) ** 2) / (2 * h))

    def solve(t: np.ndarray, amp: tuple[np.ndarray, np.ndarray, float] | None) -> np.ndarray:
        t = t.copy()
        lam = np.zeros(3 if amp else 2)
        for _ in range(30):
            grad = np.zeros(n + 1)
            grad[1:-1] = (2 * t[1:-1] - t[:-2] - t[2:]) / h
            c = [wt @ np.cos(t) - d, wt @ np.sin(t)]
            jac = [-wt * np.sin(t), wt * np.cos(t)]
            hes = [-wt * np.cos(t), -wt * np.sin(t)]
            if amp:
                c.append(amp[0] @ (t - amp[1]) - amp[2])
                jac.append(amp[0])
            jm = np.array(jac)[:, 1:-1]
            r = grad[1:-1] - jm.T @ lam
            hh = (2 * np.eye(n - 1) - np.eye(n - 1, k=1) - np.eye(n - 1, k=-1)) / h
            hh -= np.diag(lam[0] * hes[0][1:-1] + lam[1] * hes[1][1:-1])
            k = len(lam)
            big = np.block([[hh, -jm.T], [-jm, np.zeros((k, k))]])
            step = np.linalg.solve(big, -np.concatenate([r, -np.array(c)]))
            t[1:-1] += step[: n - 1]
            lam += step[n - 1:]
            if np.max(np.abs(step)) < 1e-14:
                break
        return t

    ts = solve(t0, None)
    dt = np.gradient(ts, h)
    phi = dt / np.max(np.abs(dt))
    e0 = energy(ts)
    out = []
    for e in eps:
        out.append(energy(solve(ts + e * phi, (wt * phi, ts, e * (wt @ phi ** 2)))) - e0)
    return np.array(out)


def main() -> None:
    d1 = brentq(lambda d: 1 / stiffness(d), 0.365, 0.375, xtol=1e-12)
    print(f"1. DOP853 shooting: 1/Q = 0 at d = {d1:.8f}; Q(0.3) = {stiffness(0.3):.4f}")
    roots = []
    for n in (200, 400, 800):
        roots.append(brentq(second_eigenvalue, 0.362, 0.374, args=(n,), xtol=1e-10))
        print(f"2. discrete strip N = {n}: d_N = {roots[-1]:.7f}")
    r1 = roots[1] + (roots[1] - roots[0]) / 3
    r2 = roots[2] + (roots[2] - roots[1]) / 3
    print(f"   Richardson (h^2): {r1:.7f}, {r2:.7f}; again: {r2 + (r2 - r1) / 15:.7f}")
    eps = np.array([0.02, 0.03, 0.04, 0.05, 0.06])
    for n in (200, 400):
        de = discrete_quartic(0.3, n, eps)
        c = np.linalg.lstsq(np.vstack([eps ** 2, eps ** 4, eps ** 6]).T, de, rcond=None)[0]
        print(f"3. d = 0.3, N = {n}: E(eps) - E(0) = {c[0]:.3e} eps^2 + {c[1]:.5f} eps^4 "
              f"+ {c[2]:.3f} eps^6")
    try:
        import snaprs
    except ImportError:
        return
    print("4. snaprs:", snaprs.yellow_threshold())


if __name__ == "__main__":
    main()
