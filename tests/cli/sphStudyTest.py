#!/usr/bin/python3
"""sphStudy on a coarse wedgeEntry: three variants (the default, CFL 0.4, and a speed limit
that stops the run) at two spacings. Checks that every run is the study's own (its score is
its own sphSlamLoads summary's value), that the settings took effect (CFL 0.4 takes 1.5x the
steps), the wedge's C_F against Zhao & Faltinsen within the suite's convergence band, the
stopped run reported with the solver's message, resuming (nothing rerun, the records
unchanged), and the refusals of bad input (nothing written).
Usage: sphStudyTest.py <bin dir> <source dir>
"""
import csv
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regression"))
from caseTools import Case, report  # noqa: E402

bindir, srcdir = sys.argv[1:3]
failures = []
c = Case(bindir, srcdir, "wedgeEntry")
study = """spacings: [0.01, 0.005]
variants:
  - name: default
  - name: CFL0.4
    set: {controlDict.CFL: 0.4}
  - name: speedLimit
    set: {controlDict.limits: {speed: 3}}
scores:
  - {type: slamLoads, name: C_F, quantity: C_F (window mean), reference: Zhao & Faltinsen 1993}
  - {type: table, name: C_F8ms, file: postProcessing/sphSlamLoads/wedge/force.csv, column: C_F, at: 0.008,
     referenceValue: 14.139}
"""
c.write("system/studyDict", study)


def sphStudy(*args):
    return subprocess.run([os.path.join(bindir, "sphStudy"), "-case", c.root, *args], capture_output=True, text=True)


def table():
    with open(os.path.join(c.root, "study", "study.csv")) as f:
        return {r["run"]: r for r in csv.DictReader(f)}


first = sphStudy()
report(failures, f"sphStudy exits 0 (got {first.returncode}: {first.stderr.strip()[-300:]})", first.returncode == 0)
rows = table()
report(failures, f"six runs in study.csv ({sorted(rows)})", len(rows) == 6)
zf = 14.139  # Zhao & Faltinsen 1993, C_F of the 30 deg wedge (tutorials/wedgeEntry/README.md)
for name, r in rows.items():
    run = os.path.join(c.root, "study", name)
    if r["variant"] == "speedLimit":
        report(failures, f"{name}: failed with the solver's message ({r['message']})",
               r["status"] == "failed" and "speed" in r["message"] and 0 < float(r["endTime_s"]) < 0.012)
        continue
    report(failures, f"{name}: finished ({r['status']}: {r['message']})", r["status"] == "finished")
    summary = {}
    for line in open(os.path.join(run, "postProcessing", "sphSlamLoads", "wedge", "summary.csv")).readlines()[1:]:
        q, sim, ref, value, _ = line.strip().split(",")
        summary[(q, ref)] = (float(sim), float(value))
    own, reference = summary[("C_F (window mean)", "Zhao & Faltinsen 1993")]
    report(failures, f"{name}: C_F {r['C_F']} is its own run's ({own}), reference {r['C_F_reference']}",
           abs(float(r["C_F"]) / own - 1) < 1e-5 and abs(float(r["C_F_reference"]) - zf) < 1e-3)
    force = np.loadtxt(os.path.join(run, "postProcessing", "sphSlamLoads", "wedge", "force.csv"), delimiter=",",
                       comments="#", skiprows=2)
    own8 = np.interp(0.008, force[:, 0], force[:, 3])
    report(failures, f"{name}: C_F at 8 ms {r['C_F8ms']} is its own force.csv's ({own8:.6g})",
           abs(float(r["C_F8ms"]) / own8 - 1) < 1e-5)
    report(failures, f"{name}: wall time {r['wallTime_s']} s, {r['particleSteps_per_s']} particle-steps/s, "
           f"peak memory {r['peakMemory_MB']} MB", float(r["wallTime_s"]) > 0 and
           float(r["particleSteps_per_s"]) > 1e4 and 10 < float(r["peakMemory_MB"]) < 4000)
    report(failures, f"{name}: the run's log is the study's (log.sphSolve ends with its steps)",
           f"End: {r['steps']} steps" in open(os.path.join(run, "log.sphSolve")).read())
