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
- :func:`snaprs.domain_map` -- the domain maps per ``p``: the state reached from the buckled
  shape at each point of the ``theta_A - theta_S`` plane.
- :mod:`snaprs.errors` -- the exceptions snaprs raises.

``import snaprs`` loads neither matplotlib nor scipy: plotting is imported on demand.
"""

from __future__ import annotations

from snaprs import special
from snaprs._core import __version__
from snaprs.curves import SnapCurve, SnapCurves, Spot, snap_curves
from snaprs.domains import DomainMap, domain_map
from snaprs.equilibria import Equilibrium, equilibria, equilibria_AS, equilibria_batch
from snaprs.errors import ConvergenceError, DomainError, ResolutionError, SnaprsError
from snaprs.maps import GreyLine, StableMap, grey_lines, stable_map
from snaprs.paths import Branch, Event, Path, follow
from snaprs.stability import (
    Stability,
    stability_batch,
    stable_equilibria,
    stable_equilibria_batch,
)

__all__ = [
    "Branch",
    "ConvergenceError",
    "DomainError",
    "DomainMap",
    "Equilibrium",
    "Event",
    "GreyLine",
    "Path",
    "ResolutionError",
    "SnapCurve",
    "SnapCurves",
    "SnaprsError",
    "Spot",
    "Stability",
    "StableMap",
    "__version__",
    "domain_map",
    "equilibria",
    "equilibria_AS",
    "equilibria_batch",
    "follow",
    "grey_lines",
    "snap_curves",
    "special",
    "stability_batch",
    "stable_equilibria",
    "stable_equilibria_batch",
    "stable_map",
]
