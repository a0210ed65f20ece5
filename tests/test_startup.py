"""A cheap start: ``import snaprs`` and the command line's ``--help`` and usage errors load
neither numpy nor the native module; the package's names load on first use (PEP 562) and
are the same objects as before."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import snaprs

HEAVY = ("numpy", "snaprs._core", "matplotlib", "scipy", "mpmath", "tqdm")


def loaded_after(code: str) -> list[str]:
    """The heavy modules in ``sys.modules`` after ``code`` runs in a fresh interpreter."""
    probe = (
        f"{code}\n"
        "import json, sys\n"
        f"heavy = {HEAVY!r}\n"
        "print(json.dumps(sorted(m for m in sys.modules\n"
        "                        if m.split('.')[0] in heavy or m in heavy)))"
    )
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return list(json.loads(r.stdout.strip().splitlines()[-1]))


def test_import_snaprs_and_snaprs_cli_load_neither_numpy_nor_the_native_module() -> None:
    assert loaded_after("import snaprs") == []
    assert loaded_after("import snaprs.cli") == []


@pytest.mark.parametrize("argv", [["--help"], ["solve", "--help"], ["nonsense"],
                                  ["map", "--d", "not-a-number"], []])
def test_help_and_usage_errors_load_neither_numpy_nor_the_native_module(
    argv: list[str],
) -> None:
    code = (
        "import sys\n"
        "from snaprs.cli import main\n"
        "try:\n"
        f"    main({argv!r})\n"
        "except SystemExit as e:\n"
        "    assert e.code in (0, 2), e.code\n"
        "else:\n"
        "    raise AssertionError('no SystemExit')\n"
    )
    assert loaded_after(code) == []


def test_python_m_snaprs_help_loads_neither() -> None:
    code = (
        "import runpy, sys\n"
        "sys.argv = ['snaprs', '--help']\n"
        "try:\n"
        "    runpy.run_module('snaprs', run_name='__main__')\n"
        "except SystemExit as e:\n"
        "    assert e.code == 0\n"
    )
    assert loaded_after(code) == []


def test_every_public_name_loads_on_first_use() -> None:
    code = (
        "import snaprs\n"
        "names = {n: getattr(snaprs, n) for n in snaprs.__all__}\n"
        "from snaprs.paths import follow\n"
        "from snaprs.equilibria import equilibria\n"
        "assert names['follow'] is follow and names['equilibria'] is equilibria\n"
    )
    assert "numpy" in loaded_after(code)


def test_the_lazy_names_are_the_submodules_objects() -> None:
    from snaprs import Equilibrium, Path, equilibria, special, stable_map
    from snaprs._core import Equilibrium as CoreEquilibrium
    from snaprs.maps import stable_map as maps_stable_map
    from snaprs.paths import Path as PathsPath

    assert Equilibrium is CoreEquilibrium and Path is PathsPath
    assert stable_map is maps_stable_map
    assert callable(equilibria) and special.__name__ == "snaprs.special"
    assert snaprs.__version__ == snaprs._core.__version__
    assert set(snaprs.__all__) <= set(dir(snaprs))
    with pytest.raises(AttributeError, match="no attribute 'nonsense'"):
        snaprs.nonsense  # noqa: B018


def test_snaprs_equilibria_stays_the_function_after_its_submodule_is_imported() -> None:
    code = (
        "import importlib, snaprs\n"
        "importlib.import_module('snaprs.stability')\n"  # imports snaprs.equilibria
        "import snaprs.equilibria\n"
        "assert callable(snaprs.equilibria), snaprs.equilibria\n"
        "assert snaprs.equilibria.__module__ == 'snaprs.equilibria'\n"
        "assert len(snaprs.equilibria(0.6, 0.3, -0.5)) > 0\n"
        "from snaprs import equilibria\n"
        "assert equilibria is snaprs.equilibria\n"
    )
    loaded_after(code)
