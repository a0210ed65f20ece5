"""The universal snap surfaces (paper Sect. 4.2, Fig. snap3d): the critical end conditions
of snap type 1 (orange) and type 2 (brown) over ``d/l - theta_A - theta_S``, in the octant
``theta_A >= 0`` of the buckled start ``p = 0`` (the others follow by the mirror
symmetries, eqn mirrorconds, and the ``2 pi`` periodicity, eqn transfperiod).

How (``rust/paths/src/surface/``): a *section* at fixed ``d`` is the snap curve of ``p = 0``
on the side ``theta_A > 0`` (traced by :func:`snaprs.snap_curves`' algorithm, only that
arc), on which the critical condition is solved again at the Lobatto nodes of a smooth
parameter ``z`` (type 1: ``z = (|theta_A| / theta_A^{sb1,bif}(d))^(1/3)``, interpolating
``g = |theta_S|^(2/3)``; type 2: ``z = (|theta_S| / |theta_S^red|)^(1/3)``, interpolating
``g = (theta_A - pi)^(2/3)``): these remove the ``t^3``/``t^2`` behaviour at the cusp (type
2: at the yellow spot on ``theta_S = 0``, ``d < 0.36994``) and the ``(3/2)``-power at the
red spot, so ``g(z)`` is analytic and its Chebyshev
interpolant converges geometrically; its nodes are doubled until the tail coefficients
are below the tolerance. Between sections: cubic Lagrange interpolation in ``d`` at fixed
``z``, the sections' ``d`` refined where the section at an interval's midpoint (held back)
differs from the interpolation of the others by more than ``tol``.

Why interpolation and not a warm-started solve per evaluation: one evaluation is a
Clenshaw sum on four sections (about a microsecond in Rust), against milliseconds for a
critical solve; the error estimate is honest because both of its parts are measured on
held-back data (the Chebyshev tail against doubled nodes, the ``d`` part on the midpoint
sections), which ``tests/test_surface.py`` checks against independently solved points.
"""

from __future__ import annotations

import concurrent.futures as cf
import itertools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snaprs import _core
from snaprs.errors import DomainError

__all__ = ["POINT_DTYPE", "SnapSurface", "SurfaceSection", "snap_surface"]

#: fields of :attr:`SnapSurface.points` (one row per critical condition): ``d`` (``l``),
#: ``theta_A``, ``theta_S`` (radians, the octant traced: ``p = 0``, ``theta_A >= 0``), the
#: critical shape's ``m``, ``p``, ``energy`` (``B/l``), the landing's ``energy_after``,
#: ``m_after``, ``p_after`` and ``snap_type`` (NaN/-1/0 where no landing was found), and
#: the ``residual`` of the end conditions at the critical state (its accuracy).
POINT_DTYPE = np.dtype([
    ("d", "f8"), ("theta_A", "f8"), ("theta_S", "f8"), ("m", "i8"), ("p", "i8"),
    ("energy", "f8"), ("energy_after", "f8"), ("m_after", "i8"), ("p_after", "i8"),
    ("snap_type", "i8"), ("residual", "f8"),
])

_TWO_PI = 2.0 * math.pi
#: the default sections before refinement: d = 0.02, 0.06, ..., 0.98
DEFAULT_D = tuple(round(0.02 + 0.04 * i, 12) for i in range(25))
#: intervals in d are not refined below this width
MIN_WIDTH = 1.0 / 1024


@dataclass(frozen=True)
class SurfaceSection:
    """A section of a surface by a plane ``plane = at`` (``plane`` one of ``"d"``,
    ``"theta_A"``, ``"theta_S"``; absolute values of the angles): the curve ``(x, y)`` with
    axes named ``x_name``, ``y_name`` (NaN-free; empty where the plane misses the
    surface)."""

    plane: str
    at: float
    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray


def _shift_abs(theta_A: Any) -> Any:
    a = np.asarray(theta_A, dtype=float)
    return np.abs(a - _TWO_PI * np.floor(0.5 + a / _TWO_PI))


