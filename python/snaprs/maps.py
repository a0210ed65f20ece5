"""Maps of the stable equilibria over a plane of end rotations (paper Sect. 4, Figs.
``fig_map06inclined`` and ``fig_map06abs``).

At a fixed end distance ``d`` a map holds, at every point of a grid of end rotations in the
``theta_0 - theta_l`` plane or the ``theta_A - theta_S`` plane (eqn thetasymeasym:
``theta_A = (theta_0 + theta_l)/2``, ``theta_S = (theta_l - theta_0)/2``), the number of
stable equilibria and each one's ``(m, p)``, energy and end moments; regions are told apart
by these (``I(1)``, ``II(2,2)``, ``III(0,1,2)``: the count in roman numerals and the inflection
numbers ``m`` of the stable states). The grey lines where a stable state's ``m`` changes
(null moment at one end, the clamped-hinged strip) are traced from that condition directly
(:func:`grey_lines`), not read off the grid.

How a map is computed (``rust/maps``): the grid is cut into cells of ``coarse x coarse``
points. A cell's corners are enumerated afresh (every equilibrium, each judged); where the
four corners hold the same stable states (the first corner's continue one to one onto the
others', also across a grey line where their ``m`` changes), the other points of the cell
continue the nearest corner's stable states by Newton and judge them again (status
``WARM``), falling back to a fresh enumeration wherever that fails; where the corners differ
the cell is halved, down to single points. Each point's result depends only on the point
and its cell, so the map is bitwise the same for any tiling, thread count or executor.
What continuation could miss is a stable state that exists at none of a cell's four corners
(a region narrower than a cell with its boundary crossing no corner); ``coarse=1``
enumerates every point.
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import json
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from snaprs import _core
from snaprs.errors import DomainError

__all__ = [
    "CRITICAL",
    "MISSED",
    "PLANES",
    "UNRESOLVED",
    "WARM",
    "GreyLine",
    "StableMap",
    "grey_lines",
    "region_label",
    "stable_map",
]

#: status flag: the point's states were continued from a neighbour, not enumerated afresh
WARM = 1
#: status flag: a stable state rests on the critical case (a root of det A at zeta = 1)
CRITICAL = 2
#: status flag: an equilibrium could not be judged (beyond the graded grid); the count may be low
UNRESOLVED = 4

#: status flag: no stable state found at 0 < d < l, where one must exist, with every
#: equilibrium judged (not UNRESOLVED): a missed root or a wrong verdict (still seen at
#: theta_A = theta_S = pi for d = 0.9, 0.95: the loop found there is left critical)
MISSED = 8

#: the planes a map can span, with the names of their first and second axes
PLANES: dict[str, tuple[str, str]] = {
    "theta0-thetal": ("theta_0", "theta_l"),
    "thetaA-thetaS": ("theta_A", "theta_S"),
}

_ROMAN = ["0", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"]

_STATE_FIELDS = ("m", "p", "inflectional", "energy", "beta", "modulus", "M_0", "M_l")


def region_label(ms: Iterable[int]) -> str:
    """The paper's label of a region from the inflection numbers of its stable states: the
    count in roman numerals and the ``m`` sorted, ``I(2)``, ``II(2,2)``, ``III(0,1,2)``;
    ``0`` for none."""
    ms = sorted(int(m) for m in ms)
    n = len(ms)
    roman = _ROMAN[n] if n < len(_ROMAN) else str(n)
    if n == 0:
        return roman
    return f"{roman}({','.join(str(m) for m in ms)})"


@dataclass(frozen=True)
class GreyLine:
    """A grey line: equilibria with null moment at the end ``end`` (0: ``s = 0``, 1:
    ``s = l``), of inflection number ``m`` and curvature sign ``p``, in the map's plane
    (``a``, ``b``: first and second axis, radians); ``stable`` says where the state on it is
    stable (the paper draws those parts)."""

    m: int
    p: int
    end: int
    a: np.ndarray
    b: np.ndarray
    energy: np.ndarray
    stable: np.ndarray


@dataclass(frozen=True, eq=False)
class StableMap:
    """The stable equilibria over a grid of end rotations at end distance ``d``.

    Attributes:
        d: end distance (units of ``l``).
        plane: ``"theta0-thetal"`` or ``"thetaA-thetaS"``.
        a, b: the first and second axis (radians; also as ``theta_0``/``theta_l`` or
            ``theta_A``/``theta_S`` after the plane).
        count: ``[i, j]`` the number of stable states at ``(a[i], b[j])``.
        m, p: ``[i, j, k]`` inflection number and curvature sign at ``s = 0`` of the k-th
            stable state (``-1`` past ``count``), states sorted by family and energy.
        inflectional: ``[i, j, k]`` 1 for the inflectional family, 0 for the other.
        energy: ``[i, j, k]`` its energy (eqn energyexplicit, ``B/l``; NaN past ``count``).
        beta, modulus: its resultant inclination and ``eta`` or ``xi``.
        M_0, M_l: its end moments (``B/l``).
        status: ``[i, j]`` flags :data:`WARM`, :data:`CRITICAL`, :data:`UNRESOLVED`,
            :data:`MISSED`.
        m_max, coarse, resolution: how it was computed; seconds: wall time.
    """

    d: float
    plane: str
    a: np.ndarray
    b: np.ndarray
    count: np.ndarray
    m: np.ndarray
    p: np.ndarray
    inflectional: np.ndarray
    energy: np.ndarray
    beta: np.ndarray
    modulus: np.ndarray
    M_0: np.ndarray
    M_l: np.ndarray
    status: np.ndarray
    m_max: int = 2
    coarse: int = 16
    resolution: tuple[int, int] = (24, 24)
    seconds: float = field(default=0.0, compare=False)

    def _axis(self, name: str) -> np.ndarray:
        first, second = PLANES[self.plane]
        if name == first:
            return self.a
        if name == second:
            return self.b
        raise AttributeError(f"StableMap in the {self.plane} plane has no axis {name!r}")

    @property
    def theta_A(self) -> np.ndarray:
        """The ``theta_A`` axis (``thetaA-thetaS`` plane), radians."""
        return self._axis("theta_A")

    @property
    def theta_S(self) -> np.ndarray:
        """The ``theta_S`` axis (``thetaA-thetaS`` plane), radians."""
        return self._axis("theta_S")

    @property
    def theta_0(self) -> np.ndarray:
        """The ``theta_0`` axis (``theta0-thetal`` plane), radians."""
        return self._axis("theta_0")

    @property
    def theta_l(self) -> np.ndarray:
        """The ``theta_l`` axis (``theta0-thetal`` plane), radians."""
        return self._axis("theta_l")

    @property
    def axis_names(self) -> tuple[str, str]:
        """Names of the first and second axis."""
        return PLANES[self.plane]

    @property
    def labels(self) -> np.ndarray:
        """``[i, j]`` the region label of each point (:func:`region_label`)."""
        out = np.empty(self.count.shape, dtype=object)
        for i in range(self.count.shape[0]):
            for j in range(self.count.shape[1]):
                out[i, j] = region_label(self.m[i, j, : self.count[i, j]])
        return out

    def regions(self) -> dict[str, int]:
        """Each region label and how many points carry it."""
        labels, counts = np.unique(self.labels.astype(str), return_counts=True)
        return {str(k): int(v) for k, v in zip(labels, counts, strict=True)}

    def grey_lines(self, *, stable_only: bool = True) -> list[GreyLine]:
        """The grey lines of this map's ``d`` in its plane and extent (:func:`grey_lines`)."""
        ext = (float(self.a.min()), float(self.a.max()), float(self.b.min()), float(self.b.max()))
        return grey_lines(self.d, plane=self.plane, extent=ext, m_max=self.m_max,
                          stable_only=stable_only)

    def to_dict(self) -> dict[str, Any]:
        """The counts and labels as plain Python data (what ``snaprs map --json`` prints)."""
        first, second = self.axis_names
        return {
            "d": self.d,
            "plane": self.plane,
            first: self.a.tolist(),
            second: self.b.tolist(),
            "count": self.count.tolist(),
            "labels": self.labels.astype(str).tolist(),
            "regions": self.regions(),
            "status": self.status.tolist(),
            "m_max": self.m_max,
            "coarse": self.coarse,
            "seconds": self.seconds,
        }

    def to_json(self, path: str) -> None:
        """Writes :meth:`to_dict` as JSON."""
        with open(path, "w") as f:
            json.dump(self.to_dict(), f)

    def to_npz(self, path: str) -> None:
        """Writes every array (and ``d``, ``plane``, ``m_max``, ``coarse``, ``resolution``)
        to a compressed ``.npz``; :meth:`from_npz` reads it back."""
        first, second = self.axis_names
        np.savez_compressed(
            path,
            d=self.d, plane=self.plane, m_max=self.m_max, coarse=self.coarse,
            resolution=np.asarray(self.resolution), a=self.a, b=self.b,
            axis_names=np.asarray([first, second]), count=self.count, status=self.status,
            **{k: getattr(self, k) for k in _STATE_FIELDS},
        )

    @classmethod
    def from_npz(cls, path: str) -> StableMap:
        """A map written by :meth:`to_npz`."""
        with np.load(path, allow_pickle=False) as z:
            return cls(
                d=float(z["d"]), plane=str(z["plane"]), a=z["a"], b=z["b"], count=z["count"],
                status=z["status"], m_max=int(z["m_max"]), coarse=int(z["coarse"]),
                resolution=(int(z["resolution"][0]), int(z["resolution"][1])),
                **{k: z[k] for k in _STATE_FIELDS},
            )

    def to_csv(self, path: str) -> None:
        """One row per point: both axes, the count, the label, the status and each stable
        state's ``m``, ``p`` and energy."""
        first, second = self.axis_names
        k = self.m.shape[2]
        header = [first, second, "count", "label", "status"]
        for s in range(k):
            header += [f"m{s}", f"p{s}", f"energy{s}"]
        labels = self.labels
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            for i in range(len(self.a)):
                for j in range(len(self.b)):
                    row: list[Any] = [repr(float(self.a[i])), repr(float(self.b[j])),
                                      int(self.count[i, j]), labels[i, j],
                                      int(self.status[i, j])]
                    for s in range(k):
                        if s < self.count[i, j]:
                            row += [int(self.m[i, j, s]), int(self.p[i, j, s]),
                                    repr(float(self.energy[i, j, s]))]
                        else:
                            row += ["", "", ""]
                    w.writerow(row)

    def plot(self, ax: Any = None, *, grey: bool = True, labels: bool = True,
             inclined_axes: bool | None = None, title: str | None = None) -> Any:
        """Draws the map like the paper's figures (regions I/II/III coloured and labelled
        with their ``m`` lists, the grey lines, and in the ``theta_0 - theta_l`` plane the
        ``theta_A``, ``theta_S`` axes inclined at ``pi/4``); returns the matplotlib axes."""
        from snaprs.plotting import plot_stable_map

        return plot_stable_map(self, ax=ax, grey=grey, labels=labels,
                               inclined_axes=inclined_axes, title=title)


