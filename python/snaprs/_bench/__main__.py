"""``python -m snaprs._bench``: the same as ``python -m snaprs.bench``."""

from snaprs._bench.cli import main

raise SystemExit(main())
