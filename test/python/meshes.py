# SPDX-License-Identifier: LGPL-3.0-or-later
# Meshes of the Python and Blender tests: a grid strip, flat in one pose and rolled into a
# twisted half cylinder in the other; and an OBJ writer.
import math

import numpy as np


def strip(columns=12, rows=6, bend=0.0, twist=0.0):
    """A grid of columns x rows vertices over [0, 2] x [0, 1]: flat for bend 0, else rolled about
    the y axis by `bend` radians over its length, and twisted by `twist` radians about the x axis."""
    vertices = []
    for j in range(rows):
        for i in range(columns):
            u = 2.0 * i / (columns - 1)
            v = 1.0 * j / (rows - 1) - 0.5
            if bend == 0.0:
                x, z = u, 0.0
            else:
                radius = 2.0 / bend
                x, z = radius * math.sin(u / radius), radius * (1.0 - math.cos(u / radius))
            a = twist * u / 2.0
            vertices.append((x, v * math.cos(a) - z * math.sin(a), v * math.sin(a) + z * math.cos(a)))
    faces = []
    for j in range(rows - 1):
        for i in range(columns - 1):
            a, b = j * columns + i, j * columns + i + 1
            c, d = a + columns, b + columns
            faces += [(a, b, d), (a, d, c)]
    return np.array(vertices, dtype=np.float64), np.array(faces, dtype=np.int64)


def pair(columns=12, rows=6):
    """The two poses (flat, and rolled by pi and twisted by 0.8) and their faces."""
    a, faces = strip(columns, rows)
    b, _ = strip(columns, rows, bend=math.pi, twist=0.8)
    return [a, b], faces


def write_obj(path, vertices, faces):
    """Writes vertices (n, 3) and faces (f, 3), 0-based, as an OBJ file with exact coordinates."""
    with open(path, "w") as f:
        for p in vertices:
            f.write("v %r %r %r\n" % tuple(float(c) for c in p))
        for t in faces:
            f.write("f %d %d %d\n" % tuple(int(i) + 1 for i in t))
