# SPDX-License-Identifier: LGPL-3.0-or-later
# Tests of the Python module shape_interpolation (run by CTest: test python_module), on meshes
# the tests build (meshes.py).
# SHAPE_INTERPOLATION_MINIMAL names the C++ example program `minimal`, whose frame the module
# must reproduce bit for bit.
import os
import pickle
import struct
import subprocess
import sys
import threading
import time
import json

import numpy as np
import pytest

import shape_interpolation as si
from meshes import pair, write_obj


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@pytest.fixture(scope="module")
def interpolation():
    poses, faces = pair()
    return si.Interpolation(poses, faces)


def test_poses_are_reproduced(interpolation):
    poses = interpolation.poses
    for p, w in enumerate(([1.0, 0.0], [0.0, 1.0])):
        frame = interpolation.interpolate(w)
        assert frame.shape == (interpolation.number_of_vertices, 3) and frame.dtype == np.float64
        assert np.abs(frame - poses[p]).max() < 1e-9


def test_frames_equal_the_cpp_api_bit_for_bit(tmp_path):
    program = os.environ.get("SHAPE_INTERPOLATION_MINIMAL")
    if not program:
        pytest.skip("SHAPE_INTERPOLATION_MINIMAL (the example program minimal) is not set")
    poses, faces = pair(16, 8)
    for p, x in enumerate(poses):
        write_obj(tmp_path / ("pose%d.obj" % p), x, faces)
    out = tmp_path / "frame.off"
    subprocess.run([program, str(tmp_path / "pose0.obj"), str(tmp_path / "pose1.obj"), str(out)], check=True)
    cpp_frame, cpp_faces = si.read_mesh(str(out))
    frame = si.Interpolation(poses, faces).interpolate([0.5, 0.5])
    assert np.array_equal(cpp_faces, faces)
    assert np.array_equal(frame, cpp_frame)  # minimal writes 17 significant digits: exact
    # The same poses read back through read_mesh give the same interpolation.
    read = [si.read_mesh(str(tmp_path / ("pose%d.obj" % p))) for p in range(2)]
    assert all(np.array_equal(r[0], x) and np.array_equal(r[1], faces) for r, x in zip(read, poses))


def test_parameters_are_passed_and_deterministic():
    poses, faces = pair()
    w = [0.3, 0.7]
    a = si.Interpolation(poses, faces, patches_per_node=4, leaf_faces=24, registration_sweeps=2, random_seed=7,
                         refinement="wedge", refinement_iterations=3)
    b = si.Interpolation(poses, faces, patches_per_node=4, leaf_faces=24, registration_sweeps=2, random_seed=7,
                         refinement="wedge", refinement_iterations=3)
    assert np.array_equal(a.interpolate(w), b.interpolate(w))
    unrefined = si.Interpolation(poses, faces, refinement="none")
    assert np.array_equal(unrefined.interpolate(w), unrefined.unrefined_frame(w))
    default = si.Interpolation(poses, faces)
    assert np.array_equal(default.unrefined_frame(w), unrefined.unrefined_frame(w))
    assert not np.array_equal(default.interpolate(w), unrefined.interpolate(w))


def test_hierarchy_defaults_follow_the_library():
    poses, faces = pair(101, 101)  # 20,000 faces: refined, the wide hierarchy (24, 192)
    assert len(faces) == 20000
    w = [0.4, 0.6]
    wedge = dict(refinement="wedge", refinement_iterations=1)
    default = si.Interpolation(poses, faces, **wedge).unrefined_frame(w)
    assert np.array_equal(default, si.Interpolation(poses, faces, patches_per_node=24, leaf_faces=192,
                                                    **wedge).unrefined_frame(w))
    assert np.array_equal(si.Interpolation(poses, faces, patches_per_node=8, **wedge).unrefined_frame(w),
                          si.Interpolation(poses, faces, patches_per_node=8, leaf_faces=192,
                                           **wedge).unrefined_frame(w))
    # Without refinement the paper's hierarchy (6, 0).
    unrefined = si.Interpolation(poses, faces, refinement="none").unrefined_frame(w)
    assert np.array_equal(unrefined, si.Interpolation(poses, faces, patches_per_node=6, leaf_faces=0,
                                                      refinement="none").unrefined_frame(w))
    assert not np.array_equal(default, unrefined)


