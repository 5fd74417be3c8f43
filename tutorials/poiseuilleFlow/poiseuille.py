#!/usr/bin/python3
"""Velocity profiles of the Poiseuille flow against the series solution (Morris et al. 1997):
  u(y, t) = F y (L - y) / (2 nu) - sum_{n odd} 4 F L^2 / (nu pi^3 n^3) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2)
Prints, for each written time, the largest |u_SPH - u| over the fluid particles relative to
the steady centreline speed F L^2 / (8 nu); writes poiseuille.png.
Usage: poiseuille.py [CASE] [--no-plot]
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

case = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else "."
plot = "--no-plot" not in sys.argv


def value(path, key):
    for line in open(os.path.join(case, path)):
        if line.split("#")[0].strip().startswith(key + ":"):
            return line.split("#")[0].split(":", 1)[1].strip()
    raise KeyError(key)


nu = float(value("constant/fluidProperties", "nu"))
F = float(value("constant/fluidProperties", "bodyForce").strip("[]").split(",")[0])
L = 1.0e-3
umax = F * L * L / (8 * nu)


def exact(y, t):
    u = F * y * (L - y) / (2 * nu)
    for n in range(1, 200, 2):
        u -= 4 * F * L * L / (nu * math.pi ** 3 * n ** 3) * np.sin(n * math.pi * y / L) * math.exp(-n * n * math.pi ** 2 * nu * t / (L * L))
    return u


rows, profiles = [], []
for d in ET.parse(os.path.join(case, "fluid.pvd")).getroot().findall("./Collection/DataSet"):
    t = float(d.get("timestep"))
    if t == 0:
        continue
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(case, d.get("file")))
    r.Update()
    y = vtk_to_numpy(r.GetOutput().GetPoints().GetData())[:, 1]
    u = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("velocity"))[:, 0]
    err = np.abs(u - exact(y, t)).max() / umax
    rows.append((t, err))
    profiles.append((t, y, u))
    print(f"t = {t:6.3f} s: largest |u - u_exact| / u_max = {100 * err:.2f}%")

if plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.figure(figsize=(6, 4.5))
    ys = np.linspace(0, L, 200)
    for t, y, u in profiles:
        if any(abs(t - s) < 1e-9 for s in (0.05, 0.1, 0.2, 0.5, 1.0)):
            dots = plt.plot(u / umax, y / L, ".", ms=3, label=f"t = {t:g} s")[0]
            plt.plot(exact(ys, t) / umax, ys / L, "-", lw=0.8, color=dots.get_color())
    plt.xlabel("u / u_max [-]")
    plt.ylabel("y / L [-]")
    plt.legend()
    plt.title("Poiseuille flow: sphSolve (dots), series solution (lines)")
    plt.tight_layout()
    plt.savefig(os.path.join(case, "poiseuille.png"), dpi=120)
