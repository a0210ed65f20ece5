"""The enumerator at the default resolution against windows sampled twice as finely
(``snaprs.equilibria_batch``, paper eqn sistPOSnoflex): the same equilibria, to 1e-12 in
``beta`` and ``v = atanh k``, at 2000 random end conditions (issue 15: the cold point's
bracketing leaves and Newton starts changed; a finer grid splits every cell into four and
so tests the leaves' filter and the predicted starts against other cells)."""

from __future__ import annotations

import math

import numpy as np
import snaprs

PI = math.pi


def _v(e: snaprs.Equilibrium) -> float | None:
    """``v = atanh k`` from the modulus and its exact complement (``ln((1 + k) / k')``
    next to the separatrix, where ``k`` rounds to 1); ``None`` where ``k'`` underflows
    (``v > 745``, next to ``d = l``)."""
    k = e.eta if e.eta is not None else e.xi
    assert k is not None
    if k < 0.5:
        return math.atanh(k)
    return math.log((1.0 + k) / e.k_complement) if e.k_complement > 0.0 else None


def _key(e: snaprs.Equilibrium) -> tuple[str, int, int]:
    return (e.family, e.m, e.p)


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-12 * max(1.0, abs(a))


def _same(a: snaprs.Equilibrium, b: snaprs.Equilibrium) -> bool:
    if _key(a) != _key(b) or not _close(a.beta, b.beta):
        return False
    va, vb = _v(a), _v(b)
    if va is None or vb is None:
        # v is K - ln 2 to rounding there: the loads compared instead
        return va is None and vb is None and _close(a.gamma_l, b.gamma_l)
    return _close(va, vb)


def test_a_twice_finer_grid_finds_the_same_equilibria() -> None:
    rng = np.random.default_rng(20261217)
    n = 2000
    d = rng.uniform(0.0, 1.0, n)
    ta = rng.uniform(-PI, PI, n)
    ts = rng.uniform(-PI, PI, n)
    coarse = snaprs.equilibria_batch(d, ta - ts, ta + ts, threads=2)
    fine = snaprs.equilibria_batch(d, ta - ts, ta + ts, threads=2, resolution=(48, 48))
    differ = []
    for i, (a, b) in enumerate(zip(coarse, fine, strict=True)):
        same = (len(a) == len(b)
                and all(any(_same(x, y) for y in b) for x in a)
                and all(any(_same(x, y) for x in a) for y in b))
        if not same:
            differ.append((i, float(d[i]), float(ta[i]), float(ts[i]), len(a), len(b)))
    assert not differ, differ[:5]
    # the sample is not trivial: every family with m <= 2 occurs, ~2.25 states a point
    assert sum(len(a) for a in coarse) > 2 * n
    assert {(e.m, e.p) for a in coarse for e in a if e.family == "inflectional"} >= {
        (0, 0), (1, 0), (1, 1), (2, 0), (2, 1)}