class SnapSurface:
    """The snap surface of type ``kind`` from its sections (see the module docs).

    Attributes: ``kind``, ``tol`` (radians), ``d`` (the sections' ``d``, increasing),
    ``x_max`` (per section the red spot's ``|theta_A|`` for type 1, ``|theta_S|`` for type 2;
    NaN where the section is missing), ``coefficients`` (Chebyshev coefficients of ``g``),
    ``g_error``, ``d_error`` (per interval between sections, radians), ``points`` (every
    node, :data:`POINT_DTYPE`), ``missing`` (``(d, why)`` of the sections that could not be
    computed), ``seconds``, ``grid`` (the sections' ``d`` before refinement where they were
    not the default, as the dataset's header records them; else None).
    """

    def __init__(self, kind: int, tol: float, d: np.ndarray, x_max: np.ndarray,
                 coefficients: Sequence[np.ndarray], g_error: np.ndarray,
                 d_error: np.ndarray, points: np.ndarray,
                 missing: tuple[tuple[float, str], ...] = (), seconds: float = 0.0,
                 grid: Sequence[float] | None = None) -> None:
        self.kind = int(kind)
        self.tol = float(tol)
        self.d = np.asarray(d, dtype=float)
        self.x_max = np.asarray(x_max, dtype=float)
        self.coefficients = tuple(np.asarray(c, dtype=float) for c in coefficients)
        self.g_error = np.asarray(g_error, dtype=float)
        self.d_error = np.asarray(d_error, dtype=float)
        self.points = np.asarray(points, dtype=POINT_DTYPE)
        self.missing = tuple(missing)
        self.seconds = float(seconds)
        #: the sections' ``d`` before refinement where not :data:`DEFAULT_D` (else None)
        self.grid = None if grid is None else tuple(float(x) for x in grid)
        self._interp = _core.SurfaceInterpolant(
            self.kind, [float(x) for x in self.d], [float(x) for x in self.x_max],
            [[float(v) for v in c] for c in self.coefficients],
            [float(x) for x in self.g_error], [float(x) for x in self.d_error])

    def __reduce__(self) -> tuple[Any, ...]:
        return (SnapSurface, (self.kind, self.tol, self.d, self.x_max, self.coefficients,
                              self.g_error, self.d_error, self.points, self.missing,
                              self.seconds, self.grid))

    def __repr__(self) -> str:
        return (f"SnapSurface(kind={self.kind}, tol={self.tol:g}, sections={len(self.d)}, "
                f"points={len(self.points)}, missing={len(self.missing)})")

    # --- evaluation --------------------------------------------------------------------
    def _eval(self, d: Any, x: Any, which: int) -> Any:
        if np.ndim(d) == 0 and np.ndim(x) == 0:
            return self._interp.value(float(d), float(x))[which]
        db, xb = np.broadcast_arrays(np.asarray(d, dtype=float), np.asarray(x, dtype=float))
        out = self._interp.values(np.ascontiguousarray(db.ravel()),
                                  np.ascontiguousarray(xb.ravel()))[which]
        return out.reshape(db.shape)

    def _need(self, kind: int, name: str) -> None:
        if self.kind != kind:
            raise DomainError(f"SnapSurface.{name}: defined on the type {kind} surface, this "
                              f"is type {self.kind}")

    def theta_S(self, d: Any, theta_A: Any) -> Any:
        """Type 1: the critical ``|theta_S|`` (radians) at end distance ``d`` (``l``) and
        ``theta_A`` (radians; shifted into ``[-pi, pi]`` by eqn shiftingrule, then its
        absolute value), for ``|theta_A|`` up to the red spot ``theta_A^{sb1,bif}(d)``; NaN
        outside (and where ``d`` lies outside the sections). Vectorised (broadcast)."""
        self._need(1, "theta_S")
        if np.ndim(d) == 0 and np.ndim(theta_A) == 0:
            a = float(theta_A)
            x = abs(a - _TWO_PI * math.floor(0.5 + a / _TWO_PI))
            return float(self._interp.value(float(d), x)[0])
        return self._eval(d, _shift_abs(theta_A), 0)

    def theta_A(self, d: Any, theta_S: Any) -> Any:
        """Type 2: the critical ``theta_A`` in ``[pi, 2 pi)`` (radians, continued from the
        origin; ``-theta_A`` and the ``2 pi`` shifts by symmetry) at ``d`` (``l``) and
        ``|theta_S|`` up to the red spot on ``theta_A = pi``; NaN outside. Vectorised."""
        self._need(2, "theta_A")
        return self._eval(d, np.abs(theta_S) if np.ndim(theta_S) else abs(float(theta_S)), 0)

    def error(self, d: Any, x: Any) -> Any:
        """The estimated error (radians) of :meth:`theta_S` (type 1, ``x = theta_A``) or
        :meth:`theta_A` (type 2, ``x = theta_S``) at ``(d, x)``: the section's Chebyshev
        tail plus the interval's held-back error in ``d``. NaN outside."""
        xx = _shift_abs(x) if self.kind == 1 else np.abs(np.asarray(x, dtype=float))
        if np.ndim(d) == 0 and np.ndim(x) == 0:
            return float(self._interp.value(float(d), float(xx))[1])
        return self._eval(d, xx, 1)

    def red_spot(self, d: Any) -> Any:
        """The red spot's ``|theta_A|`` (type 1, ``theta_A^{sb1,bif}(d)``) or ``|theta_S|``
        (type 2, on ``theta_A = pi``) at ``d``, interpolated (NaN outside)."""
        dd = np.atleast_1d(np.asarray(d, dtype=float))
        out = self._interp.x_max(np.ascontiguousarray(dd.ravel())).reshape(dd.shape)
        return float(out[0]) if np.ndim(d) == 0 else out

    @property
    def d_range(self) -> tuple[float, float]:
        """The ``d`` range of the sections."""
        return float(self.d[0]), float(self.d[-1])

    # --- sections, plots, files ----------------------------------------------------------
    def sections(self, *, d: Sequence[float] | np.ndarray | float | None = None,
                 theta_A: Sequence[float] | np.ndarray | float | None = None,
                 theta_S: Sequence[float] | np.ndarray | float | None = None,
                 n: int = 200) -> list[SurfaceSection]:
        """The curves in planes of constant ``d``, ``|theta_A|`` or ``|theta_S|`` (Fig.
        compare_sections), ``n`` points each (NaN-free): constant ``d``: ``|theta_S|``
        against ``|theta_A|``; constant ``|theta_A|``: type 1 ``|theta_S|`` against ``d``
        (type 2: ``|theta_S|`` where ``theta_A`` reaches it, against ``d``); constant
        ``|theta_S|``: type 1 ``|theta_A|`` (found by bisection, ``theta_S`` decreases
        along a section) or type 2 ``theta_A`` against ``d``."""
        out: list[SurfaceSection] = []
        d0, d1 = self.d_range
        dd = np.linspace(d0, d1, n)
        z = np.linspace(0.0, 1.0, n)
        xs, vs = ("theta_A", "theta_S") if self.kind == 1 else ("theta_S", "theta_A")
        for at in np.atleast_1d(d if d is not None else []):
            xm = self.red_spot(float(at))
            x = xm * (z ** 3 if self.kind == 1 else z)
            y = self._eval(np.full(n, float(at)), x, 0)
            ok = np.isfinite(y)
            out.append(SurfaceSection("d", float(at), xs, vs, x[ok], y[ok]))
        for plane, vals in (("theta_A", theta_A), ("theta_S", theta_S)):
            for at in np.abs(np.atleast_1d(vals if vals is not None else [])):
                if plane == xs:
                    y = self._eval(dd, np.full(n, float(at)), 0)
                    name = vs
                else:
                    y = self._invert(dd, float(at))
                    name = xs
                ok = np.isfinite(y)
                out.append(SurfaceSection(plane, float(at), "d", name, dd[ok], y[ok]))
        return out

    def _invert(self, d: np.ndarray, value: float) -> np.ndarray:
        """The argument ``x`` where the section at each ``d`` takes ``value`` (the value is
        monotonic along a section: bisection), NaN where it does not."""
        lo = np.zeros_like(d)
        hi = np.asarray(self.red_spot(d), dtype=float)

        def f(x: np.ndarray) -> np.ndarray:
            return np.asarray(self._eval(d, x, 0)) - value

        flo, fhi = f(lo), f(np.where(np.isfinite(hi), hi, 0.0))
        ok = np.isfinite(flo) & np.isfinite(fhi) & (flo * fhi <= 0)
        hi = np.where(ok, hi, 0.0)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            left = (fm * flo) > 0
            lo = np.where(left, mid, lo)
            flo = np.where(left, fm, flo)
            hi = np.where(left, hi, mid)
        return np.where(ok, 0.5 * (lo + hi), np.nan)

    def plot(self, ax: Any = None, *, view: str = "3d", levels: Sequence[float] | None = None,
             n: int = 60) -> Any:
        """The surface in one octant ``|theta_A|, |theta_S|, d/l`` as in Fig. snap3d
        (``view="3d"``, orange type 1, brown type 2), or its top view (``view="top"``: the
        sections at constant ``d`` in the ``|theta_A| - |theta_S|`` plane, coloured by
        ``d``; ``levels`` the ``d`` values). Needs matplotlib. Returns the axes."""
        from snaprs._surface_plot import plot_surface

        return plot_surface(self, ax=ax, view=view, levels=levels, n=n)

    def to_npz(self, path: str) -> None:
        """Writes the surface (sections, coefficients, errors and points) to ``path``."""
        arrays: dict[str, Any] = {
            "kind": self.kind, "tol": self.tol, "d": self.d, "x_max": self.x_max,
            "g_error": self.g_error, "d_error": self.d_error, "points": self.points,
            "missing_d": np.array([m[0] for m in self.missing], dtype=float),
            "missing_why": np.array([m[1] for m in self.missing], dtype=str),
            "grid": np.array(self.grid if self.grid is not None else [], dtype=float)}
        arrays.update({f"coefficients_{i}": c for i, c in enumerate(self.coefficients)})
        np.savez_compressed(path, **arrays)

    @classmethod
    def from_npz(cls, path: str) -> SnapSurface:
        """Reads a surface written by :meth:`to_npz`."""
        with np.load(path) as f:
            nsec = len(f["d"])
            return cls(int(f["kind"]), float(f["tol"]), f["d"], f["x_max"],
                       [f[f"coefficients_{i}"] for i in range(nsec)], f["g_error"],
                       f["d_error"], f["points"],
                       tuple(zip((float(x) for x in f["missing_d"]),
                                 (str(x) for x in f["missing_why"]), strict=True)),
                       grid=(tuple(f["grid"].tolist()) or None) if "grid" in f else None)

    def to_csv(self, path: str) -> None:
        """Writes :attr:`points` to ``path`` as CSV with a ``#`` header saying how it was
        made; deterministic (12 significant digits, rows by ``d`` then ``|theta_A|``), so
        the same call writes the same bytes (the packaged dataset,
        :func:`snaprs.data.snap_surface_type1`)."""
        from snaprs.data import write_points_csv

        write_points_csv(self, path)


