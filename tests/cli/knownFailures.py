#!/usr/bin/python3
"""Known failures, reproduced by sphStudy stability maps, and the defaults surviving them:
- the dam break (dx 0.02 m) with the predictor-corrector integrator above its Courant limit
  (CFL 0.8; stable at 0.6) stops with the solver's blow-up message, where the default
  kick-drift-kick runs through at 0.6 and 0.8 with the front unchanged;
- the wedge entry (dx 0.005 m) without particle shifting: the pressure noise at the spray root
  lifts Cp_max more than 20% above Zhao & Faltinsen where the default is within 6%; and a
  step far beyond the limit (CFL 2) wrecks the loads before anything blows up, which the
  map's maxChangePercent catches (C_F moves more than 25% from its value at CFL 0.6);
- the still tank at h = 1.3 dx (the dam break's h) with continuity density and no density
  diffusion: the particles' pressure noise grows to more than 1% of rho0 g H, where the
  default's diffusion holds it ten times lower (at the tutorial's h = 2 dx it is small either way);
- the walls without their contact and backstop (wallBoundary impact none, backstop none): the
  dam break's run-up jet crosses the right wall with either kernel, and the cubic spline at
  h = 1.3 dx lets the collapsing column's fluid through the left wall; the defaults keep
  every fluid particle outside the walls;
- the tensile instability: the lid-driven cavity without background pressure and without
  shifting (negative pressure in the vortex) pairs its particles up, where the tutorial's
  fixes (background pressure 3 rho U^2, shifting) keep them at their spacing.
Figures: etc/doc/performance.md, "Stability maps" and "Known failures". Usage: knownFailures.py <bin dir> <source dir>
"""
import csv
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regression"))
from caseTools import Case, report  # noqa: E402

bindir, srcdir = sys.argv[1:3]
failures = []


def study(c, text):
    c.write("system/stabilityDict", text)
    r = subprocess.run([os.path.join(bindir, "sphStudy"), "-case", c.root, "-dict",
                        os.path.join(c.root, "system", "stabilityDict")], capture_output=True, text=True)
    report(failures, f"{os.path.basename(c.root)}: sphStudy exits 0 ({r.stderr.strip()[-300:]})", r.returncode == 0)
    path = os.path.join(c.root, "stability", "study.csv")
    if not os.path.isfile(path):
        return {}
    with open(path) as f:
        return {row["run"]: row for row in csv.DictReader(f)}


# the dam break: the predictor-corrector's Courant limit
c = Case(bindir, srcdir, "damBreak")
rows = study(c, """folder: stability
spacings: [0.02]
variants:
  - name: default
  - name: predictorCorrector
    set: {sphSchemes.integrator: predictorCorrector}
stability: {parameter: controlDict.CFL, values: [0.6, 0.8, 1.0]}
postProcess: ["/usr/bin/python3 surgeFront.py . --shift 0.25 --no-plot"]
scores:
  - {type: table, name: front, file: surgeFront.csv, column: Z, at: 2.0375, referenceValue: 2.7165}
""")
for value in ("0.6", "0.8", "1"):
    r = rows.get(f"default-dx0.02-CFL{value}", {})
    report(failures, f"dam break, default at CFL {value}: stable, front within 0.5% of SPHinXsys "
           f"({r.get('status')}, {r.get('front_error_percent')}%)",
           r.get("stable") == "1" and abs(float(r.get("front_error_percent", "nan"))) < 0.5)
r = rows.get("predictorCorrector-dx0.02-CFL0.6", {})
report(failures, f"dam break, predictorCorrector at CFL 0.6: stable ({r.get('status')})", r.get("stable") == "1")
r = rows.get("predictorCorrector-dx0.02-CFL0.8", {})
report(failures, f"dam break, predictorCorrector at CFL 0.8: stopped with the solver's blow-up message "
       f"({r.get('status')}: {r.get('message', '')[:160]})",
       r.get("stable") == "0" and r.get("status") == "failed" and "blow-up at t =" in r.get("message", ""))
