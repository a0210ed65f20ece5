"""Stability of the equilibria (paper Sect. 3.1).

An equilibrium is stable when the second variation of the energy (eqn varia2) is positive
definite on the perturbations that keep the ends fixed (``phi(0) = phi(l) = 0`` and the
isoperimetric constraints, eqns isoperim): equivalently when ``det A(zeta)`` of eqn solveeq2
has no root for ``zeta`` in ``[0, 1]``. ``Equilibrium.stability()`` returns a
:class:`Stability` with:

- ``verdict``: ``"stable"`` (no root in ``[0, 1]``), ``"unstable"`` (a root in ``(0, 1)``) or
  ``"critical"`` (a root only at ``zeta = 1``, within its estimated accuracy; then
  ``variations`` holds the third to sixth variations on the eigenfunction, eqn after
  solveeq2, and ``critical_stable`` what they decide by the paper's rule: the variations
  along the eigenfunction itself, without the second-order correction that keeps the
  constraints, which can mislead at a subcritical pitchfork; for a critical full period,
  null curvature at both ends, ``reduced_quartic`` holds the energy reduced onto the
  constraint manifold along the sliding mode, ``c_4`` of ``E(eps) - E(0) = c_4 eps^4``,
  and its sign decides instead: docs/yellow_spots.md; for a critical loop between
  straight tails, its one root at 1 the loop's slide along the strip, ``loop_slide`` holds
  ``K = d^2 V / d delta^2`` of the energy reduced along that slide (``B/l^3``, the loop's
  centre moved by ``delta l``; ``loop_slide_ln`` its ``ln |K|``), whose sign decides:
  rust/stability/src/slide.rs), ``decided_by`` (``"eigenvalues"``, ``"reduced quartic"``,
  ``"loop slide"``, ``"higher variations"`` or ``"undecided"``), and ``stable``. A root so
  close to 1 that neither discretisation resolves its side (the count of roots below 1
  disagrees with the sign change of ``det A``) is also ``"critical"``, with
  ``ambiguous = True``;
- ``zeta_roots`` (each refined to 1e-12), ``double_roots``, ``n_unstable`` (the number of
  unstable modes);
- ``min_eigenvalue`` and ``morse_index``: the independent Galerkin cross-check (the
  constrained second variation on a sine basis; its eigenvalues are ``1 - 1/zeta``).

How the roots are found: ``det A`` and its exact ``zeta``-derivative come from a Numerov
integration of the three problems of eqn solveeq2 (the equilibrium sampled once), with the
three solutions re-orthonormalised every 8 steps so that tension does not drown the
determinant in cancellation. A counting function, the number of eigenvalues below
``zeta`` from the inertia of the discretised constrained form (Sturm pivots minus the index
of the 2 x 2 constraint matrix), says how many roots each interval of the scan holds, so
close pairs and tangencies are isolated, not stepped over. Under high load
(``gamma l > 64``, the strip next to taut) the shooting no longer resolves a loop between
straight parts, and the equilibrium is judged on a graded grid, fine in its boundary layers
(the ends and the loops), by the counting function alone: each eigenvalue next to 1
extrapolated from the grid halved twice, the higher variations from the eigenfunction of
the discrete form (``rust/stability/src/grid.rs``, ``graded.rs``); every equilibrium with
``m <= 2`` up to ``gamma l ~ 1e7`` gets a verdict.
"""

from __future__ import annotations

from numpy.typing import ArrayLike

from snaprs import _core
from snaprs._core import Equilibrium, Stability
from snaprs.equilibria import at_ends, batch_at_ends

__all__ = ["Stability", "stability_batch", "stable_equilibria", "stable_equilibria_batch"]


def stable_equilibria(d: float, theta_0: float, theta_l: float, *, m_max: int = 2,
                      resolution: tuple[int, int] = (24, 24)) -> list[Equilibrium]:
    """The stable equilibria among :func:`snaprs.equilibria` with the same arguments, in its
    order (paper Sect. 3.1, eqn solveeq2; only ``m <= 2`` can be stable), each judged as
    ``Equilibrium.stability()`` judges it.

    Raises:
        DomainError: bad input. ResolutionError: an equilibrium under a load beyond the
            resolved range (boundary layers finer than the graded grid holds: many loops
            under high load; every equilibrium with ``m <= 2`` up to ``gamma l ~ 1e7`` is
            judged).
    """
    return at_ends(d, theta_0, theta_l, m_max, resolution, stable=True)


def stable_equilibria_batch(d: ArrayLike, theta_0: ArrayLike, theta_l: ArrayLike, *,
                            m_max: int = 2, threads: int | None = None,
                            resolution: tuple[int, int] = (24, 24)) -> list[list[Equilibrium]]:
    """:func:`stable_equilibria` at many end conditions (arrays broadcast against each other,
    flattened in C order), in parallel Rust threads with the GIL released; the result does
    not depend on ``threads``. Interruptible (Ctrl-C) between blocks of 512 points."""
    return batch_at_ends(d, theta_0, theta_l, m_max, threads, resolution, stable=True)


def stability_batch(
    equilibria: list[Equilibrium], *, cross_check: bool = False, threads: int | None = None
) -> list[Stability]:
    """``e.stability(cross_check=...)`` for many equilibria, in parallel Rust threads with
    the GIL released; the result does not depend on ``threads``."""
    return _core.stability_batch(list(equilibria), bool(cross_check), threads)