def _run_tile(kind: int, ds: list[float], tol: float, landing: bool,
              threads: int | None) -> list[dict[str, Any]]:
    """One job: the sections at ``ds`` (module level: picklable for any executor; the
    dicts of numpy arrays it returns are picklable too)."""
    return list(_core.surface_sections(kind, ds, tol, landing=landing, threads=threads))


def _check(interp: Any, kind: int, sec: dict[str, Any]) -> float:
    """The error of ``interp`` (built without ``sec``) at ``sec``'s nodes and red spot."""
    d = float(sec["d"])
    if kind == 1:
        x, v, base = np.asarray(sec["theta_A"]), np.asarray(sec["theta_S"]), 0.0
    else:
        x, v, base = -np.asarray(sec["theta_S"]), np.asarray(sec["theta_A"]), math.pi
    xm = float(interp.x_max(np.array([d]))[0])
    if not math.isfinite(xm):
        return math.inf
    got = interp.values(np.full(len(x), d), np.ascontiguousarray(x, dtype=float))[0]
    # beyond the interpolated red spot the surface says "none": the error is the value
    got = np.where(np.isfinite(got), got, base)
    return float(max(np.max(np.abs(got - v)), abs(xm - float(sec["x_max"]))))


def _interpolant(kind: int, secs: dict[float, dict[str, Any]],
                 d_err: dict[tuple[float, float], float]) -> Any:
    ds = sorted(secs)
    ok = [secs[x]["ok"] for x in ds]
    return _core.SurfaceInterpolant(
        kind, ds, [secs[x]["x_max"] if o else math.nan for x, o in zip(ds, ok, strict=True)],
        [list(secs[x]["coefficients"]) if o else [0.0] for x, o in zip(ds, ok, strict=True)],
        [secs[x]["g_error"] if o else math.nan for x, o in zip(ds, ok, strict=True)],
        [d_err.get((a, b), math.inf) for a, b in itertools.pairwise(ds)])


