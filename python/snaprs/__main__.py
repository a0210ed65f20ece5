"""``python -m snaprs``: the same command line as ``snaprs``."""

from snaprs.cli import main

raise SystemExit(main())
