"""Symmetries of the solution set (paper eqns transfperiod, mirrorconds), each side
computed independently by the enumerator."""

from __future__ import annotations

import math

import snaprs
from conftest import SLOW_EXAMPLES
from hypothesis import given, settings
from hypothesis import strategies as st


def signature(
    eqs: list[snaprs.Equilibrium], flip_p: bool = False, end_p: bool = False
) -> list[tuple[int, int, float]]:
    """Sorted (m, p, energy) of a solution set; `end_p` uses the curvature sign at s = l
    (what a reversal of the strip puts at s = 0), `flip_p` flips it (a reflection)."""
    out = []
    for e in eqs:
        p = e.p
        if end_p:
            p = int(e.curvature(1.0) < 0) if e.curvature(1.0) != 0 else p ^ (e.m % 2)
        if flip_p:
            p = 1 - p
        out.append((e.m, p, e.energy))
    return sorted(out)


def same(a: list[tuple[int, int, float]], b: list[tuple[int, int, float]]) -> bool:
    return len(a) == len(b) and all(
        x[0] == y[0] and x[1] == y[1] and abs(x[2] - y[2]) <= 1e-7 * (1 + x[2])
        for x, y in zip(a, b, strict=True)
    )


ends = st.tuples(
    st.floats(0.05, 0.9), st.floats(-math.pi, math.pi), st.floats(-3.0, 3.0)
)


@settings(max_examples=SLOW_EXAMPLES)
@given(ends, st.integers(-3, 3))
def test_periodicity_shifts_the_solution_set(e: tuple[float, float, float], j: int) -> None:
    d, ta, ts = e
    a = snaprs.equilibria_AS(d, ta, ts)
    b = snaprs.equilibria_AS(d, ta + 2 * math.pi * j, ts)
    assert same(signature(a), signature(b))


@settings(max_examples=SLOW_EXAMPLES)
@given(ends)
def test_mirrorings_map_solution_sets(e: tuple[float, float, float]) -> None:
    d, ta, ts = e
    a = snaprs.equilibria_AS(d, ta, ts)
    # b: theta_A -> -theta_A, the strip reversed and reflected: theta_b(s) = -theta(l - s)
    b = snaprs.equilibria_AS(d, -ta, ts)
    assert same(signature(a, end_p=True), signature(b)), "theta_A -> -theta_A"
    # c: both signs, reflection in the chord: theta_c(s) = -theta(s)
    c = snaprs.equilibria_AS(d, -ta, -ts)
    assert same(signature(a, flip_p=True), signature(c)), "both signs"
    # d: theta_S -> -theta_S, the strip reversed: theta_d(s) = theta(l - s)
    dd = snaprs.equilibria_AS(d, ta, -ts)
    assert same(signature(a, end_p=True, flip_p=True), signature(dd)), "theta_S -> -theta_S"
