"""The README's Python examples run as written: every ```python block, in order, in one
namespace (as a reader would type them into one session), in a scratch directory (they
write figures and files) with matplotlib's non-interactive backend."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.DOTALL | re.MULTILINE)


def python_blocks() -> list[str]:
    return BLOCK.findall(README.read_text(encoding="utf-8"))


def test_the_readme_has_python_examples() -> None:
    assert len(python_blocks()) >= 5


def test_the_readme_python_blocks_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {"__name__": "readme"}
    try:
        for i, code in enumerate(python_blocks()):
            try:
                exec(compile(code, f"README.md, python block {i + 1}", "exec"), namespace)
            except Exception as e:  # pragma: no cover - the failure is the message
                raise AssertionError(
                    f"README.md python block {i + 1} fails: {type(e).__name__}: {e}\n{code}"
                ) from e
    finally:
        plt.close("all")