def test_intrinsic_errors_and_energy(interpolation):
    w = [0.5, 0.5]
    frame = interpolation.interpolate(w)
    errors = interpolation.intrinsic_errors(w, frame)
    linear = interpolation.intrinsic_errors(w, interpolation.linear_blend(w))
    assert 0 < errors.energy < 0.1 * linear.energy
    assert errors.nonfinite_coordinates == 0
    assert errors.edge_length.p99 <= errors.edge_length.p999 <= errors.edge_length.max
    assert errors.dihedral_degrees.max < linear.dihedral_degrees.max
    assert interpolation.intrinsic_errors([1.0, 0.0], interpolation.poses[0]).energy < 1e-24


def test_reprs_show_every_field_and_read_back(interpolation):
    w = [0.5, 0.5]
    errors = interpolation.intrinsic_errors(w, interpolation.interpolate(w))
    text = repr(errors)
    assert text.startswith("IntrinsicErrors(energy=%r, edge_length=ErrorQuantiles(p99=%r, "
                           % (errors.energy, errors.edge_length.p99))
    fields = eval(text, {"IntrinsicErrors": dict, "ErrorQuantiles": dict})  # the repr's names and values
    assert fields["energy"] == errors.energy and fields["volume_relative"] == errors.volume_relative
    assert fields["nonfinite_coordinates"] == errors.nonfinite_coordinates
    for name in ("edge_length", "dihedral_degrees"):
        quantiles = getattr(errors, name)
        assert fields[name] == {"p99": quantiles.p99, "p999": quantiles.p999, "max": quantiles.max}
    ratios = si.step_ratios(interpolation.path().frames(5))
    assert eval(repr(ratios), {"StepRatios": dict}) == {"rms": ratios.rms, "largest": ratios.largest}


def test_interpolate_frames_equal_single_frames(interpolation):
    weights = [[1 - t, t] for t in (0.0, 0.25, 0.5, 1.25)]
    independent = interpolation.interpolate_frames(weights, independent_frames=True)
    assert len(independent) == 4
    for w, x in zip(weights, independent):
        assert np.array_equal(x, interpolation.interpolate(w))
    along_a_path = interpolation.interpolate_frames(weights)
    assert np.array_equal(along_a_path[0], interpolation.poses[0])
    energy = [interpolation.intrinsic_errors(w, x).energy for w, x in zip(weights, along_a_path)]
    assert energy[2] < 2 * interpolation.intrinsic_errors(weights[2], independent[2]).energy
    assert si.step_ratios(along_a_path[:3]).rms < 1.5  # t = 0, 0.25, 0.5: equal steps


def test_coherent_path(interpolation):
    path = interpolation.path(samples=9)
    assert (path.begin, path.end) == (0.0, 1.0)
    assert path.pose_parameters == [0.0, 1.0]
    assert len(path.sample_parameters) == 9
    assert np.array_equal(path.frame(0.0), interpolation.poses[0])
    assert np.array_equal(path.frame(1.0), interpolation.poses[1])
    assert path.weights(0.25) == [0.75, 0.25]
    frames = path.frames(21)
    assert len(frames) == 21 and np.array_equal(frames[-1], interpolation.poses[1])
    ratios = si.step_ratios(frames)
    assert 1 <= ratios.rms < 2 and 1 <= ratios.largest < 3
    middle = interpolation.intrinsic_errors([0.5, 0.5], path.frame(0.5))
    assert middle.energy < interpolation.intrinsic_errors([0.5, 0.5], interpolation.linear_blend([0.5, 0.5])).energy
    through = interpolation.path(weights=[[1, 0], [0, 1], [1.2, -0.2]], samples=7)
    assert (through.begin, through.end) == (0.0, 2.0)
    assert np.isfinite(through.frame(1.5)).all()


def test_path_progress(interpolation):
    shares = []
    path = interpolation.path(samples=9, progress=shares.append)
    assert shares and shares[-1] == 1.0 and shares == sorted(set(shares))
    assert all(0 <= share <= 1 for share in shares)
    assert np.array_equal(path.frame(0.5), interpolation.path(samples=9).frame(0.5))

    class Stop(Exception):
        pass

    def stop(share):
        raise Stop(share)

    with pytest.raises(Stop):
        interpolation.path(samples=9, progress=stop)


