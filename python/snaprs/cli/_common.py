"""What the subcommands share: equilibria as JSON objects, strict JSON, table cells."""

from __future__ import annotations

import math
from typing import Any

__all__ = ["fmt", "jsonable", "state"]


def state(e: Any) -> dict[str, Any] | None:
    """An equilibrium as a JSON object."""
    if e is None:
        return None
    return {"family": e.family, "m": e.m, "p": e.p, "beta": e.beta, "eta": e.eta, "xi": e.xi,
            "energy": e.energy, "M_0": e.M_0, "M_l": e.M_l, "R_x": e.R_x, "R_y": e.R_y,
            "d": e.d, "theta_0": e.theta_0, "theta_l": e.theta_l}


def fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.16g}"
    return str(v)


def jsonable(v: Any) -> Any:
    """Strict JSON: non-finite floats become the strings "inf", "-inf", "nan"."""
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    if isinstance(v, dict):
        return {k: jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [jsonable(x) for x in v]
    return v
