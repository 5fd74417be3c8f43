#!/usr/bin/python3
"""Pressure noise of the still tank at every written time, from a finished run.

The particles' pressures below the surface layer (more than SURFACE spacings under the
highest fluid particle) are fitted by a hydrostatic line p = a + b y; the noise is the root
mean square of the particles' departures from it over the fitted bottom pressure a (rho0 g H
when the tank is at rest). A still tank with continuity density and no density diffusion
shows its noise grow. A particle-level measure: probes interpolate over the kernel.
Writes postProcessing/pressureNoise.csv (t, noise, largest speed in m/s) and prints the last row.
Usage: pressureNoise.py [CASE] [--surface SURFACE]
"""
import argparse
import os
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

parser = argparse.ArgumentParser()
parser.add_argument("case", nargs="?", default=".")
parser.add_argument("--surface", type=float, default=3.0, help="spacings below the top left out")
args = parser.parse_args()

rows = []
for d in ET.parse(os.path.join(args.case, "fluid.pvd")).getroot().findall("./Collection/DataSet"):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(args.case, d.get("file")))
    r.Update()
    out = r.GetOutput()
    dx = out.GetFieldData().GetArray("particleSpacing").GetValue(0)
    x = vtk_to_numpy(out.GetPoints().GetData())
    p = vtk_to_numpy(out.GetPointData().GetArray("pressure"))
    u = vtk_to_numpy(out.GetPointData().GetArray("velocity"))
    vertical = x.shape[1] - 1 if np.ptp(x[:, -1]) > 0 else 1  # z in 3D, y in 2D (points are 3D)
    y = x[:, vertical]
    below = y < y.max() - args.surface * dx
    b, a = np.polyfit(y[below], p[below], 1)
    noise = np.sqrt(np.mean((p[below] - (a + b * y[below])) ** 2)) / a
    rows.append((float(d.get("timestep")), noise, np.linalg.norm(u, axis=1).max()))

os.makedirs(os.path.join(args.case, "postProcessing"), exist_ok=True)
np.savetxt(os.path.join(args.case, "postProcessing", "pressureNoise.csv"), rows, delimiter=",",
           header="t,noise,speedMax", comments="", fmt="%.6g")
print("t = %g s: pressure noise %.3g of the bottom pressure, largest speed %.3g m/s" % rows[-1])
