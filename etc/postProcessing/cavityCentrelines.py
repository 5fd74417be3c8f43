#!/usr/bin/python3
"""Centreline velocities of a lid-driven cavity (the lidDrivenCavity and shearCavity
tutorials): u along the vertical centreline and v along the horizontal one, from the probes
verticalCentreline and horizontalCentreline of the latest sample (or the mean over
--average seconds at the end), scaled by the cavity's size L and the lid speed U; their
extrema, against Ghia, Ghia & Shin (1982, J. Comput. Phys. 48, 387) at Re = 100
(--reference ghia100), and the symmetry of v about x = L/2 (exact for Stokes flow, Re -> 0).
Writes cavity.png and cavity.csv.

Usage: cavityCentrelines.py [case] [--length L] [--speed U] [--reference ghia100|none]
                            [--average S] [--no-plot]
"""
import argparse
import glob
import os
import sys

import numpy as np

# Ghia, Ghia & Shin (1982), Re = 100, tables I and II (u on x = 0.5, v on y = 0.5)
GHIA_Y = [1.0, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5, 0.4531, 0.2813, 0.1719, 0.1016,
          0.0703, 0.0625, 0.0547, 0.0]
GHIA_U = [1.0, 0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662,
          -0.10150, -0.06434, -0.04775, -0.04192, -0.03717, 0.0]
GHIA_X = [1.0, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5, 0.2344, 0.2266, 0.1563, 0.0938,
          0.0781, 0.0703, 0.0625, 0.0]
GHIA_V = [0.0, -0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445, -0.24533, 0.05454, 0.17527, 0.17507,
          0.16077, 0.12317, 0.10890, 0.10091, 0.09233, 0.0]
EXTREMA = {"u_min": (-0.21090, 0.4531), "v_max": (0.17527, 0.2344), "v_min": (-0.24533, 0.8047)}


def probes(case, name, component, average):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", name + ".dat")))
    if not files:
        sys.exit(f"{case}: no postProcessing/{name}: run sphSolve first")
    points, rows = [], []
    for f in files:
        for line in open(f):
            if line.startswith("# Probe"):
                points.append([float(v) for v in line.split("(")[1].split(")")[0].split()])
            elif not line.startswith("#") and line.strip():
                rows.append([float(v) for v in line.split()])
    points = np.array(points[: (len(rows[0]) - 1) // 2])
    rows = np.array(rows)
    t = rows[:, 0]
    sel = t >= t[-1] - average - 1e-12
    values = rows[sel, 1 + component::2].mean(axis=0)
    return points, values, t[-1]


def extremum(s, f, find):
    """Extremum of f(s) refined by a parabola through the three samples around it."""
    k = int(np.argmin(f) if find == "min" else np.argmax(f))
    k = min(max(k, 1), len(f) - 2)
    a, b, c = f[k - 1], f[k], f[k + 1]
    denom = a - 2 * b + c
    shift = 0.5 * (a - c) / denom if denom != 0 else 0
    return b - 0.25 * (a - c) * shift, s[k] + shift * (s[k + 1] - s[k])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--average", type=float, default=0.0)
    ap.add_argument("--length", type=float, default=1.0)
    ap.add_argument("--speed", type=float, default=1.0)
    ap.add_argument("--reference", choices=["ghia100", "none"], default="ghia100")
    ap.add_argument("--no-plot", action="store_true")
    a = ap.parse_args()
    pv, u, t = probes(a.case, "verticalCentreline", 0, a.average)
    ph, v, _ = probes(a.case, "horizontalCentreline", 1, a.average)
    y, x = pv[:, 1] / a.length, ph[:, 0] / a.length
    u, v = u / a.speed, v / a.speed
    found = {"u_min": extremum(y, u, "min"), "v_max": extremum(x, v, "max"), "v_min": extremum(x, v, "min")}
    print(f"t = {t:g} s (mean over the last {a.average:g} s); velocities over U = {a.speed:g} m/s, "
          f"positions over L = {a.length:g} m")
    ghia = a.reference == "ghia100"
    for key, (value, at) in found.items():
        if ghia:
            ref, ref_at = EXTREMA[key]
            print(f"{key} = {value:.5f} at {at:.4f} (Ghia {ref:.5f} at {ref_at:.4f}): {100 * (value / ref - 1):+.1f}%")
        else:
            print(f"{key} = {value:.5f} at {at:.4f}")
    (vmax, xmax), (vmin, xmin) = found["v_max"], found["v_min"]
    print(f"symmetry of v about x = 1/2: v_max + v_min = {vmax + vmin:+.5f} ({100 * (vmax + vmin) / vmax:+.1f}% of v_max), "
          f"x(v_max) + x(v_min) - 1 = {xmax + xmin - 1:+.4f}")
    u_ghia = np.interp(y, GHIA_Y[::-1], GHIA_U[::-1])
    v_ghia = np.interp(x, GHIA_X[::-1], GHIA_V[::-1])
    if ghia:
        print(f"rms difference from Ghia along the centrelines: u {np.sqrt(np.mean((u - u_ghia) ** 2)):.4f}, "
              f"v {np.sqrt(np.mean((v - v_ghia) ** 2)):.4f} (over U)")
    with open(os.path.join(a.case, "cavity.csv"), "w") as out:
        out.write("s,u_on_x0.5,v_on_y0.5\n")
        for k in range(len(y)):
            out.write(f"{y[k]:.5f},{u[k]:.6f},{v[k]:.6f}\n")
    if not a.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
        ax[0].plot(u, y, "o-", ms=3, label="SPH")
        if ghia:
            ax[0].plot(GHIA_U, GHIA_Y, "ks", ms=4, mfc="none", label="Ghia et al. 1982")
        ax[0].set_xlabel("u / U on x = L/2")
        ax[0].set_ylabel("y / L")
        ax[1].plot(x, v, "o-", ms=3, label="SPH")
        if ghia:
            ax[1].plot(GHIA_X, GHIA_V, "ks", ms=4, mfc="none", label="Ghia et al. 1982")
        ax[1].set_xlabel("x / L")
        ax[1].set_ylabel("v / U on y = L/2")
        for axis in ax:
            axis.legend()
        fig.suptitle(f"Lid-driven cavity, t = {t:g} s")
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "cavity.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
