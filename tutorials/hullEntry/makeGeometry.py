#!/usr/bin/python3
"""Writes constant/geometry/wedge.stl (run by Allrun; Allclean removes it): a 30 degree wedge of breadth 0.5 m and length 1 m, keel
along y at z = 0.3 m (x = 0), closed by its flat top and two flat ends, in panels of about
0.02 m (so that pressure maps and patches resolve it), triangles facing out.
Usage: makeGeometry.py [breadth length deadrise_deg keel_z panel]"""
import math
import os
import sys

B, L, beta, z0, panel = (float(a) for a in sys.argv[1:6]) if len(sys.argv) == 6 else (0.5, 1.0, 30.0, 0.3, 0.02)
h = 0.5 * B * math.tan(math.radians(beta))
keel, right, left = (0.0, z0), (0.5 * B, z0 + h), (-0.5 * B, z0 + h)


def edge(a, b):  # points from a (included) to b (excluded), about a panel apart
    n = max(1, round(math.dist(a, b) / panel))
    return [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n)]


loop = edge(keel, right) + edge(right, left) + edge(left, keel)  # the section's boundary, in order
ny = max(1, round(L / panel))
ys = [-0.5 * L + L * j / ny for j in range(ny + 1)]
points = [(x, y, z) for y in ys for x, z in loop]
n = len(loop)
triangles = []
for j in range(ny):  # the wedge's faces and top, ring to ring
    for i in range(n):
        a, b = j * n + i, j * n + (i + 1) % n
        triangles += [(a, b + n, b), (a, a + n, b + n)]
cx, cz = sum(x for x, _ in loop) / n, sum(z for _, z in loop) / n
for j, sign in ((0, 1), (ny, -1)):  # the two ends, a fan from the section's centre
    points.append((cx, ys[j], cz))
    c = len(points) - 1
    for i in range(n):
        a, b = j * n + i, j * n + (i + 1) % n
        triangles.append((c, a, b) if sign > 0 else (c, b, a))
# face out: the signed volume must be positive
volume = sum((lambda p, q, r: p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
              + p[2] * (q[0] * r[1] - q[1] * r[0]))(points[a], points[b], points[c]) for a, b, c in triangles) / 6
if volume < 0:
    triangles = [(a, c, b) for a, b, c in triangles]
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(os.path.join(here, "constant", "geometry"), exist_ok=True)
with open(os.path.join(here, "constant", "geometry", "wedge.stl"), "w") as out:
    out.write("solid wedge\n")
    for tri in triangles:
        out.write(" facet normal 0 0 0\n  outer loop\n")
        for k in tri:
            out.write("   vertex %.9g %.9g %.9g\n" % points[k])
        out.write("  endloop\n endfacet\n")
    out.write("endsolid wedge\n")
print("wrote constant/geometry/wedge.stl: %d triangles, volume %.6g m^3" % (len(triangles), abs(volume)))
