"""The dynamic strip (paper Sect. 5.2): energy balance, the static limit, convergence, the
paper's findings on the snap delay, effects that add nothing when not named, bad input."""

from __future__ import annotations

import numpy as np
import pytest
import snaprs
from snaprs import DomainError, Path, simulate_rod

THETA_A = 0.16 * np.pi
PAPER = {"rayleigh_mass": 8.25e-3, "rayleigh_stiffness": 6.06e-3, "axial_stiffness": 1e6}
ALL = ("inertia", "damping", "extensibility")


def sim_one(d: float, omega: float) -> tuple[np.ndarray, ...]:
    """Sim. I keyframes (Sect. 5.2): theta_S 0 -> pi/2 -> -pi/2 -> 0 at |rate| = Omega / T."""
    tr = np.pi / (2 * omega)
    ts = np.array([0.0, np.pi / 2, -np.pi / 2, 0.0])
    return (np.array([0.0, tr, 3 * tr, 4 * tr]), np.full(4, d), THETA_A - ts, THETA_A + ts)


def start_at(d: float, theta_s: float = 0.0) -> snaprs.Equilibrium:
    """The buckled p = 0 state brought to (d, theta_A = 0.16 pi, theta_S)."""
    b = snaprs.follow(Path.AS([(d, THETA_A, theta_s), (d, THETA_A, theta_s + 0.01)]),
                      "buckled", p=0)
    return b.states[0]


def qs_snap(d: float) -> float:
    """theta_S of the first quasi-static snap of Sim. I's path (snaprs.follow)."""
    b = snaprs.follow(Path.AS([(d, THETA_A, 0.0), (d, THETA_A, np.pi / 2)]), "buckled", p=0)
    return next(e.theta_S for e in b.events if e.kind == "snap")


@pytest.fixture(scope="module")
def sim_04_01() -> snaprs.RodHistory:
    return simulate_rod(*sim_one(0.4, 0.1), start_at(0.4), effects=ALL, **PAPER)


def test_energy_balance_over_a_sim_one_cycle(sim_04_01: snaprs.RodHistory) -> None:
    """elastic + kinetic + dissipated = work of the clamps, to 0.5 % of the work done over
    the whole cycle (measured 0.14 %: the trapezoidal accounts and the scheme's numerical
    dissipation); both snaps happen, and nearly all the work is dissipated."""
    h = sim_04_01
    err = np.abs(h.balance_error()).max()
    assert err <= 5e-3 * np.abs(h.work).max()
    assert h.work[-1] > 10 and h.dissipated[-1] > 0.95 * h.work[-1]
    assert np.all(np.diff(h.dissipated) >= 0)
    assert h.kinetic.max() > 1.0


def qs_cycle_snaps(d: float) -> list[float]:
    """theta_S of the quasi-static snaps of the whole Sim. I cycle (snaprs.follow)."""
    b = snaprs.follow(Path.AS([(d, THETA_A, 0.0), (d, THETA_A, np.pi / 2),
                               (d, THETA_A, -np.pi / 2), (d, THETA_A, 0.0)]), "buckled", p=0)
    return [e.theta_S for e in b.events if e.kind == "snap"]


