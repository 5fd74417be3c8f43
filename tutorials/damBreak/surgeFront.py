#!/usr/bin/python3
"""Surge front of the dam break against the experiments and SPHinXsys, from a finished run.

Front Z = (largest x of a fluid particle + dx/2) / L, at T = t sqrt(2 g / L), L = 1 m.
The experiments lag every accurate simulation early on (their gate takes time to lift), so
the simulation is also drawn shifted by SHIFT in T (published studies use about 0.2).
Writes surgeFront.csv and surgeFront.png in the case; prints the deviation from the band
between the two experiments for 1 <= T <= 3.
Usage: surgeFront.py [CASE] [--shift SHIFT] [--reference DIR]
"""
import argparse
import glob
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

L, g = 1.0, 9.81
here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser()
parser.add_argument("case", nargs="?", default=".")
parser.add_argument("--shift", type=float, default=0.2)
parser.add_argument("--reference", default=os.path.join(here, "reference"))
parser.add_argument("--no-plot", action="store_true")
args = parser.parse_args()


def front(case):
    rows = []
    for d in ET.parse(os.path.join(case, "fluid.pvd")).getroot().findall("./Collection/DataSet"):
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(case, d.get("file")))
        r.Update()
        out = r.GetOutput()
        dx = out.GetFieldData().GetArray("particleSpacing").GetValue(0)
        x = vtk_to_numpy(out.GetPoints().GetData())[:, 0]
        rows.append((float(d.get("timestep")) * math.sqrt(2 * g / L), (x.max() + 0.5 * dx) / L))
    return np.array(rows)


def load(name):
    rows = [l for l in open(os.path.join(args.reference, name)) if l.strip() and not l.startswith("#")]
    return np.array([[float(v) for v in l.split(",")] for l in rows[1:]])


sim = front(args.case)
mm, ko = load("martin_moyce_1952_surge_front.csv"), load("koshizuka_oka_1996_surge_front.csv")
np.savetxt(os.path.join(args.case, "surgeFront.csv"), sim, delimiter=",", header="T,Z", comments="")

# deviation from the band between the experiments, after the shift, for 1 <= T <= 3
Ts = sim[:, 0] + args.shift  # the simulation delayed by the gate's lift time
worst = 0.0
for T, Z in zip(Ts, sim[:, 1]):
    if 1 <= T <= 3 and T <= min(mm[-1, 0], ko[-1, 0]):
        lo, hi = sorted((np.interp(T, mm[:, 0], mm[:, 1]), np.interp(T, ko[:, 0], ko[:, 1])))
        dev = (Z - hi) / hi if Z > hi else (lo - Z) / lo if Z < lo else 0.0
        worst = max(worst, dev)
print(f"largest deviation from the experiments' band for 1 <= T <= 3 with shift {args.shift}: {100 * worst:.1f}%")

if not args.no_plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.figure(figsize=(6, 4.5))
    plt.plot(mm[:, 0], mm[:, 1], "s", mfc="none", label="Martin & Moyce 1952")
    plt.plot(ko[:, 0], ko[:, 1], "o", mfc="none", label="Koshizuka & Oka 1996")
    sx = os.path.join(args.reference, "sphinxsys_dambreak_front_dx0.005.csv")
    if os.path.exists(sx):
        s = load("sphinxsys_dambreak_front_dx0.005.csv")
        plt.plot(s[:, 0], s[:, 1], "k:", label="SPHinXsys dx = 0.005")
    plt.plot(sim[:, 0], sim[:, 1], "C3-", label="sphSolve")
    plt.plot(Ts, sim[:, 1], "C3--", label=f"sphSolve, T shifted by {args.shift}")
    plt.xlabel("T = t sqrt(2 g / L) [-]")
    plt.ylabel("Z = front position / L [-]")
    plt.title(f"Dam break ({os.path.basename(os.path.abspath(args.case))}): surge front")
    plt.xlim(0, 3.2)
    plt.ylim(1, 4.1)
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(args.case, "surgeFront.png"), dpi=120)
