"""Writing a scene's outputs (its ``[outputs]`` table) after a successful run, in the
scene's units: curves and energies as CSV (one header row of names; the units are in the
summary), events and the summary as strict JSON, shapes and every response array as NPZ,
figures as PNG. Nothing is written before the run has finished."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from snaprs.scenes.keys import CURVE_KINDS
from snaprs.scenes.result import SceneResult
from snaprs.scenes.scene import Outputs

__all__ = ["summary", "write"]


def _jsonable(v: Any) -> Any:
    if isinstance(v, float | np.floating):
        x = float(v)
        return x if math.isfinite(x) else str(x)
    if isinstance(v, np.integer | np.bool_):
        return v.item()
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def _csv(path: Path, curves: dict[str, np.ndarray], names: list[str]) -> None:
    cols = [np.asarray(curves[n], dtype=float) for n in names]
    with path.open("w", encoding="utf-8") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*cols, strict=True):
            f.write(",".join(f"{v:.17g}" for v in row) + "\n")


def units_of(result: SceneResult, names: list[str] | None = None) -> dict[str, str]:
    """The unit of each response quantity (``""`` for pure numbers)."""
    u = result.scene.units
    out = {}
    for n in names if names is not None else list(result.curves):
        kind = CURVE_KINDS[n]
        out[n] = "" if kind is None else u.label(kind)
    return out


def summary(result: SceneResult, files: list[str] | None = None) -> dict[str, Any]:
    """The run as one JSON-ready document: the scene, its engine and effects, the events
    (a dynamic snap with its quasi-static one), the units, the wall time, the files."""
    s = result.scene
    doc: dict[str, Any] = {
        "scene": s.name, "source": s.source, "engine": s.engine, "effects": list(s.effects),
        "seconds": result.seconds, "samples": len(result.curves["t"]),
        "units": units_of(result),
        "events": [e.as_dict() for e in result.events],
        "ignored": list(s.ignored), "files": files or [],
    }
    if result.engine == "dynamic":
        doc["quasi_static_events"] = [e.as_dict() for e in result.quasi_static_events]
        h = result.history
        doc["rod"] = {"elements": getattr(h, "elements", None), "dt": getattr(h, "dt", None),
                      "steps": getattr(h, "steps", None),
                      "newton_iterations": getattr(h, "newton_iterations", None)}
    return dict(_jsonable(doc))


def write(result: SceneResult, out: Path, outputs: Outputs) -> list[str]:
    """Writes ``outputs`` of ``result`` into the directory ``out`` (made if needed);
    returns the files written."""
    from snaprs.scenes import plot

    out = out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    files: list[str] = []
    dynamic = result.engine == "dynamic"
    if outputs.curves:
        names = ["t", *[n for n in outputs.curves if n != "t"]]
        p = out / outputs.curves_file
        _csv(p, result.curves, names)
        files.append(str(p))
        if dynamic:
            qs_names = [n for n in names if n in result.quasi_static]
            q = p.with_name(p.stem + "_quasi_static" + p.suffix)
            _csv(q, result.quasi_static, qs_names)
            files.append(str(q))
    if outputs.energies:
        names = ["t", "energy", *(["kinetic", "dissipated", "work"] if dynamic else [])]
        p = out / outputs.energies
        _csv(p, result.curves, names)
        files.append(str(p))
    if outputs.shapes_at and result.shapes:
        p = out / outputs.shapes
        sh = result.shapes
        np.savez(p, t=np.array([x.t for x in sh]), s=np.stack([x.s for x in sh]),
                 x=np.stack([x.x for x in sh]), y=np.stack([x.y for x in sh]),
                 theta=np.stack([x.theta for x in sh]))
        files.append(str(p))
    if outputs.npz:
        p = out / outputs.npz
        arrays = dict(result.curves)
        arrays.update({f"quasi_static_{k}": v for k, v in result.quasi_static.items()}
                      if dynamic else {})
        np.savez(p, **arrays)  # type: ignore[arg-type]
        files.append(str(p))
    for f in outputs.figures:
        files.append(plot.save(result, out / f.file, x=f.x, y=f.y))
    if outputs.events:
        p = out / outputs.events
        doc = {"scene": result.scene.name, "engine": result.engine,
               "units": units_of(result, ["t", "d", "theta_0", "energy"]),
               "events": [e.as_dict() for e in result.events]}
        if dynamic:
            doc["quasi_static_events"] = [e.as_dict() for e in result.quasi_static_events]
        p.write_text(json.dumps(_jsonable(doc), indent=1, allow_nan=False) + "\n",
                     encoding="utf-8")
        files.append(str(p))
    if outputs.summary:
        p = out / outputs.summary
        files.append(str(p))
        p.write_text(json.dumps(summary(result, files), indent=1, allow_nan=False) + "\n",
                     encoding="utf-8")
    return files
