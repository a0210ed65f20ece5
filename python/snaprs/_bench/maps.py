"""``maps``: the map of the stable states per resolution and thread count, its boundaries
against a finer grid, and the adaptive scheme against enumerating every point."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from snaprs._bench.common import cell, machine

__all__ = ["bench_maps", "print_maps"]


def bench_maps(resolutions: Sequence[int] = (64, 128, 256, 512), d: float = 0.6,
               threads: Sequence[int] = (1, 2), finer_up_to: int = 256,
               exact_up_to: int = 128) -> dict[str, Any]:
    """Time of the ``|theta_A| - |theta_S|`` map on ``[0, pi]^2`` at ``d`` per resolution and
    thread count; its region boundaries against the map on a 2x finer grid (``2n - 1``
    points per axis, so every point of the coarse grid is one of the fine grid); and the
    adaptive scheme against enumerating every point (``coarse=1``)."""
    from snaprs.maps import WARM, stable_map

    rows: list[dict[str, Any]] = []
    for n in resolutions:
        row: dict[str, Any] = {"resolution": n}
        m = None
        for t in threads:
            m = stable_map(d, shape=(n, n), threads=t, progress=False)
            row[f"seconds_{t}t"] = m.seconds
        assert m is not None
        row["warm_fraction"] = float(((m.status & WARM) != 0).mean())
        row["regions"] = m.regions()
        if n <= finer_up_to:
            fine = stable_map(d, shape=(2 * n - 1, 2 * n - 1), threads=max(threads),
                              progress=False)
            shared = fine.labels[::2, ::2]
            row["shared_points_differing"] = int((shared != m.labels).sum())
            # area of each region (fraction of the square) on both grids: what the boundary
            # error costs at this resolution
            a_coarse, a_fine = m.regions(), fine.regions()
            keys = set(a_coarse) | set(a_fine)
            row["area_error"] = 0.5 * sum(abs(a_coarse.get(k, 0) / m.count.size
                                              - a_fine.get(k, 0) / fine.count.size)
                                          for k in keys)
            row["boundary_points"] = int(_boundary(m.labels).sum())
        if n <= exact_up_to:
            exact = stable_map(d, shape=(n, n), threads=max(threads), coarse=1,
                               progress=False)
            row["seconds_every_point"] = exact.seconds
            row["differ_from_every_point"] = int((exact.labels != m.labels).sum())
            ok = np.isfinite(exact.energy)
            row["energy_max_diff"] = float(np.max(np.abs(exact.energy[ok] - m.energy[ok]),
                                                  initial=0.0))
        rows.append(row)
    return {"d": d, "rows": rows}


def _boundary(labels: np.ndarray) -> np.ndarray:
    """Points with a neighbour of another label."""
    b = np.zeros(labels.shape, dtype=bool)
    b[1:, :] |= labels[1:, :] != labels[:-1, :]
    b[:-1, :] |= labels[1:, :] != labels[:-1, :]
    b[:, 1:] |= labels[:, 1:] != labels[:, :-1]
    b[:, :-1] |= labels[:, 1:] != labels[:, :-1]
    return b


def print_maps(r: dict[str, Any]) -> None:
    print(f"stable_map, |theta_A|-|theta_S| on [0, pi]^2, d = {r['d']}, coarse = 16; "
          f"{machine()}")
    print(f"{'res':>5} {'s 1 thr':>8} {'s 2 thr':>8} {'warm':>6} {'bdry pts':>9} "
          f"{'area err':>9} {'shared diff':>12} {'s every pt':>11} {'diff':>5}")
    for w in r["rows"]:
        print(f"{w['resolution']:>5} {cell(w, 'seconds_1t', '8.2f')} "
              f"{cell(w, 'seconds_2t', '8.2f')} {cell(w, 'warm_fraction', '6.3f')} "
              f"{cell(w, 'boundary_points', '9d')} {cell(w, 'area_error', '9.2e')} "
              f"{cell(w, 'shared_points_differing', '12d')} "
              f"{cell(w, 'seconds_every_point', '11.2f')} "
              f"{cell(w, 'differ_from_every_point', '5d')}")
    for w in r["rows"]:
        print(f"regions at {w['resolution']}: {w['regions']}")
