#!/usr/bin/python3
"""The hullEntry wedge's sectional force: C_F = F' / (rho V^3 t) of the strips of the hullPressure
table (F' the strip's vertical force per metre of length, both halves of the section) and of the
whole wedge (forces over its length), over the window 4-12 ms, against the 2D similarity solution
(Zhao & Faltinsen 1993, 30 deg: C_F = 14.139). Run from the case after sphSolve."""
import os

RHO, V, LENGTH, STRIP, ZHAO_FALTINSEN = 1000.0, 5.0, 1.0, 0.05, 14.139


def table(path):
    rows, names = [], None
    for line in open(path):
        if line.startswith("# Time"):
            names = line[1:].split()
        elif not line.startswith("#") and line.strip():
            rows.append([float(x) for x in line.split()])
    return names, rows


names, rows = table(os.path.join("postProcessing", "hullPressure", "0", "hullPressure.dat"))
_, forces = table(os.path.join("postProcessing", "forces", "0", "forces.dat"))
window = [r for r in rows if 0.004 <= r[0] <= 0.012]


def mean_cf(column, per_metre):
    k = names.index(column)
    return sum(per_metre * r[k] / (RHO * V ** 3 * r[0]) for r in window) / len(window)


mid = mean_cf("mid:F_z", 2 / STRIP)  # the strip holds half the section (x > 0) over STRIP of length
end = mean_cf("end:F_z", 2 / STRIP)
whole = mean_cf("F_z", 4 / LENGTH)  # the quarter's faces: the whole wedge over its length
fw = [r for r in forces if 0.004 <= r[0] <= 0.012]
pair = sum(4 * r[3] / LENGTH / (RHO * V ** 3 * r[0]) for r in fw) / len(fw)
print("hullEntry, C_F = F' / (rho V^3 t) over 4-12 ms (F' per metre of length; 2D similarity solution %.3f):"
      % ZHAO_FALTINSEN)
print("  mid-length strip (hullPressure)   %6.2f   ratio to 2D %.3f" % (mid, mid / ZHAO_FALTINSEN))
print("  end strip (hullPressure)          %6.2f   ratio to 2D %.3f" % (end, end / ZHAO_FALTINSEN))
print("  whole wedge / length (hullPressure) %4.2f   ratio to 2D %.3f" % (whole, whole / ZHAO_FALTINSEN))
print("  whole wedge / length (forces)     %6.2f   ratio to 2D %.3f" % (pair, pair / ZHAO_FALTINSEN))
print("  end effect: mid-length strip / whole wedge per metre %.3f" % (mid / whole))