def snap_surface(
    kind: int = 1,
    *,
    d: Sequence[float] | None = None,
    tol: float = 1e-8,
    threads: int | None = None,
    executor: cf.Executor | None = None,
    progress: bool | None = None,
    landing: bool = True,
    max_rounds: int = 8,
) -> SnapSurface:
    """The universal snap surface of type ``kind`` (paper Sect. 4.2, Fig. snap3d) to the
    tolerance ``tol`` (radians, on ``|theta_S|`` for type 1 and ``theta_A`` for type 2).

    Args:
        kind: 1 (orange, snap-through) or 2 (brown, the strip turns over).
        d: the sections' ``d`` (units of ``l``, in ``(0, 1)``) before refinement; default
            :data:`DEFAULT_D` (0.02 to 0.98 every 0.04). Every interval is refined at
            least once (its midpoint held back to measure the interpolation error in ``d``)
            and again while that error is above ``tol`` (down to :data:`MIN_WIDTH`;
            where a section is missing, the intervals next to it are refined to pin the
            range down to 0.01).
        tol: target error (radians), of each section's interpolant (a quarter of it) and
            of the interpolation in ``d``.
        threads: Rust threads (default: all cores); each section depends on its ``d``
            only, so the surface does not depend on it.
        executor: any ``concurrent.futures.Executor`` (process pools and a Dask client's
            ``get_executor()`` included): each tile (two ``d`` values) is one job, run on
            ``threads or 1`` threads. The result is the same bit for bit.
        progress: a progress bar (tqdm) over the sections; default: when stderr is a
            terminal.
        landing: also compute the landing of each critical state (the energy after the
            snap, ``snaprs_paths::landing``).
        max_rounds: refinement rounds in ``d``.

    Returns:
        A :class:`SnapSurface`; ``missing`` lists the ``d`` where the section could not be
        computed (type 2 for ``d >~ 0.7`` today), where it evaluates to NaN.

    Raises:
        DomainError: ``kind``, ``d`` or ``tol`` out of range.
    """
    if kind not in (1, 2):
        raise DomainError(f"snap_surface: argument kind: {kind!r} outside the allowed "
                          "values {1, 2}")
    tol = float(tol)
    if not (math.isfinite(tol) and 1e-12 <= tol <= 1.0):
        raise DomainError(f"snap_surface: argument tol: {tol} outside the allowed range "
                          "[1e-12, 1]")
    ds0 = sorted({float(x) for x in (DEFAULT_D if d is None else d)})
    if not ds0 or not all(0.0 < x < 1.0 for x in ds0):
        raise DomainError(f"snap_surface: argument d: {d!r} must be values in (0, 1) "
                          "(units of l)")
    from snaprs.maps import _progress_bar

    start = time.perf_counter()
    secs: dict[float, dict[str, Any]] = {}
    bar = _progress_bar(len(ds0), progress)
    if bar is not None:
        bar.set_description(f"snap_surface {kind}")
    tile_size = 2 if executor is not None else max(1, int(_core.default_threads()
                                                          if threads is None else threads))

    def run(ds: list[float]) -> None:
        tiles = [ds[i:i + tile_size] for i in range(0, len(ds), tile_size)]
        if executor is None:
            for t in tiles:
                for s in _run_tile(kind, t, tol, landing, threads):
                    secs[float(s["d"])] = s
                if bar is not None:
                    bar.update(len(t))
            return
        futures = {executor.submit(_run_tile, kind, t, tol, landing, threads or 1): len(t)
                   for t in tiles}
        try:
            for fut in cf.as_completed(futures):
                for s in fut.result():
                    secs[float(s["d"])] = s
                if bar is not None:
                    bar.update(futures[fut])
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise

    d_err: dict[tuple[float, float], float] = {}
    try:
        run(ds0)
        flagged = list(itertools.pairwise(ds0))
        for _ in range(max(0, int(max_rounds))):
            if not flagged:
                break
            interp = _interpolant(kind, secs, d_err)
            mids = [round(0.5 * (a + b), 12) for a, b in flagged]
            if bar is not None:
                bar.total += len(mids)
                bar.refresh()
            run(mids)
            nxt: list[tuple[float, float]] = []
            for (a, b), m in zip(flagged, mids, strict=True):
                oka, okb, okm = secs[a]["ok"], secs[b]["ok"], secs[m]["ok"]
                if oka and okb and okm:
                    e = _check(interp, kind, secs[m])
                    # the coarse interpolation's error, measured: the estimate of both
                    # halves (a bound: the finer interpolation is better), replaced if
                    # they are refined again
                    d_err[(a, m)] = d_err[(m, b)] = e
                    # (where the sections' own error is most of it, refining in d does
                    # not help: next to d = 1, where the nodes next to the cusp are hard)
                    own = max(secs[x]["error"] for x in (a, m, b))
                    if e > tol and b - a > 2 * MIN_WIDTH and e > 4 * own:
                        nxt += [(a, m), (m, b)]
                else:
                    # a missing section: pin the edge of the missing range down
                    for lo, hi in ((a, m), (m, b)):
                        if secs[lo]["ok"] != secs[hi]["ok"] and hi - lo > 0.01:
                            nxt.append((lo, hi))
                        elif secs[lo]["ok"] and secs[hi]["ok"]:
                            nxt.append((lo, hi))
            flagged = nxt
    finally:
        if bar is not None:
            bar.close()
    grid = None if tuple(ds0) == tuple(sorted(DEFAULT_D)) else ds0
    return _assemble(kind, tol, secs, d_err, time.perf_counter() - start, grid)