def test_both_snaps_of_a_sim_one_cycle(sim_04_01: snaprs.RodHistory) -> None:
    """Sim. I snaps twice a cycle (Sect. 5.2, Fig. snapex1): on the way up past the
    quasi-static snap at theta_S = +0.8448 and on the way down past the one at -0.8448,
    both found by the rod at its own steps (``snaps``; ``snap`` is the first). By the
    cycle's mirror symmetry both lie at the same |theta_S| to 1e-5 relative (measured
    6e-7 at d = 0.4 and 0.8; at Omega = 1 2e-6 and 2e-4: the second snap starts from the
    decayed transient of the first and its own step sequence); the same snaps, bit for
    bit, with any sampling of the history; without the re-arm rule only the first."""
    h = sim_04_01
    assert len(h.snaps) == 2 and h.snap == h.snaps[0]
    up, down = h.snaps
    qs_up, qs_down = qs_cycle_snaps(0.4)
    assert qs_up == pytest.approx(-qs_down, rel=1e-8)
    assert up.theta_S > qs_up > 0 > qs_down > down.theta_S
    assert abs(-down.theta_S / up.theta_S - 1) < 1e-5
    assert 0 < up.step < down.step and min(up.kinetic, down.kinetic) > 0.5
    assert up.theta_A == pytest.approx(THETA_A) and up.d == pytest.approx(0.4)
    sampled = simulate_rod(*sim_one(0.4, 0.1), start_at(0.4), effects=ALL, sample_every=1.0,
                           **PAPER)
    assert sampled.snaps == h.snaps and len(sampled.t) < len(h.t) // 10
    once = simulate_rod(*sim_one(0.4, 1.0), start_at(0.4), effects=ALL, elements=30,
                        snap_rearm=None, sample_every=1.0, **PAPER)
    assert len(once.snaps) == 1 and once.snap == once.snaps[0]


def test_static_limit_reproduces_the_exact_equilibrium() -> None:
    """Ends held still, with damping, inextensible (the penalty; the paper's EA = 1e6 alone
    moves the shape by ~6e-5 l here): the rod stays at rest at the discrete equilibrium,
    whose end moments, reactions and shape converge as h^2 to the exact ones; with 400
    elements they match to 1e-4 (theta, x, y absolute, moments and reactions relative)."""
    eq = start_at(0.4, 0.3)
    keys = ([0.0, 1.0], [0.4] * 2, [eq.theta_0] * 2, [eq.theta_l] * 2)
    exact = np.array([eq.M_0, eq.M_l, eq.R_x, eq.R_y])
    # relative errors of M_0, M_l and of the reaction vector
    scale = np.array([abs(eq.M_0), abs(eq.M_l), np.hypot(eq.R_x, eq.R_y),
                      np.hypot(eq.R_x, eq.R_y)])
    errors = []
    for n in (100, 200, 400):
        h = simulate_rod(*keys, eq, effects=("inertia", "damping"), elements=n,
                         shapes_at=[1.0], **PAPER)
        assert h.kinetic.max() < 1e-12
        # still to the Newton tolerance (1e-10 l against the stiff axial penalty)
        assert np.ptp(h.M_l) < 1e-8 * abs(h.M_l[0]) and np.ptp(h.R_x) < 1e-8 * abs(h.R_x[0])
        v = np.array([h.M_0[-1], h.M_l[-1], h.R_x[-1], h.R_y[-1]])
        sh = h.shapes[0]
        shape_err = max(np.abs(sh.x - eq.x(sh.s)).max(), np.abs(sh.y - eq.y(sh.s)).max(),
                        np.abs(sh.theta - eq.theta(sh.s)).max())
        errors.append(((np.abs(v - exact) / scale).max(), shape_err))
    (m100, s100), (m200, s200), (m400, s400) = errors
    assert m400 < 1e-4 and s400 < 1e-4
    # second order: each halving of h divides the errors by 4 to 6 (measured)
    assert 3 < m100 / m200 < 8 and 3 < s100 / s200 < 8 and 3 < s200 / s400 < 8


def test_slow_ramp_follows_the_quasi_static_path() -> None:
    """A slow ramp of theta_S (Omega = 0.01) before the snap: M_l tracks the exact
    equilibrium of the same ends within the discretisation error (about 1e-3 relative)."""
    eq = start_at(0.4)
    h = simulate_rod([0.0, 50.0], 0.4, [THETA_A, THETA_A - 0.5], [THETA_A, THETA_A + 0.5],
                     eq, effects=ALL, sample_every=5.0, **PAPER)
    assert h.snap is None and h.kinetic.max() < 1e-3
    b = snaprs.follow(Path.AS([(0.4, THETA_A, 0.0), (0.4, THETA_A, 0.5)]), "buckled", p=0)
    m_qs = np.interp(h.theta_S[1:], b.theta_S if hasattr(b, "theta_S") else
                     0.5 * (b.theta_l - b.theta_0), b.M_l)
    assert np.abs(h.M_l[1:] - m_qs).max() < 2e-3 * np.abs(m_qs).max()


