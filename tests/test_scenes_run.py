"""Running scenes (issue 14): the dict and TOML forms give the same result, a dimensional
scene the same dimensionless answer as the dimensionless one, sweeps on thread and process
pools the same as serial, the outputs written (and only after the run), the command line."""

from __future__ import annotations

import concurrent.futures as cf
import copy
import csv
import json
import math
import multiprocessing
import pickle
import subprocess
import sys
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import snaprs
from snaprs.cli import main
from snaprs.scenes import engines
from snaprs.scenes.result import SceneResult

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"

SMALL: dict[str, Any] = {
    "name": "small",
    "units": "dimensionless",
    "effects": [],
    "ends": {"frame": "AS", "start": "buckled", "p": 0, "segments": [
        {"t": 0.0, "d": 0.4, "theta_A": "0.16pi", "theta_S": 0.0},
        {"t": 2.0, "theta_S": "pi/2"}]},
}


def same(a: SceneResult, b: SceneResult) -> None:
    """Bitwise the same response and events."""
    assert a.curves.keys() == b.curves.keys()
    for k in a.curves:
        assert np.array_equal(a.curves[k], b.curves[k]), k
    assert [e.as_dict() for e in a.events] == [e.as_dict() for e in b.events]


def test_dict_and_toml_give_the_same_result() -> None:
    path = SCENES / "sim1_d0.8_qs.toml"
    raw = tomllib.loads(path.read_text(encoding="utf-8"))
    a = engines.run(snaprs.scenes.load(path))
    b = engines.run(snaprs.scenes.load(raw))
    same(a, b)
    assert len(a.snaps) == 2 and a.scene.name == b.scene.name == "sim1_d0.8_qs"