for dx in ("0.01", "0.005"):
    d, s = rows.get(f"default-dx{dx}"), rows.get(f"CFL0.4-dx{dx}")
    if d and s:
        ratio = int(s["steps"]) / int(d["steps"])
        report(failures, f"dx {dx}: CFL 0.4 takes {ratio:.2f}x the default's (0.6) steps", 1.35 < ratio < 1.65)
fine = rows.get("default-dx0.005")
if fine:
    # the suite's convergence (etc/doc/validation.md): C_F +6.7% at dx = 0.005 m
    report(failures, f"C_F at dx 0.005 within 12% of Zhao & Faltinsen ({fine['C_F_error_percent']}%)",
           abs(float(fine["C_F_error_percent"])) < 12)
report(failures, "the chart C_F.png is drawn", os.path.isfile(os.path.join(c.root, "study", "C_F.png")))

# resuming: nothing is run again
records = {n: os.stat(os.path.join(c.root, "study", n, "studyResult.yaml")).st_mtime_ns for n in rows}
second = sphStudy()
kept = second.stdout.count("(kept from before)")
report(failures, f"a second sphStudy keeps all six runs ({kept}; exit {second.returncode})",
       second.returncode == 0 and kept == 6)
report(failures, "the records are untouched and the table the same", records == {
    n: os.stat(os.path.join(c.root, "study", n, "studyResult.yaml")).st_mtime_ns for n in rows} and table() == rows)

# peers: another code's figures, not run, tabled against the same reference and drawn
peer = """peers:
  - {name: otherCode, source: a test's made-up figures, dx: 0.004, wallTime: 12.5,
     scores: [{name: C_F, value: 15.5529}]}
"""
c.write("system/studyDict", study + peer)
third = sphStudy()
p = table().get("otherCode", {})
report(failures, f"a peer is tabled, not run (status {p.get('status')}, C_F error {p.get('C_F_error_percent')}% "
       f"against {p.get('C_F_reference')}; {third.stdout.count('(kept from before)')} runs kept)",
       third.returncode == 0 and p.get("status") == "peer" and abs(float(p.get("C_F_error_percent", "nan")) - 10) < 1e-3
       and p.get("C_F8ms") == "nan" and third.stdout.count("(kept from before)") == 6 and
       not os.path.exists(os.path.join(c.root, "study", "otherCode")))
c.write("system/studyDict", study + peer.replace("name: C_F,", "name: Cf,"))
bad = sphStudy()
report(failures, f"a peer's score the study does not have is refused ({bad.stderr.strip()[-120:]})",
       bad.returncode != 0 and "no score named 'Cf'" in bad.stderr)

# a changed variant: refused, naming the record; nothing removed
c.write("system/studyDict", study.replace("CFL: 0.4", "CFL: 0.3"))
changed = sphStudy()
report(failures, f"changed settings refused ({changed.stderr.strip()[-200:]})",
       changed.returncode != 0 and "records a run with other settings" in changed.stderr and
       os.path.isfile(os.path.join(c.root, "study", "CFL0.4-dx0.01", "studyResult.yaml")))

