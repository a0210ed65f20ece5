"""``import``: what starting snaprs costs, the console script itself included.

The yardstick is a bare interpreter, ``python -c pass``, timed the same way: every figure is
the median wall time of ``repeat`` fresh processes. ``snaprs --help`` and a usage error
(``snaprs nonsense``, exit code 2) run the installed console script, as a new user would;
their ratio to the bare interpreter is what the start-up is held to (within 2x).
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import sysconfig
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["bench_import", "console_script", "print_import"]


def console_script() -> str | None:
    """The ``snaprs`` console script of this interpreter's environment, else the one on
    ``PATH``, else ``None``."""
    name = "snaprs.exe" if sys.platform == "win32" else "snaprs"
    here = Path(sysconfig.get_path("scripts")) / name
    if here.is_file():
        return str(here)
    return shutil.which("snaprs")


def _median_ms(cmd: Sequence[str], repeat: int, ok: Sequence[int] = (0,)) -> float:
    """Median wall time of ``repeat`` runs of ``cmd``, in milliseconds (one warm-up run
    first, so the page cache holds the files)."""
    times = []
    for i in range(repeat + 1):
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, check=False)
        dt = time.perf_counter() - t0
        if r.returncode not in ok:
            raise RuntimeError(f"{' '.join(cmd)} exited with {r.returncode}: {r.stderr!r}")
        if i:
            times.append(dt)
    return statistics.median(times) * 1e3


def bench_import(repeat: int = 7) -> dict[str, Any]:
    """Start-up times in milliseconds (medians of ``repeat`` runs).

    ``python_c_pass_ms``: the bare interpreter; ``script_help_ms`` and
    ``script_usage_error_ms``: the console script (``None`` where it is not installed) and
    their ratios to the bare interpreter; ``import_snaprs_ms`` (the package alone, its
    names load on first use), ``first_use_ms`` (``snaprs.equilibria`` looked up: numpy and
    the native module), ``cli_help_ms`` (``main(['--help'])`` in-process) and
    ``import_numpy_ms``, each minus the bare interpreter."""
    py = sys.executable
    base = _median_ms([py, "-c", "pass"], repeat)

    def extra(code: str) -> float:
        return _median_ms([py, "-c", code], repeat) - base

    script = console_script()
    out: dict[str, Any] = {"python_c_pass_ms": base, "script": script}
    if script is not None:
        help_ms = _median_ms([script, "--help"], repeat)
        usage_ms = _median_ms([script, "nonsense"], repeat, ok=(2,))
        out.update({"script_help_ms": help_ms, "script_help_ratio": help_ms / base,
                    "script_usage_error_ms": usage_ms, "script_usage_error_ratio": usage_ms / base})
    else:
        out.update({"script_help_ms": None, "script_help_ratio": None,
                    "script_usage_error_ms": None, "script_usage_error_ratio": None})
    out.update({
        "import_snaprs_ms": extra("import snaprs"),
        "first_use_ms": extra("import snaprs; snaprs.equilibria"),
        "cli_help_ms": extra("import sys; sys.argv=['snaprs','--help']\n"
                             "from snaprs.cli import main\ntry: main()\nexcept SystemExit: pass"),
        "import_numpy_ms": extra("import numpy"),
    })
    return out


def print_import(r: dict[str, Any], repeat: int) -> None:
    print(f"start-up, median of {repeat} runs; the bare interpreter `python -c pass` takes "
          f"{r['python_c_pass_ms']:.1f} ms")
    if r["script"] is None:
        print("console script `snaprs` not found (not installed in this environment?)")
    else:
        print(f"{'`snaprs --help`':<28} {r['script_help_ms']:8.1f} ms  "
              f"{r['script_help_ratio']:5.2f}x the bare interpreter  ({r['script']})")
        print(f"{'`snaprs nonsense` (usage)':<28} {r['script_usage_error_ms']:8.1f} ms  "
              f"{r['script_usage_error_ratio']:5.2f}x the bare interpreter")
    print("in-process, minus the bare interpreter:")
    for key in ("import_snaprs_ms", "first_use_ms", "cli_help_ms", "import_numpy_ms"):
        print(f"  {key:<20} {r[key]:8.1f} ms")