def test_cursor(interpolation):
    cursor = interpolation.cursor()
    assert cursor.weights == [] and cursor.jump_distance == 0.25
    first = cursor.move_to([0.8, 0.2])  # a jump: the independent frame
    assert np.array_equal(first, interpolation.interpolate([0.8, 0.2]))
    frames = [first] + [cursor.move_to([1 - t, t]) for t in np.linspace(0.21, 0.4, 20)]
    assert all(f.shape == first.shape and np.isfinite(f).all() for f in frames)
    assert cursor.weights == pytest.approx([0.6, 0.4])
    moved = interpolation.intrinsic_errors([0.6, 0.4], frames[-1]).energy
    settled = interpolation.intrinsic_errors([0.6, 0.4], cursor.settle()).energy
    independent = interpolation.intrinsic_errors([0.6, 0.4], interpolation.interpolate([0.6, 0.4])).energy
    assert settled == pytest.approx(independent, rel=1e-9) and settled <= moved
    with pytest.raises(ValueError):
        cursor.move_to([0.5, 0.6])
    with pytest.raises(ValueError):
        interpolation.cursor(jump_distance=0)
    with pytest.raises(ValueError):
        interpolation.cursor().settle()


@pytest.mark.skipif(not si.has_glb_export, reason="built without TinyGLTF")
def test_write_glb(tmp_path, interpolation):
    frames = [interpolation.interpolate([1 - t, t]) for t in np.linspace(0, 1, 5)]
    out = tmp_path / "frames.glb"
    si.write_glb(str(out), frames, interpolation.faces, frames_per_second=12)
    data = out.read_bytes()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert (magic, version, length) == (b"glTF", 2, len(data))
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A
    model = json.loads(data[20:20 + json_length])
    assert len(model["meshes"][0]["primitives"][0]["targets"]) == 4
    with pytest.raises(ValueError, match="cannot be written"):
        si.write_glb(str(tmp_path / "missing" / "x.glb"), frames, interpolation.faces)
    # A pathlib.Path; a write that fails (the file size limit of a child process) leaves the
    # file that was there as it was, and no partial file.
    si.write_glb(tmp_path / "path.glb", frames, interpolation.faces, frames_per_second=12)
    assert (tmp_path / "path.glb").read_bytes() == data
    script = r"""
import resource, signal, sys
import numpy as np
import shape_interpolation as si
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))
frames = [np.load(sys.argv[2])[i] for i in range(5)]
try:
    si.write_glb(sys.argv[1], frames, np.load(sys.argv[3]), frames_per_second=12)
except ValueError as e:
    print(e)
"""
    np.save(tmp_path / "frames.npy", np.array(frames))
    np.save(tmp_path / "faces.npy", interpolation.faces)
    out = subprocess.run([sys.executable, "-c", script, str(tmp_path / "frames.glb"), str(tmp_path / "frames.npy"),
                          str(tmp_path / "faces.npy")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "write error" in out.stdout, (out.stdout, out.stderr)
    assert (tmp_path / "frames.glb").read_bytes() == data
    assert not (tmp_path / "frames.glb.partial").exists()


def test_read_mesh_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.obj"):
        si.read_mesh(str(tmp_path / "missing.obj"))
    with pytest.raises(FileNotFoundError) as missing:
        si.read_mesh(tmp_path / "missing.obj")
    assert missing.value.filename == str(tmp_path / "missing.obj")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
    with pytest.raises(ValueError, match="bad.obj"):
        si.read_mesh(str(bad))


def test_vertices_in_no_face_follow_the_linear_blend(tmp_path):
    # Vertex 5 of the file, between the grid's vertices, is in no face: read_mesh() keeps it in
    # its place, and interpolate() gives it the linear blend of its positions.
    poses, faces = pair(6, 3)
    stray = 5
    files = []
    for p, x in enumerate(poses):
        loose = np.insert(x, stray, [1.0 + 2.0 * p, 2.0, 3.0], axis=0)
        path = tmp_path / ("loose%d.obj" % p)
        write_obj(path, loose, np.where(faces >= stray, faces + 1, faces))
        files.append(si.read_mesh(path))
    (a, read_faces), (b, _) = files
    assert a.shape == (len(poses[0]) + 1, 3) and np.array_equal(a[stray], [1.0, 2.0, 3.0])
    assert read_faces.max() == len(poses[0]) and stray not in read_faces
    interpolation = si.Interpolation([a, b], read_faces)
    for w in ([0.5, 0.5], [0.25, 0.75], [1.5, -0.5]):
        frame = interpolation.interpolate(w)
        assert np.isfinite(frame).all()
        assert np.allclose(frame[stray], w[0] * a[stray] + w[1] * b[stray], rtol=0, atol=1e-12), (w, frame[stray])
        assert np.array_equal(np.delete(frame, stray, axis=0),
                              si.Interpolation(poses, faces).interpolate(w)), "the stray vertex changed the frame"
    path_frame = interpolation.path().frame(0.5)  # carried by the path's rigid fits, near the blend
    assert path_frame.shape == a.shape and np.isfinite(path_frame).all()


def test_bad_input_raises_value_error_with_the_library_message():
    poses, faces = pair()
    with pytest.raises(ValueError, match="at least two poses"):
        si.Interpolation(poses[:1], faces)
    with pytest.raises(ValueError, match=r"pose 2: expected an \(n, 3\) array of vertex positions, got shape \(72, 2\)"):
        si.Interpolation([poses[0], poses[1][:, :2]], faces)
    with pytest.raises(ValueError, match="pose 1: expected an \\(n, 3\\) array of real numbers"):
        si.Interpolation([poses[0].astype(complex), poses[1]], faces)
    with pytest.raises(ValueError, match="integer vertex indices"):
        si.Interpolation(poses, faces.astype(np.float64))
    with pytest.raises(ValueError, match="vertex index -1"):
        si.Interpolation(poses, np.where(faces == 5, -1, faces))
    huge = faces.astype(np.uint64)
    huge[faces == 5] = np.iinfo(np.uint64).max
    with pytest.raises(ValueError, match="vertex index 18446744073709551615"):
        si.Interpolation(poses, huge)
    with pytest.raises(ValueError, match="refers to vertex 72"):
        si.Interpolation(poses, np.where(faces == 5, 72, faces))
    with pytest.raises(ValueError, match="pose 2"):
        si.Interpolation([poses[0], poses[1][:-1]], faces)  # a vertex fewer: the last face refers to it
    nan = poses[1].copy()
    nan[3, 1] = float("nan")
    with pytest.raises(ValueError, match="non-finite"):
        si.Interpolation([poses[0], nan], faces)
    flipped = faces.copy()
    flipped[0] = flipped[0][::-1]
    with pytest.raises(ValueError, match="oriented manifold"):
        si.Interpolation(poses, flipped)
    with pytest.raises(ValueError, match="unknown refinement 'fast'"):
        si.Interpolation(poses, faces, refinement="fast")
    with pytest.raises(ValueError, match="refinement_iterations must be at least 0"):
        si.Interpolation(poses, faces, refinement_iterations=-2)
    with pytest.raises(ValueError, match="patches_per_node must be at least 2, got 1"):
        si.Interpolation(poses, faces, patches_per_node=1)
    interpolation = si.Interpolation(poses, faces, refinement="none")
    with pytest.raises(ValueError, match="got 3 weights for 2 poses"):
        interpolation.interpolate([0.2, 0.3, 0.5])
    with pytest.raises(ValueError, match="sum"):
        interpolation.interpolate([0.2, 0.3])
    with pytest.raises(ValueError, match="rows"):
        interpolation.intrinsic_errors([0.5, 0.5], poses[0][:-1])
    with pytest.raises(ValueError, match="at least 3 frames"):
        si.step_ratios(poses)
    with pytest.raises(TypeError):
        interpolation.interpolate("half")
    three = si.Interpolation(poses + [poses[0] * 1.1], faces, refinement="none")
    with pytest.raises(ValueError, match="give the weights the path goes through"):
        three.path()
    path = interpolation.path(samples=3, polish_solves=0)
    with pytest.raises(ValueError):
        path.frame(1.5)


def test_extreme_weights_give_finite_frames_or_runtime_error():
    # Weights at the edge of the supported range: every frame is finite or the library throws
    # Numerical_failure, which must arrive as RuntimeError.
    poses, faces = pair()
    interpolation = si.Interpolation(poses + [poses[0] * 0.5], faces, refinement="none")
    for w in ([1e7, -1e7, 1.0], [-1e7 + 1, 0.0, 1e7]):
        try:
            assert np.isfinite(interpolation.interpolate(w)).all()
        except RuntimeError as e:
            assert "non-finite" in str(e) or "failed" in str(e)


def test_threads_give_the_sequential_frames(interpolation):
    weights = [[1 - t, t] for t in np.linspace(-0.2, 1.2, 8)]
    expected = [interpolation.interpolate(w) for w in weights]
    results = [None] * len(weights)

    def run(i):
        results[i] = interpolation.interpolate(weights[i])

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(weights))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, b) for a, b in zip(results, expected))


