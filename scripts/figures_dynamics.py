"""Fig. snapex1 of the paper (Sect. 5.2): the dynamic strip (snaprs.simulate_rod, paper
damping, EA = 1e6 B/l^2, 100 elements) over the quasi-static model (snaprs.follow).

Left: M_l against theta_S for Sim. I (d = 0.4 and 0.8, theta_A = 0.16 pi, the cycle
theta_S 0 -> pi/2 -> -pi/2 -> 0 at Omega = 0.01, 0.1, 1). Right: R_x against d/l for
Sim. II (theta_S = pi/8 and pi/4, theta_A = 0.16 pi, from d = 0.336 at Delta = 0.001, 0.01,
0.1; lengthening for the paper's 0.637 T / Delta, shortening stopped at d = 0.05, since the
paper's duration would make d negative). Writes docs/figures/snapex1.png.

    python scripts/figures_dynamics.py [--out docs/figures/snapex1.png]
"""

from __future__ import annotations

import argparse
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import snaprs
from snaprs import Path

THETA_A = 0.16 * np.pi
PAPER = {"rayleigh_mass": 8.25e-3, "rayleigh_stiffness": 6.06e-3, "axial_stiffness": 1e6}
EFFECTS = ("inertia", "damping", "extensibility")
COLOURS = {0: "tab:green", 1: "tab:orange", 2: "tab:red"}
D_SHORT = 0.05


def sim_one(ax: plt.Axes, d: float) -> None:
    verts = [(d, THETA_A, 0.0), (d, THETA_A, np.pi / 2), (d, THETA_A, -np.pi / 2),
             (d, THETA_A, 0.0)]
    b = snaprs.follow(Path.AS(verts), "buckled", p=0)
    start = b.states[0]
    for i, om in enumerate((0.01, 0.1, 1.0)):
        tr = np.pi / (2 * om)
        ts = np.array([0.0, np.pi / 2, -np.pi / 2, 0.0])
        t0 = time.perf_counter()
        h = snaprs.simulate_rod([0, tr, 3 * tr, 4 * tr], d, THETA_A - ts, THETA_A + ts, start,
                                effects=EFFECTS, sample_every=min(0.05, 0.01 / om), **PAPER)
        print(f"Sim. I d = {d}, Omega = {om}: {time.perf_counter() - t0:.1f} s, "
              f"snap theta_S = {h.snap.theta_S if h.snap else None}")
        ax.plot(h.theta_S, h.M_l, color=COLOURS[i], lw=0.8, label=f"Omega = {om}")
    ax.plot(0.5 * (b.theta_l - b.theta_0), b.M_l, "k.", ms=1.5, label="quasi-static")
    ax.set_xlabel("theta_S")
    ax.set_ylabel("M_l  [B/l]")
    ax.set_title(f"Sim. I, d/l = {d}, theta_A = 0.16 pi", fontsize=9)
    ax.legend(fontsize=7)


def sim_two(ax: plt.Axes, theta_s: float) -> None:
    d0 = 0.336
    for sign, d1 in ((1, d0 + 0.637), (-1, D_SHORT)):
        qs = snaprs.follow(Path.AS([(d0, THETA_A, theta_s), (d1, THETA_A, theta_s)]),
                           "buckled", p=0)
        start = qs.states[0]
        for i, delta in enumerate((0.001, 0.01, 0.1)):
            tf = abs(d1 - d0) / delta
            t0 = time.perf_counter()
            h = snaprs.simulate_rod([0, tf], [d0, d1], THETA_A - theta_s, THETA_A + theta_s,
                                    start, effects=EFFECTS, sample_every=min(0.05, tf / 2000),
                                    **PAPER)
            print(f"Sim. II theta_S = {theta_s:.4f}, Delta = {sign * delta}: "
                  f"{time.perf_counter() - t0:.1f} s, snap d = {h.snap.d if h.snap else None}")
            ax.plot(h.d, h.R_x, color=COLOURS[i], lw=0.8,
                    label=f"Delta = {delta}" if sign > 0 else None)
        ax.plot(qs.d, qs.R_x, "k.", ms=1.5, label="quasi-static" if sign > 0 else None)
    ax.set_xlabel("d / l")
    ax.set_ylabel("R_x  [B/l^2]")
    ax.set_title(f"Sim. II, theta_S = {theta_s / np.pi:.3g} pi, theta_A = 0.16 pi", fontsize=9)
    ax.legend(fontsize=7)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="docs/figures/snapex1.png")
    a = p.parse_args()
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    sim_one(axes[0, 0], 0.4)
    sim_one(axes[1, 0], 0.8)
    sim_two(axes[0, 1], np.pi / 8)
    sim_two(axes[1, 1], np.pi / 4)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
