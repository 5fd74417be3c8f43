#!/bin/bash
# The wedgeEntry tutorial's ParaView script, headless (xvfb-run -a pvbatch snapshot.py), on
# a coarse run of the case: it must write snapshot.png showing the pressure-coloured water
# and the grey wedge. Skipped (exit 77) where ParaView or xvfb is not installed; CI installs
# them (etc/installDependencies). In about one run in ten here xvfb-run -a started pvbatch
# before its X server took connections ("bad X server connection"): that case alone is retried.
# Usage: paraviewSnapshot.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
if ! command -v pvbatch > /dev/null || ! command -v xvfb-run > /dev/null ||
   ! /usr/bin/python3 -c "import paraview" 2> /dev/null; then
    echo "ParaView (pvbatch, python3-paraview) or xvfb-run not installed: skipped"
    exit 77
fi
export SPH_ETC="$src/etc" PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
sphCloneCase "$src/tutorials/wedgeEntry" "$work/case" > /dev/null && cd "$work/case" || exit 1
sed -i 's/^dx: .*/dx: 0.02/' system/sphGenerateDict
sed -i 's/^endTime: .*/endTime: 0.004/; s/^writeInterval: .*/writeInterval: 0.002/' system/controlDict
sphGenerate > log.sphGenerate 2>&1 && sphSolve > log.sphSolve 2>&1 || { echo "FAIL - the coarse run"; exit 1; }
for attempt in 1 2 3; do
    xvfb-run -a pvbatch snapshot.py . > log.pvbatch 2>&1 && break
    # xvfb-run -a sometimes hands pvbatch a display before the X server accepts it
    grep -q "bad X server connection" log.pvbatch || { echo "FAIL - pvbatch snapshot.py"; cat log.pvbatch; exit 1; }
    echo "pvbatch could not connect to the new X server (attempt $attempt); again"
    [ $attempt -eq 3 ] && { echo "FAIL - no X server in three attempts"; exit 1; }
done
/usr/bin/python3 - <<'PY'
import sys
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkPNGReader()
r.SetFileName("snapshot.png")
r.Update()
image = r.GetOutput()
w, h, _ = image.GetDimensions()
rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int)
grey = ((abs(rgb[:, 0] - rgb[:, 1]) < 8) & (abs(rgb[:, 1] - rgb[:, 2]) < 8) & (rgb[:, 0] > 60) & (rgb[:, 0] < 160)).sum()
coloured = ((rgb.max(axis=1) - rgb.min(axis=1)) > 100).sum()
failures = 0
for what, ok in [(f"snapshot.png is 1200 x 700 ({w} x {h})", (w, h) == (1200, 700)),
                 (f"water coloured by pressure ({coloured} coloured pixels)", coloured > 2000),
                 (f"the wedge in grey ({grey} grey pixels)", grey > 500)]:
    print(("ok   - " if ok else "FAIL - ") + what)
    failures += not ok
sys.exit(1 if failures else 0)
PY
[ $? -eq 0 ] || exit 1
# sphView -snapshot on the same case: the Point Gaussian view of every series, headless
sphView -case . -snapshot view.png > log.sphView 2>&1 || { echo "FAIL - sphView -snapshot"; cat log.sphView; exit 1; }
/usr/bin/python3 - <<'PY'
import sys
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkPNGReader()
r.SetFileName("view.png")
r.Update()
image = r.GetOutput()
w, h, _ = image.GetDimensions()
rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int)
coloured = ((rgb.max(axis=1) - rgb.min(axis=1)) > 100).sum()
ok = (w, h) == (1200, 800) and coloured > 2000
print(("ok   - " if ok else "FAIL - ") + f"sphView -snapshot: view.png {w} x {h}, {coloured} pixels coloured by pressure")
sys.exit(0 if ok else 1)
PY
