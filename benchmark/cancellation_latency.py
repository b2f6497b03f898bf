#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""How soon the Python module's long calls can stop: the longest gap between two of the library's
cancellation checkpoints, for each long call on two poses.

    cancellation_latency.py POSE1 POSE2 [--runs R] [--samples S]

The `cancel` callable of every call records when it is asked (the module asks it at most every
20 ms, at the library's checkpoints). Prints one JSON object: for each call (the constructor,
interpolate(), a path of S samples, a cursor's jump and settle()) its time and the longest gap
between two questions (the start and the end of the call count as questions), the median of R
runs, in ms. A request to stop is answered within that gap.
"""
import argparse
import json
import statistics
import time

import shape_interpolation as si


def timed(call):
    """(total ms, longest gap in ms) of call(cancel)."""
    asked = [time.perf_counter()]

    def cancel():
        asked.append(time.perf_counter())
        return False

    call(cancel)
    asked.append(time.perf_counter())
    gaps = [b - a for a, b in zip(asked, asked[1:])]
    return 1e3 * (asked[-1] - asked[0]), 1e3 * max(gaps)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("pose1")
    parser.add_argument("pose2")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--samples", type=int, default=41)
    args = parser.parse_args()
    (a, faces), (b, _) = si.read_mesh(args.pose1), si.read_mesh(args.pose2)
    runs = {}
    for _ in range(args.runs):
        built = []
        calls = {
            "construct": lambda c: built.append(si.Interpolation([a, b], faces, cancel=c)),
            "interpolate": lambda c: built[0].interpolate([0.5, 0.5], cancel=c),
            "path": lambda c: built[0].path(samples=args.samples, cancel=c),
        }
        for name, call in calls.items():
            runs.setdefault(name, []).append(timed(call))
        cursor = built[0].cursor()
        runs.setdefault("jump", []).append(timed(lambda c: cursor.move_to([0.5, 0.5], cancel=c)))
        cursor.move_to([0.45, 0.55])
        runs.setdefault("settle", []).append(timed(lambda c: cursor.settle(cancel=c)))
    result = {name: {"ms": round(statistics.median(r[0] for r in values), 1),
                     "longest_gap_ms": round(statistics.median(r[1] for r in values), 1)}
              for name, values in runs.items()}
    print(json.dumps({"poses": [args.pose1, args.pose2], "runs": args.runs, "calls": result}))


if __name__ == "__main__":
    main()
