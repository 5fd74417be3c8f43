#!/usr/bin/python3
"""The shock tube against the exact Riemann solution: density, velocity, pressure and
internal energy at the latest time (or --time), L1 errors over -0.4 <= x <= 0.4 (away from
the tube's free ends), the positions of the shock and the contact, and the drift of the
total energy (kinetic + internal) since the start. Writes shockTube.csv and shockTube.png.

The exact solution is computed here (Toro, "Riemann Solvers and Numerical Methods for Fluid
Dynamics", ch. 4: Newton iteration on the star pressure, then the wave pattern sampled at
x / t).
Usage: riemann.py [case] [--time T] [--no-plot]
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

GAMMA = 1.4
LEFT = (1.0, 0.0, 1.0)        # rho, u, p
RIGHT = (0.25, 0.0, 0.1795)


def pressure_function(p, rho, pk):
    """f_K(p) and its derivative for one side (Toro eqs. 4.6, 4.7)."""
    a = math.sqrt(GAMMA * pk / rho)
    if p > pk:  # shock
        A, B = 2 / ((GAMMA + 1) * rho), (GAMMA - 1) / (GAMMA + 1) * pk
        f = (p - pk) * math.sqrt(A / (p + B))
        return f, math.sqrt(A / (B + p)) * (1 - (p - pk) / (2 * (B + p)))
    f = 2 * a / (GAMMA - 1) * ((p / pk) ** ((GAMMA - 1) / (2 * GAMMA)) - 1)
    return f, (p / pk) ** (-(GAMMA + 1) / (2 * GAMMA)) / (rho * a)


def star_state(left=LEFT, right=RIGHT):
    (rl, ul, pl), (rr, ur, pr) = left, right
    p = 0.5 * (pl + pr)
    for _ in range(100):
        fl, dl = pressure_function(p, rl, pl)
        fr, dr = pressure_function(p, rr, pr)
        step = (fl + fr + ur - ul) / (dl + dr)
        p = max(p - step, 1e-12)
        if abs(step) < 1e-14 * p:
            break
    fl, _ = pressure_function(p, rl, pl)
    fr, _ = pressure_function(p, rr, pr)
    return p, 0.5 * (ul + ur) + 0.5 * (fr - fl)


def sample(x, t, left=LEFT, right=RIGHT):
    """rho, u, p at positions x (diaphragm at 0) and time t: left rarefaction, right shock
    (the pattern of this problem; checked below)."""
    (rl, ul, pl), (rr, ur, pr) = left, right
    ps, us = star_state(left, right)
    assert ps < pl and ps > pr, "expected a left rarefaction and a right shock"
    al = math.sqrt(GAMMA * pl / rl)
    rsl = rl * (ps / pl) ** (1 / GAMMA)
    asl = al * (ps / pl) ** ((GAMMA - 1) / (2 * GAMMA))
    g = (GAMMA - 1) / (GAMMA + 1)
    rsr = rr * (ps / pr + g) / (g * ps / pr + 1)
    shock = ur + math.sqrt(GAMMA * pr / rr) * math.sqrt((GAMMA + 1) / (2 * GAMMA) * ps / pr + (GAMMA - 1) / (2 * GAMMA))
    head, tail = ul - al, us - asl
    out = np.zeros((len(x), 3))
    for k, xi in enumerate(np.asarray(x) / t):
        if xi < head:
            out[k] = (rl, ul, pl)
        elif xi < tail:
            u = 2 / (GAMMA + 1) * (al + (GAMMA - 1) / 2 * ul + xi)
            c = 2 / (GAMMA + 1) * (al + (GAMMA - 1) / 2 * (ul - xi))
            rho = rl * (c / al) ** (2 / (GAMMA - 1))
            out[k] = (rho, u, pl * (c / al) ** (2 * GAMMA / (GAMMA - 1)))
        elif xi < us:
            out[k] = (rsl, us, ps)
        elif xi < shock:
            out[k] = (rsr, us, ps)
        else:
            out[k] = (rr, ur, pr)
    waves = {"head": head * t, "tail": tail * t, "contact": us * t, "shock": shock * t}
    return out, waves, (ps, us, rsl, rsr)


def read(case, name):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(case, name))
    r.Update()
    o = r.GetOutput()
    d = {"x": vtk_to_numpy(o.GetPoints().GetData())[:, 0].copy()}
    for k in ("density", "velocity", "pressure", "internalEnergy", "mass"):
        a = vtk_to_numpy(o.GetPointData().GetArray(k)).copy()
        d[k] = a[:, 0] if a.ndim > 1 else a
    d["time"] = o.GetFieldData().GetArray("TimeValue").GetValue(0)
    order = np.argsort(d["x"])
    return {k: (v[order] if isinstance(v, np.ndarray) else v) for k, v in d.items()}


def crossing(x, f, level, lo, hi):
    """First x in [lo, hi] where f crosses level, linearly interpolated."""
    sel = np.where((x >= lo) & (x <= hi))[0]
    for i, j in zip(sel[:-1], sel[1:]):
        if (f[i] - level) * (f[j] - level) <= 0 and f[i] != f[j]:
            return x[i] + (level - f[i]) * (x[j] - x[i]) / (f[j] - f[i])
    return float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--time", type=float)
    ap.add_argument("--no-plot", action="store_true")
    a = ap.parse_args()
    series = ET.parse(os.path.join(a.case, "fluid.pvd")).getroot().findall("./Collection/DataSet")
    files = [(float(s.get("timestep")), s.get("file")) for s in series]
    t, f = files[-1] if a.time is None else min(files, key=lambda e: abs(e[0] - a.time))
    sph, start = read(a.case, f), read(a.case, files[0][1])
    exact, waves, (ps, us, rsl, rsr) = sample(sph["x"], t)
    e_exact = exact[:, 2] / ((GAMMA - 1) * exact[:, 0])
    print(f"t = {t:g} s; exact star state p* = {ps:.5f}, u* = {us:.5f}, rho*L = {rsl:.5f}, rho*R = {rsr:.5f}")
    window = (sph["x"] >= -0.4) & (sph["x"] <= 0.4)
    dxs = np.gradient(sph["x"])
    errors = {}
    for name, s, e in [("density", sph["density"], exact[:, 0]), ("velocity", sph["velocity"], exact[:, 1]),
                       ("pressure", sph["pressure"], exact[:, 2]), ("internalEnergy", sph["internalEnergy"], e_exact)]:
        errors[name] = float((np.abs(s - e) * dxs)[window].sum() / (dxs[window].sum()))
        print(f"L1 error of {name} over -0.4 <= x <= 0.4: {errors[name]:.4f} (mean exact value {np.mean(np.abs(e[window])):.4f})")
    shock = crossing(sph["x"], sph["density"], 0.5 * (rsr + RIGHT[0]), waves["contact"] + 0.05, 0.5)
    contact = crossing(sph["x"], sph["density"], 0.5 * (rsl + rsr), waves["tail"] + 0.02, waves["shock"] - 0.02)
    print(f"shock at x = {shock:.4f} (exact {waves['shock']:.4f}, {abs(shock - waves['shock']) / 0.015:.2f} h away)")
    print(f"contact at x = {contact:.4f} (exact {waves['contact']:.4f}, {abs(contact - waves['contact']) / 0.015:.2f} h away)")

    def energy(d):
        return float((d["mass"] * (0.5 * d["velocity"] ** 2 + d["internalEnergy"])).sum())
    drift = energy(sph) / energy(start) - 1
    print(f"total energy (kinetic + internal) drift since t = 0: {100 * drift:+.3e}%")
    with open(os.path.join(a.case, "shockTube.csv"), "w") as out:
        out.write("x,rho,u,p,e,rho_exact,u_exact,p_exact,e_exact\n")
        for k in range(len(sph["x"])):
            out.write(",".join(f"{v:.8g}" for v in (sph["x"][k], sph["density"][k], sph["velocity"][k], sph["pressure"][k],
                                                    sph["internalEnergy"][k], *exact[k], e_exact[k])) + "\n")
    if not a.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 2, figsize=(10, 7))
        xe = np.linspace(-0.6, 0.6, 2001)
        ex, _, _ = sample(xe, t)
        for ax, (label, s, e) in zip(axes.flat, [("density [kg/m]", sph["density"], ex[:, 0]),
                                                 ("velocity [m/s]", sph["velocity"], ex[:, 1]),
                                                 ("pressure [Pa]", sph["pressure"], ex[:, 2]),
                                                 ("internal energy [J/kg]", sph["internalEnergy"], ex[:, 2] / ((GAMMA - 1) * ex[:, 0]))]):
            ax.plot(xe, e, "k-", lw=1, label="exact")
            ax.plot(sph["x"], s, "o", ms=2, label="SPH")
            ax.set_xlim(-0.4, 0.4)
            span = e.max() - e.min()
            ax.set_ylim(e.min() - 0.15 * span, e.max() + 0.15 * span)
            ax.set_xlabel("x [m]")
            ax.set_ylabel(label)
        axes[0][0].legend()
        fig.suptitle(f"Shock tube (Liu & Liu) at t = {t:g} s")
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "shockTube.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
