"""ParaView pipeline of sphView: every particle set's .pvd of a case in the Point Gaussian
representation (radius dx/2), the fluid coloured by pressure, walls and bodies grey, the
time controls on the written times. Run by `paraview --script` (case from SPH_VIEW_CASE) or
by `pvbatch sphView.py CASE FILE [TIME]`, which writes a picture of TIME (default: latest).
"""
import glob
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             GetScalarBar, OpenDataFile, Render, ResetCamera, SaveScreenshot, Show, UpdatePipeline)

batch = len(sys.argv) > 2
case = sys.argv[1] if batch else os.environ.get("SPH_VIEW_CASE", ".")
picture = sys.argv[2] if batch else ""
wanted = (sys.argv[3] if len(sys.argv) > 3 else "") if batch else os.environ.get("SPH_VIEW_TIME", "")

view = GetActiveViewOrCreate("RenderView")
if batch:
    view.ViewSize = [1200, 800]
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
scene = GetAnimationScene()
sources = {}
for pvd in sorted(glob.glob(os.path.join(case, "*.pvd"))):
    sources[os.path.splitext(os.path.basename(pvd))[0]] = OpenDataFile(pvd)
scene.UpdateAnimationUsingDataTimeSteps()
times = list(sources.get("fluid", next(iter(sources.values()))).TimestepValues or [0.0])
time = float(wanted) if wanted else times[-1]
scene.AnimationTime = time
view.ViewTime = time

for name, source in sources.items():
    UpdatePipeline(time=time, proxy=source)
    spacing = source.FieldData.GetArray("particleSpacing")
    dx = spacing.GetRange()[0] if spacing else 0.01
    display = Show(source, view)
    display.SetRepresentationType("Point Gaussian")
    display.GaussianRadius = 0.5 * dx
    if name == "fluid":
        ColorBy(display, ("POINTS", "pressure"))
        lut = GetColorTransferFunction("pressure")
        lut.ApplyPreset("Jet", True)
        display.RescaleTransferFunctionToDataRange(True, False)
        display.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title = "p [Pa]"
        bar.ComponentTitle = ""
        if batch:
            bar.TitleColor = bar.LabelColor = [0, 0, 0]
    else:
        display.ColorArrayName = ["POINTS", ""]
        display.AmbientColor = display.DiffuseColor = [0.45, 0.45, 0.45]

dimension = next(iter(sources.values())).FieldData.GetArray("dimension") if sources else None
if dimension and dimension.GetRange()[0] < 3:
    view.InteractionMode = "2D"  # looking down z at the x-y plane
ResetCamera(view)
Render(view)
if batch:
    SaveScreenshot(picture, view, ImageResolution=[1200, 800])
    print("Wrote", picture, "at t =", time)
