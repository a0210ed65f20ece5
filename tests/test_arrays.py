"""Every public function that takes an array takes any array-like, as numpy's ufuncs do:
lists, tuples, integer, non-contiguous and 0-d arrays, with the results of the float64
array of the same values (0-d in gives a float out)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import snaprs
from snaprs import special as sp

S = [0.0, 0.25, 0.5, 1.0]


@pytest.fixture(scope="module")
def e() -> snaprs.Equilibrium:
    return snaprs.equilibria(0.6, 0.3, -0.5)[0]


FIELDS = ["theta", "curvature", "x", "y"]


@pytest.mark.parametrize("field", FIELDS)
def test_fields_take_lists_and_tuples(e: snaprs.Equilibrium, field: str) -> None:
    f = getattr(e, field)
    ref = f(np.array(S))
    assert isinstance(ref, np.ndarray) and ref.dtype == np.float64 and ref.shape == (4,)
    for s in (S, tuple(S)):
        got = f(s)
        assert isinstance(got, np.ndarray) and got.dtype == np.float64
        assert np.array_equal(got, ref)
    assert [f(x) for x in S] == ref.tolist()


@pytest.mark.parametrize("field", FIELDS)
def test_fields_take_integer_float32_and_non_contiguous_arrays(
    e: snaprs.Equilibrium, field: str
) -> None:
    f = getattr(e, field)
    assert np.array_equal(f(np.array([0, 1])), f(np.array([0.0, 1.0])))
    assert np.array_equal(f(np.array([0, 1], dtype=np.int32)), f(np.array([0.0, 1.0])))
    assert np.array_equal(f(np.array(S, dtype=np.float32)),
                          f(np.array(S, dtype=np.float32).astype(np.float64)))
    s = np.linspace(0.0, 1.0, 11)
    assert np.array_equal(f(s[::2]), f(np.ascontiguousarray(s[::2])))
    grid = np.linspace(0.0, 1.0, 12).reshape(3, 4)
    assert np.array_equal(f(grid.T), f(np.ascontiguousarray(grid.T)))
    assert f(grid.T).shape == (4, 3)
    assert f([[0.0, 0.5], [1.0, 0.25]]).shape == (2, 2)
    assert f([]).shape == (0,)


@pytest.mark.parametrize("field", FIELDS)
def test_fields_of_a_scalar_or_0d_array_are_floats(e: snaprs.Equilibrium, field: str) -> None:
    f = getattr(e, field)
    ref = f(0.5)
    assert type(ref) is float
    for s in (np.array(0.5), np.float64(0.5), np.array(0.5, dtype=np.float32)):
        got = f(s)
        assert type(got) is float and got == ref
    for i in (1, np.int64(1), np.array(1)):
        got = f(i)
        assert type(got) is float and got == f(1.0)
    # a one-element array stays an array (no deprecated array-to-scalar conversion)
    one = f(np.array([0.5]))
    assert isinstance(one, np.ndarray) and one.shape == (1,) and one[0] == ref


def test_fields_reject_what_is_not_numbers(e: snaprs.Equilibrium) -> None:
    with pytest.raises(TypeError):
        e.theta(None)  # type: ignore[call-overload]
    with pytest.raises(ValueError):
        e.theta(["a"])


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("s", [float("nan"), float("inf"), -float("inf"), -0.1, 1.5, 1e300])
def test_fields_reject_arc_lengths_off_the_strip(
    e: snaprs.Equilibrium, field: str, s: float
) -> None:
    # NaN used to panic inside the Jacobi functions (an overflowing doubling count), and
    # s outside [0, 1] returned the mother curve's values beyond the strip's ends
    f = getattr(e, field)
    for arg in (s, np.array(s), [0.5, s], np.array([[0.0], [s]])):
        with pytest.raises(snaprs.DomainError, match=f"Equilibrium.{field}: argument s"):
            f(arg)
    assert np.isfinite(f(np.array([0.0, 1.0]))).all()


BINARY: list[tuple[str, Callable[..., Any], float]] = [
    ("ellipf", sp.ellipf, 0.3),
    ("ellipeinc", sp.ellipeinc, 0.3),
    ("jacobi_epsilon", sp.jacobi_epsilon, 0.3),
]


@pytest.mark.parametrize(("name", "f", "x"), BINARY)
def test_special_binary_functions_take_array_likes(
    name: str, f: Callable[..., Any], x: float
) -> None:
    xs = [0.0, x, 2 * x]
    ref = f(np.array(xs), k=np.array(0.5))
    assert isinstance(ref, np.ndarray) and ref.dtype == np.float64
    assert np.array_equal(f(xs, k=0.5), ref)
    assert np.array_equal(f(tuple(xs), k=[0.5]), ref)
    assert np.array_equal(f(np.array([0, 1]), k=0), f(np.array([0.0, 1.0]), k=0.0))
    a = np.linspace(0.0, 1.0, 9)
    assert np.array_equal(f(a[::2], k=0.5), f(np.ascontiguousarray(a[::2]), k=0.5))
    assert np.array_equal(f(xs, k=[0.1, 0.5, 0.9]),
                          [f(v, k=kk) for v, kk in zip(xs, [0.1, 0.5, 0.9], strict=True)])
    for s in (np.array(x), np.float64(x)):
        got = f(s, k=np.array(0.5))
        assert type(got) is float and got == f(x, k=0.5)


def test_special_complete_integrals_and_ellipj_take_array_likes() -> None:
    ks = [0, 0.5, 0.9]
    for f in (sp.ellipk, sp.ellipe):
        ref = f(k=np.array(ks, dtype=np.float64))
        assert np.array_equal(f(k=ks), ref) and np.array_equal(f(k=tuple(ks)), ref)
        assert np.array_equal(f(k=np.array([0, 0])), f(k=np.zeros(2)))
        assert type(f(k=np.array(0.5))) is float
    ref4 = sp.ellipj(np.array([0.1, 0.2]), k=0.5)
    for got, want in zip(sp.ellipj([0.1, 0.2], k=0.5), ref4, strict=True):
        assert np.array_equal(got, want)
    assert all(type(v) is float for v in sp.ellipj(np.array(0.1), k=np.array(0.5)))


BATCH: list[Callable[..., list[list[snaprs.Equilibrium]]]] = [
    snaprs.equilibria_batch, snaprs.stable_equilibria_batch]


def energies(rows: list[list[snaprs.Equilibrium]]) -> list[list[float]]:
    return [[e.energy for e in row] for row in rows]


@pytest.mark.parametrize("f", BATCH)
def test_batches_take_array_likes(f: Callable[..., list[list[snaprs.Equilibrium]]]) -> None:
    d = np.array([0.6, 0.5, 0.4])
    t0 = np.array([0.3, 0.0, -0.2])
    tl = np.array([-0.5, 0.0, 0.1])
    ref = energies(f(d, t0, tl))
    assert len(ref) == 3 and all(ref)
    assert energies(f(d.tolist(), tuple(t0), list(tl))) == ref
    # broadcasting, integer arrays and non-contiguous views
    assert energies(f(0.6, [0.3, 0.0], -0.5)) == energies(f([0.6, 0.6], [0.3, 0.0], [-0.5, -0.5]))
    assert energies(f(np.array([1, 0]), 0, 0)) == energies(f([1.0, 0.0], [0.0, 0.0], [0.0, 0.0]))
    wide = np.stack([d, d]).T  # (3, 2), columns equal; [:, 0] is a strided view
    assert energies(f(wide[:, 0], t0, tl)) == ref
    # a 0-d array or a number is one point
    assert energies(f(np.array(0.6), np.array(0.3), -0.5)) == ref[:1]


def test_stability_batch_takes_any_sequence_of_equilibria() -> None:
    eqs = snaprs.equilibria(0.6, 0.3, -0.5)
    ref = [s.verdict for s in snaprs.stability_batch(eqs)]
    assert [s.verdict for s in snaprs.stability_batch(tuple(eqs))] == ref  # type: ignore[arg-type]
    assert [s.verdict for s in snaprs.stability_batch(np.array(eqs, dtype=object))] == ref  # type: ignore[arg-type]
    assert [s.verdict for s in snaprs.stability_batch(iter(eqs))] == ref  # type: ignore[arg-type]
