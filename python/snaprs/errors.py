"""Exceptions raised by snaprs.

Every error that crosses the Python boundary is one of these (the Rust core never panics
into Python). ``DomainError`` is also a ``ValueError`` so that generic callers can catch
bad input the usual way.
"""

from __future__ import annotations

__all__ = [
    "ConvergenceError",
    "DomainError",
    "NumericalError",
    "ResolutionError",
    "SnaprsError",
]


class SnaprsError(Exception):
    """Base class of every snaprs-specific exception."""


class DomainError(SnaprsError, ValueError):
    """An argument is NaN, infinite, or outside the range the function is defined on.

    The message names the function, the argument and the allowed range.
    """


class ConvergenceError(SnaprsError, ArithmeticError):
    """An iterative solve did not converge to the requested tolerance."""


class ResolutionError(SnaprsError, ArithmeticError):
    """A quantity is beyond what the discretisation resolves (for example the stability of
    an equilibrium under a tension ``gamma l`` above the resolved range); the message names
    the quantity and the limit."""


class NumericalError(SnaprsError, ArithmeticError):
    """A numerical evaluation failed on valid input (for example a field of an equilibrium
    whose elliptic functions cannot be evaluated there, or the rotation profile a stability
    judgement samples); the message names the quantity. Also an ``ArithmeticError``, as
    these failures were before this class existed."""
