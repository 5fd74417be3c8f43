#!/usr/bin/python3
"""Known failures, reproduced by sphStudy stability maps, and the defaults surviving them:
- the dam break (dx 0.02 m) with the predictor-corrector integrator above its Courant limit
  (CFL 0.8; stable at 0.6) stops with the solver's blow-up message, where the default
  kick-drift-kick runs through at 0.6 and 0.8 with the front unchanged;
- the wedge entry (dx 0.005 m) without particle shifting: the pressure noise at the spray root
  lifts Cp_max more than 20% above Zhao & Faltinsen where the default is within 6%; and a
  step far beyond the limit (CFL 2) wrecks the loads before anything blows up, which the
  map's maxChangePercent catches (C_F moves more than 25% from its value at CFL 0.6).
Figures: etc/doc/performance.md, "Stability maps". Usage: knownFailures.py <bin dir> <source dir>
"""
import csv
import os
import subprocess
import sys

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

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("knownFailures: all checks passed")
