"""The shipped scenes (``scenes/``, issue 14): every one validates and is what
``scripts/scenes_make.py`` writes; every quasi-static one runs and its snaps are those of
a direct ``snaprs.follow`` of the same path, built here from the file's own values (Exp.
A/B: the snaps of ``snaprs.validation``); the dynamic ones name the paper's parameters."""

from __future__ import annotations

import importlib.util
import math
import subprocess
import sys
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import snaprs
from snaprs.scenes import engines
from snaprs.scenes.validate import load

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
ALL = sorted(SCENES.glob("*.toml"))
QUASI_STATIC = [p for p in ALL if p.stem.endswith("_qs")]
DYNAMIC = [p for p in ALL if not p.stem.endswith("_qs")]


def test_the_paper_s_scenes_are_shipped() -> None:
    names = {p.stem for p in ALL}
    for d in ("0.4", "0.8"):
        for om in ("0.01", "0.1", "1", "qs"):
            assert f"sim1_d{d}_" + (om if om == "qs" else f"omega{om}") in names
    for s in ("pi8", "pi4"):
        for way in ("lengthening", "shortening"):
            for de in ("0.001", "0.01", "0.1", "qs"):
                assert f"sim2_thetaS_{s}_{way}_" + (de if de == "qs" else f"delta{de}") in names
    assert {"exp_a", "exp_a_qs", "exp_b", "exp_b_qs"} <= names
    assert len(ALL) == 28


def test_the_files_are_what_the_generator_writes() -> None:
    script = ROOT / "scripts" / "scenes_make.py"
    spec = importlib.util.spec_from_file_location("scenes_make", script)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    written = mod.scenes()
    assert sorted(written) == [p.name for p in ALL]
    for p in ALL:
        assert p.read_text(encoding="utf-8") == written[p.name], p.name


@pytest.mark.parametrize("path", ALL, ids=lambda p: p.stem)
def test_every_shipped_scene_validates(path: Path) -> None:
    s = load(path)
    assert s.name == path.stem and not s.ignored
    assert s.engine == ("quasi-static" if path.stem.endswith("_qs") else "dynamic")


@pytest.mark.parametrize("path", DYNAMIC, ids=lambda p: p.stem)
def test_the_dynamic_scenes_carry_the_paper_s_parameters(path: Path) -> None:
    s = load(path)
    assert "inertia" in s.effects and "damping" in s.effects
    # Rayleigh 8.25e-3 / T and 6.06e-3 T in core units, whatever the file's units
    assert s.rayleigh_mass == pytest.approx(8.25e-3, rel=1e-12)
    assert s.rayleigh_stiffness == pytest.approx(6.06e-3, rel=1e-12)
    if path.stem.startswith("sim"):
        assert s.effects == ("inertia", "damping", "extensibility")
        assert s.axial_stiffness == 1e6 and s.elements == 100


def _keyframes(raw: dict[str, Any]) -> tuple[list[float], list[tuple[float, float, float]]]:
    """The file's keyframes as times and ``(d, theta_0, theta_l)`` in ``l`` and radians,
    read here independently of the scene layer."""
    units = raw["units"]
    length = 1.0 if units == "dimensionless" else raw["strip"]["length"]
    deg = isinstance(units, dict) and units.get("angle") == "deg"

    def angle(v: Any) -> float:
        if isinstance(v, str):
            num, _, den = v.partition("pi")
            return (float(num) if num not in ("", "-") else float(num + "1")) * math.pi / (
                float(den.lstrip("/")) if den else 1.0)
        return math.radians(v) if deg else float(v)

    frame = raw["ends"]["frame"]
    names = ("d", "theta_A", "theta_S") if frame == "AS" else ("d", "theta_0", "theta_l")
    last: dict[str, Any] = {}
    times, verts = [], []
    for seg in raw["ends"]["segments"]:
        last = {**last, **seg}
        d, a, b = last[names[0]] / length, angle(last[names[1]]), angle(last[names[2]])
        times.append(float(last["t"]))
        verts.append((d, a - b, a + b) if frame == "AS" else (d, a, b))
    return times, verts


@pytest.mark.parametrize("path", QUASI_STATIC, ids=lambda p: p.stem)
def test_every_quasi_static_scene_runs_and_snaps_as_follow(path: Path) -> None:
    raw = tomllib.loads(path.read_text(encoding="utf-8"))
    r = engines.run(load(path))
    times, verts = _keyframes(raw)
    b = snaprs.follow(snaprs.Path(verts), "buckled", p=raw["ends"]["p"])
    direct = [e for e in b.events if e.kind == "snap"]
    assert len(direct) >= 1 and len(r.snaps) == len(direct)
    s = r.scene
    taus = np.linspace(0.0, 1.0, len(times))
    for mine, ref in zip(r.snaps, direct, strict=True):
        assert mine.quasi_static is mine and mine.engine == "quasi-static"
        assert mine.snap_type == ref.snap_type == 1
        # the scene's units back to l and radians
        assert mine.d / s.units.strip_length == pytest.approx(ref.d, abs=1e-12)
        assert mine.theta_0 * s.units.radian == pytest.approx(ref.theta_0, abs=1e-9)
        assert mine.theta_l * s.units.radian == pytest.approx(ref.theta_l, abs=1e-9)
        assert mine.t == pytest.approx(float(np.interp(ref.tau, taus, times)), rel=1e-9)
    # the response is the followed branch, in the scene's units (and back: to rounding)
    np.testing.assert_allclose(r.core("M_l"), b.M_l, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(r.core("theta_S"), b.theta_S, rtol=1e-13, atol=1e-13)
    assert np.array_equal(r.stable, b.stable)
    if s.units.dimensionless:
        assert np.array_equal(r.M_l, b.M_l)
    assert r.curves["t"][0] == times[0] and r.curves["t"][-1] == pytest.approx(times[-1])


def test_the_experiments_snap_where_validation_says() -> None:
    """Exp. A at d = 100 mm = l/2 (theta_0 = 71.1 deg) and Exp. B at theta_0 = 60 deg
    (d = 0.6547 l = 130.9 mm): the type 1 critical conditions of ``snaprs.validation``."""
    from snaprs import validation

    a = engines.run(load(SCENES / "exp_a_qs.toml")).snaps[0]
    assert math.radians(a.theta_0) == pytest.approx(validation.exp_a(0.5), abs=1e-8)
    b = engines.run(load(SCENES / "exp_b_qs.toml")).snaps[0]
    assert b.d / 200.0 == pytest.approx(validation.exp_b(math.radians(60.0), d_start=0.3),
                                        abs=1e-8)


def test_sim2_shortening_stops_past_the_snap_at_a_positive_d() -> None:
    for s in ("pi8", "pi4"):
        r = engines.run(load(SCENES / f"sim2_thetaS_{s}_shortening_qs.toml"))
        assert r.scene.d[-1] == 0.03 > 0.0
        assert r.snaps and all(e.d > r.scene.d[-1] for e in r.snaps)
        text = (SCENES / f"sim2_thetaS_{s}_shortening_delta0.1.toml").read_text()
        assert "cannot be run" in text and "d = 0.03 l" in text


def test_a_quasi_static_scene_never_imports_the_dynamic_engine() -> None:
    path = str(SCENES / "sim1_d0.4_qs.toml")
    code = (
        "import sys\n"
        "from snaprs.scenes import engines, load\n"
        f"assert engines.run(load({path!r})).snaps\n"
        "print(sorted(m for m in sys.modules if m in ('snaprs.dynamics', "
        "'snaprs.scenes.dynamic')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "[]"
