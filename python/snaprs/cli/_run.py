"""``snaprs run``: scenes from TOML files (paper Sect. 5.2; issue 14), their events and the
files written.

The handler; its arguments are defined in :mod:`snaprs.cli`. Progress goes to stderr (a
bar on a terminal); Ctrl-C stops the run, exit code 130, nothing written.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

__all__ = ["run"]


@contextmanager
def _bar(name: str, enabled: bool) -> Iterator[Callable[[float], None] | None]:
    """A tqdm bar on stderr fed with the fraction done (None where disabled)."""
    if not enabled:
        yield None
        return
    from tqdm import tqdm  # type: ignore[import-untyped]

    with tqdm(total=100, desc=name, unit="%", leave=False, file=sys.stderr,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}]") as bar:

        def update(fraction: float) -> None:
            done = round(100 * min(max(fraction, 0.0), 1.0), 1)
            if done > bar.n:
                bar.update(done - bar.n)

        yield update


def _line(e: Any) -> str:
    text = (f"  {e.kind:<12} t = {e.t:.10g}  d = {e.d:.6g}  theta_A = {e.theta_A:.8g}  "
            f"theta_S = {e.theta_S:.8g}")
    if e.snap_type is not None:
        text += f"  type {e.snap_type}"
    if e.energy_release is not None:
        text += f"  energy released {e.energy_release:.6g}"
    if e.kinetic is not None:
        text += f"  kinetic {e.kinetic:.4g}"
    qs = e.quasi_static
    if e.kind == "snap" and e.engine == "dynamic":
        text += ("  (quasi-static: none)" if qs is None else
                 f"  (quasi-static t = {qs.t:.10g}, d = {qs.d:.6g}, theta_S = {qs.theta_S:.8g})")
    return text


def run(args: argparse.Namespace) -> int:
    import warnings

    from snaprs.errors import SceneWarning
    from snaprs.scenes.outputs import summary, units_of
    from snaprs.scenes.run import run_scene
    from snaprs.scenes.validate import load

    # every scene validated before any runs; the keys a scene gives that no named effect
    # uses (a SceneWarning) printed once each, to stderr
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SceneWarning)
        scenes = [load(f) for f in args.scene]
    for w in caught:
        if issubclass(w.category, SceneWarning):
            print(f"snaprs run: warning: {w.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    several = len(scenes) > 1
    progress = args.progress or (not args.no_progress and sys.stderr.isatty())
    docs = []
    for s in scenes:
        out = None
        if args.output is not None:
            out = Path(args.output) / s.name if several else Path(args.output)
        try:
            with _bar(s.name, progress) as update:
                r = run_scene(s, out=out, progress=update)
        except KeyboardInterrupt:
            print(f"snaprs run: {s.name}: interrupted, nothing written", file=sys.stderr)
            return 130
        docs.append(summary(r, list(r.files)))
        if args.json:
            continue
        units = units_of(r, ["t", "d", "theta_A"])
        print(f"scene {s.name}: {s.engine}, effects {list(s.effects) or 'none'}, "
              f"{len(r.curves['t'])} samples in {r.seconds * 1e3:.1f} ms "
              f"(t in {units['t'] or 'the scene parameter'}, d in {units['d']}, angles in "
              f"{units['theta_A']})")
        for e in r.events:
            print(_line(e))
        if not r.events:
            print("  no events")
        for f in r.files:
            print(f"  wrote {f}", file=sys.stderr)
    if args.json:
        print(json.dumps({"command": "run", "scenes": docs}, allow_nan=False))
    return 0