def _plane_extent(fname: str, plane: str,
                  extent: Sequence[float] | None) -> tuple[float, float, float, float]:
    """``plane`` checked and ``extent`` (``(a0, a1, b0, b1)``, radians) checked, or the
    default of the plane: the ``|theta_A| - |theta_S|`` quadrant ``[0, pi]^2``, or
    ``[-2 pi, 2 pi]^2`` in the ``theta_0 - theta_l`` plane."""
    if plane not in PLANES:
        raise DomainError(f"{fname}: argument plane: {plane!r} is not one of "
                          f"{', '.join(PLANES)}")
    if extent is None:
        extent = ((0.0, np.pi, 0.0, np.pi) if plane == "thetaA-thetaS"
                  else (-2 * np.pi, 2 * np.pi, -2 * np.pi, 2 * np.pi))
    ext = tuple(float(x) for x in extent)
    if len(ext) != 4 or not all(np.isfinite(ext)):
        raise DomainError(f"{fname}: argument extent: {extent!r} is not four finite "
                          "numbers (a0, a1, b0, b1)")
    return ext[0], ext[1], ext[2], ext[3]


def _run_tiles(d: float, plane: str, a: np.ndarray, b: np.ndarray,
               tiles: list[tuple[int, int, int, int]], m_max: int,
               resolution: tuple[int, int], coarse: int, threads: int | None,
               progress: Callable[[int], None] | None = None) -> list[_core.MapTile]:
    """One job of a map: the given tiles (a module-level function: picklable for any
    executor, and so are the tiles it returns)."""
    return list(_core.map_tiles(d, plane, a, b, tiles, m_max, resolution, coarse, threads,
                                progress))