# bad input: clear messages, exit non-zero, no study folder made
c.clean()
c = Case(bindir, srcdir, "wedgeEntry")
for bad, expected in [
    ("set: {sphSchemes.kernal: cubicSpline}", ["kernal", "did you mean 'kernel'", "studyDict"]),
    ("set: {nosuchDict.key: 1}", ["studyDict", "'nosuchDict.key'", "no system/nosuchDict"]),
    ("set: {sphSchemes: 1}", ["studyDict", "expected a dictionary file and key path"]),
    ("set: {controlDict.CFL: 3}", ["studyDict", "out of range", "CFL"]),
]:
    c.write("system/studyDict", f"variants:\n  - name: bad\n    {bad}\nscores:\n  - {{type: slamLoads, name: C_F, "
            "quantity: C_F (window mean), reference: Zhao & Faltinsen 1993}\n")
    r = sphStudy()
    report(failures, f"'{bad}' refused: {r.stderr.strip()}", r.returncode != 0 and all(e in r.stderr for e in expected)
           and not os.path.exists(os.path.join(c.root, "study")))
c.write("system/studyDict", "spacings: [0.01, 0.01]\nvariants: [{name: default}]\nscores: [{type: table, name: x, "
        "file: a.csv, column: y, referenceValue: 1}]\n")
r = sphStudy()
report(failures, f"a spacing given twice refused: {r.stderr.strip()}",
       r.returncode != 0 and "given twice" in r.stderr and not os.path.exists(os.path.join(c.root, "study")))
c.write("system/studyDict", "variants: [{name: default}]\nscores: [{type: table, name: x, file: a.csv, column: y}]\n")
r = sphStudy()
report(failures, f"a table score without referenceValue refused: {r.stderr.strip()}",
       r.returncode != 0 and "referenceValue" in r.stderr and not os.path.exists(os.path.join(c.root, "study")))
c.clean()

# keepStates false: a finished run's states are removed once scored, its record and tables kept
c = Case(bindir, srcdir, "hydrostaticTank")
c.edit("system/controlDict", "endTime", "0.2")
c.edit("system/controlDict", "writeInterval", "0.1")
c.write("system/studyDict", """spacings: [0.05]
keepStates: false
variants: [{name: default}]
postProcess: ["/usr/bin/python3 pressureNoise.py ."]
scores: [{type: table, name: noise, file: postProcessing/pressureNoise.csv, column: noise, referenceValue: 1.0e-3}]
""")
r = sphStudy()
run = os.path.join(c.root, "study", "default-dx0.05")
left = sorted(os.listdir(run)) if os.path.isdir(run) else []
report(failures, f"keepStates false: the run scored, its states gone, its record and tables kept ({left})",
       r.returncode == 0 and table().get("default-dx0.05", {}).get("status") == "finished" and
       "studyResult.yaml" in left and "log.sphSolve" in left and "postProcessing" in left and
       not any(f.endswith(".pvd") or f[0].isdigit() for f in left))
again = sphStudy()
report(failures, "keepStates false: the run is kept on a second sphStudy (its record)",
       again.returncode == 0 and "(kept from before)" in again.stdout)
c.clean()

# every tutorial's study dictionaries (any file in system/ with a top-level variants key:
# studyDict, stabilityDict, soundSpeedMapDict) are valid and their settings pass the schemas
# (-dryRun), which makes no study folder
for tutorial in sorted(os.listdir(os.path.join(srcdir, "tutorials"))):
    system = os.path.join(srcdir, "tutorials", tutorial, "system")
    for name in sorted(os.listdir(system)):
        text = open(os.path.join(system, name)).read()
        if not re.search(r"^variants:", text, re.M):
            continue
        m = re.search(r"^folder: *(\S+)", text, re.M)
        folder = m.group(1) if m else "study"
        t = Case(bindir, srcdir, tutorial)
        r = subprocess.run([os.path.join(bindir, "sphStudy"), "-case", t.root, "-dict",
                            os.path.join(t.root, "system", name), "-dryRun"], capture_output=True, text=True)
        report(failures, f"{tutorial}'s {name}: sphStudy -dryRun exits 0 ({r.stderr.strip()[-200:]})",
               r.returncode == 0 and "(default)" in r.stdout and not os.path.exists(os.path.join(t.root, folder)))
        t.clean()

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("sphStudy: all checks passed")
