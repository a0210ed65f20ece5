"""Domain maps per p (paper Sect. 4.1, Fig. fig_incremdxp06)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs


@pytest.mark.parametrize("d", [0.3, 0.6])
def test_the_two_maps_mirror_each_other(d: float) -> None:
    # Sect. 4.1: the p = 1 domains are the p = 0 ones mirrored about the theta_S axis for
    # m = 1 and about both axes for m = 0 and 2 (each map is computed on its own)
    a = snaprs.domain_map(d, 0, shape=(97, 97))
    b = snaprs.domain_map(d, 1, shape=(97, 97))
    assert ((b.m == 1) == (a.m[::-1, :] == 1)).all()
    for m in (0, 2):
        assert ((b.m == m) == (a.m[::-1, ::-1] == m)).all()
    assert (b.m == 1).sum() > 100 and (b.m == 2).sum() > 50
    e = np.where(b.m == 2, b.energy, 0.0)
    e_ref = np.where(a.m[::-1, ::-1] == 2, a.energy[::-1, ::-1], 0.0)
    assert np.allclose(e, e_ref, rtol=1e-9, atol=0.0)


def test_every_state_is_stable_of_its_p_and_the_origin_is_buckled() -> None:
    dm = snaprs.domain_map(0.5, 0, shape=(41, 41))
    i0, j0 = 20, 20
    assert dm.theta_A[i0] == 0.0 and dm.theta_S[j0] == 0.0
    assert dm.m[i0, j0] == 2 and dm.layer[i0, j0] == 0
    rng = np.random.default_rng(3)
    idx = np.argwhere(dm.reached)
    for i, j in idx[rng.choice(len(idx), size=25, replace=False)]:
        a, s = dm.theta_A[i], dm.theta_S[j]
        es = [e for e in snaprs.stable_equilibria(0.5, a - s, a + s) if e.p == 0]
        assert any(abs(e.energy - dm.energy[i, j]) < 1e-9 * (1 + e.energy) for e in es), (a, s)
    assert set(np.unique(dm.m)) <= {-1, 0, 1, 2}


def test_the_buckled_shape_is_reached_up_to_its_snap() -> None:
    # d = 0.5, theta_A = 0.1 is not a grid line; theta_A = 0 is: the p = 0 shape snaps at
    # the symmetric bifurcation theta_S* = 1.4774570739 (issue 4); the map's column
    # theta_A = 0 is red below it
    dm = snaprs.domain_map(0.5, 0, shape=(41, 81), extent=(-math.pi, math.pi, -2.0, 2.0))
    i0 = 20
    below = (dm.theta_S >= 0.0) & (dm.theta_S < 1.4774570739)
    assert (dm.m[i0, below] == 2).all()
    k = int(np.argmin(np.abs(dm.theta_S - 1.4)))
    b = snaprs.follow(snaprs.Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, dm.theta_S[k])]), "buckled",
                      p=0)
    assert b.end == "completed"
    assert dm.energy[i0, k] == pytest.approx(b.energy[-1], rel=1e-12)


def test_threads_do_not_change_the_map() -> None:
    a = snaprs.domain_map(0.4, 1, shape=(33, 33), threads=1)
    b = snaprs.domain_map(0.4, 1, shape=(33, 33), threads=2)
    assert (a.m == b.m).all() and (a.layer == b.layer).all()
    assert np.array_equal(a.energy, b.energy, equal_nan=True)


def test_plot_and_bad_input(tmp_path) -> None:
    dm = snaprs.domain_map(0.6, 0, shape=(33, 33))
    ax = dm.plot()
    ax.figure.savefig(tmp_path / "d.png")
    assert (tmp_path / "d.png").read_bytes()[:4] == b"\x89PNG"
    assert sum(dm.fractions().values()) == pytest.approx(1.0)
    for kw, arg in (({"d": 1.0, "p": 0}, "d"), ({"d": 0.5, "p": 2}, "p"),
                    ({"d": 0.5, "p": 0, "extent": (1.0, 2.0, -1.0, 1.0)}, "extent"),
                    ({"d": math.nan, "p": 0}, "d")):
        with pytest.raises(snaprs.DomainError, match=f"argument {arg}"):
            snaprs.domain_map(**kw)  # type: ignore[arg-type]


def test_ctrl_c_stops_a_domain_map() -> None:
    import os
    import signal
    import threading
    import time

    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            snaprs.domain_map(0.8, 0, shape=(1025, 1025))  # ~40 s uninterrupted
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 5.0