def test_snap_is_delayed_at_omega_1_and_near_quasi_static_when_slow(
        sim_04_01: snaprs.RodHistory) -> None:
    """The paper's finding (Sect. 5.2, Fig. snapex1): the faster the clamps rotate, the later
    the dynamic snap; at Omega = 0.1 it is a few % past the quasi-static snap, at
    Omega = 1 more than 10 %."""
    qs = qs_snap(0.4)
    fast = simulate_rod(*sim_one(0.4, 1.0), start_at(0.4), effects=ALL, **PAPER)
    assert sim_04_01.snap is not None and fast.snap is not None
    mid, late = sim_04_01.snap.theta_S, fast.snap.theta_S
    assert qs < mid < late
    assert 0.01 < mid / qs - 1 < 0.1
    assert late / qs - 1 > 0.1


@pytest.mark.slow
@pytest.mark.parametrize("d", [0.4, 0.8])
def test_snap_at_omega_001_is_close_to_the_quasi_static_one(d: float) -> None:
    """Omega = 0.01 (630 T): the dynamic snap (kinetic energy past 0.5 B/l) lies past the
    quasi-static one by less than 1 % of the cycle's theta_S amplitude pi/2 (measured 0.75 %
    at d = 0.4 and 0.57 % at d = 0.8 with 100 elements). Relative to theta_S itself it is
    not within 1 %: +1.400 % (d = 0.4) and +3.070 % (d = 0.8) at 100 elements, +1.240 %
    and +2.865 % extrapolated to infinitely many elements: the slow passage through the
    fold, not numerics (docs/dynamics.md; the tests below). From Omega = 0.1 the delay
    shrinks by 4.3 and 4.6 (10^(2/3) = 4.64)."""
    qs = qs_snap(d)
    eq = start_at(d)
    slow, mid = (simulate_rod(*sim_one(d, om), eq, effects=ALL, sample_every=1.0, **PAPER)
                 for om in (0.01, 0.1))
    assert slow.snap is not None and mid.snap is not None
    delay, delay_mid = slow.snap.theta_S - qs, mid.snap.theta_S - qs
    assert 0 < delay < 0.01 * np.pi / 2
    assert 3.5 < delay_mid / delay < 5.5


def first_quarter(d: float, omega: float, theta_s: float, **kw: object) -> snaprs.RodHistory:
    """Sim. I up to just past its first snap: theta_S from 0 to ``theta_s`` at Omega / T."""
    return simulate_rod([0.0, theta_s / omega], d, [THETA_A, THETA_A - theta_s],
                        [THETA_A, THETA_A + theta_s], start_at(d), effects=ALL,
                        sample_every=1.0, **PAPER, **kw)  # type: ignore[arg-type]


