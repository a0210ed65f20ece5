"""The benchmarks (private: ``import snaprs`` never loads this package, and nothing here is
API). Run them as
``python -m snaprs.bench special|import|equilibria|stability|maps|paths|surfaces|scenes``
(needs the ``bench`` extra: scipy for the side-by-side comparison, mpmath for the error
column). Benchmarks print figures; they assert nothing (the tests check correctness).

Why here and not in a top-level ``benches/``: they measure the installed build, the
``snaprs`` console script included (``import``), so they ship with it and run without a
source tree; the underscore keeps them out of the package's public surface.

One module a stage: :mod:`~snaprs._bench.special`, :mod:`~snaprs._bench.startup`
(``import``), :mod:`~snaprs._bench.equilibria`, :mod:`~snaprs._bench.stability`,
:mod:`~snaprs._bench.maps`, :mod:`~snaprs._bench.paths`, :mod:`~snaprs._bench.surfaces`,
:mod:`~snaprs._bench.scenes` (the dynamic strip); :mod:`~snaprs._bench.cli` the command line.
"""

from __future__ import annotations

from snaprs._bench.cli import main
from snaprs._bench.equilibria import bench_equilibria
from snaprs._bench.maps import bench_maps
from snaprs._bench.paths import bench_paths
from snaprs._bench.scenes import bench_scenes
from snaprs._bench.special import bench_special
from snaprs._bench.stability import bench_stability
from snaprs._bench.startup import bench_import
from snaprs._bench.surfaces import bench_surfaces

__all__ = ["bench_equilibria", "bench_import", "bench_maps", "bench_paths", "bench_scenes",
           "bench_special", "bench_stability", "bench_surfaces", "main"]
