"""The dynamic dispatch of the scene layer, checked against the agreed interface of
``snaprs.dynamics.simulate_rod`` (docs of the rod, issue 14) with a recording double in
its place: what a scene with inertia passes (core units, only the effects named, the
exact start of the path) and how the history comes back (the scene's units, the rod's
snaps beside the quasi-static ones). The rod itself is tested in
``tests/test_scenes_dynamic.py`` and ``tests/test_dynamics.py``; the snap and shape records
are the real :class:`snaprs.dynamics.DynamicSnap` and :class:`snaprs.dynamics.RodShape`."""

from __future__ import annotations

import copy
import math
import sys
import types
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import snaprs
from snaprs.dynamics import DynamicSnap as Snap
from snaprs.dynamics import RodShape as Shape
from snaprs.scenes import engines

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"


@dataclass
class History:
    """A history of the interface's form: the ends interpolated from the keyframes, the
    moments and reactions a known function of time, the kinetic energy given."""

    t: np.ndarray
    d: np.ndarray
    theta_0: np.ndarray
    theta_l: np.ndarray
    kinetic: np.ndarray
    snaps: tuple[Snap, ...]
    shapes: list[Shape]
    theta_A: np.ndarray = field(init=False)
    theta_S: np.ndarray = field(init=False)
    M_0: np.ndarray = field(init=False)
    M_l: np.ndarray = field(init=False)
    R_x: np.ndarray = field(init=False)
    R_y: np.ndarray = field(init=False)
    elastic: np.ndarray = field(init=False)
    dissipated: np.ndarray = field(init=False)
    work: np.ndarray = field(init=False)
    steps: int = 10
    newton_iterations: int = 20
    elements: int = 8
    dt: float = 0.01

    @property
    def snap(self) -> Snap | None:
        return self.snaps[0] if self.snaps else None

    def __post_init__(self) -> None:
        self.theta_A = 0.5 * (self.theta_0 + self.theta_l)
        self.theta_S = 0.5 * (self.theta_l - self.theta_0)
        self.M_0, self.M_l = 1.0 + self.t, 2.0 + self.t
        self.R_x, self.R_y = -self.t, 3.0 * self.t
        self.elastic, self.dissipated = 10.0 + self.t, 0.1 * self.t
        self.work = self.elastic + self.kinetic + self.dissipated - 10.0


def recorder(kinetic: Any, snap_at: tuple[float, ...] | None = None
             ) -> tuple[types.ModuleType, list[dict[str, Any]]]:
    """A module ``snaprs.dynamics`` whose ``simulate_rod`` records its arguments and
    returns a :class:`History` sampled every 0.01 with the kinetic energy ``kinetic(t)``
    and snaps at the first sample above the threshold (or at the times ``snap_at``)."""
    calls: list[dict[str, Any]] = []

    def simulate_rod(t: Any, d: Any, theta_0: Any, theta_l: Any, start: Any, **kw: Any
                     ) -> History:
        calls.append({"t": np.asarray(t), "d": np.asarray(d), "theta_0": np.asarray(theta_0),
                      "theta_l": np.asarray(theta_l), "start": start, **kw})
        ts = np.arange(0.0, float(t[-1]) + 1e-12, 0.01)
        ke = kinetic(ts)
        limit = kw["snap_kinetic_energy"]
        times = snap_at
        if times is None:
            times = (float(ts[int(np.argmax(ke > limit))]),) if np.any(ke > limit) else ()
        snaps = tuple(Snap(x, float(np.interp(x, t, d)), float(np.interp(x, t, theta_0)),
                           float(np.interp(x, t, theta_l)), 0.0, 0.0, 0.5 + k, k + 1)
                      for k, x in enumerate(times))
        shapes = [Shape(float(x), np.linspace(0, 1, 3), np.array([0.0, 0.2, 0.4]),
                        np.zeros(3), np.array([0.1, 0.2, 0.3])) for x in kw["shapes_at"]]
        return History(ts, np.interp(ts, t, d), np.interp(ts, t, theta_0),
                       np.interp(ts, t, theta_l), ke, snaps, shapes)

    mod = types.ModuleType("snaprs.dynamics")
    mod.simulate_rod = simulate_rod  # type: ignore[attr-defined]
    return mod, calls


def bumps(*centres: float) -> Any:
    """A kinetic energy with a unit bump at each centre (width 0.05)."""
    return lambda t: sum(np.exp(-(((t - c) / 0.05) ** 2)) for c in centres)