def _assemble(kind: int, tol: float, secs: dict[float, dict[str, Any]],
              d_err: dict[tuple[float, float], float], seconds: float,
              grid: Sequence[float] | None = None) -> SnapSurface:
    ds = sorted(secs)
    okd = [x for x in ds if secs[x]["ok"]]
    rows: list[np.ndarray] = []
    for x in okd:
        s = secs[x]
        n = len(s["z"])
        r = np.zeros(n, dtype=POINT_DTYPE)
        r["d"] = x
        for f in POINT_DTYPE.names or ():
            if f != "d":
                r[f] = s[f]
        order = np.argsort(s["z"], kind="stable")
        rows.append(r[order])
    points = np.concatenate(rows) if rows else np.zeros(0, dtype=POINT_DTYPE)
    ok = {x: secs[x]["ok"] for x in ds}
    return SnapSurface(
        kind, tol, np.array(ds),
        np.array([secs[x]["x_max"] if ok[x] else math.nan for x in ds]),
        [np.asarray(secs[x]["coefficients"]) if ok[x] else np.zeros(1) for x in ds],
        np.array([secs[x]["g_error"] if ok[x] else math.nan for x in ds]),
        np.array([d_err.get((a, b), math.inf) for a, b in itertools.pairwise(ds)]),
        points,
        tuple((x, str(secs[x]["message"])) for x in ds if not ok[x]),
        seconds, grid)
