"""The events of the shipped quasi-static scenes (issue 14) are those recorded in
``tests/data/qs_events.json`` (written by ``scripts/qs_events.py`` from the build before
``follow`` crossed the separatrix by Newton and stopped re-solving the critical condition
at every failed step): the same snaps, at the same ``tau`` to the snap tolerance
``follow`` states (``tol``), the same critical points and landings, the same grey lines
crossed and the same state at the path's end. A second check holds them to a fine-step
run of the same paths (``ds = 1/512``), which the step control cannot shortcut."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "qs_events.json"

#: ``tau`` of a snap (the last stable step of a bisection to ``tol = 1e-10``): two runs
#: agree to the bisection's width, from either side
SNAP_TAU = 3e-10
#: the critical condition solved by Newton (``1e-12`` residuals)
ROOT_TAU = 1e-9
#: a grey line: solved on the line by Newton, or bisected to ``tol`` where that fails (from
#: the steps either side: a fine-step run moves it by ~1e-9)
GREY_TAU = 1e-8
#: energies and moments of the states (exact equilibria polished by Newton, ``B/l``)
STATE = 1e-7


def _load_script() -> Any:
    spec = importlib.util.spec_from_file_location("qs_events", ROOT / "scripts" / "qs_events.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _close(a: float | None, b: float | None, tol: float) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return math.isclose(a, b, rel_tol=0.0, abs_tol=tol)


def _state_differences(where: str, a: dict[str, Any] | None,
                       b: dict[str, Any] | None) -> list[str]:
    if a is None or b is None:
        return [] if a is None and b is None else [f"{where}: {a} != {b}"]
    out = [f"{where}.{k}: {a[k]} != {b[k]}" for k in ("family", "m", "p") if a[k] != b[k]]
    scale = 1.0 + abs(a["energy"])
    out += [f"{where}.{k}: {a[k]} != {b[k]}" for k in ("energy", "M_0", "M_l")
            if not _close(a[k], b[k], STATE * scale)]
    return out


def differences(want: dict[str, Any], got: dict[str, Any], snap_tau: float = SNAP_TAU,
                root_tau: float = ROOT_TAU, grey_tau: float = GREY_TAU) -> list[str]:
    """What differs between two scenes' events (empty: the same to the tolerances)."""
    out = []
    if want["end"] != got["end"]:
        out.append(f"end: {want['end']} != {got['end']}")
    kinds = ([e["kind"] for e in want["events"]], [e["kind"] for e in got["events"]])
    if kinds[0] != kinds[1]:
        return [*out, f"events: {kinds[0]} != {kinds[1]}"]
    out += _state_differences("final", want["final"], got["final"])
    for k, (a, b) in enumerate(zip(want["events"], got["events"], strict=True)):
        at = f"event {k} ({a['kind']})"
        tol = snap_tau if a["kind"] == "snap" else grey_tau
        for key in ("tau", "d", "theta_0", "theta_l"):
            if not _close(a[key], b[key], tol):
                out.append(f"{at}.{key}: {a[key]!r} != {b[key]!r}")
        if a["kind"] != "snap":
            # the family passed into (the states either side lie `tol` from the line, or
            # nearer the step where Newton fails there, and `p` of the one whose end
            # curvature is about null is not defined: neither is compared further)
            for key in ("family", "m"):
                if a["after"][key] != b["after"][key]:
                    out.append(f"{at}.after.{key}: {a['after'][key]} != {b['after'][key]}")
            continue
        for key in ("snap_type", "bifurcation"):
            if a[key] != b[key]:
                out.append(f"{at}.{key}: {a[key]} != {b[key]}")
        if not _close(a["tau_upper"], b["tau_upper"], snap_tau):
            out.append(f"{at}.tau_upper: {a['tau_upper']!r} != {b['tau_upper']!r}")
        if not _close(a["tau_critical"], b["tau_critical"], root_tau):
            out.append(f"{at}.tau_critical: {a['tau_critical']!r} != {b['tau_critical']!r}")
        if not _close(a["energy_release"], b["energy_release"], STATE):
            out.append(f"{at}.energy_release: {a['energy_release']} != {b['energy_release']}")
        out += _state_differences(f"{at}.landing", a["landing"], b["landing"])
        out += _state_differences(f"{at}.critical", a["critical"], b["critical"])
    return out


WANT = json.loads(DATA.read_text(encoding="utf-8"))


@pytest.mark.parametrize("name", sorted(WANT))
def test_the_shipped_quasi_static_scenes_keep_their_events(name: str) -> None:
    mod = _load_script()
    got = mod.scene_events(mod.SCENES / f"{name}.toml")
    assert differences(WANT[name], got) == []


@pytest.mark.parametrize("name", ["sim1_d0.8_qs", "sim2_thetaS_pi4_lengthening_qs"])
def test_the_recorded_events_are_those_of_a_fine_step_run(name: str) -> None:
    # the same path with 8 times more steps (largest step 1/512 in tau): its snaps and
    # grey lines are those recorded, to the same tolerances
    from snaprs.paths import follow
    from snaprs.scenes import kinematics
    from snaprs.scenes.validate import load

    mod = _load_script()
    scene = load(mod.SCENES / f"{name}.toml")
    b = follow(kinematics.path(scene), scene.start, p=scene.p, ds=1.0 / 512.0, tol=1e-10,
               self_contact=False)
    got = mod.branch_events(b)
    assert differences(WANT[name], got) == []


def test_a_moved_snap_is_a_difference() -> None:
    # the comparison can fail: a snap moved by twice the tolerance, a landing's energy
    # changed, a grey line dropped
    want = WANT["sim1_d0.8_qs"]
    moved = json.loads(json.dumps(want))
    moved["events"][0]["tau"] += 2 * SNAP_TAU
    assert any("tau" in d for d in differences(want, moved))
    moved = json.loads(json.dumps(want))
    moved["events"][0]["landing"]["energy"] += 1e-5
    assert any("landing.energy" in d for d in differences(want, moved))
    moved = json.loads(json.dumps(want))
    del moved["events"][1]
    assert differences(want, moved)
