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


def graded_ends_by_quadrature(e: snaprs.Equilibrium, width: float) -> tuple[float, float]:
    """(x(l), y(l)) by Gauss-Legendre on panels graded geometrically towards both ends
    from ``width`` (boundary layers of a strip under high tension), uniform inside."""
    h = np.geomspace(width * 1e-3, 0.5, 80)
    edges = np.unique(np.concatenate([[0.0, 1.0], h, 1.0 - h, np.linspace(0, 1, 41)]))
    a, b = edges[:-1, None], edges[1:, None]
    s = (0.5 * (b - a) * X + 0.5 * (a + b)).ravel()
    th = np.asarray(e.theta(s)).reshape(len(edges) - 1, -1)
    w = 0.5 * (b - a) * W
    return float((np.cos(th) * w).sum()), float((np.sin(th) * w).sum())


def test_sign_conventions_by_hand() -> None:
    # the force-free arc from -pi/4 to pi/4: constant curvature pi/2, no reaction
    ts = math.pi / 4
    (arc,) = snaprs.equilibria_AS(math.sin(ts) / ts, 0.0, ts)
    assert arc.family == "non-inflectional" and arc.xi == 0.0
    assert abs(arc.M_0 - math.pi / 2) < 1e-14 and abs(arc.M_l - math.pi / 2) < 1e-14
    assert arc.R_x == 0.0 and arc.R_y == 0.0
    assert abs(arc.energy - 2 * ts**2) < 1e-14
    # it leaves s = 0 heading down-right and turns left: a sag below the chord,
    # y(1/2) = int_0^(1/2) sin(-pi/4 + pi s / 2) ds = -(1 - cos(pi/4)) / (pi/2)
    assert abs(arc.y(0.5) + (1 - math.cos(ts)) / (math.pi / 2)) < 1e-15
    assert abs(arc.x(0.5) - math.sin(ts) / (math.pi / 2)) < 1e-15
    # buckled: the clamps push the ends together; pulled straight: they pull them apart
    assert all(e.R_x > 0 for e in snaprs.equilibria(0.5, 0.0, 0.0) if e.m == 2)
    (taut,) = snaprs.equilibria(0.999999, 0.5, -0.3)
    assert taut.R_x < -1e9 and abs(taut.R_y) < 1e-3 * abs(taut.R_x)
    # a clockwise end rotation at s = 0 bends the taut strip clockwise there
    assert taut.M_0 < 0 and taut.M_l < 0


@pytest.mark.parametrize(
    ("d", "theta_0", "theta_l"),
    [(0.6, 0.3, -0.5), (0.2, 1.0, 2.5), (0.9, -4.4496, -0.1955), (0.5, 2.0, -2.9),
     (0.999999, 0.5, 0.3), (0.05, -3.0, 0.4)],
)
def test_balance_of_moments(d: float, theta_0: float, theta_l: float) -> None:
    """M_l - M_0 = d R_y: the clamps' moments (M_l at s = l, -M_0 at s = 0) balance the
    couple of the reactions (R at s = 0, -R at (d, 0))."""
    eqs = snaprs.equilibria(d, theta_0, theta_l)
    assert eqs
    for e in eqs:
        # under high tension beta sits 1e-7 from pi: R_y from the rounded beta kept only
        # ~1e-9 of this, R_y from the root inside beta's rounding (Shape::resultant_direction)
        # keeps it to rounding
        scale = 1 + abs(e.M_0) + abs(e.M_l) + abs(d * e.R_y)
        assert abs(e.M_l - e.M_0 - d * e.R_y) < 1e-13 * scale, e


def test_high_tension_next_to_d_equal_l() -> None:
    eqs = snaprs.equilibria(0.999999, 0.5, 0.3)
    assert [(e.m, e.p) for e in eqs] == [(1, 0), (1, 1), (2, 0), (2, 1)]
    assert sum(e.gamma_l > 5e6 for e in eqs) == 3
    for e in eqs:
        assert e.k_complement < 1e-300 and math.isfinite(e.energy)
        assert abs(e.theta(0.0) - 0.5) < 1e-11 and abs(e.theta(1.0) - 0.3) < 1e-10
        assert abs(e.x(1.0) - 0.999999) < 1e-12 and abs(e.y(1.0)) < 1e-12
    # the short-layer shape (no interior loop) by graded quadrature
    short = next(e for e in eqs if e.gamma_l < 1e6)
    x, y = graded_ends_by_quadrature(short, 1.0 / short.gamma_l)
    assert abs(x - 0.999999) < 1e-10 and abs(y) < 1e-10


