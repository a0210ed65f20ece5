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
    "SceneError",
    "SceneWarning",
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


class SceneError(SnaprsError, ValueError):
    """A scene (a TOML file or its dict, :func:`snaprs.run_scene`) that cannot run: an
    unknown key, a value of the wrong type or out of range, an effect whose property is
    missing, a path leaving ``0 <= d <= l``, inconsistent units, or TOML that does not
    parse. Raised before anything runs or is written.

    The message names the key (a dotted path such as ``ends.segments[2].d``) and, for a
    file, the line where it is found; ``key``, ``line`` (1-based, None where unknown) and
    ``source`` (the file, None for a dict) hold them."""

    def __init__(self, message: str, *, key: str | None = None, line: int | None = None,
                 source: str | None = None) -> None:
        where = source or "scene"
        if line is not None:
            where += f":{line}"
        text = f"{where}: {key}: {message}" if key else f"{where}: {message}"
        super().__init__(text)
        self.key = key
        self.line = line
        self.source = source
        self.reason = message

    def __reduce__(self) -> tuple[object, ...]:
        return (_scene_error, (self.reason, self.key, self.line, self.source))


class SceneWarning(UserWarning):
    """A scene that runs but gives keys no named effect uses (for example
    ``strip.axial_stiffness`` without the effect ``extensibility``: the rod stays
    inextensible). Issued once per scene by :func:`snaprs.scenes.load` (and so by
    :func:`snaprs.run_scene`), naming each key and the effect that would use it; the keys
    are also in ``Scene.ignored``."""


def _scene_error(message: str, key: str | None, line: int | None,
                 source: str | None) -> SceneError:
    """Rebuilds a pickled :class:`SceneError` (process executors send errors back)."""
    return SceneError(message, key=key, line=line, source=source)
