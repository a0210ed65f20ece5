"""``python -m snaprs.bench special|import|equilibria|stability|maps|paths``.

Only this command: the benchmarks live in the private package :mod:`snaprs._bench` (not
API, never loaded by ``import snaprs``); this module keeps their documented command.
"""

from __future__ import annotations

__all__: list[str] = []

if __name__ == "__main__":
    from snaprs._bench.cli import main

    raise SystemExit(main())
