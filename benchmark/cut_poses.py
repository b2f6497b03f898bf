#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Open meshes from closed ones: keeps the faces of two or more poses (OBJ, one connectivity)
whose centroid in the first pose has a coordinate at most a quantile of those of all faces,
and writes the poses of the kept faces (their vertices renumbered in order) as OBJ files.

    cut_poses.py --axis {0,1,2} --quantile Q POSE1 POSE2 [...] --out OUT1 OUT2 [...]

For example, `--axis 1 --quantile 0.6` keeps the lower 60 % of the faces along y.
"""
import argparse


def read_obj(path):
    points, faces = [], []
    with open(path) as lines:
        for line in lines:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                points.append(tuple(float(x) for x in fields[1:4]))
            elif fields[0] == "f":
                if len(fields) != 4:
                    raise SystemExit(f"{path}: only triangles are supported")
                faces.append(tuple(int(x.split("/")[0]) - 1 for x in fields[1:4]))
    return points, faces


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--axis", type=int, choices=(0, 1, 2), required=True)
    parser.add_argument("--quantile", type=float, required=True)
    parser.add_argument("poses", nargs="+")
    parser.add_argument("--out", nargs="+", required=True)
    args = parser.parse_args()
    if len(args.out) != len(args.poses) or len(args.poses) < 2:
        raise SystemExit("give two or more poses and as many outputs")
    if not 0 < args.quantile <= 1:
        raise SystemExit("the quantile must be in (0, 1]")
    poses = [read_obj(p) for p in args.poses]
    faces = poses[0][1]
    if any(f != faces for _, f in poses):
        raise SystemExit("the poses do not have the same faces")
    first = poses[0][0]
    centroid = [sum(first[v][args.axis] for v in f) / 3 for f in faces]
    ranked = sorted(centroid)
    bound = ranked[max(0, min(len(ranked) - 1, int(args.quantile * len(ranked)) - 1))]
    kept = [f for f, c in zip(faces, centroid) if c <= bound]
    used = sorted({v for f in kept for v in f})
    index = {v: k + 1 for k, v in enumerate(used)}
    for (points, _), out in zip(poses, args.out):
        with open(out, "w") as obj:
            obj.writelines("v %.9g %.9g %.9g\n" % points[v] for v in used)
            obj.writelines("f %d %d %d\n" % tuple(index[v] for v in f) for f in kept)
    print(f"{len(used)} vertices, {len(kept)} faces")


if __name__ == "__main__":
    main()