def test_the_gil_is_released_during_a_frame():
    # With a switch interval of 100 s, another Python thread runs while a frame is computed
    # only if the module released the GIL: the main thread sees the frame unfinished.
    poses, faces = pair(60, 30)
    interpolation = si.Interpolation(poses, faces)
    state = {"finished": False}
    entered = threading.Event()

    def frame():
        entered.set()
        interpolation.interpolate([0.5, 0.5])
        state["finished"] = True

    previous = sys.getswitchinterval()
    sys.setswitchinterval(100)
    try:
        worker = threading.Thread(target=frame)
        worker.start()
        entered.wait()
        ran_during_the_frame = not state["finished"]
        worker.join()
    finally:
        sys.setswitchinterval(previous)
    assert ran_during_the_frame and state["finished"]


def test_no_memory_growth_over_1000_frames():
    poses, faces = pair(10, 5)
    interpolation = si.Interpolation(poses, faces, refinement="wedge")
    path = interpolation.path(samples=5)
    for i in range(100):
        interpolation.interpolate([1 - i / 100, i / 100])
        path.frame(i / 100)
    before = rss_bytes()
    for i in range(1000):
        t = i / 1000
        interpolation.interpolate([1 - t, t])
        path.frame(t)
        interpolation.intrinsic_errors([1 - t, t], interpolation.linear_blend([1 - t, t]))
    growth = rss_bytes() - before
    assert growth < 1 << 20, "resident memory grew by %d bytes over 1000 frames" % growth