r = rows.get("predictorCorrector-dx0.02-CFL1", {})
report(failures, f"dam break, predictorCorrector at CFL 1: not run after the failure ({r.get('status')})",
       r.get("status") == "skipped" and not os.path.exists(os.path.join(c.root, "stability",
                                                                        "predictorCorrector-dx0.02-CFL1")))
report(failures, "the map is drawn (stability.png)", os.path.isfile(os.path.join(c.root, "stability", "stability.png")))
c.clean()

# the wedge: the pressure noise without shifting, and a step far too long
c = Case(bindir, srcdir, "wedgeEntry")
rows = study(c, """folder: stability
spacings: [0.005]
variants:
  - name: default
  - name: noShifting
    set: {sphSchemes.shifting: {type: none}}
stability: {parameter: controlDict.CFL, values: [0.6, 2.0], maxChangePercent: 25}
scores:
  - {type: slamLoads, name: C_F, quantity: C_F (window mean), reference: Zhao & Faltinsen 1993}
  - {type: slamLoads, name: Cp_max, quantity: Cp_max (window-mean profile), reference: Zhao & Faltinsen 1993}
""")
d, n = rows.get("default-dx0.005-CFL0.6", {}), rows.get("noShifting-dx0.005-CFL0.6", {})
report(failures, f"wedge, default: Cp_max within 6% of Zhao & Faltinsen ({d.get('Cp_max_error_percent')}%)",
       d.get("stable") == "1" and abs(float(d.get("Cp_max_error_percent", "nan"))) < 6)
report(failures, f"wedge, no shifting: Cp_max more than 20% high ({n.get('Cp_max_error_percent')}%)",
       n.get("status") == "finished" and float(n.get("Cp_max_error_percent", "nan")) > 20)
for variant in ("default", "noShifting"):
    r = rows.get(f"{variant}-dx0.005-CFL2", {})
    report(failures, f"wedge, {variant} at CFL 2: unstable by the loads' change ({r.get('status')}, C_F "
           f"{r.get('C_F')} against {rows.get(f'{variant}-dx0.005-CFL0.6', {}).get('C_F')} at 0.6)",
           r.get("stable") == "0")
c.clean()


def run(tutorial, generate={}, control={}, schemes={}, properties={}):
    """A tutorial's copy with top-level keys edited, generated and solved; the Case"""
    c = Case(bindir, srcdir, tutorial)
    for dictionary, keys in (("system/sphGenerateDict", generate), ("system/controlDict", control),
                             ("system/sphSchemes", schemes), ("constant/fluidProperties", properties)):
        for key, value in keys.items():
            c.edit(dictionary, key, value)
    c.run("sphGenerate")
    r = c.run("sphSolve", check=False)
    report(failures, f"{tutorial} {schemes} {properties}: sphSolve exits 0 ({r.stderr.strip()[-200:]})",
           r.returncode == 0)
    return c


# the still tank: continuity density without diffusion at h = 1.3 dx
noise = {}
for name, schemes in (("default", {}), ("noDiffusion", {"densityDiffusion": "{type: none}"})):
    c = run("hydrostaticTank", {"dx": 0.02}, {"endTime": 5, "writeInterval": 1}, {"hdx": 1.3, **schemes})
    c.read(c.times()[-1][1])  # (the states pressureNoise.py reads are this run's: StaleResult otherwise)
    subprocess.run(["/usr/bin/python3", os.path.join(c.root, "pressureNoise.py"), c.root], check=True,
                   capture_output=True)
    table = os.path.join(c.root, "postProcessing", "pressureNoise.csv")
    noise[name] = np.loadtxt(table, delimiter=",", skiprows=1)[-1, 1]
    c.clean()
report(failures, f"still tank, h = 1.3 dx, no density diffusion: pressure noise above 1% of rho0 g H at 5 s "
       f"({noise['noDiffusion']:.2e})", noise["noDiffusion"] > 1e-2)