@pytest.mark.slow
def test_omega_001_delay_is_not_numerical() -> None:
    """Sim. I, d = 0.4, Omega = 0.01 (docs/dynamics.md, table (a)): the snap at
    theta_S = 0.8566481 (+1.400 % past the exact fold 0.8448216, 100 elements) moves by less
    than 2e-6 relative under halving the step (dt 0.01 T, tolerance / 8: +4e-7), a Newton
    tolerance of 1e-12 (+0) and rho_inf = 1 (no numerical dissipation: +6e-7); doubling the
    elements moves it as h^2 towards the fold's own h^2 shift (measured 0.8556330 at 200,
    0.8553793 at 400: +1.240 % extrapolated), by -0.12 %, far less than the delay."""
    base = first_quarter(0.4, 0.01, 0.9)
    assert base.snap is not None
    ref = base.snap.theta_S
    assert ref == pytest.approx(0.8566481, abs=2e-7)
    for kw in ({"dt": 0.01, "tolerance": 1.25e-7}, {"newton_tolerance": 1e-12},
               {"rho_inf": 1.0}):
        h = first_quarter(0.4, 0.01, 0.9, **kw)
        assert h.snap is not None
        assert abs(h.snap.theta_S / ref - 1) < 2e-6, kw
    fine = first_quarter(0.4, 0.01, 0.9, elements=200)
    assert fine.snap is not None
    qs = qs_snap(0.4)
    assert -1.5e-3 < fine.snap.theta_S / ref - 1 < -1e-3
    assert fine.snap.theta_S / qs - 1 > 0.012


@pytest.mark.slow
@pytest.mark.parametrize(("d", "theta_s"), [(0.4, 0.9), (0.8, 0.33)])
def test_slow_passage_law_and_within_1_percent_at_omega_0001(d: float, theta_s: float
                                                            ) -> None:
    """Sim. I at Omega = 0.001, 0.003, 0.01 up to just past the first snap (100 elements;
    docs/dynamics.md, table (b)): the snap angle follows the slow passage through a fold,
    theta_snap = theta_f + C Omega^p, with p = 0.683 (d = 0.4) and 0.703 (d = 0.8) here
    (the overdamped fold's 2/3 and the build-up of the kinetic energy to 0.5 B/l) and
    theta_f the 100-element rod's own fold, 0.142 % (d = 0.4) and 0.157 % (d = 0.8) past
    the exact one (its h^2 error); at Omega = 0.001 the dynamic snap is within 1 % of the
    quasi-static one (+0.403 % and +0.734 %; +0.242 % and +0.528 % extrapolated in the
    elements)."""
    qs = qs_snap(d)
    snaps = []
    for om in (0.001, 0.003, 0.01):
        h = first_quarter(d, om, theta_s)
        assert h.snap is not None and len(h.snaps) == 1
        snaps.append(h.snap.theta_S)
    assert 0 < snaps[0] / qs - 1 < 0.01
    # theta_f + C Omega^p through the three points: p from the ratio of the differences
    ratio = (snaps[2] - snaps[1]) / (snaps[1] - snaps[0])
    ps = np.linspace(0.4, 1.0, 60001)
    f = (0.01**ps - 0.003**ps) / (0.003**ps - 0.001**ps)
    p = float(np.interp(ratio, f, ps))
    assert 0.64 < p < 0.78
    c = (snaps[1] - snaps[0]) / (0.003**p - 0.001**p)
    fold = snaps[0] - c * 0.001**p
    # the rod's fold lies past the exact one by its h^2 error (1e-3 relative at most)
    assert 0 < fold / qs - 1 < 3e-3


def sim_two(theta_s: float, stop: float, delta: float) -> tuple[float, float]:
    """Sim. II (Sect. 5.2) from d = 0.336 at |dd/dt| = Delta l / T to ``stop``: the quasi-static
    snap's d and the dynamic one's."""
    b = snaprs.follow(Path.AS([(0.336, THETA_A, theta_s), (stop, THETA_A, theta_s)]),
                      "buckled", p=0)
    qs = next(e.d for e in b.events if e.kind == "snap")
    h = simulate_rod([0.0, abs(stop - 0.336) / delta], [0.336, stop], THETA_A - theta_s,
                     THETA_A + theta_s, b.states[0], effects=ALL, sample_every=1.0, **PAPER)
    assert h.snap is not None
    return qs, h.snap.d


@pytest.mark.slow
@pytest.mark.parametrize(("theta_s", "stop", "qs_d"), [
    (np.pi / 8, 0.776, 0.746132), (np.pi / 4, 0.500, 0.470157),
    (np.pi / 8, 0.054, 0.084060), (np.pi / 4, 0.172, 0.201750)])
