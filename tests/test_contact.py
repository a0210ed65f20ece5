"""Self-contact of an equilibrium (paper Sect. 3.4, Fig. fig_selfcomp):
``Equilibrium.self_contact`` against a brute-force segment intersection of the sampled
centreline, its thickness and mirror properties, ``follow``'s ``self_contact`` event, and
the paper's observations on the snap curves."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from conftest import SLOW_EXAMPLES
from hypothesis import given, settings
from hypothesis import strategies as st
from snaprs import contact
from snaprs.paths import Path, follow


def polyline_crossings(e: snaprs.Equilibrium, n: int) -> np.ndarray:
    """``(s1, s2)`` of every crossing of two non-adjacent segments of the centreline sampled
    at ``n + 1`` points (vectorised brute force)."""
    s = np.linspace(0.0, 1.0, n + 1)
    p = np.stack([e.x(s), e.y(s)], axis=1)
    a, r = p[:-1], p[1:] - p[:-1]
    i, j = np.triu_indices(n, k=2)
    q = a[j] - a[i]
    den = r[i, 0] * r[j, 1] - r[i, 1] * r[j, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (q[:, 0] * r[j, 1] - q[:, 1] * r[j, 0]) / den
        u = (q[:, 0] * r[i, 1] - q[:, 1] * r[i, 0]) / den
    hit = (den != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    return np.stack([(i[hit] + t[hit]) / n, (j[hit] + u[hit]) / n], axis=1)


ends = st.tuples(st.floats(0.02, 0.5), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0))


@settings(max_examples=SLOW_EXAMPLES)
@given(ends)
def test_touching_agrees_with_brute_force_intersection(e3: tuple[float, float, float]) -> None:
    for e in snaprs.equilibria(*e3, m_max=3):
        if e.gamma_l > 40:
            continue
        c = e.self_contact()
        if 1e-12 < c.distance < 1e-3:
            continue  # near-tangent: the polyline cannot tell
        xs = polyline_crossings(e, 800)
        assert c.touching == (len(xs) > 0), (e, c, xs)
        if c.touching:
            assert c.distance < 1e-10
            assert math.hypot(e.x(c.s1) - e.x(c.s2), e.y(c.s1) - e.y(c.s2)) < 1e-10
            assert np.min(np.abs(xs[:, 0] - c.s1) + np.abs(xs[:, 1] - c.s2)) < 4e-3
        elif math.isfinite(c.distance):
            # the pair is at the distance reported, and no sampled pair of the same
            # neighbourhood comes closer
            assert math.hypot(e.x(c.s1) - e.x(c.s2), e.y(c.s1) - e.y(c.s2)) == pytest.approx(
                c.distance, abs=1e-12)
            s1 = np.clip(c.s1 + np.linspace(-0.01, 0.01, 41), 0, 1)[:, None]
            s2 = np.clip(c.s2 + np.linspace(-0.01, 0.01, 41), 0, 1)[None, :]
            d = np.hypot(e.x(s1) - e.x(s2), e.y(s1) - e.y(s2))
            assert d.min() >= c.distance - 1e-12


@settings(max_examples=SLOW_EXAMPLES)
@given(ends)
def test_a_thicker_strip_touches_wherever_a_thinner_one_does(
        e3: tuple[float, float, float]) -> None:
    for e in snaprs.equilibria(*e3, m_max=2):
        was = False
        for h in (0.0, 0.01, 0.03, 0.1, 0.3):
            c = e.self_contact(thickness=h)
            assert c.thickness == h
            assert c.touching or not was
            assert c.touching == (c.distance <= h + 1e-12)
            assert c.pairs == e.self_contact().pairs  # the strip's, whatever its thickness
            was = c.touching


@settings(max_examples=SLOW_EXAMPLES)
@given(ends)
def test_contact_is_mirror_symmetric(e3: tuple[float, float, float]) -> None:
    """The mirror image (eqn mirrorconds, reflected in the chord's bisector: ``s -> 1 - s``,
    ``theta_0, theta_l -> -theta_l, -theta_0``) has the mirrored contact pairs."""
    d, t0, tl = e3
    mirrored = snaprs.equilibria(d, -tl, -t0, m_max=2)
    for e in snaprs.equilibria(d, t0, tl, m_max=2):
        twins = [f for f in mirrored
                 if abs(f.energy - e.energy) < 1e-9 * max(1.0, e.energy)
                 and abs(f.theta(0.3) + e.theta(0.7)) < 1e-7]
        if len(twins) != 1:
            continue
        c, cm = e.self_contact(), twins[0].self_contact()
        assert c.touching == cm.touching
        if math.isinf(c.distance):
            assert math.isinf(cm.distance)
            continue
        assert cm.distance == pytest.approx(c.distance, abs=1e-10)
        pairs = sorted((round(1 - s2, 6), round(1 - s1, 6)) for s1, s2, _ in c.pairs)
        pm = sorted((round(s1, 6), round(s2, 6)) for s1, s2, _ in cm.pairs)
        assert len(pairs) == len(pm)
        assert np.allclose(pairs, pm, atol=2e-6)


def test_bad_thickness_is_a_domain_error() -> None:
    e = snaprs.equilibria(0.5, 0.0, 0.0)[0]
    for h in (-0.1, math.nan, math.inf):
        with pytest.raises(snaprs.DomainError, match="thickness"):
            e.self_contact(thickness=h)


def test_follow_reports_the_first_contact_where_self_contact_switches() -> None:
    d = 0.2
    b = follow(Path.AS([(d, 0.0, 0.0), (d, 0.0, 1.0)]), "buckled", p=0)
    evs = [e for e in b.events if e.kind == "self_contact"]
    assert len(evs) == 1
    ev = evs[0]
    assert not ev.before.self_contact().touching and ev.after.self_contact().touching
    assert ev.theta_A == 0.0 and 0.4 < ev.theta_S < 0.5
    # the switch itself: the states followed to just before and just after
    for dt, touching in ((-1e-7, False), (1e-7, True)):
        g = follow(Path.AS([(d, 0.0, 0.0), (d, 0.0, ev.theta_S + dt)]), "buckled", p=0)
        assert g.states[-1].self_contact().touching is touching
    # where it touches: the contact pair of the state just past the event has met
    c = ev.after.self_contact()
    assert c.distance < 1e-9 and 0.0 < c.s1 < 0.5 < c.s2 < 1.0


def test_follow_without_the_contact_search_has_the_same_branch() -> None:
    """``self_contact=False`` drops the search and its events, nothing else: the steps,
    the snap and the other events are bit for bit those of the full follow."""
    path = Path.AS([(0.2, 0.0, 0.0), (0.2, 0.0, 1.0), (0.2, 0.6, 2.0)])
    full = follow(path, "buckled", p=0)
    bare = follow(path, "buckled", p=0, self_contact=False)
    kinds = [e.kind for e in full.events]
    assert "self_contact" in kinds and "snap" in kinds
    assert [e.kind for e in bare.events] == [k for k in kinds if k != "self_contact"]
    for name in ("tau", "theta_0", "theta_l", "beta", "energy", "M_0", "M_l", "R_x", "R_y"):
        assert np.array_equal(getattr(full, name), getattr(bare, name)), name
    snaps = [[(e.tau, e.snap_type, e.energy_release) for e in b.events if e.kind == "snap"]
             for b in (full, bare)]
    assert snaps[0] == snaps[1]


def test_buckled_start_touches_itself_below_a_distance() -> None:
    d0 = contact.start_contact_d(xtol=1e-6)
    assert 0.14 < d0 < 0.16
    assert snaprs.paths.buckled_start(d0 - 1e-5, 0).self_contact().touching
    assert not snaprs.paths.buckled_start(d0 + 1e-5, 0).self_contact().touching


def test_the_paper_observations_on_the_snap_curves() -> None:
    """Sect. 3.4: type 1 reached without self-intersection for ``d`` above about ``l/4``,
    type 2 only after one (its critical states cross themselves)."""
    assert not contact.critical_contacts(0.5, type=1, points=9).any()
    t2 = contact.critical_contacts(0.5, type=2, points=9)
    assert t2.size and t2.all()
    r = contact.symmetric_contact(0.3)
    assert r.contact is None and r.snap_type == 1
    r = contact.symmetric_contact(0.2)
    assert r.contact is not None and r.snap is not None and r.contact[1] < r.snap[1]
