"""Maps of stable states (paper Sect. 4): symmetries, planes, counts, tiling, threads,
executors, continuation against enumeration, exports and the CLI."""

from __future__ import annotations

import concurrent.futures as cf
import json
import math
import multiprocessing
from pathlib import Path

import numpy as np
import pytest
import snaprs
from conftest import SLOW_EXAMPLES
from hypothesis import given, settings
from hypothesis import strategies as st
from snaprs.cli import main as cli_main
from snaprs.maps import WARM, StableMap, region_label, stable_map

PI = math.pi


def states_at(d: float, theta_a: float, theta_s: float) -> list[tuple[int, int, float]]:
    """The stable states of a one-point map: sorted ``(m, p, energy)``."""
    m = stable_map(d, extent=(theta_a, theta_a, theta_s, theta_s), shape=(1, 1), coarse=1,
                   progress=False)
    n = int(m.count[0, 0])
    return sorted((int(m.m[0, 0, k]), int(m.p[0, 0, k]), float(m.energy[0, 0, k]))
                  for k in range(n))


def same(a: list[tuple[int, int, float]], b: list[tuple[int, int, float]]) -> bool:
    return len(a) == len(b) and all(
        x[:2] == y[:2] and abs(x[2] - y[2]) <= 1e-8 * (1 + abs(x[2])) for x, y in
        zip(sorted(a), sorted(b), strict=True))


def mirrored(s: list[tuple[int, int, float]], flip_a: bool, flip_s: bool):
    """``p`` under the mirrors of eqn mirrorconds: ``theta_S -> -theta_S`` with
    ``theta_A -> -theta_A`` (Conf. c) reflects about the chord, so the curvature changes
    sign (``p -> 1 - p``); ``theta_A -> -theta_A`` alone (Conf. b) reverses ``s``, so the new
    curvature at ``s = 0`` is the old one at ``l``, of sign ``(-1)^m`` times that at 0;
    Conf. d is both. ``m = 0`` shapes keep ``p`` as the curvature sign too."""
    out = []
    for m, p, e in s:
        q = p
        if flip_a and flip_s:
            q = 1 - p
        elif flip_a:
            q = p if m % 2 == 0 else 1 - p
        elif flip_s:
            q = 1 - p if m % 2 == 0 else p
        out.append((m, q, e))
    return sorted(out)


@settings(max_examples=SLOW_EXAMPLES)
@given(
    d=st.floats(0.05, 0.95),
    theta_a=st.floats(-PI, PI),
    theta_s=st.floats(-PI, PI),
    j=st.integers(-2, 2),
)
def test_counts_and_states_are_invariant_under_the_symmetries(d, theta_a, theta_s, j):
    ref = states_at(d, theta_a, theta_s)
    assert 1 <= len(ref) <= 3, ref
    # each side computed independently
    assert same(states_at(d, theta_a + 2 * j * PI, theta_s), ref)  # eqn shifting
    assert same(states_at(d, -theta_a, theta_s), mirrored(ref, True, False))  # Conf. b
    assert same(states_at(d, theta_a, -theta_s), mirrored(ref, False, True))  # Conf. d
    assert same(states_at(d, -theta_a, -theta_s), mirrored(ref, True, True))  # Conf. c


def test_the_theta0_thetal_map_has_the_period_2pi_2pi():
    ext = (-1.0, 1.5, -0.5, 2.0)
    base = stable_map(0.6, plane="theta0-thetal", extent=ext, shape=(9, 9), progress=False)
    shifted = stable_map(0.6, plane="theta0-thetal",
                         extent=(ext[0] + 2 * PI, ext[1] + 2 * PI, ext[2] + 2 * PI,
                                 ext[3] + 2 * PI), shape=(9, 9), progress=False)
    assert (base.labels == shifted.labels).all()
    ok = np.isfinite(base.energy)
    assert np.allclose(base.energy[ok], shifted.energy[ok], rtol=1e-9, atol=1e-9)


def test_the_two_planes_agree_on_shared_points():
    # the theta_0 - theta_l grid {-1, 0, 1}^2 is the theta_A - theta_S grid rotated by pi/4
    t0l = stable_map(0.4, plane="theta0-thetal", extent=(-1, 1, -1, 1), shape=(3, 3),
                     progress=False)
    for i, t0 in enumerate(t0l.theta_0):
        for j, tl in enumerate(t0l.theta_l):
            ta, ts = (t0 + tl) / 2, (tl - t0) / 2
            one = stable_map(0.4, extent=(ta, ta, ts, ts), shape=(1, 1), progress=False)
            assert one.labels[0, 0] == t0l.labels[i, j]
            n = t0l.count[i, j]
            assert np.allclose(one.energy[0, 0, :n], t0l.energy[i, j, :n], rtol=1e-9)


