"""Domain maps per ``p`` (paper Sect. 4.1, Figs. fig_incremdxp06, fig_collectiond1,
fig_collectiond2): at a fixed ``d``, the stable state the strip reaches at each point of the
``theta_A - theta_S`` plane when the end rotations evolve quasi-statically from
``theta_A = theta_S = 0``, starting from the buckled shape of curvature sign ``p`` at
``s = 0``, without snapping.

How (``rust/paths/src/domain.rs``): a flood fill from the origin over the grid, each point
continued from a neighbour already reached, kept where it is stable, keeps ``p`` (crossing
a continuous grey line flips ``p``: the state belongs to the other map and the point is
white here) and does not jump. Layers of the fill run in parallel; the map does not depend
on the number of threads.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from snaprs import _core
from snaprs.errors import DomainError

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["DomainMap", "domain_map"]


@dataclass(frozen=True, eq=False)
class DomainMap:
    """The domain map of ``p`` at end distance ``d``.

    Attributes:
        d: end distance (units of ``l``); p: the buckled start's curvature sign at s = 0.
        theta_A, theta_S: the axes (radians).
        reached: ``[i, j]`` whether a stable state of this ``p`` is reached there.
        m: its inflection number (-1 where not reached: the paper's white regions; blue,
            green, red are ``m = 0, 1, 2``).
        energy (``B/l``), beta, modulus, M_0, M_l (``B/l``): of the state (NaN where not
            reached); inflectional: 1 for the inflectional family.
        layer: the flood fill's layer that reached the point (-1: not reached).
    """

    d: float
    p: int
    theta_A: np.ndarray
    theta_S: np.ndarray
    m: np.ndarray
    inflectional: np.ndarray
    energy: np.ndarray
    beta: np.ndarray
    modulus: np.ndarray
    M_0: np.ndarray
    M_l: np.ndarray
    layer: np.ndarray

    @property
    def reached(self) -> np.ndarray:
        """``[i, j]``: a stable state of this ``p`` is reached from the origin there."""
        return np.asarray(self.m >= 0)

    @property
    def grey(self) -> np.ndarray:
        """``[i, j]``: in the grey region ``|theta_A| > pi``, where the state is the one of
        the shifted point ``theta_A - 2 pi floor(1/2 + theta_A/(2 pi))`` (eqn
        shiftingrule)."""
        return np.asarray(np.abs(self.theta_A)[:, None] > math.pi) & np.ones(
            (1, len(self.theta_S)), dtype=bool)

    def fractions(self) -> dict[str, float]:
        """Area fractions of the white, blue (m = 0), green (1) and red (2) regions within
        ``|theta_A| <= pi`` of the grid."""
        inside = ~self.grey
        n = max(int(inside.sum()), 1)
        return {name: float(((self.m == m) & inside).sum()) / n
                for name, m in (("white", -1), ("blue", 0), ("green", 1), ("red", 2))}

    def plot(self, ax: Axes | None = None, *, curves: Any = None, grey_lines: bool = True,
             title: str | None = None) -> Axes:
        """Draws the map like the paper (:func:`snaprs.plotting.plot_domain_map`): blue,
        green and red regions, white, the grey region ``|theta_A| > pi``, the grey lines
        (dashed where ``m`` changes with ``p`` kept, continuous where ``p`` flips), the
        dash-dotted lines ``theta_S = +-pi`` and, if given, the snap curves of this ``p``
        (orange type 1, brown type 2) with their red and yellow spots. Returns the axes."""
        from snaprs.plotting import plot_domain_map

        return plot_domain_map(self, ax=ax, curves=curves, grey_lines=grey_lines,
                               title=title)


def domain_map(
    d: float,
    p: int,
    *,
    shape: tuple[int, int] = (129, 129),
    extent: Sequence[float] | None = None,
    m_max: int = 2,
    threads: int | None = None,
) -> DomainMap:
    """The domain map of ``p`` at end distance ``d`` (paper Sect. 4.1, Fig. fig_incremdxp06).

    Args:
        d: end distance, ``0 < d < 1`` (units of ``l``).
        p: 0 or 1, the buckled start's curvature sign at ``s = 0``.
        shape: points along ``theta_A`` and ``theta_S``.
        extent: ``(theta_A lo, hi, theta_S lo, hi)`` in radians, containing the origin
            (default ``(-2 pi, 2 pi, -2 pi, 2 pi)``).
        m_max: largest inflection number a state may pass into, ``0 <= m_max <= 1000``.
        threads: Rust threads (default: all cores).

    Returns:
        A :class:`DomainMap`.

    Raises:
        DomainError: ``d``, ``p``, ``shape`` or ``extent`` out of range.
    """
    if p not in (0, 1):
        raise DomainError(f"domain_map: argument p: {p!r} must be 0 or 1")
    ext = None
    if extent is not None:
        if len(extent) != 4:
            raise DomainError("domain_map: argument extent: four values (a0, a1, b0, b1)")
        ext = (float(extent[0]), float(extent[1]), float(extent[2]), float(extent[3]))
    if not (isinstance(d, int | float) and math.isfinite(d)):
        raise DomainError(f"domain_map: argument d: {d!r} is not a finite number")
    r = _core.domain_map(float(d), int(p), (int(shape[0]), int(shape[1])), ext, int(m_max),
                         threads)
    return DomainMap(d=r.d, p=r.p, theta_A=r.theta_A, theta_S=r.theta_S, m=r.m,
                     inflectional=r.inflectional, energy=r.energy, beta=r.beta,
                     modulus=r.modulus, M_0=r.M_0, M_l=r.M_l, layer=r.layer)
