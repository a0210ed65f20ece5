"""The benchmarks' command line, ``python -m snaprs.bench WHAT`` (or ``python -m
snaprs._bench WHAT``): one stage per module of :mod:`snaprs._bench`, imported when chosen."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import Any

__all__ = ["main"]

STAGES = ("special", "import", "equilibria", "stability", "maps", "paths", "surfaces", "scenes")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m snaprs.bench",
        description="Benchmarks: python -m snaprs.bench "
                    "special|import|equilibria|stability|maps|paths|surfaces|scenes (figures, no "
                    "assertions).")
    p.add_argument("what", choices=STAGES)
    p.add_argument("--res", type=int, nargs="+", default=[64, 128, 256, 512],
                   help="maps: resolutions")
    p.add_argument("--n", type=int, default=1_000_000, help="points per function")
    p.add_argument("--ref", type=int, default=1000, help="points checked against mpmath")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--repeat", type=int, default=7, help="import: runs per figure (median)")
    p.add_argument("--json", action="store_true")
    return p


def main(argv: list[str] | None = None) -> int:
    a = _parser().parse_args(argv)
    from snaprs._bench.common import machine, print_yardstick, yardstick_ns

    yardstick_ns()  # timed first, on the same machine and in the same run as the figures

    if a.what == "special":
        from snaprs._bench.special import bench_special, print_special

        rows = bench_special(a.n, a.ref, a.threads)
        if a.json:
            print(json.dumps({"machine": machine(), "yardstick_ns": yardstick_ns(),
                              "rows": rows}))
        else:
            print_special(rows, a.threads)
            print_yardstick(rows)
        return 0
    if a.what == "import":
        from snaprs._bench.startup import bench_import, print_import

        res = bench_import(a.repeat)
        if a.json:
            print(json.dumps({"machine": machine(), "yardstick_ns": yardstick_ns(), **res}))
        else:
            print_import(res, a.repeat)
            print_yardstick(res)
        return 0
    r: dict[str, Any]
    show: Callable[[dict[str, Any]], None]
    if a.what == "equilibria":
        from snaprs._bench.equilibria import bench_equilibria, print_equilibria

        r, show = bench_equilibria(threads=max(a.threads, 2)), print_equilibria
    elif a.what == "stability":
        from snaprs._bench.stability import bench_stability, print_stability

        r, show = bench_stability(), print_stability
    elif a.what == "maps":
        from snaprs._bench.maps import bench_maps, print_maps

        r, show = bench_maps(a.res), print_maps
    elif a.what == "surfaces":
        from snaprs._bench.surfaces import bench_surfaces, print_surfaces

        r, show = bench_surfaces(), print_surfaces
    elif a.what == "scenes":
        from snaprs._bench.scenes import bench_scenes, print_scenes

        r, show = bench_scenes(), print_scenes
    else:
        from snaprs._bench.paths import bench_paths, print_paths

        r, show = bench_paths(threads=a.threads if a.threads > 1 else 2), print_paths
    if a.json:
        print(json.dumps({"machine": machine(), "yardstick_ns": yardstick_ns(), **r}))
    else:
        show(r)
        print_yardstick(r)
    return 0