def test_degenerate_end_conditions() -> None:
    (straight,) = snaprs.equilibria(1.0, 0.0, 0.0)
    assert straight.energy == 0.0 and straight.gamma_l == 0.0 and straight.m == 0
    assert straight.theta(np.linspace(0, 1, 5)).tolist() == [0.0] * 5
    assert snaprs.equilibria(1.0, 0.3, 0.3) == []
    assert snaprs.equilibria(1.0, 0.0, 2 * math.pi) == []
    eights = [e for e in snaprs.equilibria(0.0, 0.3, 0.3) if e.continuum]
    assert [(e.m, e.p) for e in eights] == [(2, 0), (2, 1)]
    assert abs(eights[0].energy - eights[1].energy) < 1e-12 * eights[0].energy
    for e in eights:
        x, y = ends_by_quadrature(e, 80)
        assert abs(x) < 1e-10 and abs(y) < 1e-10
    assert not any(e.continuum for e in snaprs.equilibria(1e-9, 0.3, 0.3))


@pytest.mark.parametrize("res", [(3, 24), (24, 2000), (-1, 5)])
def test_resolution_is_checked(res: tuple[int, int]) -> None:
    with pytest.raises((DomainError, OverflowError), match=r"resolution|negative|overflow"):
        snaprs.equilibria(0.5, 0.0, 0.0, resolution=res)


def test_coarse_resolution_still_finds_the_buckled_pair() -> None:
    eqs = snaprs.equilibria(0.6, 0.0, 0.0, resolution=(8, 8))
    assert sorted(e.p for e in eqs if e.m == 2 and abs(e.beta) < 1e-9) == [0, 1]


FIELDS = ("family", "m", "p", "beta", "eta", "xi", "k_complement", "continuum", "gamma_l",
          "energy", "R_x", "R_y", "M_0", "M_l", "d", "theta_0", "theta_l", "residual")


def same_bits(a: snaprs.Equilibrium, b: snaprs.Equilibrium) -> bool:
    """Every parameter and a field along the strip equal, bit for bit (NaN-safe)."""
    s = np.linspace(0.0, 1.0, 9)
    fields = [(getattr(a, k), getattr(b, k)) for k in FIELDS]
    arrays = [(f(a)(s), f(b)(s)) for f in (lambda e: e.theta, lambda e: e.x, lambda e: e.y)]
    return (repr(a) == repr(b) and all(repr(x) == repr(y) for x, y in fields)
            and all(np.array_equal(x, y, equal_nan=True) for x, y in arrays))


@pytest.mark.parametrize(("d", "t0", "tl"), [
    (0.4, 0.5, 0.5), (0.3, -1.0, 2.0), (0.9, 0.1, 0.7), (0.999999, 0.5, 0.3), (1.0, 0.0, 0.0),
    (0.0, 0.3, 0.3), (0.6, 7.0, 6.5)])
def test_equilibria_pickle_bit_for_bit(d: float, t0: float, tl: float) -> None:
    """An Equilibrium pickles by its exact parameters (``__reduce__``) and comes back the
    same in every field, bit for bit, without a new solve: both families, high tension next
    to the separatrix, the straight strip, the figure-eight continuum, a rotated copy."""
    import copy
    import pickle

    eqs = snaprs.equilibria(d, t0, tl)
    assert eqs
    for e in eqs:
        for back in (pickle.loads(pickle.dumps(e)), copy.deepcopy(e)):
            assert type(back) is type(e) and same_bits(e, back)


def test_an_unpicklable_parts_tuple_is_a_domain_error() -> None:
    from snaprs import _core

    f, args = snaprs.equilibria(0.4, 0.5, 0.5)[0].__reduce__()
    assert f is _core._equilibrium_from_parts
    bad = list(args)
    bad[1] = (1.5, 0.0, 0.0)  # d outside [0, 1]
    with pytest.raises(DomainError, match="ends"):
        f(*bad)
    bad = list(args)
    bad[2] = float("nan")
    with pytest.raises(DomainError, match="not finite"):
        f(*bad)
