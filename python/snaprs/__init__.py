"""snaprs: snapping of elastic strips with kinematically controlled ends.

The model is Cazzolli & Dal Corso, "Snapping of elastic strips with controlled ends",
Int. J. Solids Struct. (2019). Lengths are in units of the strip length ``l``, energies and
moments in units of ``B/l``; angles are rotations in radians (unbounded).

Submodules:

- :mod:`snaprs.special` -- elliptic integrals and Jacobi functions in the paper's modulus
  ``k`` (the numerical foundation of every closed-form elastica).
- :func:`snaprs.equilibria` -- every equilibrium for end conditions ``(d, theta_0, theta_l)``.
- :func:`snaprs.stable_equilibria`, ``Equilibrium.stability()`` -- which are stable.
- :func:`snaprs.stable_map` -- maps of the stable states over a plane of end rotations, and
  :func:`snaprs.grey_lines`, where their inflection number changes.
- :func:`snaprs.follow` -- a stable state followed along a loading :class:`snaprs.Path`, and
  its events: where it snaps, bifurcates, changes ``m`` or ``p``.
- :func:`snaprs.snap_curves` -- the snap curves (type 1 and 2) at a fixed ``d``, with the
  red and yellow spots.
- :func:`snaprs.snap_surface` -- the universal snap surfaces (type 1 and 2) over
  ``d - theta_A - theta_S``; :mod:`snaprs.data`, the packaged type 1 dataset.
- :func:`snaprs.domain_map` -- the domain maps per ``p``: the state reached from the buckled
  shape at each point of the ``theta_A - theta_S`` plane.
- ``Equilibrium.self_contact()`` and :mod:`snaprs.contact` -- where the strip touches itself
  (Sect. 3.4); :func:`snaprs.landing` and :func:`snaprs.energy_release` -- where a snap
  lands and the energy it releases (Sect. 3.5); :mod:`snaprs.validation` -- the
  experiments' plane and symmetric section (Sect. 5.1).
- :func:`snaprs.run_scene`, :func:`snaprs.run_scenes` and :mod:`snaprs.scenes` -- scenes:
  a strip, its ends moving in time and only the effects it names (quasi-static on the
  exact elastica, or the dynamic rod with inertia), from a TOML file (Sect. 5.2).
- :func:`snaprs.simulate_rod` -- the dynamic strip (inertia, Rayleigh damping, optional
  extensibility and weight) along end histories in time (Sect. 5.2, Sim. I and II).
- :mod:`snaprs.errors` -- the exceptions snaprs raises.

``import snaprs`` is cheap: it loads neither numpy nor the native module. Each name above
is imported from its submodule on first use (PEP 562), so ``snaprs --help`` starts in the
time of a bare interpreter; matplotlib and scipy are imported only by what draws or needs
them.
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from snaprs import special as special
    from snaprs._core import SelfContact
    from snaprs._core import __version__ as __version__
    from snaprs.curves import (
        SnapCurve,
        SnapCurves,
        Spot,
        YellowThreshold,
        snap_curves,
        yellow_threshold,
    )
    from snaprs.domains import DomainMap, domain_map
    from snaprs.dynamics import DynamicSnap, RodHistory, RodShape, simulate_rod
    from snaprs.energy import EnergyRelease, Landing, energy_release, landing
    from snaprs.equilibria import Equilibrium, equilibria, equilibria_AS, equilibria_batch
    from snaprs.errors import (
        ConvergenceError,
        DomainError,
        NumericalError,
        ResolutionError,
        SceneError,
        SceneWarning,
        SnaprsError,
    )
    from snaprs.maps import GreyLine, StableMap, grey_lines, stable_map
    from snaprs.paths import Branch, Event, Path, follow
    from snaprs.scenes.result import SceneResult
    from snaprs.scenes.run import run_scene, run_scenes
    from snaprs.stability import (
        Stability,
        stability_batch,
        stable_equilibria,
        stable_equilibria_batch,
    )
    from snaprs.surface import SnapSurface, SurfaceSection, snap_surface

__all__ = [
    "Branch",
    "ConvergenceError",
    "DomainError",
    "DomainMap",
    "DynamicSnap",
    "EnergyRelease",
    "Equilibrium",
    "Event",
    "GreyLine",
    "Landing",
    "NumericalError",
    "Path",
    "ResolutionError",
    "RodHistory",
    "RodShape",
    "SceneError",
    "SceneResult",
    "SceneWarning",
    "SelfContact",
    "SnapCurve",
    "SnapCurves",
    "SnapSurface",
    "SnaprsError",
    "Spot",
    "Stability",
    "StableMap",
    "SurfaceSection",
    "YellowThreshold",
    "__version__",
    "domain_map",
    "energy_release",
    "equilibria",
    "equilibria_AS",
    "equilibria_batch",
    "follow",
    "grey_lines",
    "landing",
    "run_scene",
    "run_scenes",
    "simulate_rod",
    "snap_curves",
    "snap_surface",
    "special",
    "stability_batch",
    "stable_equilibria",
    "stable_equilibria_batch",
    "stable_map",
    "yellow_threshold",
]

#: where each public name lives (its submodule); imported on first use
_HOME = {
    "__version__": "snaprs._core",
    "SnapCurve": "snaprs.curves",
    "SnapCurves": "snaprs.curves",
    "Spot": "snaprs.curves",
    "snap_curves": "snaprs.curves",
    "YellowThreshold": "snaprs.curves",
    "yellow_threshold": "snaprs.curves",
    "DomainMap": "snaprs.domains",
    "domain_map": "snaprs.domains",
    "DynamicSnap": "snaprs.dynamics",
    "RodHistory": "snaprs.dynamics",
    "RodShape": "snaprs.dynamics",
    "simulate_rod": "snaprs.dynamics",
    "EnergyRelease": "snaprs.energy",
    "Landing": "snaprs.energy",
    "energy_release": "snaprs.energy",
    "landing": "snaprs.energy",
    "SelfContact": "snaprs._core",
    "Equilibrium": "snaprs.equilibria",
    "equilibria": "snaprs.equilibria",
    "equilibria_AS": "snaprs.equilibria",
    "equilibria_batch": "snaprs.equilibria",
    "ConvergenceError": "snaprs.errors",
    "DomainError": "snaprs.errors",
    "NumericalError": "snaprs.errors",
    "ResolutionError": "snaprs.errors",
    "SceneError": "snaprs.errors",
    "SceneWarning": "snaprs.errors",
    "SnaprsError": "snaprs.errors",
    "GreyLine": "snaprs.maps",
    "StableMap": "snaprs.maps",
    "grey_lines": "snaprs.maps",
    "stable_map": "snaprs.maps",
    "Branch": "snaprs.paths",
    "Event": "snaprs.paths",
    "Path": "snaprs.paths",
    "follow": "snaprs.paths",
    "SceneResult": "snaprs.scenes.result",
    "run_scene": "snaprs.scenes.run",
    "run_scenes": "snaprs.scenes.run",
    "Stability": "snaprs.stability",
    "stability_batch": "snaprs.stability",
    "stable_equilibria": "snaprs.stability",
    "stable_equilibria_batch": "snaprs.stability",
    "SnapSurface": "snaprs.surface",
    "SurfaceSection": "snaprs.surface",
    "snap_surface": "snaprs.surface",
}

#: submodules reachable as attributes of ``snaprs`` without their own import, as before
#: the names became lazy (``snaprs.maps.WARM`` after a bare ``import snaprs``)
_SUBMODULES = frozenset({"_core", "contact", "curves", "data", "domains", "dynamics",
                         "energy", "equilibria", "errors", "maps", "paths", "scenes",
                         "special", "stability", "surface", "validation"})


def __getattr__(name: str) -> object:
    """Imports a public name (or a submodule) on first use (PEP 562) and caches it."""
    home = _HOME.get(name)
    if home is not None:
        value: object = getattr(importlib.import_module(home), name)
    elif name in _SUBMODULES:
        value = importlib.import_module(f"snaprs.{name}")
    else:
        raise AttributeError(f"module 'snaprs' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    """The public names, loaded or not, the submodules and the module's own dunders."""
    dunders = {n for n in globals() if n.startswith("__") and n.endswith("__")}
    return sorted(dunders | set(__all__) | _SUBMODULES)


class _Package(types.ModuleType):
    """The module type of ``snaprs``: ``snaprs.equilibria`` stays the function, as in the
    eager package, when the submodule of that name is imported (the import system binds a
    submodule as an attribute of its package; that one binding is dropped here, and the
    submodule stays ``sys.modules["snaprs.equilibria"]``)."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "equilibria" and isinstance(value, types.ModuleType):
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
