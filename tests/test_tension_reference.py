"""The reactions of strips pulled nearly straight (``d -> l``, high tension) against the
50-digit table of ``tests/data/generate_tension_reference.py``: the resultant is within
``1e-7 .. 1e-14`` of ``beta = pi`` and ``gamma l`` from 800 to 4e5 (issue 15), where
``R_y = (gamma l)^2 sin(beta)`` (eqn ``eptSP``) from the rounded ``beta`` loses
``(gamma l)^2`` ulps of ``pi``."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import snaprs

TABLE = Path(__file__).with_name("data") / "tension_reference.tsv"
EPS = 2.0**-52


def _rows() -> list[dict[str, float]]:
    lines = TABLE.read_text().splitlines()
    names = lines[0].lstrip("# ").split("\t")
    return [dict(zip(names, map(float, line.split("\t")), strict=True)) for line in lines[1:]]


ROWS = _rows()


def _state(row: dict[str, float]) -> snaprs.Equilibrium:
    eqs = [e for e in snaprs.equilibria(row["d"], row["theta_0"], row["theta_l"])
           if (e.m, e.p) == (row["m"], row["p"])
           and abs(e.gamma_l - row["gamma_l"]) < 1e-9 * row["gamma_l"]]
    assert len(eqs) == 1, row
    return eqs[0]


def test_the_table_spans_the_hard_region() -> None:
    assert len(ROWS) >= 20
    deltas = [abs(r["beta_minus_pi"]) for r in ROWS]
    loads = [r["gamma_l"] for r in ROWS]
    assert min(deltas) < 1e-13 and max(deltas) > 1e-6
    assert min(loads) < 1e3 and max(loads) > 1e5


def _id(r: dict[str, float]) -> str:
    return f"d{r['d']}-dt{r['theta_l'] - r['theta_0']:.0e}-p{r['p']:.0f}"


@pytest.mark.parametrize("row", ROWS, ids=_id)
def test_reactions_next_to_beta_pi(row: dict[str, float]) -> None:
    e = _state(row)
    # what the data can give: the end moments are ~gamma l, known to their rounding, and
    # d R_y = M_l - M_0 (the inputs' own rounding moves R_y by about as much)
    scale = (abs(row["M_0"]) + abs(row["M_l"])) / row["d"]
    assert abs(e.R_y - row["R_y"]) <= 16 * EPS * scale, (e.R_y, row["R_y"])
    assert math.copysign(1.0, e.R_y) == math.copysign(1.0, row["R_y"])
    for name in ("M_0", "M_l"):
        assert abs(getattr(e, name) - row[name]) <= 256 * EPS * scale, name
    assert abs(e.gamma_l - row["gamma_l"]) <= 1e-13 * row["gamma_l"]
    r_x = -row["gamma_l"] ** 2 * math.cos(row["beta_minus_pi"])
    assert abs(e.R_x - r_x) <= 1e-13 * abs(r_x)
