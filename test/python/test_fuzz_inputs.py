# SPDX-License-Identifier: LGPL-3.0-or-later
# Randomized inputs to every array entry point of the module shape_interpolation: arrays of
# random shapes, dtypes (float16/32/64, integers, bool, object, complex, strings), layouts
# (Fortran order, non-contiguous views, 0-d, empty), vertex indices (negative, too large,
# 2^64 - 1) and values (NaN, inf, huge), and Python objects that are no arrays. Every call
# must return finite arrays of the right shape (or its documented object) or raise one of the
# documented exceptions; the cases run in child processes, so that a crash of the interpreter
# (a signal) fails the test instead of ending the run. Fixed seeds: the cases are the same on
# every run.
import math
import os
import random
import subprocess
import sys
import traceback
import warnings

import numpy as np
import pytest

# The exceptions the module documents; shape_interpolation.Cancelled is not expected here.
DOCUMENTED = (ValueError, TypeError, RuntimeError, MemoryError)
# Seeds of the child processes, and the cases each runs.
SEEDS = (1, 2, 3, 4)
CASES_PER_SEED = 90
DTYPES = ("float16", "float32", "float64", "int8", "int32", "int64", "uint8", "uint64", "bool", "object",
          "complex128", "U3")
SPECIAL_VALUES = (math.nan, math.inf, -math.inf, 1e300, -1e300, 1e-310, 0.0)


def the_strip():
    """A small strip of 4 x 3 vertices, flat and bent: poses and faces of valid input."""
    vertices = np.array([(i / 3.0, j / 2.0, 0.0) for j in range(3) for i in range(4)])
    faces = []
    for j in range(2):
        for i in range(3):
            a = 4 * j + i
            faces += [(a, a + 1, a + 5), (a, a + 5, a + 4)]
    bent = vertices.copy()
    bent[:, 2] = 0.3 * np.sin(math.pi * vertices[:, 0])
    return [vertices, bent], np.array(faces, dtype=np.int64)


class Inputs:
    """Random inputs, valid and not, from one seeded random.Random."""

    def __init__(self, rng, poses, faces):
        self.rng, self.poses, self.faces = rng, poses, faces

    def shape(self, rows, columns):
        choices = [(rows, columns), (rows, columns), (rows, columns + 1), (rows, columns - 1), (rows,), (),
                   (0, columns), (0,), (rows, columns, 1), (1, rows, columns), (rows + 1, columns), (columns, rows)]
        return self.rng.choice(choices)

    def layout(self, a):
        """`a` as it is, in Fortran order, or as a non-contiguous view of a larger array."""
        kind = self.rng.randrange(3)
        if kind == 1:
            return np.asfortranarray(a)
        if kind == 2 and a.ndim > 0:
            wide = np.repeat(a, 2, axis=0)
            return wide[::2]
        return a

    def cast(self, values):
        dtype = self.rng.choice(DTYPES)
        with np.errstate(all="ignore"):
            if dtype == "object":
                a = np.empty(values.shape, dtype=object)
                a[...] = values.tolist() if values.ndim > 0 else values.item()
                return a
            return values.astype(dtype)

    def spoil(self, values):
        """Writes special values (NaN, inf, huge, subnormal) into a few entries of a float array."""
        if values.size and self.rng.random() < 0.3:
            flat = values.reshape(-1)
            for _ in range(self.rng.randrange(1, 3)):
                flat[self.rng.randrange(flat.size)] = self.rng.choice(SPECIAL_VALUES)
        return values

    def points(self, base):
        """A pose: the valid one, or a random array or object."""
        if self.rng.random() < 0.4:
            return self.layout(base.copy())
        if self.rng.random() < 0.1:
            return self.rng.choice([None, "points", 3.0, [[0.0, 0.0]], [[1, 2, 3]] * len(base), {}])
        shape = self.shape(len(base), 3)
        values = np.resize(base, shape) if shape else np.array(self.rng.uniform(-2, 2))
        return self.layout(self.cast(self.spoil(values)))

    def face_array(self):
        """Faces: the valid ones, with some indices replaced, or a random array or object."""
        if self.rng.random() < 0.3:
            return self.layout(self.faces.copy())
        if self.rng.random() < 0.1:
            return self.rng.choice([None, "faces", [[0, 1, 2]], [[0, 1]], 7, [[0.0, 1.0, 2.0]]])
        bad = [-1, len(self.poses[0]), 2**31 - 1, 2**31, 2**63 - 1, -(2**63)]
        shape = self.shape(len(self.faces), 3)
        faces = np.resize(self.faces, shape) if shape else np.array(1)
        if faces.size and self.rng.random() < 0.5:
            flat = faces.reshape(-1)
            flat[self.rng.randrange(flat.size)] = self.rng.choice(bad)
        dtype = self.rng.choice(("int64", "int32", "int16", "uint32", "uint64", "float64", "bool", "object",
                                 "complex128"))
        if dtype == "uint64" and self.rng.random() < 0.5:
            faces = faces.astype(np.uint64)
            if faces.size:
                faces.reshape(-1)[0] = np.iinfo(np.uint64).max
            return self.layout(faces)
        with np.errstate(all="ignore"):
            return self.layout(faces.astype(dtype))

    def weights(self, k):
        """Weights for k poses: valid, of another count, special values, other dtypes and objects."""
        kind = self.rng.randrange(8)
        t = self.rng.uniform(-1.5, 2.5)
        valid = [1.0 - t] + [t / (k - 1)] * (k - 1)
        if kind == 0:
            return valid
        if kind == 1:
            return np.array(valid, dtype=self.rng.choice(("float16", "float32", "float64", "int64", "bool",
                                                          "object", "complex128")))
        if kind == 2:
            return valid + [0.0] if self.rng.random() < 0.5 else valid[:-1]
        if kind == 3:
            spoiled = list(valid)
            spoiled[self.rng.randrange(k)] = self.rng.choice(SPECIAL_VALUES + (1e7, -1e7, 1e8))
            return spoiled
        if kind == 4:
            return np.array(valid)[::-1][::1] if self.rng.random() < 0.5 else np.array([valid, valid]).T[:, 0]
        if kind == 5:
            return self.rng.choice([None, "ab", 0.5, np.float64(0.5), np.array(0.5), {}, [[0.5, 0.5]], [None, 1.0],
                                    ["0.5", "0.5"], [1 + 0j, 0j]])
        if kind == 6:
            return np.array([]) if self.rng.random() < 0.5 else []
        return [1.0] + [0.0] * (k - 1)

    def frames(self, n, count):
        """A list (or other sequence) of frames for step_ratios() and write_glb()."""
        base = self.poses[1]
        frames = [self.points(base) if self.rng.random() < 0.2 else base * (1 + 0.01 * i) for i in range(count)]
        return tuple(frames) if self.rng.random() < 0.2 else frames


