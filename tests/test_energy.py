"""The energy released at a type 1 snap (paper Sect. 3.5, Fig. deltaenergysnap1): each
release is the energy difference of two exact equilibria at the same ends, the landing
stable; the release is largest at ``theta_A = 0``; the paper's numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from snaprs import energy


@pytest.fixture(scope="module")
def release_04() -> energy.EnergyRelease:
    return energy.energy_release(0.4, points=9)


def test_delta_E_is_the_energy_difference_of_two_exact_equilibria(
        release_04: energy.EnergyRelease) -> None:
    r = release_04
    found = np.isfinite(r.delta_E)
    assert found.sum() >= 7  # all but the red spots (no snap there)
    for c, lnd, dE, e0, e1 in zip(r.critical, r.landed, r.delta_E, r.E_0, r.E_1, strict=True):
        if lnd is None:
            assert math.isnan(dE)
            continue
        # both at the same ends, each an exact equilibrium there
        assert (lnd.d, lnd.theta_0, lnd.theta_l) == (c.d, c.theta_0, c.theta_l)
        assert max(map(abs, c.residual)) < 1e-10 and max(map(abs, lnd.residual)) < 1e-10
        assert dE == pytest.approx(c.energy - lnd.energy, abs=1e-12)
        assert (e0, e1) == (c.energy, lnd.energy)
        assert dE > 0
        # the landing stable, another state than the critical one, and among the stable
        # equilibria an independent enumeration finds at those ends
        assert lnd.stability().stable
        assert abs(lnd.M_0 - c.M_0) + abs(lnd.M_l - c.M_l) > 1e-3
        stable = snaprs.stable_equilibria(c.d, c.theta_0, c.theta_l)
        assert min(abs(s.energy - lnd.energy) for s in stable) < 1e-9


def test_the_landing_binding_and_its_errors(release_04: energy.EnergyRelease) -> None:
    c = release_04.critical[len(release_04.critical) // 2 + 1]
    a = energy.landing(c)
    b = energy.landing(c, enumerate=True, segments=256)
    assert a.state.energy == pytest.approx(b.state.energy, abs=1e-10)
    assert a.energy_release == pytest.approx(c.energy - a.state.energy, abs=1e-12)
    assert abs(a.discrete_release - a.energy_release) < 1e-2 * a.energy_release
    with pytest.raises(snaprs.DomainError, match="segments"):
        energy.landing(c, segments=4)
    with pytest.raises(snaprs.DomainError, match="direction"):
        energy.landing(c, direction=0)
    # a stable state is not critical: no snap from it
    with pytest.raises(snaprs.NumericalError):
        energy.landing(snaprs.stable_equilibria(0.4, 0.1, 0.2)[0])


@pytest.mark.parametrize("d", [0.2, 0.6])
def test_the_largest_release_at_fixed_d_is_at_theta_A_0(d: float) -> None:
    r = energy.energy_release(d, points=9)
    k = int(np.nanargmax(r.delta_E))
    assert r.ratio[k] == pytest.approx(0.0, abs=1e-9)
    assert np.nanmax(r.relative) == pytest.approx(r.relative[k], abs=1e-12)
    # and it is the symmetric snap followed along theta_S at theta_A = 0
    s = energy.symmetric_release(d)
    assert s.theta_S == pytest.approx(r.theta_S[k], abs=1e-7)
    assert s.delta_E == pytest.approx(r.delta_E[k], rel=1e-7)


def test_the_paper_numbers_at_theta_A_0() -> None:
    """Sect. 3.5: ``Delta E / E_0 = 0.884`` at ``d = l/4``, ``0.889`` as ``d -> l``, the
    largest ``Delta E`` about ``76.67 B/l`` at ``d ~ 0.189 l``; the mirror start ``p = 1``
    releases the same."""
    assert round(energy.symmetric_release(0.25).relative, 3) == 0.884
    assert round(energy.symmetric_release(0.95).relative, 3) == 0.889
    s = energy.symmetric_release(0.189)
    assert s.delta_E == pytest.approx(76.67, abs=0.05)
    assert energy.symmetric_release(0.189, p=1).delta_E == pytest.approx(s.delta_E, rel=1e-9)
    near = [energy.symmetric_release(x).delta_E for x in (0.17, 0.21)]
    assert max(near) < s.delta_E


def test_the_energy_command(capsys: pytest.CaptureFixture[str], tmp_path: object) -> None:
    import json
    from pathlib import Path

    from snaprs.cli import main

    assert main(["energy", "--d", "0.25", "0.5", "--no-max", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["command"] == "energy" and doc["maximum"] is None
    rows = doc["symmetric"]
    assert [r["d"] for r in rows] == [0.25, 0.5]
    assert round(rows[0]["relative"], 3) == 0.884
    assert rows[0]["delta_E"] == pytest.approx(rows[0]["E_0"] - rows[0]["E_1"], abs=1e-12)
    png = Path(str(tmp_path)) / "energy.png"
    assert main(["energy", "--d", "0.5", "--points", "5", "--grid", "3", "--no-max",
                 "-o", str(png)]) == 0
    assert png.stat().st_size > 10_000
    assert "Delta E" in capsys.readouterr().out