def test_a_dimensional_scene_gives_the_dimensionless_answer() -> None:
    """Exp. B in mm, N, g, s and degrees against the same path written dimensionless (d/l,
    radians, t/T): the same snap, its values converted back with l = 200 mm, B/l = 4.5/200
    N mm and T = 0.7701 s."""
    dim = snaprs.scenes.load(SCENES / "exp_b_qs.toml")
    T = dim.units.T
    assert T is not None and T == pytest.approx(0.77010821750366, rel=1e-12)
    nondim = {"units": "dimensionless", "effects": [], "ends": {
        "frame": "0l", "p": 1, "segments": [
            {"t": 0.0, "d": 0.3, "theta_0": "pi/3", "theta_l": 0.0},
            {"t": 20.0 / T, "d": 0.8}]}}
    a, b = engines.run(dim), engines.run(snaprs.scenes.load(nondim))
    assert len(a.snaps) == len(b.snaps) == 1
    sa, sb = a.snaps[0], b.snaps[0]
    assert sa.d / 200.0 == pytest.approx(sb.d, abs=1e-9)
    assert math.radians(sa.theta_0) == pytest.approx(sb.theta_0, abs=1e-12)
    assert sa.t / T == pytest.approx(sb.t, rel=1e-9)
    assert sa.energy_release / (4.5 / 200.0) == pytest.approx(sb.energy_release, rel=1e-7)
    # the response: the same path, so the same steps; back in core units to rounding
    for k in ("d", "theta_0", "M_0", "M_l", "R_x", "energy", "t"):
        np.testing.assert_allclose(a.core(k), b.curves[k], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(a.M_0, b.M_0 * 4.5 / 200.0, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a.R_x, b.R_x * 4.5 / 200.0**2, rtol=1e-9, atol=1e-14)


def test_outputs_are_written_in_the_scene_units(tmp_path: Path) -> None:
    scene = copy.deepcopy(SMALL)
    scene["units"] = {"angle": "deg", "system": "dimensionless"}
    scene["ends"]["segments"][1]["theta_S"] = 90.0
    scene["outputs"] = {"curves": ["theta_S", "M_l", "stable"], "events": True,
                        "shapes_at": [0.0, 1.0, 2.0], "energies": "e.csv", "npz": True,
                        "figures": ["fig.png", {"file": "sub/r.png", "x": "t",
                                                "y": ["M_0", "M_l"]}]}
    r = snaprs.run_scene(scene, out=tmp_path / "o")
    o = tmp_path / "o"
    names = sorted(str(Path(f).relative_to(o)) for f in r.files)
    assert names == ["curves.csv", "e.csv", "events.json", "fig.png", "result.npz",
                     "shapes.npz", "sub/r.png", "summary.json"]
    with (o / "curves.csv").open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["t", "theta_S", "M_l", "stable"]
    ts = np.array([float(x[1]) for x in rows[1:]])
    assert ts[0] == 0.0 and ts[-1] == pytest.approx(90.0) and np.allclose(ts, r.theta_S)
    events = json.loads((o / "events.json").read_text())
    snap = next(e for e in events["events"] if e["kind"] == "snap")
    assert snap["theta_S"] == pytest.approx(math.degrees(0.8448215529), abs=1e-6)
    assert events["units"]["theta_0"] == "deg"
    with np.load(o / "shapes.npz") as npz:
        shapes = dict(npz)
    assert shapes["x"].shape == (3, 201) and list(shapes["t"]) == [0.0, 1.0, 2.0]
    # the ends of each shape: (0, 0) and (d, 0); the rotation at s = l is theta_l
    assert np.allclose(shapes["x"][:, -1], 0.4, atol=1e-9)
    assert np.allclose(shapes["y"][:, [0, -1]], 0.0, atol=1e-9)
    assert shapes["theta"][0, -1] == pytest.approx(0.16 * 180.0, abs=1e-7)
    assert shapes["theta"][2, -1] == pytest.approx(0.16 * 180.0 + 90.0, abs=1e-7)
    with np.load(o / "result.npz") as npz:
        assert np.array_equal(npz["M_l"], r.M_l)
    assert (o / "fig.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((o / "summary.json").read_text())
    assert summary["engine"] == "quasi-static" and summary["units"]["M_l"] == "B/l"


def test_shapes_are_the_states_of_the_path() -> None:
    """A shape between steps is the followed state continued along the scene's own path:
    its end moments lie on the response curve between the steps around it."""
    scene = copy.deepcopy(SMALL)
    scene["outputs"] = {"shapes_at": [0.37, 1.5]}
    s = snaprs.scenes.load(scene)
    r = engines.run(s)
    for sh in r.shapes:
        d, t0, tl = (float(x) for x in snaprs.scenes.kinematics.ends_at(s, sh.t))
        assert sh.x[-1] == pytest.approx(d, abs=1e-9) and sh.y[-1] == pytest.approx(0.0,
                                                                                  abs=1e-9)
        assert sh.theta[0] == pytest.approx(t0, abs=1e-9)
        assert sh.theta[-1] == pytest.approx(tl, abs=1e-9)


def test_without_an_outputs_table_nothing_is_written(tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    r = snaprs.run_scene(SMALL)
    assert r.files == () and not any(tmp_path.iterdir())
    assert r.snaps and r.snaps[0].quasi_static is r.snaps[0]


def test_an_engine_failure_writes_nothing(tmp_path: Path) -> None:
    """A scene that validates but whose start the engine refuses (the lead-in from the
    buckled shape to theta_S = 3 pi snaps) raises and writes nothing."""
    scene = copy.deepcopy(SMALL)
    scene["ends"]["segments"][0]["theta_S"] = "3pi"
    scene["outputs"] = {"events": True}
    with pytest.raises(snaprs.SnaprsError):
        snaprs.run_scene(scene, out=tmp_path / "o")
    assert not (tmp_path / "o").exists()


def test_self_contact_events_only_with_the_effect() -> None:
    """Sim. II shortening at theta_S = pi/8 touches itself at d = 0.188 l before its snap
    (Sect. 3.4: for d below about l/4 the snap follows a self-intersection)."""
    raw = tomllib.loads((SCENES / "sim2_thetaS_pi8_shortening_qs.toml").read_text())
    plain = engines.run(snaprs.scenes.load(raw))
    raw["effects"] = ["self_contact"]
    contact = engines.run(snaprs.scenes.load(raw))
    assert "self_contact" not in [e.kind for e in plain.events]
    kinds = [e.kind for e in contact.events]
    assert kinds.count("self_contact") == 1 and kinds.index("self_contact") < kinds.index("snap")
    e = next(e for e in contact.events if e.kind == "self_contact")
    assert 0.15 < e.d < 0.25
    same_curves = all(np.array_equal(plain.curves[k], contact.curves[k]) for k in plain.curves)
    assert same_curves


def test_progress_is_reported() -> None:
    seen: list[float] = []
    snaprs.run_scene(SMALL, progress=seen.append)
    assert seen[0] == 0.0 and seen[-1] == 1.0


def same_branch(a: snaprs.Branch, b: snaprs.Branch) -> None:
    """The same arrays and the same equilibria, bit for bit (every parameter and a field
    along the strip)."""
    for k in ("tau", "d", "theta_0", "theta_l", "beta", "modulus", "M_0", "M_l", "R_x",
              "R_y", "energy", "stable", "segment"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k
    assert len(a.states) == len(b.states) and a.end == b.end
    s = np.linspace(0.0, 1.0, 7)
    for x, y in zip(a.states, b.states, strict=True):
        assert repr(x) == repr(y)
        for name in ("family", "m", "p", "beta", "eta", "xi", "k_complement", "continuum",
                     "gamma_l", "M_0", "M_l", "R_x", "R_y", "energy", "d", "theta_0",
                     "theta_l", "residual"):
            assert getattr(x, name) == getattr(y, name), name
        assert np.array_equal(x.theta(s), y.theta(s)) and np.array_equal(x.y(s), y.y(s))
    assert [e.kind for e in a.events] == [e.kind for e in b.events]


def test_results_pickle_with_the_branch() -> None:
    r = engines.run(snaprs.scenes.load(SMALL))
    s = pickle.loads(pickle.dumps(r))
    same(r, s)
    assert s.branch is not None and r.branch is not None
    same_branch(r.branch, s.branch)
    assert s.snaps[0].quasi_static is s.snaps[0]


def _sweep() -> list[dict[str, Any]]:
    out = []
    for d in (0.4, 0.6):
        s = copy.deepcopy(SMALL)
        s["name"] = f"small_{d}"
        s["ends"]["segments"][0]["d"] = d
        out.append(s)
    return out


def test_run_scenes_on_thread_and_process_pools_is_serial(tmp_path: Path) -> None:
    serial = snaprs.run_scenes(_sweep())
    with cf.ThreadPoolExecutor(2) as ex:
        threads = snaprs.run_scenes(_sweep(), ex)
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(2, mp_context=ctx) as ex:
        processes = snaprs.run_scenes(_sweep(), ex, out=tmp_path)
    for a, b, c in zip(serial, threads, processes, strict=True):
        same(a, b)
        same(a, c)
        assert a.branch is not None and c.branch is not None
        same_branch(a.branch, c.branch)
    assert [r.scene.name for r in processes] == ["small_0.4", "small_0.6"]
    assert (tmp_path / "small_0.6" / "events.json").exists()


def test_run_scenes_validates_every_scene_first(tmp_path: Path) -> None:
    bad = _sweep()
    bad[1]["ends"]["segments"][1]["d"] = 1.5
    with pytest.raises(snaprs.SceneError, match=r"ends\.segments\[1\]\.d"):
        snaprs.run_scenes(bad, out=tmp_path)
    assert not any(tmp_path.iterdir())


def test_the_cli_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(SCENES / "sim1_d0.4_qs.toml"), "-o", str(tmp_path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["command"] == "run" and len(doc["scenes"]) == 1
    sc = doc["scenes"][0]
    assert sc["engine"] == "quasi-static" and sc["scene"] == "sim1_d0.4_qs"
    snaps = [e for e in sc["events"] if e["kind"] == "snap"]
    assert [round(e["theta_S"], 6) for e in snaps] == [0.844822, -0.844822]
    assert (tmp_path / "M_l-theta_S.png").exists() and (tmp_path / "curves.csv").exists()
    assert sorted(sc["files"]) == sorted(str(p) for p in tmp_path.iterdir())


def test_the_cli_text_and_errors(tmp_path: Path) -> None:
    r = subprocess.run([sys.executable, "-m", "snaprs", "run",
                        str(SCENES / "exp_a_qs.toml"), "-o", str(tmp_path / "a")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "scene exp_a_qs: quasi-static" in r.stdout and "snap" in r.stdout
    assert "wrote" in r.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text((SCENES / "exp_a_qs.toml").read_text().replace("[strip]", "[stirp]"))
    r = subprocess.run([sys.executable, "-m", "snaprs", "run", str(bad), "-o",
                        str(tmp_path / "b")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "stirp" in r.stderr and "did you mean 'strip'" in r.stderr
    assert not (tmp_path / "b").exists()


def test_the_cli_stops_on_ctrl_c_and_writes_nothing(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    """A KeyboardInterrupt during the run (the dynamic rod raises it on Ctrl-C): exit code
    130, a message, no files."""
    def interrupted(scene: Any, progress: Any = None) -> SceneResult:
        raise KeyboardInterrupt

    monkeypatch.setattr(engines, "run", interrupted)
    assert main(["run", str(SCENES / "sim1_d0.4_qs.toml"), "-o", str(tmp_path / "o")]) == 130
    assert "interrupted, nothing written" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