def check_frame(x, n):
    assert isinstance(x, np.ndarray) and x.shape == (n, 3) and x.dtype == np.float64, (type(x), getattr(x, "shape", 0))
    assert x.flags.c_contiguous and np.all(np.isfinite(x)), "a frame that is not finite or not C-ordered"


def check_errors(e):
    for q in (e.edge_length, e.dihedral_degrees):
        assert q.p99 <= q.p999 <= q.max or not math.isfinite(q.max)
    assert isinstance(e.energy, float) and isinstance(e.nonfinite_coordinates, int)


def call_interpolation(si, inputs, rng, tmp):
    """Builds an Interpolation of random poses and faces, then calls its entry points at random."""
    poses, faces = inputs.poses, inputs.faces
    k = rng.choice((2, 2, 3))
    chosen = [poses[i % 2] for i in range(k)]
    spoilt = rng.randrange(4)  # none, the poses, the faces or the parameters
    if spoilt == 1:
        chosen = [inputs.points(p) for p in chosen]
    parameters = {}
    if spoilt == 3:
        parameters = dict(patches_per_node=rng.choice((None, 6, 2, 1, -3, 2**31)),
                          leaf_faces=rng.choice((None, 0, 4, -1, 10**9)), registration_sweeps=rng.choice((4, 1, 0, -1)),
                          random_seed=rng.choice((0, 7, 2**32 - 1, -1, 2**40)),
                          refinement_iterations=rng.choice((None, 0, 2, -1)),
                          refinement=rng.choice(("gauss-newton", "wedge+local-gauss-newton", "fast", "")))
    else:
        parameters["refinement"] = rng.choice(("none", "wedge", "wedge+gauss-newton"))
    interpolation = si.Interpolation(chosen, inputs.face_array() if spoilt == 2 else faces, **parameters)
    n = interpolation.number_of_vertices
    assert interpolation.faces.shape[1] == 3 and len(interpolation.poses) == k
    for _ in range(3):
        guarded(lambda: check_frame(interpolation.interpolate(inputs.weights(k)), n))
        guarded(lambda: check_frame(interpolation.unrefined_frame(inputs.weights(k)), n))
        guarded(lambda: check_frame(interpolation.linear_blend(inputs.weights(k)), n))
        guarded(lambda: check_errors(interpolation.intrinsic_errors(inputs.weights(k), inputs.points(poses[0]))))
        guarded(lambda: [check_frame(x, n) for x in interpolation.interpolate_frames(
            [inputs.weights(k) for _ in range(rng.randrange(4))], independent_frames=rng.random() < 0.5)])
    guarded(lambda: call_path(interpolation, inputs, rng, k, n))
    guarded(lambda: call_cursor(interpolation, inputs, rng, k, n))


