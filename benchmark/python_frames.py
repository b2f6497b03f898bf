#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Frames of the Python module: time per frame from one thread, and the throughput of the same
frames from several Python threads (the module releases the GIL), on two poses.

    python_frames.py POSE1 POSE2 [--frames N] [--threads T] [--runs R] [--refinement METHOD]

Prints one JSON object: preprocessing, the median time of the N x R frames from one thread,
the median over R runs of the wall time per frame from T threads, and the ratio. The frames are at
t = (i + 0.5) / N, i = 0 .. N - 1; the threads' frames are checked to equal the sequential ones.
"""
import argparse
import json
import statistics
import threading
import time

import numpy as np

import shape_interpolation as si


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("pose1")
    parser.add_argument("pose2")
    parser.add_argument("--frames", type=int, default=6)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--refinement", default="wedge+gauss-newton")
    args = parser.parse_args()
    (a, faces), (b, _) = si.read_mesh(args.pose1), si.read_mesh(args.pose2)
    start = time.perf_counter()
    interpolation = si.Interpolation([a, b], faces, refinement=args.refinement)
    preprocessing = time.perf_counter() - start
    weights = [[1 - t, t] for t in ((i + 0.5) / args.frames for i in range(args.frames))]

    sequential_runs, threaded_runs = [], []
    expected = None
    for _ in range(args.runs):
        frames = []
        for w in weights:
            start = time.perf_counter()
            frames.append(interpolation.interpolate(w))
            sequential_runs.append(time.perf_counter() - start)
        expected = frames

        results = [None] * args.frames

        def work(first):
            for i in range(first, args.frames, args.threads):
                results[i] = interpolation.interpolate(weights[i])

        threads = [threading.Thread(target=work, args=(k,)) for k in range(args.threads)]
        start = time.perf_counter()
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        threaded_runs.append((time.perf_counter() - start) / args.frames)
        assert all(np.array_equal(x, y) for x, y in zip(results, expected)), "threaded frames differ"

    sequential, threaded = statistics.median(sequential_runs), statistics.median(threaded_runs)
    print(json.dumps({
        "vertices": interpolation.number_of_vertices, "refinement": args.refinement,
        "preprocessing_ms": round(1000 * preprocessing, 1),
        "frame_ms_one_thread": round(1000 * sequential, 1),
        "frame_ms_%d_threads" % args.threads: round(1000 * threaded, 1),
        "speedup": round(sequential / threaded, 2),
        "runs_threads_ms": [round(1000 * x, 1) for x in threaded_runs]}))


if __name__ == "__main__":
    main()
