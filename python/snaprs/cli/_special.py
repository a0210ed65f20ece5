"""``snaprs special``: the elliptic functions at a few moduli, with identity residuals.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import Any

from snaprs.cli._common import fmt, jsonable

__all__ = ["run"]


def _special_rows(moduli: Sequence[float], u: float) -> list[dict[str, Any]]:
    from snaprs import special as sp
    from snaprs.errors import DomainError

    rows: list[dict[str, Any]] = []
    for k in moduli:
        if not math.isfinite(k):
            raise DomainError(f"--k: modulus k={k} must be finite")
        row: dict[str, Any] = {"k": k}
        if abs(k) <= 1.0:
            row["K"] = sp.ellipk(k=k)
            row["E"] = sp.ellipe(k=k)
            phi = math.pi / 3
        else:
            row["K"] = row["E"] = None
            phi = 0.5 * math.asin(1.0 / abs(k))
        row["phi"] = phi
        row["F(phi)"] = sp.ellipf(phi, k=k)
        row["E(phi)"] = sp.ellipeinc(phi, k=k)
        sn, cn, dn, am = sp.ellipj(u, k=k)
        row.update({"u": u, "sn": sn, "cn": cn, "dn": dn, "am": am})
        row["eps"] = sp.jacobi_epsilon(u, k=k)
        # identities: sn^2 + cn^2 = 1, dn^2 + k^2 sn^2 = 1
        row["res_sn_cn"] = sn * sn + cn * cn - 1.0
        row["res_dn_sn"] = dn * dn + k * k * sn * sn - 1.0
        rows.append(row)
    return rows


def run(args: argparse.Namespace) -> int:
    rows = _special_rows(args.k, args.u)
    figure = None
    if args.plot:
        from snaprs.plotting import plot_special

        figure = plot_special(args.plot)
    if args.json:
        doc = {"command": "special", "rows": rows, "figure": figure}
        print(json.dumps(jsonable(doc), allow_nan=False))
        return 0
    cols = ["k", "K", "E", "F(phi)", "E(phi)", "sn", "cn", "dn", "am", "eps", "res_sn_cn"]
    print(
        f"Elliptic functions, modulus k (u = {args.u:g}; phi = pi/3, or arcsin(1/k)/2 for k > 1)"
    )
    print("  ".join(f"{c:>22}" for c in cols))
    for r in rows:
        print("  ".join(f"{fmt(r[c]):>22}" for c in cols))
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0