def call_path(interpolation, inputs, rng, k, n):
    weights = None if k == 2 and rng.random() < 0.3 else [inputs.weights(k) for _ in range(rng.randrange(1, 4))]
    samples = rng.choice((0, 1, 2, 5, 2**40, -1))
    path = interpolation.path(weights, samples=samples, polish_solves=rng.choice((None, 0, 1, -1)))
    for s in (path.begin, path.end, rng.uniform(-1, 3), math.nan, math.inf):
        guarded(lambda: check_frame(path.frame(s), n))
        guarded(lambda: path.weights(s))
    guarded(lambda: [check_frame(x, n) for x in path.frames(rng.choice((0, 1, 2, 3, 2**62, -1)))])


def call_cursor(interpolation, inputs, rng, k, n):
    cursor = interpolation.cursor(rng.choice((0.25, 0.0, -1.0, math.nan, math.inf, 1e300)))
    for _ in range(3):
        guarded(lambda: check_frame(cursor.move_to(inputs.weights(k)), n))
    guarded(lambda: check_frame(cursor.settle(), n))


def call_files(si, inputs, rng, tmp):
    """read_mesh() of random files written from random arrays; write_glb() of random frames."""
    path = os.path.join(tmp, "case.obj")
    with open(path, "w") as f:
        for p in inputs.poses[0]:
            f.write("v %s %s %s\n" % tuple(rng.choice([repr(float(c)), "nan", "1e400", "x", "-0"]) if
                                          rng.random() < 0.05 else repr(float(c)) for c in p))
        for t in inputs.faces:
            f.write("f %s\n" % " ".join(str(int(i) + 1) if rng.random() > 0.05 else
                                        rng.choice(["0", "-1", "99", "18446744073709551617", "1/2/3"]) for i in t))
    vertices, faces = guarded(lambda: si.read_mesh(path)) or (None, None)
    if vertices is not None:
        check_frame(vertices, len(vertices))
        assert faces.dtype == np.int64 and faces.shape[1] == 3 and faces.min() >= 0 and faces.max() < len(vertices)
    n = len(inputs.poses[0])
    guarded(lambda: si.step_ratios(inputs.frames(n, rng.randrange(5))))
    if si.has_glb_export:
        guarded(lambda: si.write_glb(os.path.join(tmp, "case.glb"), inputs.frames(n, rng.randrange(4)),
                                     inputs.face_array(), frames_per_second=rng.choice((24.0, 0.0, -1.0, math.nan)),
                                     normals=rng.random() < 0.5))


def guarded(call):
    """Calls `call`; a documented exception is an accepted answer (None), any other is a failure."""
    try:
        return call()
    except DOCUMENTED:
        return None


def run_cases(seed, count, tmp):
    """The child process: `count` random cases of seed `seed`; prints each failure and exits 1 if any."""
    import shape_interpolation as si

    rng = random.Random(seed)
    poses, faces = the_strip()
    failures = 0
    for case in range(count):
        inputs = Inputs(rng, poses, faces)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", np.ComplexWarning)  # a complex number converted silently
            try:
                guarded(lambda: (call_interpolation if case % 3 else call_files)(si, inputs, rng, tmp))
            except Exception:  # an undocumented exception or a wrong result
                failures += 1
                print("seed %d, case %d:\n%s" % (seed, case, traceback.format_exc()), flush=True)
        for warning in caught:
            if issubclass(warning.category, np.ComplexWarning):
                failures += 1
                print("seed %d, case %d: %s (line %d)" % (seed, case, warning.message, warning.lineno), flush=True)
    sys.exit(1 if failures else 0)


def test_complex_weights_raise_type_error():
    # NumPy's complex numbers convert to float by dropping their imaginary parts: refused.
    import shape_interpolation as si

    poses, faces = the_strip()
    interpolation = si.Interpolation(poses, faces, refinement="none")
    for weights in (np.array([0.5 + 1j, 0.5]), [np.complex128(0.5), 0.5], np.array([0.5, 0.5], dtype=np.complex64)):
        with pytest.raises(TypeError, match="complex"):
            interpolation.interpolate(weights)
    with pytest.raises(TypeError):
        interpolation.interpolate([0.5 + 0j, 0.5])


@pytest.mark.parametrize("seed", SEEDS)
def test_random_inputs_return_results_or_documented_errors(seed, tmp_path):
    child = subprocess.run([sys.executable, os.path.abspath(__file__), str(seed), str(CASES_PER_SEED), str(tmp_path)],
                           capture_output=True, text=True, timeout=300)
    assert child.returncode >= 0, "the interpreter was killed by signal %d:\n%s" % (-child.returncode, child.stderr)
    assert child.returncode == 0, child.stdout + child.stderr


if __name__ == "__main__":
    run_cases(int(sys.argv[1]), int(sys.argv[2]), sys.argv[3])
