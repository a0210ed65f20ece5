"""Regenerates the paper's three maps of stable states (Sect. 4) into docs/figures/:

- Fig. fig_map06inclined (left): d = 0.6 in the theta_0 - theta_l plane, with the
  theta_A, theta_S axes inclined at pi/4;
- Fig. fig_map06abs: d = 0.3 (left) and d = 0.6 (right) in the |theta_A| - |theta_S| plane,
  each region labelled with the inflection numbers of its stable states.

Run: ``python scripts/figures_maps.py [--res N]`` (about a minute at the default 256).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import snaprs
from snaprs.plotting import save_stable_map

OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--res", type=int, default=256)
    a = p.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    jobs = [
        ("map_d0.6_theta0_thetal.png", 0.6, "theta0-thetal",
         (-2 * math.pi, 2 * math.pi, -2 * math.pi, 2 * math.pi)),
        ("map_d0.3_abs.png", 0.3, "thetaA-thetaS", (0.0, math.pi, 0.0, math.pi)),
        ("map_d0.6_abs.png", 0.6, "thetaA-thetaS", (0.0, math.pi, 0.0, math.pi)),
    ]
    for name, d, plane, extent in jobs:
        m = snaprs.stable_map(d, plane=plane, extent=extent, shape=(a.res, a.res))
        save_stable_map(m, OUT / name,
                        title=f"stable equilibria, d = {d:g} l ({a.res} x {a.res})")
        print(f"{name}: {m.seconds:.1f} s, regions {m.regions()}")


if __name__ == "__main__":
    main()