@pytest.mark.parametrize("d", [0.1, 0.3, 0.6, 0.8])
def test_one_to_three_stable_states_on_the_papers_maps(d):
    m = stable_map(d, shape=(33, 33), progress=False)
    assert set(np.unique(m.count)) <= {1, 2, 3}, np.unique(m.count)
    # the paper's Fig. fig_map06abs: regions with one, two and three stable states
    assert {1, 2, 3} <= set(np.unique(m.count).tolist())
    assert m.count[0, 0] == 2  # theta_A = theta_S = 0: the two buckled m = 2 shapes
    assert m.labels[0, 0] == "II(2,2)"


def test_tiling_threads_and_executors_do_not_change_the_map():
    kw = dict(extent=(0, PI, 0, PI), shape=(21, 17), progress=False, coarse=4)
    ref = stable_map(0.6, tile=1, threads=1, **kw)
    others = [stable_map(0.6, tile=3, threads=2, **kw), stable_map(0.6, tile=50, **kw)]
    with cf.ThreadPoolExecutor(2) as ex:
        others.append(stable_map(0.6, executor=ex, tile=2, **kw))
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(2, mp_context=ctx) as ex:
        others.append(stable_map(0.6, executor=ex, tile=2, **kw))
    for o in others:
        assert np.array_equal(o.count, ref.count)
        assert np.array_equal(o.status, ref.status)
        for f in ("m", "p", "energy", "beta", "modulus", "M_0", "M_l"):
            assert np.array_equal(getattr(o, f), getattr(ref, f), equal_nan=True), f


def test_continuation_agrees_with_enumerating_every_point():
    kw = dict(shape=(25, 25), progress=False)
    warm = stable_map(0.6, coarse=8, **kw)
    cold = stable_map(0.6, coarse=1, **kw)
    assert ((warm.status & WARM) != 0).sum() > 200
    assert not (cold.status & WARM).any()
    assert (warm.labels == cold.labels).all()
    ok = np.isfinite(cold.energy)
    assert np.array_equal(ok, np.isfinite(warm.energy))
    assert np.allclose(warm.energy[ok], cold.energy[ok], rtol=1e-9, atol=1e-10)


def test_region_labels():
    assert region_label([2]) == "I(2)"
    assert region_label([2, 2]) == "II(2,2)"
    assert region_label([2, 0, 1]) == "III(0,1,2)"
    assert region_label([]) == "0"


def test_exports_round_trip(tmp_path: Path):
    m = stable_map(0.6, shape=(6, 5), progress=False)
    m.to_npz(tmp_path / "m.npz")
    back = StableMap.from_npz(str(tmp_path / "m.npz"))
    assert back.plane == m.plane and back.d == m.d
    assert np.array_equal(back.count, m.count)
    assert np.array_equal(back.energy, m.energy, equal_nan=True)
    assert np.array_equal(back.theta_S, m.theta_S)
    m.to_csv(str(tmp_path / "m.csv"))
    rows = (tmp_path / "m.csv").read_text().splitlines()
    assert rows[0].startswith("theta_A,theta_S,count,label,status")
    assert len(rows) == 1 + 30
    first = rows[1].split(",")
    assert float(first[0]) == m.theta_A[0] and int(first[2]) == m.count[0, 0]


def test_axes_are_named_after_the_plane():
    m = stable_map(0.6, plane="theta0-thetal", extent=(0, 1, 0, 1), shape=(2, 3),
                   progress=False)
    assert m.theta_0.shape == (2,) and m.theta_l.shape == (3,) and m.count.shape == (2, 3)
    with pytest.raises(AttributeError):
        _ = m.theta_A


@pytest.mark.parametrize(
    "kw",
    [dict(d=1.5), dict(d=float("nan")), dict(d=0.5, plane="x-y"),
     dict(d=0.5, extent=(0, float("inf"), 0, 1)), dict(d=0.5, coarse=0),
     dict(d=0.5, shape=(0, 3))],
)
def test_bad_input_raises_domain_error(kw):
    d = kw.pop("d")
    with pytest.raises(snaprs.DomainError):
        stable_map(d, progress=False, **kw)


