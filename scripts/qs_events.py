"""Writes the events of every shipped quasi-static scene (``scenes/*_qs.toml``) to
``tests/data/qs_events.json``: what ``tests/test_scenes_qs_events.py`` holds a run of the
quasi-static engine (paper Sect. 4.1: the snaps, their landings and the grey lines
crossed along the path) to, so that a change of how ``snaprs.follow`` steps (issue 14:
the cost of a quasi-static scene) cannot move a snap or a landing unnoticed.

Run from the repository root with the build to take as the reference:
``python scripts/qs_events.py`` (``--check`` compares instead of writing and exits 1 on a
difference, with the tolerances of the test). The values are those of the build at hand:
this script computes, it does not copy numbers from anywhere.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
OUT = ROOT / "tests" / "data" / "qs_events.json"


def _state(eq: Any) -> dict[str, Any] | None:
    """What tells an equilibrium from the others at the same ends: its family, ``m``,
    ``p``, energy and end moments (``B/l``)."""
    if eq is None:
        return None
    return {"family": eq.family, "m": int(eq.m), "p": int(eq.p), "energy": float(eq.energy),
            "M_0": float(eq.M_0), "M_l": float(eq.M_l)}


def _opt(x: Any) -> float | None:
    return None if x is None else float(x)


def scene_events(path: Path) -> dict[str, Any]:
    """The events of one quasi-static scene (as its engine follows it), in the path's
    ``tau`` and core units."""
    from snaprs.scenes.quasistatic import quasi_static
    from snaprs.scenes.validate import load

    return branch_events(quasi_static(load(path)).branch)


def branch_events(b: Any) -> dict[str, Any]:
    """The events of a followed :class:`snaprs.Branch`, its end and its last state."""
    events = []
    for e in b.events:
        row: dict[str, Any] = {"kind": e.kind, "tau": float(e.tau), "d": float(e.d),
                               "theta_0": float(e.theta_0), "theta_l": float(e.theta_l)}
        if e.kind == "snap":
            row.update(tau_upper=_opt(e.tau_upper), tau_critical=_opt(e.tau_critical),
                       snap_type=e.snap_type, energy_release=_opt(e.energy_release),
                       bifurcation=e.bifurcation, landing=_state(e.landing),
                       critical=_state(e.critical))
        else:
            row.update(before=_state(e.before), after=_state(e.after))
        events.append(row)
    return {"end": b.end, "final": _state(b.states[-1]), "events": events}


def all_events() -> dict[str, Any]:
    """Every shipped quasi-static scene's events, by scene name."""
    return {p.stem: scene_events(p) for p in sorted(SCENES.glob("*_qs.toml"))}


def main(argv: list[str]) -> int:
    got = all_events()
    if "--check" in argv:
        sys.path.insert(0, str(ROOT / "tests"))
        from test_scenes_qs_events import differences

        want = json.loads(OUT.read_text(encoding="utf-8"))
        bad = [f"{name}: {d}" for name in want for d in differences(want[name], got[name])]
        print("\n".join(bad) if bad else "the same events")
        return 1 if bad else 0
    OUT.write_text(json.dumps(got, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)}: {sum(len(v['events']) for v in got.values())} events")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