@pytest.mark.skipif(not si.has_glb_export, reason="built without TinyGLTF")
@pytest.mark.parametrize("document", ["README.md", "doc/python.md"])
def test_documented_python_programs_run(document, tmp_path, monkeypatch):
    # The first ```python block of README.md and of the manual page, on two generated poses.
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir)
    with open(os.path.join(root, document)) as f:
        text = f.read()
    block = text.split("```python\n", 1)[1].split("```", 1)[0]
    poses, faces = pair()
    for name, x in zip(("A.obj", "B.obj"), poses):
        write_obj(tmp_path / name, x, faces)
    monkeypatch.chdir(tmp_path)
    exec(compile(block, document, "exec"), {})
    assert (tmp_path / "animation.glb").stat().st_size > 1000


def test_objects_made_without_init_raise_instead_of_crashing():
    # Every attribute of every class, read or called on an object made by __new__ alone, in a
    # child interpreter (a crash would end it with a signal).
    script = r"""
import inspect
import shape_interpolation as si
classes = [getattr(si, n) for n in dir(si) if inspect.isclass(getattr(si, n))]
classes = [c for c in classes if c.__module__ == "shape_interpolation" and not issubclass(c, BaseException)]
checked = 0
for cls in classes:
    obj = cls.__new__(cls)
    for name in [n for n in dir(cls) if not n.startswith("_")] + ["__repr__"]:
        try:
            value = getattr(obj, name)
            if callable(value):
                value(*([0.5] if name in ("frame", "weights") else []))
        except TypeError as e:
            assert "never initialised" in str(e) or "incompatible function arguments" in str(e), (cls, name, e)
            checked += 1
            continue
        if name == "__repr__" and cls.__repr__ is object.__repr__:
            continue
        raise AssertionError("%s.%s gave a value on an object made without __init__" % (cls.__name__, name))
print(len(classes), checked)
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    classes, checked = map(int, out.stdout.split())
    assert classes >= 6 and checked >= 20


def test_lower_precision_weights_are_checked_at_their_precision(interpolation):
    # 0.1 and 0.9 in float32 sum to 1 in float32 but not within 1e-9 in double: accepted and
    # divided by their sum; weights that do not sum to 1 at their precision are refused.
    for dtype in (np.float32, np.float16):
        w = np.array([0.1, 0.9], dtype=dtype)
        assert abs(float(w[0]) + float(w[1]) - 1) > 1e-9
        wide = w.astype(np.float64) / w.astype(np.float64).sum()
        assert np.array_equal(interpolation.interpolate(w), interpolation.interpolate(wide.tolist()))
        assert np.array_equal(interpolation.linear_blend(w), interpolation.linear_blend(wide.tolist()))
        cursor = interpolation.cursor()
        assert np.array_equal(cursor.move_to(w), interpolation.cursor().move_to(wide.tolist()))
        frames = interpolation.interpolate_frames(np.array([[1, 0], [0.1, 0.9]], dtype=dtype), independent_frames=True)
        assert np.array_equal(frames[1], interpolation.interpolate(wide.tolist()))
        with pytest.raises(ValueError, match="not 1 within"):
            interpolation.interpolate(np.array([0.1, 0.89], dtype=dtype))
    assert interpolation.path(weights=np.array([[1, 0], [0.1, 0.9]], dtype=np.float32), samples=5).end == 1
    with pytest.raises(ValueError, match="sum to 1"):
        interpolation.interpolate(np.array([0.3, 0.7 + 1e-7]))  # float64 keeps the library's tolerance


def test_cancel_stops_long_calls_and_changes_nothing(interpolation):
    poses, faces = pair()
    asked = []

    def cancel_at_once():
        asked.append(threading.get_ident())
        return True

    for call in (lambda: si.Interpolation(poses, faces, cancel=cancel_at_once),
                 lambda: interpolation.interpolate([0.5, 0.5], cancel=cancel_at_once),
                 lambda: interpolation.interpolate_frames([[1, 0], [0.5, 0.5]], cancel=cancel_at_once),
                 lambda: interpolation.path(samples=9, cancel=cancel_at_once)):
        with pytest.raises(si.Cancelled, match="cancelled"):
            call()
    assert set(asked) == {threading.get_ident()}  # asked on the calling thread only
    path = interpolation.path(samples=9, cancel=lambda: False)
    with pytest.raises(si.Cancelled):
        path.frames(5, cancel=cancel_at_once)
    cursor = interpolation.cursor()
    with pytest.raises(si.Cancelled):
        cursor.move_to([0.8, 0.2], cancel=cancel_at_once)
    assert cursor.weights == []
    first = cursor.move_to([0.8, 0.2])
    moved = cursor.move_to([0.7, 0.3])
    for call in (lambda: cursor.move_to([0.6, 0.4], cancel=cancel_at_once), lambda: cursor.settle(cancel=cancel_at_once)):
        with pytest.raises(si.Cancelled):
            call()
        assert cursor.weights == pytest.approx([0.7, 0.3])
    assert np.array_equal(cursor.move_to([0.7, 0.3]), moved) and np.isfinite(first).all()

    def failing():
        raise ZeroDivisionError("the cancel callable failed")

    with pytest.raises(ZeroDivisionError, match="the cancel callable failed"):
        interpolation.interpolate([0.5, 0.5], cancel=failing)
    assert np.array_equal(interpolation.interpolate([0.5, 0.5], cancel=lambda: 0), interpolation.interpolate([0.5, 0.5]))


def test_ctrl_c_interrupts_a_long_call():
    # SIGINT 0.3 s into a path that takes far longer: KeyboardInterrupt, then the interpreter
    # goes on (a child process, so that the signal reaches no other test).
    script = r"""
