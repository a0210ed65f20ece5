"""snaprs returns every stable equilibrium that an independent finite-difference oracle
(tests/oracle.py: energy minimisation with the two constraints, no elliptic functions)
finds, matched by energy and by shape."""

from __future__ import annotations

import numpy as np
import oracle
import pytest
import snaprs

# the first 12 points always; all 200 with --runslow (oracle and enumerator take ~1 s a point)
N_FAST = 12
RNG = np.random.default_rng(20261214)
POINTS = [
    pytest.param(
        float(RNG.uniform(0.1, 0.85)),
        float(RNG.uniform(-np.pi, np.pi)),
        float(RNG.uniform(-2.5, 2.5)),
        marks=() if i < N_FAST else pytest.mark.slow,
    )
    for i in range(200)
]


@pytest.mark.parametrize(("d", "theta_a", "theta_s"), POINTS)
def test_snaprs_returns_every_stable_equilibrium_of_the_oracle(
    d: float, theta_a: float, theta_s: float
) -> None:
    t0, tl = theta_a - theta_s, theta_a + theta_s
    found = oracle.stable_equilibria(t0, tl, d)
    eqs = snaprs.equilibria(d, t0, tl)
    assert found, "the oracle found no stable equilibrium"
    for energy, s, theta, theta_err, energy_err in found:
        # matched within the oracle's own stated errors (refined to 1e-5 relative)
        assert energy_err <= 1e-4 * (1.0 + energy), "oracle not converged"
        matches = [
            e for e in eqs
            if abs(e.energy - energy) <= 3.0 * energy_err + 1e-7 * (1.0 + energy)
            and np.max(np.abs(np.asarray(e.theta(s)) - theta)) < max(1e-3, 3.0 * theta_err)
        ]
        assert matches, (
            f"oracle equilibrium with energy {energy:.6f} (theta error {theta_err:.1e}) "
            f"missing; snaprs energies "
            f"{[round(e.energy, 6) for e in eqs]}"
        )
        # a minimiser of the energy: snaprs must judge it stable
        assert any(e.stability(cross_check=False).stable for e in matches), (
            f"oracle minimum with energy {energy:.6f} judged unstable"
        )
