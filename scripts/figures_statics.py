"""Regenerates the paper's static-result figures (Sects. 3.4, 3.5, 5.1) into docs/figures/
and prints the numbers the README quotes:

- Fig. deltaenergysnap1 (deltaenergysnap1.png): the energy released at snap type 1 along the
  type 1 curves for d in {0.05, 0.1, 0.2, ..., 0.9} and at theta_A = 0 against d, with the
  largest release (a 1-D optimisation in d);
- Fig. fig_selfcomp (fig_selfcomp.png): the first-contact curves at a few d inside the
  type 1 curves, and at theta_A = 0 the boundary of the self-intersecting states (blue)
  against the type 1 snap (orange), with the example shape at |theta_S| = pi/4;
- Fig. exp (exp.png): the critical theta_0 for theta_l = 0 from the paths of Exp. A and
  Exp. B and the snap curves' crossings of theta_A = -theta_S.

Everything is deterministic (no random input; the results do not depend on the threads).
Run: ``python scripts/figures_statics.py`` (a few minutes on one core).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from snaprs import contact, energy, validation
from snaprs.curves import snap_curves
from snaprs.paths import Path as LoadPath
from snaprs.paths import follow
from snaprs.plot_statics import plot_energy, plot_exp, plot_selfcomp

OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"


def fig_energy() -> None:
    curves = [energy.energy_release(d, points=41)
              for d in (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)]
    grid = np.linspace(0.02, 0.98, 49)
    sym = [energy.symmetric_release(float(x)) for x in grid]
    best = energy.max_symmetric_release(xtol=1e-6)
    fig = plot_energy(curves, grid, np.array([s.delta_E for s in sym]),
                      np.array([s.relative for s in sym]), best=(best.d, best.delta_E))
    fig.savefig(OUT / "deltaenergysnap1.png", dpi=110)
    print(f"largest Delta E at theta_A = 0: {best.delta_E:.6f} B/l at d = {best.d:.6f} l")
    for d in (0.25, 0.5, 0.9, 0.99):
        print(f"  Delta E / E_0 at d = {d}: {energy.symmetric_release(d).relative:.6f}")
    for r in curves:
        k = int(np.nanargmax(r.delta_E))
        print(f"  d = {r.d}: largest release along the curve at ratio {r.ratio[k]:.2e} "
              f"(Delta E = {r.delta_E[k]:.6f})")


def fig_selfcomp() -> None:
    d_start = contact.start_contact_d()
    d_meet = contact.contact_meets_snap()
    d_tip = contact.contact_tip_d()
    print(f"buckled start crosses itself below d = {d_start:.8f} l")
    print(f"first contact at the yellow spot (blue meets orange): d = {d_meet:.6f} l")
    print(f"largest d of a self-intersecting state before the type 1 snap: d = {d_tip:.5f} l")
    ds = np.concatenate([np.linspace(d_start + 1e-4, 0.245, 24), [d_tip - 2e-4]])
    enter, leave = [], []
    for d in ds:
        a, b, _ = contact.symmetric_interval(float(d))
        enter.append(a)
        leave.append(b)
    enter_a, leave_a = np.array(enter), np.array(leave)
    keep = np.isfinite(leave_a)
    # from the start's own contact on theta_S = 0, where it starts touching, round the tip,
    # where it stops touching, down to where that meets the snap (the critical state touches)
    meet = abs(energy.symmetric_snap(d_meet).theta_S)
    blue_d = np.concatenate([[d_start], ds, ds[keep][::-1], [d_meet]])
    blue_s = np.concatenate([[0.0], enter_a, leave_a[keep][::-1], [meet]])
    od = np.linspace(0.02, 0.5, 25)
    orange = np.array([abs(energy.symmetric_snap(float(x)).theta_S) for x in od])
    # along rays from the origin: the near side of each contact region
    curves = [contact.contact_curve(d, rays=24) for d in (0.16, 0.18, 0.2, 0.22, 0.24)]
    type1 = {}
    for c in curves:
        t1 = snap_curves(c.d, type2=False, points=81).of(type=1, p=0)[0]
        type1[c.d] = (t1.theta_A, t1.theta_S)
    b = follow(LoadPath.AS([(0.2, 0.0, 0.0), (0.2, 0.0, math.pi / 4)]), "buckled", p=0)
    fig = plot_selfcomp(curves, type1, (blue_d, blue_s), (od, orange), example=b.states[-1])
    fig.savefig(OUT / "fig_selfcomp.png", dpi=110)


def fig_exp() -> None:
    d = np.linspace(0.02, 0.98, 49)
    theta_0 = validation.critical_curve(d)
    db = []
    t0b = np.linspace(0.3, 1.3, 6)
    for t0 in t0b:
        db.append((validation.exp_b(float(t0), d_end=0.999), float(t0)))
        db.append((validation.exp_b(float(t0), d_end=0.01), float(t0)))
    dc = np.array([0.1, 0.3, 0.5, 0.7, 0.9])
    tc = np.array([validation.snap_curve_crossing(float(x)) for x in dc])
    fig = plot_exp(d, theta_0, (np.array([x[0] for x in db]), np.array([x[1] for x in db])),
                   (dc, tc))
    fig.savefig(OUT / "exp.png", dpi=110)
    err = max(abs(validation.exp_a(x) - t) for x, t in db)
    print(f"Exp. A at the d of Exp. B against its theta_0: largest difference {err:.2e} rad")
    print("Exp. A against the snap curves' crossing: largest difference "
          f"{np.max(np.abs(tc - validation.critical_curve(dc))):.2e} rad")
    k = int(np.argmax(theta_0))
    print(f"largest critical theta_0 on the grid: {theta_0[k]:.6f} at d = {d[k]:.2f}")
    sec = validation.symmetric_section()
    print("symmetric section theta_A = 0: d/l, |theta_S| (rad), |theta_S| / pi")
    for x, t in zip(sec.d, sec.theta_S, strict=True):
        print(f"  | {x:.3f} | {t:.6f} | {t / math.pi:.5f} |")


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    fig_energy()
    fig_exp()
    fig_selfcomp()