import os, signal, threading, time
import shape_interpolation as si
from meshes import pair
poses, faces = pair(60, 30)
interpolation = si.Interpolation(poses, faces)
threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
start = time.monotonic()
try:
    interpolation.path(samples=2000)
    print("finished")
except KeyboardInterrupt:
    print("interrupted", time.monotonic() - start)
print(interpolation.interpolate([1.0, 0.0]).shape)
"""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(__file__), os.environ.get("PYTHONPATH", "")]))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, env=env)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.split("\n")
    assert lines[0].startswith("interrupted"), out.stdout
    assert lines[1] == "(%d, 3)" % (60 * 30)


def test_counts_are_bounded_before_allocation(interpolation):
    # Counts whose memory would be out of reach are refused before anything is allocated.
    n = interpolation.number_of_vertices
    with pytest.raises(ValueError, match="exceed the bound of 2\\^26 sample coordinates; at most %d" % (2**26 // (3 * n))):
        interpolation.path(samples=10**7)
    path = interpolation.path(samples=5)
    with pytest.raises(ValueError, match="exceed the bound of 2\\^28 coordinates"):
        path.frames(10**9)
    assert len(path.frames(3)) == 3


def test_out_of_memory_raises_memory_error():
    # Under address-space limits from too little to enough, each child process either finishes
    # or catches MemoryError, within 60 s: never a hang, a crash or an exit of the interpreter.
    # A limit too small for the imports themselves is skipped.
    script = r"""
