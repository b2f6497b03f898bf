#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
# Copyright (c) 2026 Shape_interpolation contributors
"""Writes the linear blend and the library's frame of two poses at one t, and their energies.

    linear_blend_frames.py POSE1 POSE2 T OUT_DIR

writes OUT_DIR/linear.obj ((1 - T) POSE1 + T POSE2, vertex by vertex) and OUT_DIR/library.obj
(Interpolation.interpolate([1 - T, T]) at the default settings), and prints one line per
frame: its name and its intrinsic energy E against the blended edge lengths and dihedral
angles (Interpolation.intrinsic_errors). The module shape_interpolation must be importable
(PYTHONPATH=BUILD_DIR/python).
"""

import pathlib
import sys

import shape_interpolation as si


def write_obj(path, points, faces):
    with open(path, "w", encoding="ascii") as out:
        out.writelines(f"v {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in points)
        out.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces)


def main():
    if len(sys.argv) != 5:
        print("usage: linear_blend_frames.py POSE1 POSE2 T OUT_DIR", file=sys.stderr)
        return 2
    t = float(sys.argv[3])
    out = pathlib.Path(sys.argv[4])
    out.mkdir(parents=True, exist_ok=True)
    first, faces = si.read_mesh(sys.argv[1])
    second, _ = si.read_mesh(sys.argv[2])
    weights = [1 - t, t]
    interpolation = si.Interpolation([first, second], faces)
    frames = {"linear": weights[0] * first + weights[1] * second, "library": interpolation.interpolate(weights)}
    for name, points in frames.items():
        write_obj(out / f"{name}.obj", points, faces)
        print(f"{name} {interpolation.intrinsic_errors(weights, points).energy:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
