"""Type stub of the native module ``snaprs._core`` (pyo3; see rust/snaprs-py)."""

from collections.abc import Callable, Sequence
from typing import Any, final, overload

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "Equilibrium",
    "Stability",
    "__version__",
    "default_threads",
    "domain_map",
    "ellipe",
    "ellipe_into",
    "ellipeinc",
    "ellipeinc_into",
    "ellipf",
    "ellipf_into",
    "ellipj",
    "ellipj_into",
    "ellipk",
    "ellipk_into",
    "equilibria",
    "equilibria_batch",
    "follow",
    "hinge_curves",
    "jacobi_epsilon",
    "jacobi_epsilon_into",
    "map_tiles",
    "map_tiling",
    "snap_curves",
    "stability_batch",
    "stable_equilibria",
    "stable_equilibria_batch",
]

#: what the fields of an Equilibrium take besides a number: any array-like, of any shape and
#: numeric dtype (a 0-d array gives a float, like a number)
_Array = NDArray[Any] | Sequence[Any]

__version__: str

_F = NDArray[np.float64]

def ellipf(x: float, k: float) -> float: ...
def ellipf_into(x: _F, k: _F, out: _F, threads: int | None = None) -> None: ...
def ellipeinc(x: float, k: float) -> float: ...
def ellipeinc_into(x: _F, k: _F, out: _F, threads: int | None = None) -> None: ...
def ellipk(k: float) -> float: ...
def ellipk_into(k: _F, out: _F, threads: int | None = None) -> None: ...
def ellipe(k: float) -> float: ...
def ellipe_into(k: _F, out: _F, threads: int | None = None) -> None: ...
def ellipj(u: float, k: float) -> tuple[float, float, float, float]: ...
def ellipj_into(
    u: _F, k: _F, sn: _F, cn: _F, dn: _F, am: _F, threads: int | None = None
) -> None: ...
def jacobi_epsilon(x: float, k: float) -> float: ...
def jacobi_epsilon_into(x: _F, k: _F, out: _F, threads: int | None = None) -> None: ...
def default_threads() -> int: ...

@final
class Stability:
    @property
    def verdict(self) -> str: ...
    @property
    def stable(self) -> bool: ...
    @property
    def zeta_roots(self) -> list[float]: ...
    @property
    def double_roots(self) -> list[bool]: ...
    @property
    def n_unstable(self) -> int: ...
    @property
    def min_eigenvalue(self) -> float | None: ...
    @property
    def morse_index(self) -> int | None: ...
    @property
    def variations(self) -> tuple[float, float, float, float] | None: ...
    @property
    def critical_stable(self) -> bool | None: ...
    @property
    def zeta_one_tolerance(self) -> float: ...
    @property
    def ambiguous(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def steps(self) -> int: ...

@final
class Equilibrium:
    @property
    def family(self) -> str: ...
    @property
    def m(self) -> int: ...
    @property
    def p(self) -> int: ...
    @property
    def beta(self) -> float: ...
    @property
    def eta(self) -> float | None: ...
    @property
    def xi(self) -> float | None: ...
    @property
    def k_complement(self) -> float: ...
    @property
    def continuum(self) -> bool: ...
    @property
    def gamma_l(self) -> float: ...
    @property
    def energy(self) -> float: ...
    @property
    def R_x(self) -> float: ...
    @property
    def R_y(self) -> float: ...
    @property
    def M_0(self) -> float: ...
    @property
    def M_l(self) -> float: ...
    @property
    def d(self) -> float: ...
    @property
    def theta_0(self) -> float: ...
    @property
    def theta_l(self) -> float: ...
    @property
    def residual(self) -> tuple[float, float]: ...
    def stability(
        self, cross_check: bool = True, samples: int = 32, steps: int | None = None
    ) -> Stability: ...
    @overload
    def theta(self, s: float) -> float: ...
    @overload
    def theta(self, s: _Array) -> NDArray[np.float64]: ...
    @overload
    def curvature(self, s: float) -> float: ...
    @overload
    def curvature(self, s: _Array) -> NDArray[np.float64]: ...
    @overload
    def x(self, s: float) -> float: ...
    @overload
    def x(self, s: _Array) -> NDArray[np.float64]: ...
    @overload
    def y(self, s: float) -> float: ...
    @overload
    def y(self, s: _Array) -> NDArray[np.float64]: ...

def equilibria(
    d: float,
    theta_0: float,
    theta_l: float,
    m_max: int = 2,
    resolution: tuple[int, int] = ...,
) -> list[Equilibrium]: ...
def equilibria_batch(
    d: NDArray[np.float64],
    theta_0: NDArray[np.float64],
    theta_l: NDArray[np.float64],
    m_max: int = 2,
    threads: int | None = None,
    resolution: tuple[int, int] = ...,
) -> list[list[Equilibrium]]: ...
def stable_equilibria(
    d: float,
    theta_0: float,
    theta_l: float,
    m_max: int = 2,
    resolution: tuple[int, int] = ...,
) -> list[Equilibrium]: ...
def stable_equilibria_batch(
    d: NDArray[np.float64],
    theta_0: NDArray[np.float64],
    theta_l: NDArray[np.float64],
    m_max: int = 2,
    threads: int | None = None,
    resolution: tuple[int, int] = ...,
) -> list[list[Equilibrium]]: ...
def stability_batch(
    equilibria: list[Equilibrium], cross_check: bool = False, threads: int | None = None
) -> list[Stability]: ...
def map_tiling(na: int, nb: int, coarse: int, tile: int) -> list[tuple[int, int, int, int]]: ...
def map_tiles(
    d: float,
    plane: str,
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    tiles: list[tuple[int, int, int, int]],
    m_max: int = 2,
    resolution: tuple[int, int] = ...,
    coarse: int = 16,
    threads: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> list[dict[str, Any]]: ...
def hinge_curves(d: float, m_max: int = 2) -> list[dict[str, Any]]: ...
def follow(
    vertices: list[tuple[float, float, float]],
    start: Equilibrium,
    as_: bool = False,
    max_step: float = ...,
    tol: float = 1e-10,
    m_max: int = 2,
    branch: int = 0,
    direction: int = 1,
) -> dict[str, Any]: ...
def domain_map(
    d: float,
    p: int,
    shape: tuple[int, int] = ...,
    extent: tuple[float, float, float, float] | None = None,
    m_max: int = 2,
    threads: int | None = None,
) -> dict[str, Any]: ...
def snap_curves(
    d: float,
    spacing: float = 0.05,
    points: int = 0,
    m_max: int = 2,
    threads: int | None = None,
    type2: bool = True,
) -> dict[str, Any]: ...