import shape_interpolation as si
from meshes import pair
print("imported", flush=True)
poses, faces = pair(80, 40)
try:
    interpolation = si.Interpolation(poses, faces)
    interpolation.interpolate([0.5, 0.5])
    interpolation.path(samples=9).frames(3)
    print("finished")
except MemoryError as error:
    print("MemoryError", error)
"""
    import resource

    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(__file__), os.environ.get("PYTHONPATH", "")]))
    outcomes = set()
    for limit_mib in range(100, 261, 20):
        def limit(b=limit_mib << 20):
            resource.setrlimit(resource.RLIMIT_AS, (b, b))

        out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60, env=env,
                             preexec_fn=limit)
        if not out.stdout.startswith("imported"):
            continue
        assert out.returncode == 0, (limit_mib, out.returncode, out.stderr[-2000:])
        outcomes.add(out.stdout.split()[1])
    assert outcomes == {"finished", "MemoryError"}, outcomes


def test_a_second_init_raises(interpolation):
    poses, faces = pair()
    with pytest.raises(TypeError, match="built already"):
        interpolation.__init__(poses, faces)
    assert np.abs(interpolation.interpolate([1.0, 0.0]) - poses[0]).max() < 1e-9
    fresh = si.Interpolation.__new__(si.Interpolation)
    fresh.__init__(poses, faces, refinement="none")
    assert fresh.number_of_vertices == interpolation.number_of_vertices


def test_pickling_and_copying_raise_type_error():
    # Every class, built or made by __new__ alone, refuses pickling at every protocol, copying
    # and __reduce__ with TypeError; in child processes, so that a crash fails the test.
    script = r"""
import copy, pickle, sys
import shape_interpolation as si
from meshes import pair
poses, faces = pair(6, 3)
interpolation = si.Interpolation(poses, faces, refinement="none")
errors = interpolation.intrinsic_errors([0.5, 0.5], interpolation.interpolate([0.5, 0.5]))
built = {"Interpolation": interpolation, "Path": interpolation.path(samples=3), "Cursor": interpolation.cursor(),
         "IntrinsicErrors": errors, "ErrorQuantiles": errors.edge_length,
         "StepRatios": si.step_ratios(interpolation.path(samples=3).frames(3))}
calls = ["pickle.dumps(o, protocol=%d)" % p for p in range(pickle.HIGHEST_PROTOCOL + 1)]
calls += ["copy.copy(o)", "copy.deepcopy(o)", "o.__reduce__()", "o.__reduce_ex__(0)"]
for name, o in built.items():
    for made in (o, type(o).__new__(type(o))):
        for call in calls:
            try:
                eval(call)
                print("no error", name, call)
            except TypeError as error:
                assert str(error) == "cannot pickle 'shape_interpolation.%s' object" % name, (name, call, error)
