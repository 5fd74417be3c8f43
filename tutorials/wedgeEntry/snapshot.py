"""ParaView snapshot of the wedge entry: the water coloured by pressure, the wedge in grey,
the half domain mirrored about the symmetry plane x = 0 so the whole section shows.

Usage (headless, in the case folder):  xvfb-run -a pvbatch snapshot.py [case] [time]
Writes snapshot.png (the latest time unless a time is given).
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, OpenDataFile,
                             Reflect, SaveScreenshot, Show, UpdatePipeline)

case = sys.argv[1] if len(sys.argv) > 1 else "."
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 700]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 0

fluid = OpenDataFile(os.path.join(case, "fluid.pvd"))
wedge = OpenDataFile(os.path.join(case, "wedge.pvd"))
times = list(fluid.TimestepValues)
time = float(sys.argv[2]) if len(sys.argv) > 2 else times[-1]
view.ViewTime = time

for source, colour in [(fluid, None), (wedge, [0.45, 0.45, 0.45])]:
    UpdatePipeline(time=time, proxy=source)
    whole = Reflect(Input=source)  # the other half, about x = 0
    whole.Plane = "X"
    whole.CopyInput = 1
    display = Show(whole, view)
    display.SetRepresentationType("Points")
    display.PointSize = 2
    if colour:
        display.ColorArrayName = ["POINTS", ""]
        display.AmbientColor = display.DiffuseColor = colour
    else:
        ColorBy(display, ("POINTS", "pressure"))
        lut = GetColorTransferFunction("pressure")
        lut.ApplyPreset("Jet", True)
        lut.RescaleTransferFunction(0.0, 1.2e5)  # Cp = p / (0.5 rho V^2) from 0 to 9.6 at 5 m/s
        display.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title = "p [Pa]"
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]

# frame the wedge: keel at y = 1.6 - V t, half-breadth 0.3 m
keel = 1.6 - 5.0 * time
view.CameraPosition = [0, keel + 0.08, 2]
view.CameraFocalPoint = [0, keel + 0.08, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.2
SaveScreenshot(os.path.join(case, "snapshot.png"), view, ImageResolution=[1200, 700])
print("Wrote", os.path.join(case, "snapshot.png"), "at t =", time)