def _progress_bar(total: int, progress: bool | None) -> Any:
    show = sys.stderr.isatty() if progress is None else bool(progress)
    if not show:
        return None
    try:
        from tqdm import tqdm  # type: ignore[import-untyped]
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=total, unit="tile", desc="stable_map", leave=False)


def stable_map(
    d: float,
    *,
    plane: str = "thetaA-thetaS",
    extent: Sequence[float] | None = None,
    shape: tuple[int, int] = (128, 128),
    m_max: int = 2,
    threads: int | None = None,
    executor: cf.Executor | None = None,
    progress: bool | None = None,
    coarse: int = 16,
    tile: int | None = None,
    resolution: tuple[int, int] = (24, 24),
) -> StableMap:
    """The stable equilibria over a grid of end rotations at end distance ``d`` (paper
    Sect. 4, Figs. fig_map06inclined and fig_map06abs; stability by eqn solveeq2).

    Args:
        d: end distance, units of ``l``, ``0 <= d <= 1``.
        plane: ``"thetaA-thetaS"`` (axes ``theta_A``, ``theta_S`` of eqn thetasymeasym) or
            ``"theta0-thetal"`` (axes ``theta_0``, ``theta_l``); radians.
        extent: ``(a0, a1, b0, b1)``; the grid is ``linspace(a0, a1, na) x linspace(b0,
            b1, nb)``, both ends included. Default: ``(0, pi, 0, pi)`` (the paper's
            ``|theta_A| - |theta_S|`` quadrant) or ``(-2 pi, 2 pi, -2 pi, 2 pi)``.
        shape: ``(na, nb)`` points.
        m_max: largest inflection number enumerated (only ``m <= 2`` can be stable),
            ``0 <= m_max <= 1000``.
        threads: Rust threads per job (default: all cores; 1 per job with an executor).
        executor: any ``concurrent.futures.Executor`` (a process pool, a Dask client's
            ``get_executor()``): each tile is one job. The result does not depend on it.
        progress: a progress bar (tqdm) over the tiles; default: when stderr is a terminal.
        coarse: cell size of the adaptive scheme in points (``1``: every point enumerated).
        tile: tile size in cells (the unit of parallel work; default: up to 4, small enough
            for at least 9 tiles). The result does not depend on it.
        resolution: the enumerator's sampling, as in :func:`snaprs.equilibria`.

    Returns:
        A :class:`StableMap`. Ctrl-C interrupts it (``KeyboardInterrupt``).

    Raises:
        DomainError: ``d`` outside ``[0, 1]``, a non-finite extent, an unknown plane, or
            ``shape``/``coarse``/``tile`` out of range.
    """
    a0, a1, b0, b1 = _plane_extent("stable_map", plane, extent)
    na, nb = (int(x) for x in shape)
    if not (1 <= na <= 1 << 14 and 1 <= nb <= 1 << 14):
        raise DomainError(f"stable_map: argument shape: {shape!r} outside [1, 16384]^2")
    if tile is None:
        cells = max(1, -(-(max(na, nb) - 1) // max(1, int(coarse))))
        tile = max(1, min(4, cells // 3))
    if int(tile) < 1:
        raise DomainError(f"stable_map: argument tile: {tile} must be >= 1")
    if not 1 <= int(coarse) <= 64:
        raise DomainError(f"stable_map: argument coarse: {coarse} outside the allowed range "
                           "[1, 64]")
    a = np.linspace(a0, a1, na)
    b = np.linspace(b0, b1, nb)
    d = float(d)
    res = (int(resolution[0]), int(resolution[1]))
    start = time.perf_counter()
    tiles = _core.map_tiling(na, nb, int(coarse), int(tile))
    bar = _progress_bar(len(tiles), progress)
    results: list[_core.MapTile] = []
    try:
        if executor is None:
            # one call: the tiles run on Rust threads without a barrier between them, and
            # the core reports progress and checks for Ctrl-C every 25 ms
            shown = [0]

            def report(done: int) -> None:
                if bar is not None:
                    bar.update(done - shown[0])
                    shown[0] = done

            results = _run_tiles(d, plane, a, b, tiles, int(m_max), res, int(coarse), threads,
                                 report if bar is not None else None)
        else:
            futures = [executor.submit(_run_tiles, d, plane, a, b, [t], int(m_max), res,
                                       int(coarse), threads or 1) for t in tiles]
            try:
                for fut in cf.as_completed(futures):
                    results += fut.result()
                    if bar is not None:
                        bar.update(1)
            except BaseException:
                for fut in futures:
                    fut.cancel()
                raise
    finally:
        if bar is not None:
            bar.close()
    k = max([r.m.shape[2] for r in results] + [3])
    count = np.zeros((na, nb), dtype=np.int64)
    status = np.zeros((na, nb), dtype=np.uint8)
    arrays = {f: np.full((na, nb, k), -1 if f in ("m", "p", "inflectional") else np.nan,
                         dtype=np.int8 if f in ("m", "p", "inflectional") else np.float64)
              for f in _STATE_FIELDS}
    for r in results:
        rows, cols = r.count.shape
        count[r.i0:r.i0 + rows, r.j0:r.j0 + cols] = r.count
        status[r.i0:r.i0 + rows, r.j0:r.j0 + cols] = r.flags
        for f in _STATE_FIELDS:
            part = getattr(r, f)
            arrays[f][r.i0:r.i0 + rows, r.j0:r.j0 + cols, : part.shape[2]] = part
    return StableMap(d=d, plane=plane, a=a, b=b, count=count, status=status, m_max=int(m_max),
                     coarse=int(coarse), resolution=res,
                     seconds=time.perf_counter() - start, **arrays)


def _to_plane(plane: str, theta_a: np.ndarray, theta_s: np.ndarray) -> tuple[np.ndarray,
                                                                               np.ndarray]:
    if plane == "thetaA-thetaS":
        return theta_a, theta_s
    return theta_a - theta_s, theta_a + theta_s


def grey_lines(
    d: float,
    *,
    plane: str = "thetaA-thetaS",
    extent: Sequence[float] | None = None,
    m_max: int = 2,
    stable_only: bool = True,
) -> list[GreyLine]:
    """The grey lines of the maps at end distance ``d`` (paper Sect. 4): the end conditions
    where an equilibrium has null moment at one end (``omega_0 = (-1)^p pi/2`` in eqn
    sistPOSnoflex for a hinge at ``s = 0``), so that its number of inflection points ``m``
    changes. Traced from that condition (``rust/maps/src/grey_lines``) in ``theta_A in
    [-pi, pi]`` and repeated with the period ``theta_A -> theta_A + 2 pi`` (eqn shifting)
    over ``extent`` (as in :func:`stable_map`; points outside it are dropped).

    Args:
        d: end distance, units of ``l``.
        plane: the plane of the returned coordinates.
        extent: ``(a0, a1, b0, b1)`` in that plane (radians).
        m_max: largest inflection number, ``0 <= m_max <= 1000``.
        stable_only: keep only the parts where the state on the line is stable (what the
            paper draws); the others are NaN-separated gaps.
    """
    a0, a1, b0, b1 = _plane_extent("grey_lines", plane, extent)
    curves = _core.grey_lines(float(d), int(m_max))
    if plane == "thetaA-thetaS":
        shifts = range(int(np.floor((a0 - np.pi) / (2 * np.pi))),
                       int(np.ceil((a1 + np.pi) / (2 * np.pi))) + 1)
    else:
        # theta_A = (theta_0 + theta_l)/2 ranges over the extent's corners
        lo, hi = (a0 + b0) / 2, (a1 + b1) / 2
        shifts = range(int(np.floor((lo - np.pi) / (2 * np.pi))),
                       int(np.ceil((hi + np.pi) / (2 * np.pi))) + 1)
    pad = 1e-9
    out = []
    for c in curves:
        for j in shifts:
            ta = c.theta_A + 2 * np.pi * j
            x, y = _to_plane(plane, ta, c.theta_S)
            keep = ((x >= a0 - pad) & (x <= a1 + pad) & (y >= b0 - pad) & (y <= b1 + pad))
            if stable_only:
                keep &= c.stable
            if not keep.any():
                continue
            x = np.where(keep, x, np.nan)
            y = np.where(keep, y, np.nan)
            out.append(GreyLine(m=c.m, p=c.p, end=c.end, a=x, b=y, energy=c.energy,
                                stable=c.stable))
    return out