print("refused", len(built) * 2 * len(calls))
"""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(__file__), os.environ.get("PYTHONPATH", "")]))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, (out.returncode, out.stdout[-1000:], out.stderr[-1000:])
    assert out.stdout == "refused %d\n" % (6 * 2 * (pickle.HIGHEST_PROTOCOL + 5)), out.stdout


def test_write_glb_stops_when_cancelled_and_keeps_the_previous_file(tmp_path, interpolation):
    if not si.has_glb_export:
        pytest.skip("the module was built without TinyGLTF")
    target = tmp_path / "kept.glb"
    target.write_bytes(b"previous")
    frames = interpolation.path().frames(50)
    with pytest.raises(si.Cancelled):
        si.write_glb(target, frames, interpolation.faces, cancel=lambda: True)
    with pytest.raises(KeyboardInterrupt):
        si.write_glb(target, frames, interpolation.faces, cancel=raise_keyboard_interrupt)
    assert target.read_bytes() == b"previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kept.glb"]
    si.write_glb(target, frames, interpolation.faces, cancel=lambda: False)
    assert target.read_bytes()[:4] == b"glTF"


def raise_keyboard_interrupt():
    raise KeyboardInterrupt


def test_interpolate_frames_count_is_bounded_before_the_weights_are_read(interpolation):
    most = 2 ** 28 // (3 * interpolation.number_of_vertices)
    weights = [[0.5, 0.5]] * (most + 1)  # one list repeated: cheap to make, long to read
    start = time.monotonic()
    with pytest.raises(ValueError, match="interpolate_frames: %d frames exceed the bound of 2\\^28 coordinates; "
                                         "at most %d" % (most + 1, most)):
        interpolation.interpolate_frames(weights, independent_frames=True)
    assert time.monotonic() - start < 1.0


def pinched_strips():
    """Two strips of pair(6, 3) whose corners are one vertex, whose faces form two fans: the poses,
    the faces and that vertex."""
    poses, faces = pair(6, 3)
    pinch = len(poses[0]) - 1
    second = [p[1:] - p[0] + p[-1] for p in poses]  # the second strip's vertex 0 is the first's last
    faces = np.vstack([faces, np.where(faces == 0, pinch, faces + pinch)])
    return [np.vstack([p, q]) for p, q in zip(poses, second)], faces, pinch


def test_a_vertex_of_several_fans_is_split_inside(tmp_path):
    poses, faces, pinch = pinched_strips()
    n = len(poses[0])
    interpolation = si.Interpolation(poses, faces)
    assert interpolation.number_of_vertices == n
    assert np.array_equal(interpolation.faces, faces)
    # The same frames as the split mesh that read_mesh() makes of the file, less the copy.
    write_obj(tmp_path / "a.obj", poses[0], faces)
    write_obj(tmp_path / "b.obj", poses[1], faces)
    (a, split), (b, _) = si.read_mesh(tmp_path / "a.obj"), si.read_mesh(tmp_path / "b.obj")
    assert len(a) == n + 1
    reference = si.Interpolation([a, b], split)
    w = [0.4, 0.6]
    frame = interpolation.interpolate(w)
    assert frame.shape == (n, 3)
    assert np.array_equal(frame, reference.interpolate(w)[:n])
    assert np.array_equal(interpolation.interpolate([0, 1]), poses[1])
    assert [p.shape for p in interpolation.poses] == [(n, 3), (n, 3)]
    # The errors of a frame given with the vertices given: the copy at the split vertex's place.
    joined = reference.interpolate(w)
    joined[n] = joined[pinch]
    assert interpolation.intrinsic_errors(w, frame).energy == reference.intrinsic_errors(w, joined).energy
    for x in (interpolation.linear_blend(w), interpolation.unrefined_frame(w), interpolation.path(samples=5).frame(0.5),
              interpolation.cursor().move_to(w), *interpolation.interpolate_frames([[1, 0], w]), *interpolation.path().frames(3)):
        assert x.shape == (n, 3)


def test_read_mesh_stops_when_cancelled(tmp_path):
    poses, faces = pair(60, 30)  # more than 64 KiB of text: several checkpoints
    path = tmp_path / "large.obj"
    write_obj(path, poses[0], faces)
    assert path.stat().st_size > 65536
    with pytest.raises(si.Cancelled):
        si.read_mesh(path, cancel=lambda: True)
    with pytest.raises(KeyboardInterrupt):
        si.read_mesh(path, cancel=raise_keyboard_interrupt)
    vertices, _ = si.read_mesh(path, cancel=lambda: False)
    assert np.array_equal(vertices, poses[0])


def test_read_mesh_out_of_memory_raises_memory_error(tmp_path):
    # Under address-space limits from too little to enough, reading a mesh of 45,000 vertices
    # either finishes or raises MemoryError (never ValueError), in child processes; a limit too
    # small for the imports themselves is skipped.
    poses, faces = pair(300, 150)
    path = tmp_path / "large.obj"
    write_obj(path, poses[0], faces)
    small_poses, small_faces = pair(3, 2)
    small = tmp_path / "small.obj"
    write_obj(small, small_poses[0], small_faces)
    script = r"""
import sys
import shape_interpolation as si
si.read_mesh(sys.argv[2])  # loads what a first call loads, so that the limit meets the reading
print("imported", flush=True)
try:
    si.read_mesh(sys.argv[1])
    print("finished")
except MemoryError as error:
    print("MemoryError", error)
"""
    import resource

    outcomes = set()
    for limit_mib in range(60, 201, 10):
        def limit(b=limit_mib << 20):
            resource.setrlimit(resource.RLIMIT_AS, (b, b))

        out = subprocess.run([sys.executable, "-c", script, str(path), str(small)], capture_output=True, text=True,
                             timeout=60, preexec_fn=limit)
        if not out.stdout.startswith("imported"):
            continue
        assert out.returncode == 0, (limit_mib, out.returncode, out.stderr[-2000:])
        outcomes.add(out.stdout.split()[1])
    assert outcomes == {"finished", "MemoryError"}, outcomes
