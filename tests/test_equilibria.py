"""Equilibria: closed forms, end conditions checked independently by quadrature, hard cases."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import snaprs
from snaprs import DomainError
from snaprs import special as sp
from snaprs.cli import main

X, W = np.polynomial.legendre.leggauss(20)


def ends_by_quadrature(e: snaprs.Equilibrium, panels: int) -> tuple[float, float]:
    """(x(l), y(l)) from cos/sin of the returned rotation field (no elliptic closed form)."""
    edges = np.linspace(0.0, 1.0, panels + 1)
    a, b = edges[:-1, None], edges[1:, None]
    s = (0.5 * (b - a) * X + 0.5 * (a + b)).ravel()
    th = np.asarray(e.theta(s)).reshape(panels, -1)
    w = 0.5 * (b - a) * W
    return float((np.cos(th) * w).sum()), float((np.sin(th) * w).sum())


@pytest.mark.parametrize("d", [0.3, 0.6])
def test_buckled_closed_form(d: float) -> None:
    eqs = snaprs.equilibria(d, 0.0, 0.0)
    buckled = [e for e in eqs if e.m == 2 and abs(e.beta) < 1e-9]
    assert sorted(e.p for e in buckled) == [0, 1]
    for e in buckled:
        eta = e.eta
        assert eta is not None
        kk, ee = sp.ellipk(k=eta), sp.ellipe(k=eta)
        assert abs(2 * ee / kk - 1 - d) < 1e-12
        assert abs(e.gamma_l - 4 * kk) < 1e-12 * kk
        assert e.R_x > 0 and abs(e.R_y) < 1e-9 * e.R_x
        # the two shapes are mirror images: equal energy, opposite end moments
    assert abs(buckled[0].energy - buckled[1].energy) < 1e-9 * buckled[0].energy
    assert abs(buckled[0].M_0 + buckled[1].M_0) < 1e-8 * abs(buckled[0].M_0)


@pytest.mark.parametrize(
    ("d", "theta_0", "theta_l"),
    [(0.6, 0.3, -0.5), (0.2, 1.0, 2.5), (0.9, -4.4496, -0.1955), (0.5, 2.0, -2.9)],
)
def test_every_equilibrium_meets_its_end_conditions(
    d: float, theta_0: float, theta_l: float
) -> None:
    eqs = snaprs.equilibria(d, theta_0, theta_l)
    assert eqs
    for e in eqs:
        x, y = ends_by_quadrature(e, 40 + int(4 * e.gamma_l))
        assert abs(x - d) < 1e-10 and abs(y) < 1e-10, (e, x, y)
        assert abs(e.theta(0.0) - theta_0) < 1e-11
        assert abs(e.theta(1.0) - theta_l) < 1e-10
        assert abs(e.x(1.0) - d) < 1e-11 and abs(e.y(1.0)) < 1e-11
        # number of interior zeros of the curvature = m
        kappa = np.asarray(e.curvature(np.linspace(1e-6, 1 - 1e-6, 20001)))
        assert int((np.sign(kappa[1:]) != np.sign(kappa[:-1])).sum()) == e.m
        assert (kappa[0] < 0) == (e.p == 1)


def test_large_rotation_uses_the_shift() -> None:
    a = snaprs.equilibria_AS(0.6, 0.4, 0.9)
    b = snaprs.equilibria_AS(0.6, 0.4 + 2 * math.pi * 159, 0.9)
    assert [e.m for e in a] == [e.m for e in b]
    for x, y in zip(a, b, strict=True):
        assert abs(x.energy - y.energy) < 1e-9 * (1 + x.energy)


@pytest.mark.parametrize(
    ("d", "t0", "tl", "arg"),
    [(math.nan, 0.0, 0.0, "d"), (1.5, 0.0, 0.0, "d"), (-0.1, 0.0, 0.0, "d"),
     (0.5, math.inf, 0.0, "theta_0"), (0.5, 0.0, math.nan, "theta_l")],
)
def test_bad_input_is_a_domain_error(d: float, t0: float, tl: float, arg: str) -> None:
    with pytest.raises(DomainError, match=f"argument {arg}"):
        snaprs.equilibria(d, t0, tl)


def test_cli_solve(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "shapes.png"
    assert main(["solve", "--d", "0.6", "--theta0", "0.3", "--thetal", "-0.5", "--json",
                 "--plot", str(png)]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["command"] == "solve" and doc["equilibria"]
    assert all(r["energy"] > 0 for r in doc["equilibria"])
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["solve", "--d", "2"]) == 1


def test_batch_equals_single_calls_for_any_thread_count() -> None:
    d = np.array([0.3, 0.6, 0.9])
    t0 = np.array([0.0, 0.3, -4.4496])
    tl = np.array([0.0, -0.5, -0.1955])
    one = snaprs.equilibria_batch(d, t0, tl, threads=1)
    two = snaprs.equilibria_batch(d, t0, tl, threads=2)
    for i in range(3):
        single = snaprs.equilibria(float(d[i]), float(t0[i]), float(tl[i]))
        assert [(e.m, e.beta, e.energy) for e in one[i]] == [
            (e.m, e.beta, e.energy) for e in single
        ]
        assert [(e.beta, e.energy) for e in one[i]] == [(e.beta, e.energy) for e in two[i]]
    with pytest.raises(DomainError, match="index 1"):
        snaprs.equilibria_batch([0.5, 1.5], 0.0, 0.0)