report(failures, f"still tank, h = 1.3 dx, the default diffusion: noise at least 10 times lower "
       f"({noise['default']:.2e})", noise["default"] < 0.1 * noise["noDiffusion"])


def closest_to_walls(c, width=4, height=4):
    """The fluid's closest approach to the dam-break tank's walls [dx] over the written states
    (negative: inside a wall), above the walls' top left out"""
    d = []
    for _, f in c.times():
        s = c.read(f)
        x = s["x"]
        x = x[x[:, 1] < height]
        d.append(np.minimum(np.minimum(x[:, 0], width - x[:, 0]), x[:, 1]).min() / s["dx"])
    return min(d)


noContact = "{type: adami, impact: none, backstop: none}"


def approaches(kernel, dx, end):
    """closest_to_walls of the dam break with the kernel at the spacing to the end time, with the
    default walls and without their contact: {walls: closest approach [dx]}"""
    approach = {}
    for walls in ("default", noContact):
        schemes = {"kernel": kernel} | ({} if walls == "default" else {"wallBoundary": walls})
        c = run("damBreak", {"dx": dx}, {"endTime": end, "writeInterval": 0.01}, schemes)
        approach[walls] = closest_to_walls(c)
        c.clean()
    return approach


for kernel in ("wendlandC2", "cubicSpline"):
    approach = approaches(kernel, 0.02, 1.0)
    report(failures, f"dam break, {kernel}, no walls' contact: the run-up jet crosses the right wall by more "
           f"than a spacing ({approach[noContact]:.2f} dx)", approach[noContact] < -1)
    report(failures, f"dam break, {kernel}, the default walls: every fluid particle outside them "
           f"({approach['default']:.2f} dx)", approach["default"] > 0.03)
approach = approaches("cubicSpline", 0.01, 0.3)
report(failures, f"dam break, dx 0.01 m, cubic spline at h = 1.3 dx, no walls' contact: the collapsing "
       f"column's fluid enters the left wall by 0.3 s ({approach[noContact]:.2f} dx)", approach[noContact] < -0.1)
report(failures, f"the same with the default walls: outside them ({approach['default']:.2f} dx)",
       approach["default"] > 0.1)


def paired(c):
    """The share of fluid particles whose nearest neighbour is closer than 0.7 dx, and the
    closest pair [dx], in the last written state"""
    s = c.read(c.times()[-1][1])
    x = s["x"][:, :2]
    nearest = np.empty(len(x))
    for i in range(0, len(x), 500):
        r = np.linalg.norm(x[i:i + 500, None] - x[None], axis=2)
        r[np.arange(len(r)), np.arange(i, i + len(r))] = np.inf
        nearest[i:i + 500] = r.min(axis=1) / s["dx"]
    return (nearest < 0.7).mean(), nearest.min()


# the tensile instability: the lid-driven cavity at rest pressure 0 without shifting
share = {}
for name, eos, shifting in (("default", "{type: tait, gamma: 7, backgroundPressure: 3}", "{type: fickian}"),
                            ("noFix", "{type: tait, gamma: 7, backgroundPressure: 0}", "{type: none}")):
    c = run("lidDrivenCavity", {"dx": 0.02}, {"endTime": 3, "writeInterval": 1, "functions": "[]"},
            {"shifting": shifting}, {"equationOfState": eos})
    share[name] = paired(c)
    c.clean()
report(failures, f"cavity without background pressure and shifting: more than 20% of the particles paired "
       f"closer than 0.7 dx at 3 s ({100 * share['noFix'][0]:.1f}%, closest {share['noFix'][1]:.2f} dx)",
       share["noFix"][0] > 0.2)
report(failures, f"cavity with the tutorial's fixes: under 1% ({100 * share['default'][0]:.1f}%, closest "
       f"{share['default'][1]:.2f} dx)", share["default"][0] < 0.01)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("knownFailures: all checks passed")