def test_a_dimensional_dynamic_scene_passes_core_units_and_only_its_effects(
        monkeypatch: pytest.MonkeyPatch) -> None:
    mod, calls = recorder(bumps(6.0))
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", mod)
    s = snaprs.scenes.load(SCENES / "exp_a.toml")
    r = engines.run(s)
    (c,) = calls
    T = s.units.T
    assert T is not None
    # keyframes from t = 0 in T, d in l, radians
    assert np.allclose(c["t"], [0.0, 9.0 / T]) and np.allclose(c["d"], [0.5, 0.5])
    assert np.allclose(c["theta_0"], [0.0, math.pi / 2]) and np.allclose(c["theta_l"], 0.0)
    assert c["effects"] == ("inertia", "damping")
    assert c["rayleigh_mass"] == pytest.approx(8.25e-3, rel=1e-12)
    assert c["rayleigh_stiffness"] == pytest.approx(6.06e-3, rel=1e-12)
    assert c["axial_stiffness"] is None and c["gravity"] == (0.0, 0.0)
    assert c["elements"] == 100 and c["dt"] is None
    assert c["sample_every"] == pytest.approx(0.02, rel=1e-12)
    assert c["snap_kinetic_energy"] == 0.5
    assert np.allclose(c["shapes_at"], [0.0, 4.5 / T, 9.0 / T])
    # the start: the exact equilibrium of the path's first keyframe (the buckled p = 1)
    st = c["start"]
    assert (st.d, st.theta_0, st.theta_l, st.p) == (0.5, 0.0, 0.0, 1)
    # back in the scene's units: t in s, moments in N mm (B/l = 4.5/200), forces in N
    assert np.allclose(r.t, r.history.t * T)
    assert np.allclose(r.M_0, (1.0 + r.history.t) * 4.5 / 200.0)
    assert np.allclose(r.R_y, 3.0 * r.history.t * 4.5 / 200.0**2)
    assert np.allclose(r.kinetic, r.history.kinetic * 4.5 / 200.0)
    assert np.allclose(r.theta_0, np.degrees(r.history.theta_0))
    assert [sh.t for sh in r.shapes] == pytest.approx([0.0, 4.5, 9.0])
    assert np.allclose(r.shapes[0].x, [0.0, 40.0, 80.0])
    assert np.allclose(r.shapes[0].theta, np.degrees([0.1, 0.2, 0.3]))
    # one dynamic snap, beside the quasi-static one (Exp. A: theta_0 = 71.1 deg at 7.11 s)
    (e,) = r.events
    assert e.engine == "dynamic" and e.t == pytest.approx(r.history.snap.t * T)
    qs = e.quasi_static
    assert qs is not None and qs.engine == "quasi-static"
    assert qs.theta_0 == pytest.approx(71.0964, abs=1e-3)
    assert r.quasi_static_events[0] == qs
    assert "stable" in r.quasi_static and "stable" not in r.curves


def test_only_the_named_effects_reach_the_rod(monkeypatch: pytest.MonkeyPatch) -> None:
    mod, calls = recorder(bumps())
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", mod)
    raw: dict[str, Any] = {
        "units": "dimensionless", "effects": ["inertia", "gravity", "self_contact"],
        "strip": {"weight_per_length": 0.5, "thickness": 0.01, "axial_stiffness": 1e6},
        "ends": {"segments": [{"t": 0.0, "d": 0.5, "theta_A": 0.0, "theta_S": 0.0},
                              {"t": 1.0, "d": 0.6}]},
        "discretisation": {"elements": 40, "dt": 1e-3}}
    with pytest.warns(snaprs.SceneWarning, match="strip.axial_stiffness"):
        scene = snaprs.scenes.load(raw)
    r = engines.run(scene)
    (c,) = calls
    assert c["effects"] == ("inertia", "gravity", "self_contact")
    assert c["gravity"] == (0.0, -0.5) and c["thickness"] == 0.01
    assert c["axial_stiffness"] is None  # given, but extensibility is not named
    assert c["rayleigh_mass"] == 0.0 and c["rayleigh_stiffness"] == 0.0
    assert (c["elements"], c["dt"]) == (40, 1e-3)
    assert r.scene.ignored == ("strip.axial_stiffness",)
    assert r.events == ()


def test_the_rods_snaps_pair_in_order_with_the_quasi_static_ones(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Sim. I at Omega = 1 (two quasi-static snaps, at t = 0.845 and 3.99 T): the rod's
    snaps (found by the rod, ``RodHistory.snaps``) come back in the scene's units, each
    with its kinetic energy, paired in order with the quasi-static ones; a third has
    none beside it."""
    mod, calls = recorder(bumps(), snap_at=(1.0, 4.2, 5.5))
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", mod)
    r = engines.run(snaprs.scenes.load(SCENES / "sim1_d0.4_omega1.toml"))
    assert "snap_rearm" not in calls[0]  # the rod's default rule
    assert [e.t for e in r.snaps] == pytest.approx([1.0, 4.2, 5.5])
    assert [e.kinetic for e in r.snaps] == [0.5, 1.5, 2.5]
    assert [e.quasi_static.theta_S for e in r.snaps[:2] if e.quasi_static] == pytest.approx(
        [0.8448215529, -0.8448215527], abs=1e-8)
    assert r.snaps[2].quasi_static is None
    for e in r.snaps:
        assert e.theta_A == pytest.approx(0.16 * math.pi)
    assert r.snaps[0].theta_S == pytest.approx(1.0)  # theta_S = Omega t up to pi/2


def test_dynamic_outputs_carry_the_quasi_static_curves(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    mod, _ = recorder(bumps(5.0))
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", mod)
    raw = snaprs.scenes.load(SCENES / "sim2_thetaS_pi8_lengthening_delta0.1.toml")
    r = snaprs.run_scene(raw, out=tmp_path)
    names = sorted(Path(f).name for f in r.files)
    assert names == ["M_l-d.png", "R_x-d.png", "curves.csv", "curves_quasi_static.csv",
                     "energies.csv", "events.json", "response.npz", "shapes.npz",
                     "summary.json"]
    header = (tmp_path / "energies.csv").read_text().splitlines()[0]
    assert header == "t,energy,kinetic,dissipated,work"
    import json

    ev = json.loads((tmp_path / "events.json").read_text())
    assert ev["events"][0]["quasi_static"]["d"] == pytest.approx(0.7461, abs=1e-4)
    assert ev["quasi_static_events"][0]["kind"] == "snap"


def test_a_dynamic_scene_without_the_rod_fails_cleanly(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """Where ``snaprs.dynamics`` cannot be imported the run raises ImportError and writes
    nothing."""
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", None)
    scene = copy.deepcopy(snaprs.scenes.load(SCENES / "sim1_d0.4_omega1.toml"))
    with pytest.raises(ImportError):
        snaprs.run_scene(scene, out=tmp_path / "o")
    assert not (tmp_path / "o").exists()
