"""Bounds on the size-like arguments of the public functions (issue 15): each one just
outside its range raises ``snaprs.DomainError`` naming it, before anything is allocated,
and just inside it is accepted. The calls that could abort the interpreter if a bound were
missing (``snaprs.equilibria(0.5, 0, 0, m_max=10**9)`` asked for 48 GB) run in a
subprocess."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import snaprs
from snaprs import special as sp

M_MAX = 1000  # rust/elastica/src/limits.rs
BATCH_MAX = 1 << 23
THREADS_MAX = 1024

#: (name, code raising DomainError, the words the message must hold); run in one subprocess
OUTSIDE = {
    "equilibria m_max 10**9": ("snaprs.equilibria(0.5, 0, 0, m_max=10**9)",
                               ["m_max", "[0, 1000]"]),
    "equilibria m_max": ("snaprs.equilibria(0.5, 0, 0, m_max=1001)", ["m_max", "[0, 1000]"]),
    "equilibria m_max 2**40": ("snaprs.equilibria(0.5, 0, 0, m_max=2**40)", ["m_max"]),
    "equilibria m_max -1": ("snaprs.equilibria(0.5, 0, 0, m_max=-1)", ["m_max"]),
    "stable_equilibria m_max": ("snaprs.stable_equilibria(0.5, 0, 0, m_max=1001)",
                                ["m_max", "[0, 1000]"]),
    "equilibria resolution": ("snaprs.equilibria(0.5, 0, 0, resolution=(1025, 24))",
                              ["resolution", "[4, 1024]"]),
    "equilibria resolution low": ("snaprs.equilibria(0.5, 0, 0, resolution=(24, 3))",
                                  ["resolution"]),
    "equilibria frame": ("snaprs.equilibria(0.5, 0, 0, m_max=7, resolution=(1024, 1024))",
                         ["m_max, resolution", "samples"]),
    "equilibria_batch length": (
        f"n = {BATCH_MAX // 3 + 1}; z = np.zeros(n); "
        "snaprs.equilibria_batch(z + 0.5, z, z, m_max=2)", ["batch length", "split"]),
    "equilibria_batch m_max": ("snaprs.equilibria_batch([0.5], [0.0], [0.0], m_max=1001)",
                               ["m_max"]),
    "stable_map m_max": ("snaprs.stable_map(0.5, shape=(2, 2), m_max=1001)", ["m_max"]),
    "map_tiling na": ("snaprs._core.map_tiling(16385, 4, 16, 1)", ["na", "16384"]),
    "map_tiling coarse": ("snaprs._core.map_tiling(4, 4, 0, 1)", ["coarse"]),
    "map_tiling tile": ("snaprs._core.map_tiling(4, 4, 16, 0)", ["tile"]),
    "grey_lines m_max": ("snaprs.grey_lines(0.5, m_max=1001)", ["m_max"]),
    "domain_map m_max": ("snaprs.domain_map(0.5, p=0, shape=(2, 2), m_max=1001)", ["m_max"]),
    "snap_curves m_max": ("snaprs.snap_curves(0.5, m_max=1001)", ["m_max"]),
    "follow m_max": ("snaprs.follow(snaprs.Path.AS([(0.5, 0, 0), (0.5, 0.1, 0)]), "
                     "'buckled', p=0, m_max=1001)", ["m_max"]),
    "follow ds": ("snaprs.follow(snaprs.Path.AS([(0.5, 0, 0), (0.5, 0.1, 0)]), "
                  "'buckled', p=0, ds=9e-8)", ["ds", "1e-7"]),
    "landing m_max": ("e = snaprs.equilibria(0.5, 0.0, 0.0)[0]; "
                      "snaprs.landing(e, m_max=1001)", ["m_max"]),
    "ellipf threads": ("sp.ellipf(np.zeros(4), k=0.5, threads=1025)", ["threads", "1024"]),
    "ellipj threads": ("sp.ellipj(np.zeros(4), k=0.5, threads=1025)", ["threads"]),
    "equilibria_batch threads": (
        "snaprs.equilibria_batch([0.5], [0.0], [0.0], threads=10**6)", ["threads"]),
    "simulate_rod shapes_at": (
        "e = snaprs.equilibria(0.5, 0.0, 0.0)[0]; "
        "snaprs.simulate_rod([0.0, 1.0], [0.5, 0.5], [0.0, 0.0], [0.0, 0.0], e, "
        "effects={'inertia'}, elements=100_000, shapes_at=[0.5] * 1000)",
        ["shapes_at", "100000000"]),
    "simulate_rod elements": (
        "e = snaprs.equilibria(0.5, 0.0, 0.0)[0]; "
        "snaprs.simulate_rod([0.0, 1.0], [0.5, 0.5], [0.0, 0.0], [0.0, 0.0], e, "
        "effects={'inertia'}, elements=100_001)", ["elements", "100000"]),
    "Path.sampled n": ("snaprs.Path.sampled(lambda t: (0.5, t, 0.0), n=10**9)",
                       ["n", "1000000"]),
    # negative sizes: an OverflowError from pyo3's extraction of an unsigned integer before
    "equilibria resolution negative": ("snaprs.equilibria(0.5, 0, 0, resolution=(-1, 2))",
                                       ["resolution", "(-1, 2)"]),
    "equilibria_batch resolution negative": (
        "snaprs.equilibria_batch([0.5], [0.0], [0.0], resolution=(24, -1))", ["resolution"]),
    "stable_map resolution negative": (
        "snaprs.stable_map(0.5, shape=(2, 2), resolution=(-1, 2), progress=False)",
        ["resolution"]),
    "stable_map shape negative": ("snaprs.stable_map(0.5, shape=(-3, 4), progress=False)",
                                  ["shape"]),
    "domain_map shape negative": ("snaprs.domain_map(0.5, p=0, shape=(-3, 4))",
                                  ["shape", "(-3, 4)"]),
    "stable_map threads negative": (
        "snaprs.stable_map(0.5, shape=(2, 2), threads=-1, progress=False)", ["threads", "-1"]),
    "ellipf threads negative": ("sp.ellipf(np.zeros(4), k=0.5, threads=-1)",
                                ["threads", "-1"]),
    "ellipk threads negative": ("sp.ellipk(k=np.zeros(4), threads=-1)", ["threads"]),
    "ellipj threads negative": ("sp.ellipj(np.zeros(4), k=0.5, threads=-1)", ["threads"]),
    "equilibria_batch threads negative": (
        "snaprs.equilibria_batch([0.5], [0.0], [0.0], threads=-1)", ["threads", "-1"]),
    "stability_batch threads negative": (
        "snaprs.stability_batch(snaprs.equilibria(0.5, 0.0, 0.0), threads=-1)", ["threads"]),
    "domain_map threads negative": ("snaprs.domain_map(0.5, p=0, shape=(2, 2), threads=-1)",
                                    ["threads"]),
    "snap_curves threads negative": ("snaprs.snap_curves(0.5, threads=-1)", ["threads"]),
    "snap_curves points negative": ("snaprs.snap_curves(0.5, points=-1)", ["points", "-1"]),
}

SCRIPT = textwrap.dedent("""
    import json, sys
    import numpy as np
    import snaprs
    from snaprs import special as sp
    cases = json.loads(sys.argv[1])
    out = {}
    for name, code in cases.items():
        try:
            exec(code)
            out[name] = "no error"
        except snaprs.DomainError as e:
            out[name] = "DomainError: " + str(e)
        except Exception as e:
            out[name] = type(e).__name__ + ": " + str(e)
    print(json.dumps(out))
