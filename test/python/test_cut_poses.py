# SPDX-License-Identifier: LGPL-3.0-or-later
# Tests of benchmark/cut_poses.py, which makes open meshes from closed ones for the benchmarks.
import os
import subprocess
import sys

import numpy as np
import pytest

from meshes import pair, write_obj

BENCHMARK = os.path.join(os.path.dirname(__file__), "..", "..", "benchmark")
SCRIPT = os.path.join(BENCHMARK, "cut_poses.py")
sys.path.insert(0, BENCHMARK)
import cut_poses  # noqa: E402  (its OBJ reader reads the outputs back)


def read_obj(path):
    points, faces = cut_poses.read_obj(path)
    return np.array(points), np.array(faces)


def cut(tmp_path, poses, faces, *options):
    """Runs the script on the poses (faces: one array for all, or a list of one per pose)."""
    inputs, outputs = [], []
    for p, x in enumerate(poses):
        inputs.append(str(tmp_path / ("pose%d.obj" % p)))
        outputs.append(str(tmp_path / ("cut%d.obj" % p)))
        write_obj(inputs[-1], x, faces[p] if isinstance(faces, list) else faces)
    result = subprocess.run([sys.executable, SCRIPT, *options, *inputs, "--out", *outputs],
                            capture_output=True, text=True)
    return result, outputs


def test_keeps_the_faces_below_the_quantile_in_every_pose(tmp_path):
    poses, faces = pair()
    result, outputs = cut(tmp_path, poses, faces, "--axis", "0", "--quantile", "0.5")
    assert result.returncode == 0, result.stderr
    centroid = poses[0][faces][:, :, 0].mean(axis=1)
    expected = faces[centroid <= np.sort(centroid)[len(faces) // 2 - 1]]
    cuts = [read_obj(out) for out in outputs]
    for (points, cut_faces), x in zip(cuts, poses):
        assert len(cut_faces) == len(expected)
        # The kept faces, in order, on the same input points (up to the 9 digits written).
        np.testing.assert_allclose(points[cut_faces], x[expected], rtol=0, atol=1e-8)
    assert np.array_equal(cuts[0][1], cuts[1][1])
    assert len(cuts[0][0]) == len(np.unique(expected))
    assert result.stdout.strip() == "%d vertices, %d faces" % (len(np.unique(expected)), len(expected))


def test_quantile_one_keeps_the_whole_mesh(tmp_path):
    poses, faces = pair()
    result, outputs = cut(tmp_path, poses, faces, "--axis", "2", "--quantile", "1")
    assert result.returncode == 0, result.stderr
    points, cut_faces = read_obj(outputs[1])
    assert np.array_equal(cut_faces, faces)
    np.testing.assert_allclose(points, poses[1], rtol=0, atol=1e-8)


@pytest.mark.parametrize("options, message", [
    (["--axis", "0", "--quantile", "0"], "the quantile must be in (0, 1]"),
    (["--axis", "0", "--quantile", "1.5"], "the quantile must be in (0, 1]"),
])
def test_refuses_a_quantile_outside_the_unit_interval(tmp_path, options, message):
    poses, faces = pair()
    result, _ = cut(tmp_path, poses, faces, *options)
    assert result.returncode != 0 and message in result.stderr


def test_refuses_poses_with_different_faces(tmp_path):
    poses, faces = pair()
    result, _ = cut(tmp_path, poses, [faces, faces[::-1]], "--axis", "1", "--quantile", "0.5")
    assert result.returncode != 0 and "the poses do not have the same faces" in result.stderr
