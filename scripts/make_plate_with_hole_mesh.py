#!/usr/bin/env python3
"""Writes analysis/meshes/plate_with_hole.msh (Gmsh ASCII 2.2): a 24 mm square plate with a central
hole of radius 5 mm, triangulated from a jittered 24 x 24 grid (irregular, seeded). Reproducible:
python3 scripts/make_plate_with_hole_mesh.py"""
import math, os, random

random.seed(2006)
n, size, radius = 24, 0.024, 0.005
h = size / n
nodes = {}
for j in range(n + 1):
    for i in range(n + 1):
        x, y = i * h, j * h
        if 0 < i < n and 0 < j < n:
            x += random.uniform(-0.2, 0.2) * h
            y += random.uniform(-0.2, 0.2) * h
        nodes[(i, j)] = (x, y)
tris = []
c = size / 2
for j in range(n):
    for i in range(n):
        a, b, cc, d = (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
        pair = [(a, b, cc), (a, cc, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, cc, d)]
        for t in pair:
            gx = sum(nodes[v][0] for v in t) / 3
            gy = sum(nodes[v][1] for v in t) / 3
            if math.hypot(gx - c, gy - c) > radius:
                tris.append(t)
used = sorted({v for t in tris for v in t}, key=lambda v: (v[1], v[0]))
tag = {v: k + 1 for k, v in enumerate(used)}
out = os.path.join(os.path.dirname(__file__), "..", "analysis", "meshes", "plate_with_hole.msh")
with open(out + ".tmp", "w") as f:
    f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(used))
    for v in used:
        f.write("%d %.12g %.12g 0\n" % (tag[v], nodes[v][0], nodes[v][1]))
    f.write("$EndNodes\n$Elements\n%d\n" % len(tris))
    for k, t in enumerate(tris):
        f.write("%d 2 2 1 1 %d %d %d\n" % (k + 1, tag[t[0]], tag[t[1]], tag[t[2]]))
    f.write("$EndElements\n")
os.replace(out + ".tmp", out)
print("wrote", out, len(used), "nodes", len(tris), "triangles")
