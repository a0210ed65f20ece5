"""An independent oracle for equilibria: finite differences, no elliptic functions.

The rotation field is discretised at ``n + 1`` nodes ``theta_i`` (``theta_0``, ``theta_n``
imposed), the energy is ``sum (theta_{i+1} - theta_i)^2 / (2 h)`` and the end conditions
``h sum cos(theta_{i+1/2}) = d``, ``h sum sin(theta_{i+1/2}) = 0`` use midpoint values.
Local minima are reached from many smooth starting shapes by SLSQP (scipy) and polished
by Newton on the Lagrange (KKT) system; a stationary point is stable when the Hessian of
the Lagrangian is positive definite on the tangent space of the constraints. The
discretisation error of the energy is O(h^2); two resolutions extrapolated (Richardson)
bring it to O(h^4).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

F = NDArray[np.float64]


def _kkt(theta_in: F, t0: float, tl: float, d: float, lam: F, h: float) -> tuple[F, F]:
    th = np.concatenate(([t0], theta_in, [tl]))
    mid = 0.5 * (th[1:] + th[:-1])
    n_in = theta_in.size
    dth = np.diff(th) / h
    # gradient of E - lam1 (h sum cos - d) - lam2 (h sum sin)
    g_e = dth[:-1] - dth[1:]  # dE/dtheta_i for interior nodes
    s, c = np.sin(mid), np.cos(mid)
    # d/dtheta_i of h sum cos(mid) = -h/2 (sin(mid_{i-1}) + sin(mid_i))
    dcos = -0.5 * h * (s[:-1] + s[1:])
    dsin = 0.5 * h * (c[:-1] + c[1:])
    grad = g_e - lam[0] * dcos - lam[1] * dsin
    res = np.concatenate((grad, [h * c.sum() - d, h * s.sum()]))
    # Hessian of the Lagrangian (tridiagonal) and constraint Jacobian
    main = np.full(n_in, 2.0 / h)
    off = np.full(n_in - 1, -1.0 / h)
    # second derivatives of the constraint terms
    d2cos_m = -0.25 * h * (c[:-1] + c[1:])  # d2/dtheta_i^2 of h sum cos(mid)
    d2cos_o = -0.25 * h * c[1:-1]
    d2sin_m = -0.25 * h * (s[:-1] + s[1:])
    d2sin_o = -0.25 * h * s[1:-1]
    hm = main - lam[0] * d2cos_m - lam[1] * d2sin_m
    ho = off - lam[0] * d2cos_o - lam[1] * d2sin_o
    hess = np.diag(hm) + np.diag(ho, 1) + np.diag(ho, -1)
    jac = np.zeros((n_in + 2, n_in + 2))
    jac[:n_in, :n_in] = hess
    jac[:n_in, n_in] = -dcos
    jac[:n_in, n_in + 1] = -dsin
    jac[n_in, :n_in] = dcos
    jac[n_in + 1, :n_in] = dsin
    return res, jac


def stationary(t0: float, tl: float, d: float, n: int, start: F, lam0: F,
               iters: int = 60) -> tuple[F, F, float, bool] | None:
    """Newton on the KKT system from ``start`` (interior nodes); returns the interior
    rotations, multipliers, energy and stability, or None if it does not converge."""
    h = 1.0 / n
    x = start.copy()
    lam = lam0.copy()
    for _ in range(iters):
        res, jac = _kkt(x, t0, tl, d, lam, h)
        if np.max(np.abs(res)) < 1e-11:
            break
        try:
            step = np.linalg.solve(jac, -res)
        except np.linalg.LinAlgError:
            return None
        t = 1.0
        for _ in range(30):
            xn = x + t * step[:-2]
            ln = lam + t * step[-2:]
            rn, _ = _kkt(xn, t0, tl, d, ln, h)
            if np.max(np.abs(rn)) < np.max(np.abs(res)):
                break
            t *= 0.5
        x, lam = xn, ln
    res, jac = _kkt(x, t0, tl, d, lam, h)
    if np.max(np.abs(res)) > 1e-9:
        return None
    th = np.concatenate(([t0], x, [tl]))
    energy = float((np.diff(th) ** 2).sum() / (2 * h))
    # stability: Hessian of the Lagrangian on the null space of the constraint gradients
    n_in = x.size
    hess = jac[:n_in, :n_in]
    g = jac[n_in:, :n_in]
    q, _ = np.linalg.qr(g.T, mode="complete")
    z = q[:, 2:]
    stable = bool(np.linalg.eigvalsh(z.T @ hess @ z).min() > 0)
    return x, lam, energy, stable


def _descend(t0: float, tl: float, d: float, n: int, start: F) -> tuple[F, F] | None:
    """A local minimum of the discrete energy under the two constraints (SLSQP), and the
    multipliers fitted to its stationarity condition: the starting point of Newton."""
    from scipy.optimize import minimize

    h = 1.0 / n

    def full(x: F) -> F:
        return np.concatenate(([t0], x, [tl]))

    def energy(x: F) -> float:
        return float((np.diff(full(x)) ** 2).sum() / (2 * h))

    def energy_grad(x: F) -> F:
        dth = np.diff(full(x)) / h
        return dth[:-1] - dth[1:]

    def mids(x: F) -> F:
        th = full(x)
        return 0.5 * (th[1:] + th[:-1])

    cons = [
        {"type": "eq", "fun": lambda x: h * np.cos(mids(x)).sum() - d,
         "jac": lambda x: -0.5 * h * (np.sin(mids(x))[:-1] + np.sin(mids(x))[1:])},
        {"type": "eq", "fun": lambda x: h * np.sin(mids(x)).sum(),
         "jac": lambda x: 0.5 * h * (np.cos(mids(x))[:-1] + np.cos(mids(x))[1:])},
    ]
    res = minimize(energy, start, jac=energy_grad, constraints=cons, method="SLSQP",
                   options={"maxiter": 300, "ftol": 1e-12})
    x = res.x
    g = np.vstack([c["jac"](x) for c in cons]).T
    lam, *_ = np.linalg.lstsq(g, energy_grad(x), rcond=None)
    return x, lam


def _refine(t0: float, tl: float, d: float, n: int, e: float, x: F, lam: F,
            rel_tol: float = 1e-5, max_level: int = 4
            ) -> tuple[float, F, F, float, float] | None:
    """Doubles the resolution until two successive Richardson extrapolations of the energy
    agree to ``rel_tol``; returns ``(energy, s, theta, theta_error, energy_error)``."""
    s = np.linspace(0.0, 1.0, n + 1)[1:-1]
    prev_x, prev_s, prev_e, prev_extra = x, s, e, None
    for level in range(1, max_level + 1):
        m = n * 2**level
        s2 = np.linspace(0.0, 1.0, m + 1)[1:-1]
        xs = np.interp(s2, np.concatenate(([0.0], prev_s, [1.0])),
                       np.concatenate(([t0], prev_x, [tl])))
        out = stationary(t0, tl, d, m, xs, lam)
        if out is None:
            return None
        x2, lam, e2, _ = out
        extra = (4 * e2 - prev_e) / 3
        coarse = np.interp(prev_s, s2, x2)
        theta_err = float(np.max(np.abs(coarse - prev_x))) / 3.0
        if prev_extra is not None:
            e_err = abs(extra - prev_extra)
            if e_err <= rel_tol * (1.0 + abs(extra)) or level == max_level:
                return extra, s2, x2, theta_err, max(e_err, 1e-9 * (1.0 + abs(extra)))
        prev_x, prev_s, prev_e, prev_extra = x2, s2, e2, extra
    return None


def stable_equilibria(t0: float, tl: float, d: float, n: int = 80, starts: int = 16,
                      seed: int = 0) -> list[tuple[float, F, F, float, float]]:
    """The distinct stable equilibria found from ``starts`` smooth random starting
    shapes: ``(energy, s, theta(s), theta_error, energy_error)``. The energy is
    Richardson-extrapolated from successive doublings of the resolution until two
    extrapolations agree to 1e-5 relative (``energy_error`` is their difference); the
    rotations come from the finest resolution with an estimate of their error (a third
    of the change from the previous one, as for an O(h^2) error)."""
    rng = np.random.default_rng(seed)
    found: list[tuple[float, F, F]] = []
    s = np.linspace(0.0, 1.0, n + 1)[1:-1]
    for _ in range(starts):
        amp = rng.normal(0.0, 2.5, 4)
        base = t0 + (tl - t0) * s
        shape = base + sum(a * np.sin((j + 1) * np.pi * s) for j, a in enumerate(amp))
        descended = _descend(t0, tl, d, n, shape)
        if descended is None:
            continue
        out = stationary(t0, tl, d, n, descended[0], descended[1])
        if out is None or not out[3]:
            continue
        x, lam, e, _ = out
        if any(abs(e - f) < 1e-6 * (1 + e) and np.max(np.abs(x - y)) < 1e-3 for f, y, _ in found):
            continue
        found.append((e, x, lam))
    result = []
    for e, x, lam in found:
        refined = _refine(t0, tl, d, n, e, x, lam)
        if refined is not None:
            result.append(refined)
    return sorted(result, key=lambda r: r[0])
