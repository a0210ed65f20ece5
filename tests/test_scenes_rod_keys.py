"""The rod's snap rule and Newton tolerance as scene keys (issue 14): ``snap_rearm =
[fraction, window]`` (or ``false``) and ``discretisation.newton_tolerance``, validated
like the other keys (a SceneError naming the key), converted to core units, passed to
``simulate_rod`` only by a dynamic scene and listed as unused by a quasi-static one."""

from __future__ import annotations

import sys
import types
from typing import Any

import pytest
import snaprs
from snaprs.errors import SceneError
from snaprs.scenes import engines
from snaprs.scenes.keys import SNAP_REARM
from snaprs.scenes.validate import load


def raw(**top: Any) -> dict[str, Any]:
    """A small dynamic scene (dimensionless) with ``top`` added."""
    disc = top.pop("discretisation", {})
    return {"units": "dimensionless", "effects": ["inertia"],
            "discretisation": {"elements": 8, **disc},
            "ends": {"segments": [{"t": 0, "d": 0.5, "theta_A": 0, "theta_S": 0},
                                  {"t": 0.05, "theta_S": 0.01}]}, **top}


def test_the_default_is_the_rod_s() -> None:
    from snaprs.dynamics import DEFAULT_SNAP_REARM

    assert SNAP_REARM == DEFAULT_SNAP_REARM
    s = load(raw())
    assert s.snap_rearm == DEFAULT_SNAP_REARM and s.newton_tolerance is None


def test_given_values_are_kept_in_core_units() -> None:
    s = load(raw(snap_rearm=[0.2, 2.5], discretisation={"newton_tolerance": 1e-8}))
    assert s.snap_rearm == (0.2, 2.5) and s.newton_tolerance == 1e-8
    assert load(raw(snap_rearm=False)).snap_rearm is None
    assert load(raw(snap_rearm=[0.5, 0])).snap_rearm == (0.5, 0.0)
    # a window in seconds: in T in the core
    exp = raw(snap_rearm=[0.1, 3.0])
    exp["units"] = {"length": "mm", "force": "N", "mass": "g", "time": "s"}
    exp["strip"] = {"length": 200.0, "bending_stiffness": 4.5, "mass_per_length": 1.668e-3}
    exp["ends"]["segments"] = [{"t": 0, "d": 100.0, "theta_A": 0, "theta_S": 0},
                               {"t": 0.05, "theta_S": 0.01}]
    s = load(exp)
    assert s.snap_rearm is not None
    assert s.snap_rearm[1] == pytest.approx(s.units.to_core(3.0, "time"), rel=1e-15)
    assert s.snap_rearm[1] != 3.0


@pytest.mark.parametrize("value, says", [
    ([1.5, 1.0], "fraction must be in (0, 1)"),
    ([0.0, 1.0], "fraction must be in (0, 1)"),
    ([0.1, -1.0], "window must be >= 0"),
    ([0.1], "must be [fraction, window]"),
    ("often", "must be [fraction, window]"),
    (True, "must be [fraction, window]"),
    ([0.1, float("inf")], "must be [fraction, window]"),
])
def test_a_bad_snap_rearm_is_named(value: Any, says: str) -> None:
    with pytest.raises(SceneError) as info:
        load(raw(snap_rearm=value))
    assert info.value.key == "snap_rearm" and says in str(info.value)


@pytest.mark.parametrize("value, says", [
    (0.0, "must be > 0"), (-1e-9, "must be > 0"), (0.5, "must be < 1e-2"),
    ("tight", "must be a finite number"),
])
def test_a_bad_newton_tolerance_is_named(value: Any, says: str) -> None:
    with pytest.raises(SceneError) as info:
        load(raw(discretisation={"newton_tolerance": value}))
    assert info.value.key == "discretisation.newton_tolerance" and says in str(info.value)


def test_a_quasi_static_scene_lists_them_as_unused() -> None:
    r = raw(snap_rearm=[0.2, 1.0], discretisation={"newton_tolerance": 1e-8})
    r["effects"] = []
    del r["discretisation"]["elements"]
    with pytest.warns(snaprs.SceneWarning, match=r"snap_rearm \(only for the dynamic rod"):
        s = load(r)
    assert s.ignored == ("discretisation.newton_tolerance", "snap_rearm")


class _Stop(Exception):
    pass


def test_the_dynamic_engine_passes_them_to_the_rod(monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[dict[str, Any]] = []

    def simulate_rod(*args: Any, **kw: Any) -> Any:
        calls.append(kw)
        raise _Stop

    mod = types.ModuleType("snaprs.dynamics")
    mod.simulate_rod = simulate_rod  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "snaprs.dynamics", mod)
    # not given (or given as the rod's default): the rod's own rule, nothing passed
    for given in (raw(), raw(snap_rearm=list(SNAP_REARM))):
        with pytest.raises(_Stop):
            engines.run(load(given))
        assert "snap_rearm" not in calls[-1] and "newton_tolerance" not in calls[-1]
    for given, rearm, tol in ((raw(snap_rearm=False, discretisation={"newton_tolerance": 1e-9}),
                               None, 1e-9),
                              (raw(snap_rearm=[0.3, 2.0]), (0.3, 2.0), None)):
        with pytest.raises(_Stop):
            engines.run(load(given))
        assert calls[-1]["snap_rearm"] == rearm
        assert calls[-1].get("newton_tolerance") == tol