def test_sim_two_at_delta_0001(theta_s: float, stop: float, qs_d: float) -> None:
    """Sim. II at Delta = 0.001 (100 elements; docs/dynamics.md, table (e)): lengthening,
    the dynamic snap is within 1 % of the quasi-static one in d (+0.237 % at
    theta_S = pi/8, +0.679 % at pi/4; +0.184 % and +0.413 % extrapolated in the elements).
    Shortening it is not, relative to its small d: -2.289 % (pi/8, d = 0.0841) and -1.326 %
    (pi/4, d = 0.2017; -2.19 % and -1.03 % extrapolated; -1.05 % and -0.73 % at
    Delta = 0.0003), a delay of less than 0.003 l (0.3 % of the length) in d."""
    qs, dyn = sim_two(theta_s, stop, 0.001)
    assert qs == pytest.approx(qs_d, abs=1e-6)
    delay = dyn / qs - 1
    if stop > 0.336:
        assert 0 < delay < 0.01
    else:
        assert delay < 0 and abs(dyn - qs) < 0.003


@pytest.mark.slow
def test_converged_in_dt_and_elements(sim_04_01: snaprs.RodHistory) -> None:
    """Halving the step (tolerance / 8) and doubling the elements moves the Sim. I snap
    angle at Omega = 0.1 by less than 0.2 %."""
    fine = simulate_rod(*sim_one(0.4, 0.1), start_at(0.4), effects=ALL, elements=200,
                        dt=0.01, tolerance=1.25e-7, sample_every=0.5, **PAPER)
    assert sim_04_01.snap is not None and fine.snap is not None
    assert abs(fine.snap.theta_S / sim_04_01.snap.theta_S - 1) < 2e-3


def short_run(**kw: object) -> snaprs.RodHistory:
    eq = start_at(0.4)
    return simulate_rod([0.0, 2.0], 0.4, [THETA_A, THETA_A - 0.2], [THETA_A, THETA_A + 0.2],
                        eq, **kw)  # type: ignore[arg-type]


def test_effects_off_add_nothing() -> None:
    """Without damping nothing is dissipated; gravity named with zero weight gives the same
    bits as no gravity (its term is the only difference); the weight does work."""
    bare = short_run(effects={"inertia"})
    assert np.all(bare.dissipated == 0.0) and np.all(bare.potential == 0.0)
    damped = short_run(effects={"inertia", "damping"}, **PAPER)
    assert damped.dissipated[-1] > 0
    zero_g = short_run(effects={"inertia", "damping", "gravity"}, gravity=(0.0, 0.0), **PAPER)
    for name in ("t", "M_l", "R_x", "kinetic", "elastic", "work", "dissipated"):
        assert np.array_equal(getattr(zero_g, name), getattr(damped, name))
    heavy = short_run(effects={"inertia", "damping", "gravity"}, gravity=(0.0, -1.0), **PAPER)
    assert np.abs(heavy.potential).max() > 0 and not np.array_equal(heavy.M_l, damped.M_l)
    err = np.abs(heavy.balance_error()).max()
    assert err < 1e-3 * max(1.0, np.abs(heavy.work).max())


def test_progress_and_shapes() -> None:
    seen: list[float] = []
    h = short_run(effects={"inertia"}, shapes_at=[0.0, 1.0, 2.0], progress=seen.append)
    assert [s.t for s in h.shapes] == [0.0, 1.0, 2.0]
    assert h.shapes[1].x[-1] == pytest.approx(0.4) and h.shapes[1].theta[-1] == pytest.approx(
        THETA_A + 0.1)
    assert seen and all(0 <= x <= 1 for x in seen)


