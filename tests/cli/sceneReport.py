#!/usr/bin/python3
"""sphSolve's start-up report, what the scene needs (solver/SceneReport.cpp), on the wedge
entry at dx = 0.0025 m and on the still tank: each estimate from the case's own numbers
(V = 5 m/s, the wedge's half-breadth, c0 = 250 m/s, endTime 12 ms), the C_F errors read
from etc/sceneEstimates.yaml at the case's Mach number and particle count, and a symmetry
plane proposed where the geometry allows one (the tank) and not where the case uses it or a
lid moves along it; without gravity the lid's speed is the scale, and at rest there is none.
Usage: sceneReport.py <bin dir> <source dir>
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regression"))
from caseTools import Case, report  # noqa: E402

bindir, srcdir = sys.argv[1:3]
failures = []


def scene(c):
    c.run("sphGenerate")

    r = subprocess.run([os.path.join(bindir, "sphSolve"), "-case", c.root, "-dryRun"], capture_output=True, text=True)
    report(failures, f"{os.path.basename(c.root)}: sphSolve -dryRun exits 0 ({r.stderr.strip()[-200:]})",
           r.returncode == 0)
    lines = {}
    for line in r.stdout.splitlines():
        m = re.match(r"  (Scene|Gravity|Viscosity|Sound|Resolution|Convergence|Symmetry)\s+(.*)", line)
        if m:
            lines[m.group(1)] = m.group(2)
    return lines


def number(pattern, text):
    m = re.search(pattern, text or "")
    return float(m.group(1)) if m else float("nan")


c = Case(bindir, srcdir, "wedgeEntry")
c.edit("system/sphGenerateDict", "dx", "0.0025")
s = scene(c)
half = number(r"half-breadth (\S+) m", s.get("Scene"))
report(failures, f"wedge: entering at 5 m/s, half-breadth {half} m (the wedge's 0.3 m less the lattice's margin)",
       "entering at 5 m/s" in s.get("Scene", "") and 0.28 < half < 0.31)
froude = number(r"V/sqrt\(g L\) = (\S+),", s.get("Gravity"))
report(failures, f"wedge: Froude number {froude} = 5 / sqrt(9.81 L)", abs(froude / (5 / math.sqrt(9.81 * half)) - 1)
       < 0.01)
share = number(r"g \(V T\)/V\^2 = (\S+) ", s.get("Gravity"))
report(failures, f"wedge: gravity's share g T / V = {share} (9.81 x 0.012 / 5 = 0.0235), off is right",
       abs(share - 0.0235) < 2e-4 and "off is right" in s.get("Gravity", ""))
re_ = number(r"V L/nu = (\S+) ", s.get("Viscosity"))
report(failures, f"wedge: Reynolds number {re_} = 5 L / 1e-6, inviscid is right",
       abs(re_ / (5 * half / 1e-6) - 1) < 0.01 and "inviscid is right" in s.get("Viscosity", ""))
report(failures, "wedge: Mach number 0.02 and the c0 study's -1.4% at it",
       "V/c0 = 0.02:" in s.get("Sound", "") and "C_F 1.4% low" in s.get("Sound", ""))
n0 = number(r": (\S+) at t = 0.004 s", s.get("Resolution"))
# the wetted half-width at 4 ms: V t / tan 30 deg = 0.0346 m, over dx 0.0025
report(failures, f"wedge: {n0} particles per geometric half-width at 4 ms (0.0346 m / dx = 13.9)",
       abs(n0 - 13.9) < 0.7 and "slamLoadsDict's window" in s.get("Resolution", ""))
report(failures, "wedge: the convergence table's +1.8% at that count",
       "error near +1.8% at" in s.get("Resolution", ""))
# the spacings of a convergence study: the geometric half-width at 4 ms over the table's counts
spacings = [float(v) for v in re.search(r"\[(.*)\] m", s.get("Convergence", "[]")).group(1).split(",")]
report(failures, f"wedge: the spacings of a convergence study 0.0346 m / (6.96, 13.9, 27.8) ({spacings})",
       len(spacings) == 3 and all(abs(v / (0.0346 / n) - 1) < 0.05 for v, n in zip(spacings, (6.96, 13.9, 27.8))))
r = subprocess.run([os.path.join(bindir, "sphStudy"), "-case", c.root, "-proposeSpacings"], capture_output=True,
                   text=True)
report(failures, "wedge: sphStudy -proposeSpacings prints them as studyDict's spacings "
       f"({r.stdout.strip().splitlines()[-1:]})",
       r.returncode == 0 and "spacings: [" + ", ".join("%g" % v for v in spacings) + "]" in r.stdout)
report(failures, f"wedge: the symmetry plane it uses, no other ({s.get('Symmetry')})",
       s.get("Symmetry", "").startswith("used: x"))
c.clean()

# a hull from an STL file (lattice layers, two symmetry planes): its half-breadth, not its
# half-length, and the wedge's half-width at 4 ms, 0.02 m / tan 30 deg = 0.0346 m, over dx 0.01
# (the lattice layer below that height: about 3); lattice layers on the slab's faces once
# gave none
c = Case(bindir, srcdir, "hullEntry")
subprocess.run(["/usr/bin/python3", os.path.join(c.root, "makeGeometry.py")], cwd=c.root, check=True,
               capture_output=True)
s = scene(c)
breadth = number(r"half-breadth (\S+) m", s.get("Scene"))
report(failures, f"hull: the half-breadth 0.23 m across, not the half-length 0.5 m ({breadth})",
       abs(breadth - 0.23) < 0.02)
n0 = number(r": (\S+) at t = 0.004 s", s.get("Resolution"))
report(failures, f"hull: {n0} particles per half-width at 4 ms (3.46 geometric, lattice layers)", 2.5 <= n0 <= 3.5)
c.clean()

c = Case(bindir, srcdir, "hydrostaticTank")
s = scene(c)
report(failures, f"still tank: a free-surface flow, gravity drives it ({s.get('Gravity')})",
       "no body entering" in s.get("Scene", "") and "drives the flow" in s.get("Gravity", ""))
report(failures, "still tank: no convergence spacings (no body entering)", "Convergence" not in s)
r = subprocess.run([os.path.join(bindir, "sphStudy"), "-case", c.root, "-proposeSpacings"], capture_output=True,
                   text=True)
report(failures, f"still tank: sphStudy -proposeSpacings says why it proposes none ({r.stdout.strip()[:80]})",
       r.returncode == 0 and "proposes no spacings" in r.stdout and "spacings: [" not in r.stdout)
report(failures, f"still tank: a symmetry plane proposed at the tank's middle ({s.get('Symmetry')})",
       "symmetric about x = " in s.get("Symmetry", "") and "symmetryPlane" in s.get("Symmetry", ""))
c.clean()

# without gravity: the lid's speed is the scale (Re = 1 m/s x 1 m / 0.01 m^2/s = 100) and the
# lid's motion along x rules out the plane; at rest (Poiseuille, driven by a body force) no scale
c = Case(bindir, srcdir, "lidDrivenCavity")
s = scene(c)
report(failures, f"lid-driven cavity: the lid's 1 m/s is the speed scale, Re = 100 ({s.get('Viscosity')})",
       "largest particle speed at the start, 1 m/s" in s.get("Scene", "") and
       abs(number(r"V L/nu = (\S+) ", s.get("Viscosity")) - 100) < 1)
report(failures, f"lid-driven cavity: no symmetry plane, the lid moves along x ({s.get('Symmetry')})",
       s.get("Symmetry", "").startswith("none"))
c.clean()
c = Case(bindir, srcdir, "poiseuilleFlow")
s = scene(c)
report(failures, f"Poiseuille flow at rest: no speed scale, no Reynolds or Mach line ({s.get('Scene')})",
       "no speed scale" in s.get("Scene", "") and "Viscosity" not in s and "Sound" not in s)
c.clean()

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("sceneReport: all checks passed")
