"""The command line: exit codes, JSON, figures, and a start-up that loads no plotting."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import snaprs
from snaprs.cli import main


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "snaprs", *args], capture_output=True,
                          text=True, timeout=120)


def test_special_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["special", "--json", "--k", "0.5", "1.0", "2.0"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["command"] == "special"
    ks = [r["k"] for r in doc["rows"]]
    assert ks == [0.5, 1.0, 2.0]
    assert doc["rows"][1]["K"] == "inf"
    assert abs(doc["rows"][0]["res_sn_cn"]) < 1e-15


def test_special_table_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "special.png"
    assert main(["special", "--table", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "sn" in out and "0.999999999999" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_exit_codes() -> None:
    assert run("special", "--k", "nan").returncode == 1
    assert run("nonsense").returncode == 2
    r = run("--help")
    assert r.returncode == 0 and "special" in r.stdout


def test_start_up_loads_no_plotting_or_scipy() -> None:
    code = (
        "import sys, snaprs, snaprs.cli\n"
        "from snaprs.cli import _parser\n"
        "try:\n    _parser().parse_args(['--help'])\nexcept SystemExit:\n    pass\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in ('matplotlib', 'scipy', 'mpmath')]\n"
        "print(bad)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "[]"


def test_solve_in_the_theta_a_theta_s_parametrisation(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", "--d", "0.6", "--thetaA", "-0.1", "--thetaS", "-0.4", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert abs(doc["theta_0"] - 0.3) < 1e-15 and abs(doc["theta_l"] + 0.5) < 1e-15
    # the same end conditions to the last bit give the same equilibria to the last bit
    same = snaprs.equilibria(0.6, doc["theta_0"], doc["theta_l"])
    assert [r["energy"] for r in doc["equilibria"]] == [e.energy for e in same]
    # and theta_0 = 0.3 (the CLI's is 0.30000000000000004) the same ones to rounding
    ref = snaprs.equilibria(0.6, 0.3, -0.5)
    assert [r["energy"] for r in doc["equilibria"]] == pytest.approx(
        [e.energy for e in ref], rel=1e-12)


def test_solve_reports_the_figure_eight_continuum(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", "--d", "0", "--theta0", "0.3", "--thetal", "0.3"]) == 0
    out = capsys.readouterr().out
    assert "figure-eight" in out and "representative" in out


def test_solve_with_stability(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", "--d", "0.3", "--stability", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [r["verdict"] for r in doc["equilibria"]] == ["stable", "stable"]
    assert all(r["n_unstable"] == 0 and r["min_eigenvalue"] > 0 for r in doc["equilibria"])


def test_follow_prints_the_snap_and_writes_the_response(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the example: d = 0.4, theta_A = 0.16 pi, theta_S from 0 to pi/2
    png = tmp_path / "follow.png"
    args = ["follow", "--d", "0.4", "--thetaA", "0.16pi", "--thetaS", "0:pi/2", "--p", "0"]
    assert main([*args, "-o", str(png)]) == 0
    out = capsys.readouterr().out
    assert "snap" in out and "theta_S = 0.84482" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main([*args, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    (snap,) = [e for e in doc["events"] if e["kind"] == "snap"]
    assert snap["theta_A"] == pytest.approx(0.16 * math.pi)
    assert abs(snap["tau_critical"] - snap["tau"]) < 1e-8
    assert doc["end"] == "completed" and doc["final"]["p"] == 1
    assert snap["snap_type"] == 1 and snap["energy_release"] > 0
    assert (snap["critical"]["p"], snap["landing"]["p"]) == (0, 1)
    # the other buckled shape does not snap on this path
    assert main(["follow", "--d", "0.4", "--thetaA", "0.16pi", "--thetaS", "0:pi/2", "--p", "1",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["end"] == "completed" and "snap" not in [e["kind"] for e in doc["events"]]


def test_curves_prints_the_spots_and_draws(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "curves.png"
    assert main(["curves", "--d", "0.6", "-o", str(png)]) == 0
    out = capsys.readouterr().out
    assert "type 1, p = 0" in out and "red" in out and "yellow" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["curves", "--d", "0.4", "--no-type2", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert {c["type"] for c in doc["curves"]} == {1}
    yellow = [s for s in doc["spots"] if s["colour"] == "yellow"]
    assert abs(yellow[0]["theta_S"]) == pytest.approx(1.6214, abs=1e-4)