@pytest.mark.parametrize(("kw", "arg"), [
    ({"effects": {"damping"}}, "effects"),
    ({"effects": {"inertia", "magic"}}, "effects"),
    ({"effects": {"inertia", "extensibility"}}, "axial_stiffness"),
    ({"effects": {"inertia"}, "elements": 2}, "elements"),
    ({"effects": {"inertia"}, "dt": -1.0}, "dt"),
    ({"effects": {"inertia", "damping"}, "rayleigh_mass": -1.0}, "rayleigh_mass"),
    ({"effects": {"inertia"}, "snap_rearm": (1.5, 1.0)}, "snap_rearm"),
    ({"effects": {"inertia"}, "snap_rearm": (0.1, -1.0)}, "snap_rearm"),
    ({"effects": {"inertia"}, "snap_rearm": 3.0}, "snap_rearm"),
])
def test_bad_input_names_the_argument(kw: dict[str, object], arg: str) -> None:
    with pytest.raises(DomainError, match=f"argument {arg}"):
        short_run(**kw)


def test_bad_keyframes_and_start() -> None:
    eq = start_at(0.4)
    with pytest.raises(DomainError, match="argument t"):
        simulate_rod([0.0, 0.0], 0.4, THETA_A, THETA_A, eq, effects={"inertia"})
    with pytest.raises(DomainError, match="argument d"):
        simulate_rod([0.0, 1.0], [0.4, 1.3], THETA_A, THETA_A, eq, effects={"inertia"})
    with pytest.raises(DomainError, match="argument start"):
        simulate_rod([0.0, 1.0], 0.5, THETA_A, THETA_A, eq, effects={"inertia"})


def crossings(shape: snaprs.RodShape) -> int:
    """Pairs of non-neighbouring segments of the centreline that cross."""
    p = np.stack([shape.x, shape.y], axis=1)
    a, b = p[:-1], p[1:]
    def orient(u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        return np.sign((v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1])
                       - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0]))
    n = len(a)
    i, j = np.triu_indices(n, k=2)
    o1 = orient(a[i], b[i], a[j]) * orient(a[i], b[i], b[j])
    o2 = orient(a[j], b[j], a[i]) * orient(a[j], b[j], b[i])
    return int(np.count_nonzero((o1 < 0) & (o2 < 0)))


def test_self_contact_keeps_the_strip_from_passing_through_itself() -> None:
    """d = 0.2, theta_A = 0, theta_S 0.25 -> 0.6 (the analytical strip touches itself at
    theta_S ~ 0.45, Sect. 3.4, and then passes through itself; 40 elements): with
    ``self_contact`` the rod stops at the thickness, without it the centreline crosses
    itself."""
    d, thick = 0.2, 0.01
    eq = snaprs.follow(Path.AS([(d, 0.0, 0.25), (d, 0.0, 0.26)]), "buckled", p=0).states[0]
    keys = ([0.0, 5.0], d, [-0.25, -0.6], [0.25, 0.6])
    kw = {"elements": 40, "shapes_at": [5.0], **PAPER}
    free = simulate_rod(*keys, eq, effects=ALL, **kw)  # type: ignore[arg-type]
    assert crossings(free.shapes[0]) > 0 and np.isnan(free.least_distance).all()
    touch = simulate_rod(*keys, eq, effects=(*ALL, "self_contact"), thickness=thick,
                         **kw)  # type: ignore[arg-type]
    assert crossings(touch.shapes[0]) == 0
    assert touch.first_contact is not None
    theta_s = np.interp(touch.first_contact, touch.t, touch.theta_S)
    assert 0.3 < theta_s < 0.5
    assert touch.least_distance.min() > 0.9 * thick and touch.contact.max() > 0
    err = np.abs(touch.balance_error()).max()
    assert err < 5e-3 * np.abs(touch.work).max()


def test_ctrl_c_stops_a_run() -> None:
    import os
    import signal
    import threading
    import time

    keys = sim_one(0.4, 0.001)  # 6300 T, half a minute uninterrupted
    eq = start_at(0.4)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            simulate_rod(*keys, eq, effects=ALL, sample_every=10.0, **PAPER)
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 5.0
