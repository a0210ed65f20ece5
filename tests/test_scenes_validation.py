"""Scene validation (issue 14): every malformed scene fails before anything runs with one
SceneError naming the key and its TOML line, and writes nothing; the units and the TOML
line finder on their own."""

from __future__ import annotations

import copy
import math
import pickle
import textwrap
from pathlib import Path
from typing import Any

import pytest
import snaprs
from snaprs.errors import SceneError, SnaprsError
from snaprs.scenes.lines import line_of
from snaprs.scenes.units import Units, angle_value
from snaprs.scenes.validate import load

GOOD = textwrap.dedent("""\
    # a small quasi-static scene
    name = "small"
    units = "dimensionless"
    effects = []

    [ends]
    frame = "AS"
    start = "buckled"
    p = 0
    segments = [
      {t = 0.0, d = 0.4, theta_A = "0.16pi", theta_S = 0.0},
      {t = 1.0, theta_S = "pi/2"},
    ]

    [outputs]
    curves = ["theta_S", "M_l"]
    events = true
    """)


def write(tmp_path: Path, text: str, name: str = "scene.toml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def fails(tmp_path: Path, text: str) -> SceneError:
    """The SceneError of the scene ``text`` run with an output directory, which must stay
    unwritten."""
    out = tmp_path / "out"
    with pytest.raises(SceneError) as info:
        snaprs.run_scene(write(tmp_path, text), out=out)
    assert not out.exists()
    return info.value


def line(text: str, needle: str) -> int:
    """The 1-based line of the first occurrence of ``needle``."""
    return text[: text.index(needle)].count("\n") + 1


def test_the_good_scene_validates() -> None:
    s = snaprs.scenes.load({"units": "dimensionless", "effects": [], "ends": {
        "segments": [{"t": 0, "d": 0.5, "theta_A": 0, "theta_S": 0}, {"t": 1, "theta_S": 1}]}})
    assert s.engine == "quasi-static" and s.d == (0.5, 0.5) and s.theta_l == (0.0, 1.0)
    assert s.theta_0 == (0.0, -1.0) and s.p == 0 and s.frame == "AS"


def test_an_unknown_key_is_named_with_a_did_you_mean_and_its_line(tmp_path: Path) -> None:
    text = GOOD.replace("[ends]", "[strip]\nlenght = 1.0\n\n[ends]")
    e = fails(tmp_path, text)
    assert e.key == "strip.lenght" and "did you mean 'length'" in str(e)
    assert e.line == line(text, "lenght") and f"scene.toml:{e.line}:" in str(e)
    assert isinstance(e, ValueError) and isinstance(e, SnaprsError)


def test_an_unknown_key_in_a_keyframe(tmp_path: Path) -> None:
    text = GOOD.replace('{t = 1.0, theta_S = "pi/2"}', '{t = 1.0, theta_s = "pi/2"}')
    e = fails(tmp_path, text)
    assert e.key == "ends.segments[1].theta_s" and "did you mean 'theta_S'" in str(e)
    assert e.line == line(text, "theta_s")


def test_a_key_of_the_other_frame(tmp_path: Path) -> None:
    text = GOOD.replace('{t = 1.0, theta_S = "pi/2"}', '{t = 1.0, theta_0 = 0.3}')
    e = fails(tmp_path, text)
    assert e.key == "ends.segments[1].theta_0" and 'frame "AS"' in str(e)


def test_an_effect_that_needs_a_missing_property(tmp_path: Path) -> None:
    text = GOOD.replace("effects = []", 'effects = ["inertia", "extensibility"]')
    e = fails(tmp_path, text)
    assert e.key == "strip.axial_stiffness" and "'extensibility' needs it" in str(e)
    assert e.line == line(text, "effects")
    text = GOOD.replace("effects = []", 'effects = ["inertia", "damping"]')
    e = fails(tmp_path, text)
    assert e.key == "damping" and "needs the table [damping]" in str(e)
    text = GOOD.replace("effects = []", 'effects = ["inertia", "gravity"]')
    assert fails(tmp_path, text).key == "strip.weight_per_length"
    text = GOOD.replace("effects = []", 'effects = ["inertia", "self_contact"]')
    assert fails(tmp_path, text).key == "strip.thickness"


def test_inertia_in_a_dimensional_scene_needs_the_mass_per_length(tmp_path: Path) -> None:
    text = GOOD.replace('units = "dimensionless"', "").replace("effects = []", (
        'effects = ["inertia"]\n[units]\nlength = "mm"\nforce = "N"\ntime = "s"\n'
        "[strip]\nlength = 200.0\nbending_stiffness = 4.5"))
    text = text.replace("d = 0.4", "d = 80.0")
    e = fails(tmp_path, text)
    assert e.key == "strip.mass_per_length" and "'inertia' needs it" in str(e)


def test_effects_beyond_the_quasi_static_elastica_need_inertia(tmp_path: Path) -> None:
    e = fails(tmp_path, GOOD.replace("effects = []", 'effects = ["damping"]'))
    assert e.key == "effects" and "needs 'inertia'" in str(e)
    e = fails(tmp_path, GOOD.replace("effects = []", 'effects = ["intertia"]'))
    assert e.key == "effects[0]" and "did you mean 'inertia'" in str(e)


def test_a_path_leaving_0_le_d_le_l(tmp_path: Path) -> None:
    text = GOOD.replace('{t = 1.0, theta_S = "pi/2"}', '{t = 1.0, d = 1.2}')
    e = fails(tmp_path, text)
    assert e.key == "ends.segments[1].d" and "0 <= d <= l" in str(e)
    assert e.line == line(text, "d = 1.2")
    text = GOOD.replace('{t = 1.0, theta_S = "pi/2"}', '{t = 1.0, d = -0.1}')
    assert fails(tmp_path, text).key == "ends.segments[1].d"
    # the buckled start needs 0 < d < l
    assert fails(tmp_path, GOOD.replace("d = 0.4", "d = 1.0")).key == "ends.segments[0].d"


def test_times_must_increase(tmp_path: Path) -> None:
    e = fails(tmp_path, GOOD.replace("t = 1.0", "t = 0.0"))
    assert e.key == "ends.segments[1].t" and "does not increase" in str(e)


def test_inconsistent_units(tmp_path: Path) -> None:
    # a dimensional value in a dimensionless scene
    text = GOOD.replace("[ends]", "[strip]\nlength = 200.0\n\n[ends]")
    e = fails(tmp_path, text)
    assert e.key == "strip.length" and "inconsistent units" in str(e)
    assert e.line == line(text, "length = 200")
    # a unit in a dimensionless scene
    text = GOOD.replace('units = "dimensionless"',
                        '[units]\nsystem = "dimensionless"\nlength = "mm"\n')
    text = text.replace("effects = []\n", "").replace('name = "small"', 'name = "small"\n'
                                                       "effects = []")
    assert fails(tmp_path, text).key == "units.length"
    # a dimensional scene without the unit of force, an unknown unit, a mass without time
    dim = GOOD.replace('units = "dimensionless"\n', "").replace("[ends]", (
        '[units]\nlength = "mm"\n\n[strip]\nlength = 200.0\nbending_stiffness = 4.5\n\n'
        "[ends]")).replace("d = 0.4", "d = 80.0")
    assert fails(tmp_path, dim).key == "units.force"
    e = fails(tmp_path, dim.replace('length = "mm"', 'length = "mmm"\nforce = "N"'))
    assert e.key == "units.length" and "did you mean 'mm'" in str(e)
    e = fails(tmp_path, dim.replace('length = "mm"', 'length = "mm"\nforce = "N"').replace(
        "bending_stiffness = 4.5", "bending_stiffness = 4.5\nmass_per_length = 1e-3"))
    assert e.key == "strip.mass_per_length" and "inconsistent units" in str(e)
    e = fails(tmp_path, dim.replace('length = "mm"', 'length = "mm"\nforce = "N"\nmass = "g"')
              .replace("bending_stiffness = 4.5",
                       "bending_stiffness = 4.5\nmass_per_length = 1e-3"))
    assert e.key == "units.time" and "inconsistent units" in str(e)
    assert fails(tmp_path, GOOD.replace('units = "dimensionless"', 'units = "SI"')).key == "units"
    assert fails(tmp_path, GOOD.replace('units = "dimensionless"\n', "")).key == "units"


def test_wrong_types(tmp_path: Path) -> None:
    e = fails(tmp_path, GOOD.replace("p = 0", "p = 2"))
    assert e.key == "ends.p" and e.line == line(GOOD, "p = 0")
    e = fails(tmp_path, GOOD.replace("effects = []", 'effects = "inertia"'))
    assert e.key == "effects" and "list of strings" in str(e)
    e = fails(tmp_path, GOOD + '\n[discretisation]\nelements = "100"\n')
    assert e.key == "discretisation.elements"
    e = fails(tmp_path, GOOD.replace('theta_S = "pi/2"', 'theta_S = "half pi"'))
    assert e.key == "ends.segments[1].theta_S" and "not an angle" in str(e)
    e = fails(tmp_path, GOOD.replace('"theta_S", "M_l"', '"theta_S", "M_1"'))
    assert e.key == "outputs.curves" and "did you mean 'M_l'" in str(e)
    e = fails(tmp_path, GOOD.replace('"theta_S", "M_l"', '"theta_S", "kinetic"'))
    assert e.key == "outputs.curves" and "needs the effect 'inertia'" in str(e)
    e = fails(tmp_path, GOOD.replace("events = true", 'events = "../events.json"'))
    assert e.key == "outputs.events"


def test_toml_that_does_not_parse(tmp_path: Path) -> None:
    text = GOOD.replace("p = 0", "p = = 0")
    e = fails(tmp_path, text)
    assert e.line == line(text, "p = = 0") and "not valid TOML" in str(e)


def test_a_dict_fails_alike_without_a_line() -> None:
    scene: dict[str, Any] = {"units": "dimensionless", "effects": [], "ends": {
        "segments": [{"t": 0, "d": 0.5, "theta_A": 0, "theta_S": 0}, {"t": 1, "d": 2.0}]}}
    with pytest.raises(SceneError) as info:
        snaprs.run_scene(scene)
    assert info.value.key == "ends.segments[1].d" and info.value.line is None
    bad = copy.deepcopy(scene)
    bad["ends"]["segmnts"] = bad["ends"].pop("segments")
    with pytest.raises(SceneError, match="did you mean 'segments'"):
        snaprs.run_scene(bad)


def test_scene_error_pickles() -> None:
    e = SceneError("bad", key="a.b", line=3, source="x.toml")
    f = pickle.loads(pickle.dumps(e))
    assert (f.key, f.line, f.source, str(f)) == ("a.b", 3, "x.toml", str(e))


def test_unused_keys_are_listed() -> None:
    with pytest.warns(snaprs.SceneWarning) as rec:
        s = load({"units": "dimensionless", "effects": [], "strip": {"axial_stiffness": 1e6},
                  "damping": {"mass": 0.1, "stiffness": 0.1}, "ends": {"segments": [
                      {"t": 0, "d": 0.5, "theta_A": 0, "theta_S": 0}, {"t": 1, "theta_S": 1}]}})
    assert s.ignored == ("strip.axial_stiffness", "damping")
    assert len(rec) == 1


def test_axial_stiffness_without_extensibility_warns(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    """A dynamic scene that gives ``axial_stiffness`` but does not name ``extensibility``:
    one SceneWarning naming the key and what happens (the rod stays inextensible), the key
    in ``Scene.ignored``, the rod given no EA; ``snaprs run`` prints it once to stderr. The
    shipped scenes give no unused key (tests/test_scenes_shipped.py)."""
    raw = {"units": "dimensionless", "effects": ["inertia", "damping"],
           "strip": {"axial_stiffness": 1e6},
           "damping": {"mass": 8.25e-3, "stiffness": 6.06e-3},
           "discretisation": {"elements": 8},
           "ends": {"segments": [{"t": 0, "d": 0.5, "theta_A": 0, "theta_S": 0},
                                 {"t": 0.05, "theta_S": 0.01}]}}
    with pytest.warns(snaprs.SceneWarning, match=r"strip\.axial_stiffness \(only with the "
                      r"effect 'extensibility'.*inextensible\)") as rec:
        s = load(raw)
    assert len(rec) == 1 and s.ignored == ("strip.axial_stiffness",)
    assert s.axial_stiffness is None
    raw["effects"].append("extensibility")
    assert load(raw).axial_stiffness == 1e6  # no warning (warnings are errors here)
    raw["effects"].remove("extensibility")
    f = tmp_path / "ea.toml"
    f.write_text(textwrap.dedent("""\
        units = "dimensionless"
        effects = ["inertia", "damping"]
        [strip]
        axial_stiffness = 1e6
        [damping]
        mass = 8.25e-3
        stiffness = 6.06e-3
        [discretisation]
        elements = 8
        [ends]
        segments = [{t = 0.0, d = 0.5, theta_A = 0.0, theta_S = 0.0},
                    {t = 0.05, theta_S = 0.01}]
        """), encoding="utf-8")
    from snaprs.cli import main

    assert main(["run", str(f)]) == 0
    err = capsys.readouterr().err
    assert err.count("warning:") == 1 and "strip.axial_stiffness" in err
    assert "inextensible" in err


def test_line_of_finds_keys_tables_and_inline_items() -> None:
    text = textwrap.dedent("""\
        a = 1
        [ends]
        # segments = [ a comment ]
        segments = [
          {t = 0.0, d = "x,]}", theta_A = 0.0},  # a comment with { and ]
          {t = 1.0,
           d = 0.5},
        ]
        [[outputs.figures]]
        file = "a.png"
        [[outputs.figures]]
        file = "b.png"
        """)
    assert line_of(text, ("a",)) == 1
    assert line_of(text, ("ends",)) == 2
    assert line_of(text, ("ends", "segments")) == 4
    assert line_of(text, ("ends", "segments", 0, "theta_A")) == 5
    assert line_of(text, ("ends", "segments", 1)) == 6
    assert line_of(text, ("ends", "segments", 1, "d")) == 7
    assert line_of(text, ("outputs", "figures", 1, "file")) == 12
    assert line_of(text, ("ends", "missing")) == 2
    assert line_of(text, ("nothing",)) is None


def test_angles_with_pi() -> None:
    assert angle_value("0.16pi") == 0.16 * math.pi
    assert angle_value("pi/8") == math.pi / 8 and angle_value("-3*pi/4") == -3 * math.pi / 4
    assert angle_value("0.5") == 0.5
    with pytest.raises(ValueError):
        angle_value("pie")


def test_units_scales_and_time() -> None:
    """The film strip of Exp. A/B: l = 200 mm, B = 4.5 N mm^2, rho = 1.668e-3 g/mm, so
    T = sqrt(rho l^4 / B) = sqrt(1.668e-3 kg/m 0.2^4 m^4 / 4.5e-6 N m^2) = 0.7701 s."""
    u = Units(False, (("length", "mm"), ("force", "N"), ("mass", "g"), ("time", "s")), "deg",
              200.0, 4.5, 1.668e-3)
    t = math.sqrt(1.668e-3 * 0.2**4 / 4.5e-6)
    assert u.T == pytest.approx(t, rel=1e-14) and abs(t - 0.7701) < 1e-4
    assert u.scale("moment") == pytest.approx(4.5 / 200.0, rel=1e-14)  # B/l in N mm
    assert u.scale("force") == pytest.approx(4.5 / 200.0**2, rel=1e-14)  # B/l^2 in N
    assert u.scale("force_per_length") == pytest.approx(4.5 / 200.0**3, rel=1e-14)
    assert u.scale("rate") == pytest.approx(1.0 / t, rel=1e-14)
    assert u.scale("mass_per_length") == pytest.approx(1.668e-3, rel=1e-14)
    for kind in ("length", "moment", "time", "rate", "force", "energy"):
        assert u.to_core(u.from_core(0.37, kind), kind) == pytest.approx(0.37, rel=1e-15)
    assert u.angle_to_core(180.0) == pytest.approx(math.pi, rel=1e-15)
    # mass derived from force, time and length: N s^2 / mm = 1000 kg, so the mass per
    # length 1.668e-3 kg/m is 1.668e-9 N s^2 / mm^2
    v = Units(False, (("length", "mm"), ("force", "N"), ("time", "s")), "rad", 200.0, 4.5,
              1.668e-9)
    assert v.T == pytest.approx(t, rel=1e-12)
    # without a mass per length, time keeps its scale (a time-like parameter)
    w = Units(False, (("length", "mm"), ("force", "N")), "rad", 200.0, 4.5, None)
    assert w.T is None and w.scale("time") == 1.0