def test_grey_lines_have_a_null_end_moment():
    lines = snaprs.grey_lines(0.6)
    assert lines, "no grey line at d = 0.6"
    checked = at_corner = 0
    for line in lines:
        # a few points along the line, and every point within 0.02 of theta_A = +-pi, where
        # the lines of the two ends meet in a loop state with null moments at both ends
        # (beta = pi, at the corner of its window; found since rust/elastica/src/corner.rs)
        ok = np.flatnonzero(np.isfinite(line.a) & (np.abs(line.a) < PI - 0.02))
        corner = np.flatnonzero(np.isfinite(line.a) & (np.abs(line.a) >= PI - 0.02))
        for k in [*ok[:: max(1, len(ok) // 4)], *corner]:
            ta, ts = float(line.a[k]), float(line.b[k])
            # just off the line, on both sides: the end moment of the stable state closest
            # to a null one changes sign across
            nearest = []
            for off in (-1e-5, 1e-5):
                eqs = snaprs.stable_equilibria(0.6, ta - ts - off, ta + ts + off)
                moments = [e.M_0 if line.end == 0 else e.M_l for e in eqs]
                assert moments, (ta, ts)
                nearest.append(min(moments, key=abs))
            assert nearest[0] * nearest[1] < 0 or max(map(abs, nearest)) < 1e-3, (
                line.m, line.p, line.end, ta, ts, nearest)
            # on the line the state has a null end moment: its root lies on the edge of
            # its window, which the enumerator reaches exactly
            eqs = snaprs.stable_equilibria(0.6, ta - ts, ta + ts)
            moments = [abs(e.M_0 if line.end == 0 else e.M_l) for e in eqs]
            assert min(moments, default=1.0) < 1e-6, (line.m, line.p, line.end, ta, ts)
            checked += 1
            at_corner += k in corner
    assert checked >= 8 and at_corner >= 8


def test_cli_writes_a_png_and_a_json_document(tmp_path: Path, capsys):
    png, npz = tmp_path / "map.png", tmp_path / "map.npz"
    code = cli_main(["map", "--d", "0.6", "--res", "12", "-o", str(png), "--json",
                     "--npz", str(npz)])
    assert code == 0
    doc = json.loads(capsys.readouterr().out)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert np.array(doc["count"]).shape == (12, 12)
    assert set(np.unique(doc["count"]).tolist()) <= {1, 2, 3}
    assert doc["plane"] == "thetaA-thetaS" and len(doc["theta_A"]) == 12
    assert StableMap.from_npz(str(npz)).count.tolist() == doc["count"]


def test_the_plot_draws_regions_labels_and_axes():
    pytest.importorskip("matplotlib")
    m = stable_map(0.6, plane="theta0-thetal", extent=(-2 * PI, 2 * PI, -2 * PI, 2 * PI),
                   shape=(24, 24), progress=False)
    ax = m.plot()
    texts = [t.get_text() for t in ax.texts]
    assert any(t.startswith("II(") for t in texts) and any(t.startswith("I") for t in texts)
    # the inclined theta_A, theta_S axes and the grey lines
    assert len(ax.lines) >= 2


def test_progress_bar_on_request(capsys):
    stable_map(0.6, shape=(5, 5), coarse=1, tile=1, progress=True)
    assert "stable_map" in capsys.readouterr().err
    stable_map(0.6, shape=(5, 5), coarse=1, tile=1, progress=False)
    assert capsys.readouterr().err == ""


def test_ctrl_c_interrupts_a_long_map():
    import os
    import signal
    import threading
    import time

    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            stable_map(0.6, shape=(96, 96), coarse=1, progress=False)  # ~10 s uninterrupted
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 5.0


def test_an_error_in_the_progress_callback_stops_the_map():
    from snaprs import _core

    a = np.linspace(0, PI, 20)
    tiles = _core.map_tiling(20, 20, 1, 1)

    def boom(done: int) -> None:
        raise RuntimeError(f"stop at {done}")

    with pytest.raises(RuntimeError, match="stop at"):
        _core.map_tiles(0.6, "thetaA-thetaS", a, a, tiles, 2, (24, 24), 1, 2, boom)


def test_the_core_returns_typed_tiles_and_lines_that_pickle():
    import pickle

    from snaprs import _core

    a = np.linspace(0, PI, 5)
    (tile,) = _core.map_tiles(0.6, "thetaA-thetaS", a, a, _core.map_tiling(5, 5, 4, 4), 2,
                              (24, 24), 4, 1)
    assert isinstance(tile, _core.MapTile) and (tile.i0, tile.j0) == (0, 0)
    assert tile.count.shape == (5, 5) and tile.count.dtype == np.uint8
    assert tile.m.dtype == np.int8 and tile.M_0.dtype == np.float64
    assert tile.energy.shape == tile.m.shape == (5, 5, tile.m.shape[2])
    back = pickle.loads(pickle.dumps(tile))
    for f in ("count", "flags", "m", "p", "inflectional", "energy", "beta", "modulus", "M_0",
              "M_l"):
        assert np.array_equal(getattr(back, f), getattr(tile, f), equal_nan=True), f
    lines = _core.grey_lines(0.3)
    assert lines and all(isinstance(c, _core.GreyLine) for c in lines)
    for c in lines:
        assert c.theta_A.shape == c.theta_S.shape == c.energy.shape == c.stable.shape
        assert c.stable.dtype == np.bool_ and c.end in (0, 1)