""")


@pytest.fixture(scope="module")
def outside() -> dict[str, str]:
    cases = {name: code for name, (code, _) in OUTSIDE.items()}
    run = subprocess.run([sys.executable, "-c", SCRIPT, json.dumps(cases)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, f"the interpreter died ({run.returncode}): {run.stderr[-2000:]}"
    return dict(json.loads(run.stdout.strip().splitlines()[-1]))


@pytest.mark.parametrize("name", sorted(OUTSIDE))
def test_just_outside_raises_domain_error_naming_the_argument(
        outside: dict[str, str], name: str) -> None:
    msg = outside[name]
    assert msg.startswith("DomainError: "), msg
    for word in OUTSIDE[name][1]:
        assert word in msg, (word, msg)


def test_m_max_at_its_bound_is_computed() -> None:
    # m = 1000 at the coarsest resolution: ~2000 families, a few seconds at most
    eqs = snaprs.equilibria(0.5, 0.3, 0.1, m_max=M_MAX, resolution=(4, 4))
    assert eqs and max(e.m for e in eqs) <= M_MAX
    assert snaprs.equilibria(0.5, 0.3, 0.1, m_max=0) == [
        e for e in snaprs.equilibria(0.5, 0.3, 0.1, m_max=2) if e.m == 0]


def test_resolution_at_its_bounds_is_computed() -> None:
    for res in [(4, 4), (1024, 4), (4, 1024)]:
        assert snaprs.equilibria(0.5, 0.3, 0.1, resolution=res) is not None


def test_batch_length_at_its_bound_passes_the_check() -> None:
    # the largest batch passes the bound: the next check (a bad d at its end) is what fails
    n = BATCH_MAX // 3
    z = np.zeros(n)
    d = z + 0.5
    d[-1] = 2.0
    with pytest.raises(snaprs.DomainError, match=f"index {n - 1}"):
        snaprs.equilibria_batch(d, z, z, m_max=2)


def test_threads_at_its_bound_is_accepted() -> None:
    x = np.linspace(0.0, 1.0, 8)
    assert np.array_equal(sp.ellipf(x, k=0.5, threads=THREADS_MAX), sp.ellipf(x, k=0.5))
    assert np.array_equal(sp.ellipf(x, k=0.5, threads=0), sp.ellipf(x, k=0.5))


def test_map_tiling_at_its_bounds() -> None:
    tiles = snaprs._core.map_tiling(16384, 1, 64, 1)
    assert len(tiles) == 256
    assert snaprs._core.map_tiling(1, 1, 1, 1) == [(0, 1, 0, 1)]
