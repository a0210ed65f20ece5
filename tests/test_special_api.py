"""API contract of snaprs.special: types, broadcasting, keyword-only modulus, threads, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from snaprs import DomainError, SnaprsError
from snaprs import special as sp


def test_scalar_in_float_out() -> None:
    assert type(sp.ellipf(0.3, k=0.5)) is float
    assert type(sp.ellipf(np.float64(0.3), k=np.array(0.5))) is float
    assert type(sp.ellipk(k=0.5)) is float
    assert all(type(v) is float for v in sp.ellipj(0.3, k=0.5))


def test_modulus_is_keyword_only() -> None:
    with pytest.raises(TypeError):
        sp.ellipf(0.3, 0.5)  # type: ignore[misc]
    with pytest.raises(TypeError):
        sp.ellipk(0.5)  # type: ignore[misc]


def test_broadcasting_shapes_and_values() -> None:
    phi = np.linspace(-3, 3, 7).reshape(7, 1)
    k = np.array([0.0, 0.5, 0.99])
    out = sp.ellipf(phi, k=k)
    assert isinstance(out, np.ndarray) and out.shape == (7, 3) and out.dtype == np.float64
    for i in range(7):
        for j in range(3):
            assert out[i, j] == sp.ellipf(float(phi[i, 0]), k=float(k[j]))
    sn, cn, dn, am = sp.ellipj(phi, k=k)
    assert sn.shape == cn.shape == dn.shape == am.shape == (7, 3)
    assert np.array_equal(sp.ellipk(k=k), [sp.ellipk(k=float(v)) for v in k])
    assert sp.ellipf(np.empty((0, 3)), k=0.5).shape == (0, 3)


def test_non_contiguous_input() -> None:
    x = np.linspace(0, 20, 400)[::3]
    assert np.array_equal(sp.jacobi_epsilon(x, k=0.7), sp.jacobi_epsilon(x.copy(), k=0.7))


def test_results_do_not_depend_on_the_thread_count() -> None:
    rng = np.random.default_rng(7)
    u = rng.uniform(-100, 100, 200_000)  # above the parallel threshold
    k = rng.uniform(0, 3, u.size)
    for f in (sp.jacobi_epsilon, sp.ellipf):
        x = u if f is sp.jacobi_epsilon else rng.uniform(-1, 1, u.size) * np.pi
        kk = k if f is sp.jacobi_epsilon else k / 3
        one = f(x, k=kk, threads=1)
        two = f(x, k=kk, threads=2)
        assert np.array_equal(np.asarray(one).view(np.int64), np.asarray(two).view(np.int64))
    a = sp.ellipj(u, k=0.9, threads=1)
    b = sp.ellipj(u, k=0.9, threads=2)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(np.asarray(x).view(np.int64), np.asarray(y).view(np.int64))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_raises_naming_the_argument(bad: float) -> None:
    with pytest.raises(DomainError, match="phi"):
        sp.ellipf(bad, k=0.5)
    with pytest.raises(DomainError, match="argument k"):
        sp.ellipf(0.5, k=bad)
    with pytest.raises(DomainError, match="argument u"):
        sp.ellipj(np.array([0.0, bad]), k=0.5)
    with pytest.raises(DomainError, match="argument k"):
        sp.ellipk(k=np.array([0.5, bad]))


def test_domain_error_is_a_value_error_and_a_snaprs_error() -> None:
    assert issubclass(DomainError, ValueError)
    assert issubclass(DomainError, SnaprsError)


def test_sign_of_modulus_is_irrelevant() -> None:
    assert sp.ellipf(1.0, k=-0.7) == sp.ellipf(1.0, k=0.7)
    assert sp.ellipj(2.0, k=-1.7) == sp.ellipj(2.0, k=1.7)


def test_overflowing_reciprocal_argument_is_an_error_not_nan() -> None:
    with pytest.raises(DomainError, match=r"k\*u"):
        sp.ellipj(1e300, k=1e10)
