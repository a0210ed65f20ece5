"""Scenes with inertia on the dynamic rod (``snaprs.dynamics``, issue 14): short versions
of every shipped dynamic scene run through the agreed interface and start from the exact
equilibrium; at Omega = 1 the dynamic snap of Sim. I comes after the quasi-static one
(paper Sect. 5.2, Fig. snapex1). Skipped where the rod is not built into this tree."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import snaprs
from snaprs.scenes import kinematics
from snaprs.scenes.scene import Outputs, Scene

pytest.importorskip("snaprs.dynamics")

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
DYNAMIC = sorted(p for p in SCENES.glob("*.toml") if not p.stem.endswith("_qs"))


def shortened(scene: Scene, until: float, elements: int) -> Scene:
    """The scene up to time ``until`` (core), keyframes cut there, with fewer elements and
    no files."""
    keep = [k for k, t in enumerate(scene.t) if t < until]
    d, a, b = (float(x) for x in kinematics.ends_at(scene, until))

    def cut(xs: tuple[float, ...], last: float) -> tuple[float, ...]:
        return (*[xs[k] for k in keep], last)

    return dataclasses.replace(
        scene, t=cut(scene.t, until), d=cut(scene.d, d), theta_0=cut(scene.theta_0, a),
        theta_l=cut(scene.theta_l, b), elements=elements, sample_every=None,
        outputs=Outputs(summary=None))


@pytest.mark.parametrize("path", DYNAMIC, ids=lambda p: p.stem)
def test_every_shipped_dynamic_scene_runs_a_short_version(path: Path) -> None:
    s = snaprs.scenes.load(path)
    short = shortened(s, s.t[0] + 0.5, elements=s.elements)
    r = snaprs.run_scene(short)
    assert r.engine == "dynamic" and r.files == ()
    core_t = r.core("t")
    assert core_t[0] == pytest.approx(0.0, abs=1e-12) and core_t[-1] == pytest.approx(0.5)
    # the first state is the exact equilibrium the quasi-static path starts from, as the
    # scene's 100 elements resolve it (the end moment's error falls as 1/elements^2: for
    # Sim. I at d = 0.4, 3.7 %, 0.90 %, 0.22 %, 0.085 % at 16, 32, 64, 100 elements)
    assert r.branch is not None
    assert r.core("M_l")[0] == pytest.approx(r.branch.M_l[0], rel=1e-2)
    assert r.core("M_0")[0] == pytest.approx(r.branch.M_0[0], rel=1e-2)
    for k in ("kinetic", "dissipated", "work", "energy"):
        assert np.all(np.isfinite(r.curves[k]))


def test_sim1_omega_1_snaps_after_the_quasi_static_snap() -> None:
    s = snaprs.scenes.load(SCENES / "sim1_d0.4_omega1.toml")
    short = shortened(s, s.t[1], elements=40)  # the first quarter, theta_S: 0 -> pi/2
    r = snaprs.run_scene(short)
    assert r.snaps, "no dynamic snap up to theta_S = pi/2"
    e = r.snaps[0]
    qs = e.quasi_static
    assert qs is not None and qs.theta_S == pytest.approx(0.8448215529, abs=1e-8)
    assert e.t > qs.t and e.theta_S > qs.theta_S
    assert e.kinetic is not None and e.kinetic >= 0.5


def test_ctrl_c_stops_a_long_dynamic_scene_and_writes_nothing(tmp_path: Path) -> None:
    """``snaprs run`` on Sim. I at Omega = 0.01 (628 T) stopped by SIGINT once its progress
    bar is up (the run under way, however long the imports took): exit code 130 well
    before the run would end, nothing written."""
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "o"
    proc = subprocess.Popen([sys.executable, "-m", "snaprs", "run", "--progress",
                             str(SCENES / "sim1_d0.4_omega0.01.toml"), "-o", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    seen = ""
    while "%" not in seen:  # the bar's first frame: validated, the run starting
        c = proc.stderr.read(1)
        assert c, f"snaprs run ended before its progress bar: {seen!r}"
        seen += c
    time.sleep(0.5)
    start = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    _, rest = proc.communicate(timeout=60)
    err = seen + rest
    assert proc.returncode == 130, err
    assert time.perf_counter() - start < 5.0
    assert "interrupted, nothing written" in err and not out.exists()


def test_sim1_omega_1_whole_cycle_snaps_twice_each_beside_its_quasi_static_snap() -> None:
    """The whole Sim. I cycle at Omega = 1 (6.3 T, 40 elements): the rod's two snaps, each
    after the quasi-static snap it is paired with (theta_S = +0.8448 on the way up,
    -0.8448 on the way down)."""
    s = snaprs.scenes.load(SCENES / "sim1_d0.4_omega1.toml")
    r = snaprs.run_scene(dataclasses.replace(s, elements=40, outputs=Outputs(summary=None)))
    up, down = r.snaps
    assert up.quasi_static is not None and down.quasi_static is not None
    assert up.quasi_static.theta_S == pytest.approx(0.8448215529, abs=1e-8)
    assert down.quasi_static.theta_S == pytest.approx(-0.8448215527, abs=1e-8)
    assert up.t > up.quasi_static.t and up.theta_S > up.quasi_static.theta_S
    assert down.t > down.quasi_static.t and down.theta_S < down.quasi_static.theta_S
    assert r.history is not None and len(r.history.snaps) == 2
