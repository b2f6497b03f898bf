#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Two poses of one mesh -> the frames of a coherent animation between them -> one .glb.

    interpolate.py POSE1 POSE2 OUT.glb [--frames N] [--extrapolate E]

POSE1 and POSE2 are OBJ, OFF or PLY triangle meshes with the same combinatorics. The frames
go from POSE1 (t = -E) to POSE2 (t = 1 + E) along one coherent path (no pops between
neighbouring frames); OUT.glb plays them at 24 frames per second (any glTF viewer, or
Blender's File > Import > glTF 2.0). The script prints the intrinsic energy E of the middle
frame against that of the linear blend of the poses.
"""
import argparse
import sys

import shape_interpolation as si


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("pose1")
    parser.add_argument("pose2")
    parser.add_argument("output", help="the animated glTF binary to write (.glb)")
    parser.add_argument("--frames", type=int, default=25, help="number of frames (default 25)")
    parser.add_argument("--extrapolate", type=float, default=0.0,
                        help="go E beyond both poses: t from -E to 1 + E (default 0)")
    args = parser.parse_args()
    if not si.has_glb_export:
        sys.exit("this shape_interpolation module was built without TinyGLTF: no .glb export")
    try:
        (a, faces), (b, faces_b) = si.read_mesh(args.pose1), si.read_mesh(args.pose2)
        if faces.shape != faces_b.shape or (faces != faces_b).any():
            sys.exit("the poses do not have the same faces")
        interpolation = si.Interpolation([a, b], faces)  # preprocessing, once
        e = args.extrapolate
        ends = [[1 + e, -e], [-e, 1 + e]]
        path = interpolation.path(weights=ends if e else None)
        frames = path.frames(args.frames)
        si.write_glb(args.output, frames, faces)
        middle = [0.5, 0.5]
        energy = interpolation.intrinsic_errors(middle, path.frame((path.begin + path.end) / 2)).energy
        linear = interpolation.intrinsic_errors(middle, interpolation.linear_blend(middle)).energy
    except ValueError as error:  # the library's Invalid_input
        sys.exit(str(error))
    print("%d frames of %d vertices written to %s; E at t = 0.5: %.3g (linear blend %.3g)"
          % (len(frames), interpolation.number_of_vertices, args.output, energy, linear))


if __name__ == "__main__":
    main()
