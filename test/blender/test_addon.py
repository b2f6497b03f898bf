# SPDX-License-Identifier: LGPL-3.0-or-later
# The Blender add-on blender/shape_interpolation_keys.py, headless (CTest: blender_addon):
#   blender -b --factory-startup --python-exit-code 1 --python test/blender/test_addon.py
# SHAPE_INTERPOLATION_PYTHONPATH is the directory of the Python module, SHAPE_INTERPOLATION_ADDON
# that of the add-on; Blender ignores PYTHONPATH. Any failure raises, and Blender exits with 1.
import math
import os
import random
import sys
import tempfile
import time

for variable in ("SHAPE_INTERPOLATION_PYTHONPATH", "SHAPE_INTERPOLATION_ADDON"):
    sys.path.insert(0, os.environ[variable])
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "python"))

import bpy
import numpy as np

import shape_interpolation as si
import shape_interpolation_keys as addon
from meshes import pair


def mesh_object(name, poses, faces, key_names):
    """A mesh object whose Basis is poses[0] and whose further shape keys are the other poses."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(poses[0].tolist(), [], faces.tolist())
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.shape_key_add(name="Basis")
    for key_name, pose in zip(key_names, poses[1:]):
        key = obj.shape_key_add(name=key_name, from_mix=False)
        key.data.foreach_set("co", pose.astype(np.float32).ravel())
    bpy.context.view_layer.objects.active = obj
    return obj


def positions(block):
    co = np.empty(len(block.data) * 3, dtype=np.float32)
    block.data.foreach_get("co", co)
    return co.reshape(-1, 3)


def run_operator():
    result = bpy.ops.object.shape_interpolation_inbetweens()
    assert result == {'FINISHED'}, result


def expect_refusal(message):
    try:
        bpy.ops.object.shape_interpolation_inbetweens()
    except RuntimeError as error:  # an operator's error report arrives as RuntimeError
        assert message in str(error), str(error)
        return
    raise AssertionError("the operator did not refuse: expected '%s'" % message)


def test_two_keys():
    poses, faces = pair()
    obj = mesh_object("strip", poses, faces, ["Bent"])
    settings = obj.data.shape_interpolation
    settings.inbetweens = 3
    run_operator()
    blocks = obj.data.shape_keys.key_blocks
    names = [b.name for b in blocks]
    # The in-betweens stand between their two keys in the list.
    assert names == ["Basis", "Basis > Bent 1/4", "Basis > Bent 2/4", "Basis > Bent 3/4", "Bent"], names
    # The module's frames of the same float32 positions, at the same path parameters.
    inputs = [positions(blocks["Basis"]).astype(np.float64), positions(blocks["Bent"]).astype(np.float64)]
    path = si.Interpolation(inputs, faces).path(weights=[[1, 0], [0, 1]], samples=41)
    for name, s in zip(names[1:4], (0.25, 0.5, 0.75)):
        expected = path.frame(s).astype(np.float32)
        assert np.array_equal(positions(blocks[name]), expected), name
        assert blocks[name].relative_key == blocks["Basis"] and blocks[name].value == 0.0
    errors = si.Interpolation(inputs, faces).intrinsic_errors([0.5, 0.5], positions(blocks[names[2]]))
    assert errors.energy < 1e-3, errors.energy


def test_all_keys_keyframed_along_the_path():
    poses, faces = pair(10, 5)
    twisted = poses[1].copy()
    twisted[:, 2] *= -1.0  # rolled the other way
    obj = mesh_object("three", [poses[0], poses[1], twisted], faces, ["Up", "Down"])
    settings = obj.data.shape_interpolation
    settings.mode, settings.inbetweens, settings.quality, settings.animate = "ALL", 1, "GOOD", True
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 9
    run_operator()
    blocks = obj.data.shape_keys.key_blocks
    assert [b.name for b in blocks] == ["Basis", "Basis > Up 1/2", "Up", "Up > Down 1/2", "Down"]
    # Sequence Basis, Basis > Up, Up, Up > Down, Down at frames 1, 3, 5, 7, 9.
    for frame, shown in ((1, None), (3, "Basis > Up 1/2"), (5, "Up"), (7, "Up > Down 1/2"), (9, "Down")):
        scene.frame_set(frame)
        values = {b.name: b.value for b in blocks if b != obj.data.shape_keys.reference_key}
        assert all(math.isclose(v, 1.0 if n == shown else 0.0, abs_tol=1e-6) for n, v in values.items()), values
    scene.frame_set(4)
    assert math.isclose(blocks["Basis > Up 1/2"].value, 0.5, abs_tol=1e-6)
    assert math.isclose(blocks["Up"].value, 0.5, abs_tol=1e-6)


def test_keys_between():
    # From "Down" back to Basis through "Up": the keys listed between, in reverse order.
    poses, faces = pair(8, 4)
    down = poses[1].copy()
    down[:, 2] *= -1.0
    obj = mesh_object("between", [poses[0], poses[1], down], faces, ["Up", "Down"])
    settings = obj.data.shape_interpolation
    settings.key_from, settings.key_to, settings.through_between, settings.inbetweens = "Down", "Basis", True, 1
    run_operator()
    # Listed from the earlier-listed key of each pair to the later-listed one.
    names = [b.name for b in obj.data.shape_keys.key_blocks]
    assert names == ["Basis", "Up > Basis 1/2", "Up", "Down > Up 1/2", "Down"], names
    settings.through_between = False
    run_operator()
    # Just before the later-listed key of the pair (Down), after the other keys between them.
    names = [b.name for b in obj.data.shape_keys.key_blocks]
    assert names == ["Basis", "Up > Basis 1/2", "Up", "Down > Up 1/2", "Down > Basis 1/2", "Down"], names


def test_vertices_in_no_face_are_kept():
    poses, faces = pair(6, 3)
    loose = [np.vstack([p, [[5.0 + 2.0 * i, 5.0, 5.0]]]) for i, p in enumerate(poses)]  # vertex 18: in no face
    obj = mesh_object("loose", loose, faces, ["Bent"])
    obj.data.shape_interpolation.inbetweens = 3
    run_operator()
    blocks = obj.data.shape_keys.key_blocks
    assert len(blocks) == 5
    inputs = [positions(blocks["Basis"]).astype(np.float64), positions(blocks["Bent"]).astype(np.float64)]
    path = si.Interpolation(inputs, faces).path(weights=[[1, 0], [0, 1]], samples=41)
    for block, s in zip(blocks[1:4], (0.25, 0.5, 0.75)):
        middle = positions(block)
        assert middle.shape == (19, 3) and np.isfinite(middle).all()
        assert np.array_equal(middle, path.frame(s).astype(np.float32)), block.name


def test_refusals():
    poses, faces = pair(6, 3)
    # A second face on the border edge of vertices 0 and 1, traversing it as the first does.
    extra = [np.vstack([p, [[0.1, -0.5, 0.5]]]) for p in poses]
    obj = mesh_object("nonmanifold", extra, np.vstack([faces, [[0, 1, 18]]]), ["Bent"])
    expect_refusal("pose 1: not an oriented manifold surface")
    expect_refusal("(poses: 1 = 'Basis', 2 = 'Bent')")
    assert len(obj.data.shape_keys.key_blocks) == 2  # nothing added
    obj = mesh_object("same", poses, faces, ["Bent"])
    obj.data.shape_interpolation.key_from = "Bent"
    obj.data.shape_interpolation.key_to = "Bent"
    expect_refusal("pick two different shape keys")
    obj.data.shape_interpolation.key_to = "Missing"
    expect_refusal("there is no shape key 'Missing'")
    obj.data.shape_interpolation.key_to = ""
    bpy.ops.object.mode_set(mode='EDIT')
    expect_refusal("switch to Object Mode")
    bpy.ops.object.mode_set(mode='OBJECT')
    assert len(obj.data.shape_keys.key_blocks) == 2


def test_quads_are_triangulated():
    # A quad grid: the add-on interpolates Blender's triangulation of it.
    columns, rows = 8, 4
    poses, _ = pair(columns, rows)
    quads = [(j * columns + i, j * columns + i + 1, (j + 1) * columns + i + 1, (j + 1) * columns + i)
             for j in range(rows - 1) for i in range(columns - 1)]
    mesh = bpy.data.meshes.new("quads")
    mesh.from_pydata(poses[0].tolist(), [], quads)
    obj = bpy.data.objects.new("quads", mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.shape_key_add(name="Basis")
    obj.shape_key_add(name="Bent", from_mix=False).data.foreach_set("co", poses[1].astype(np.float32).ravel())
    bpy.context.view_layer.objects.active = obj
    obj.data.shape_interpolation.inbetweens = 1
    run_operator()
    middle = positions(obj.data.shape_keys.key_blocks[1])
    assert np.isfinite(middle).all() and not np.array_equal(middle, positions(obj.data.shape_keys.key_blocks[0]))


def test_keys_are_read_as_blender_shows_them():
    # A key relative to another key, and a key limited to a vertex group: the in-betweens
    # interpolate the shapes Blender shows at value 1 (the reference plus the key's offset from
    # its relative key, times the group's weights), not the stored positions.
    poses, faces = pair(10, 5)
    obj = mesh_object("relative", [poses[0], poses[1], poses[1] + [0.0, 0.0, 0.3]], faces, ["Bent", "Raised"])
    blocks = obj.data.shape_keys.key_blocks
    blocks["Raised"].relative_key = blocks["Bent"]
    group = obj.vertex_groups.new(name="Half")
    half = [i for i, p in enumerate(poses[0]) if p[0] < poses[0][:, 0].mean()]
    group.add(half, 0.5, 'REPLACE')
    blocks["Bent"].vertex_group = "Half"
    weights = np.zeros(len(poses[0]))
    weights[half] = 0.5
    basis = positions(blocks["Basis"]).astype(np.float64)
    shown_bent = basis + (positions(blocks["Bent"]) - basis) * weights[:, None]
    shown_raised = basis + (positions(blocks["Raised"]).astype(np.float64) - positions(blocks["Bent"]))
    assert np.allclose(addon.visible_positions(obj, blocks["Bent"]), shown_bent)
    assert np.allclose(addon.visible_positions(obj, blocks["Raised"]), shown_raised)
    settings = obj.data.shape_interpolation
    settings.key_from, settings.key_to, settings.inbetweens = "Basis", "Raised", 1
    run_operator()
    path = si.Interpolation([basis, addon.visible_positions(obj, blocks["Raised"])], faces).path(
        weights=[[1, 0], [0, 1]], samples=41)
    assert np.array_equal(positions(blocks["Basis > Raised 1/2"]), path.frame(0.5).astype(np.float32))


def test_absolute_keys_and_meshes_without_faces_are_refused():
    poses, faces = pair(6, 3)
    obj = mesh_object("absolute", poses, faces, ["Bent"])
    obj.data.shape_keys.use_relative = False
    expect_refusal("the shape keys are absolute (Relative is off)")
    assert len(obj.data.shape_keys.key_blocks) == 2
    mesh = bpy.data.meshes.new("points")
    mesh.from_pydata(poses[0].tolist(), [], [])
    points = bpy.data.objects.new("points", mesh)
    bpy.context.scene.collection.objects.link(points)
    points.shape_key_add(name="Basis")
    points.shape_key_add(name="Moved", from_mix=False)
    bpy.context.view_layer.objects.active = points
    expect_refusal("the mesh has %d vertices but no faces" % len(poses[0]))


def test_muted_keys_and_pinched_meshes():
    # A muted key shows nothing of its shape: refused with the reason. A vertex whose faces form
    # two fans (two strips sharing a corner) is split inside: the in-betweens keep the mesh's
    # vertices and reproduce the keys at their ends.
    poses, faces = pair(6, 3)
    obj = mesh_object("muted", poses, faces, ["Bent"])
    obj.data.shape_keys.key_blocks["Bent"].mute = True
    expect_refusal("the shape key 'Bent' is muted: Blender shows none of it")
    assert len(obj.data.shape_keys.key_blocks) == 2
    pinch = len(poses[0]) - 1
    pinched = [np.vstack([p, p[1:] - p[0] + p[-1]]) for p in poses]
    obj = mesh_object("pinched", pinched, np.vstack([faces, np.where(faces == 0, pinch, faces + pinch)]), ["Bent"])
    obj.data.shape_interpolation.inbetweens = 1
    run_operator()
    blocks = obj.data.shape_keys.key_blocks
    assert [b.name for b in blocks] == ["Basis", "Basis > Bent 1/2", "Bent"]
    assert positions(blocks["Basis > Bent 1/2"]).shape == pinched[0].shape


def test_long_key_names_keep_their_number():
    poses, faces = pair(6, 3)
    long_name = "Ä" * 30 + "b"  # 61 bytes in UTF-8
    obj = mesh_object("long names", poses, faces, [long_name])
    obj.data.shape_interpolation.inbetweens = 2
    run_operator()
    names = [b.name for b in obj.data.shape_keys.key_blocks][1:3]
    assert [n[-4:] for n in names] == [" 1/3", " 2/3"], names
    assert all(len(n.encode()) <= 63 and n.startswith("Basis > Ä") for n in names), names


def evaluated_positions(obj, block):
    """The positions Blender itself shows with `block` at value 1 and every other key at 0."""
    blocks = obj.data.shape_keys.key_blocks
    values = [b.value for b in blocks]
    for b in blocks:
        b.value = 1.0 if b == block else 0.0
    bpy.context.view_layer.update()
    mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    for b, v in zip(blocks, values):
        b.value = v
    return co.reshape(-1, 3).astype(np.float64)


def random_key_setup(rng, case):
    """A strip with 2 to 4 random keys (relative to a random earlier key, to itself or to the
    reference), some limited to vertex groups of random weights, one to a missing group."""
    columns, rows = rng.choice(((6, 3), (8, 4), (5, 5)))
    poses, faces = pair(columns, rows)
    count = rng.randrange(1, 4)
    shapes = [poses[0]] + [poses[rng.randrange(2)] + np.array([rng.uniform(-0.5, 0.5) for _ in range(3)]) *
                           rng.random() for _ in range(count)]
    obj = mesh_object("random %d" % case, shapes, faces, ["Key %d" % i for i in range(1, count + 1)])
    blocks = obj.data.shape_keys.key_blocks
    for i in range(1, len(blocks)):
        blocks[i].relative_key = blocks[rng.randrange(i + 1)]
        kind = rng.randrange(4)
        if kind == 1:
            group = obj.vertex_groups.new(name="group %d" % i)
            for v in range(len(poses[0])):
                if rng.random() < 0.7:
                    group.add([v], rng.choice((0.0, 1.0, rng.random())), 'REPLACE')
            blocks[i].vertex_group = group.name
        elif kind == 2:
            blocks[i].vertex_group = "missing group"
    return obj, faces


def test_random_key_setups():
    # Fixed seeds: relative keys, vertex groups and key counts at random. The add-on reads every
    # key as Blender evaluates it, and its in-betweens are the module's path of those shapes, or
    # the operator refuses with a message and adds nothing.
    rng = random.Random(7)
    for case in range(12):
        obj, faces = random_key_setup(rng, case)
        blocks = obj.data.shape_keys.key_blocks
        for block in blocks:
            shown = evaluated_positions(obj, block)
            assert np.allclose(addon.visible_positions(obj, block), shown, rtol=0, atol=1e-6), (case, block.name)
        settings = obj.data.shape_interpolation
        settings.mode = rng.choice(("PAIR", "ALL"))
        settings.inbetweens, settings.quality = rng.randrange(1, 4), "DRAFT"
        keys = addon.chosen_keys(obj.data, settings)
        before = len(blocks)
        try:
            bpy.ops.object.shape_interpolation_inbetweens()
        except RuntimeError as error:  # a refusal: nothing added
            assert len(obj.data.shape_keys.key_blocks) == before, (case, str(error))
            continue
        blocks = obj.data.shape_keys.key_blocks
        assert len(blocks) == before + (len(keys) - 1) * settings.inbetweens, (case, [b.name for b in blocks])
        inputs = [addon.visible_positions(obj, k) for k in keys]
        n = settings.inbetweens + 1
        path = si.Interpolation(inputs, faces, refinement="none").path(
            weights=np.eye(len(keys)).tolist(), samples=addon.path_samples(len(keys) - 1, settings.inbetweens))
        for j in range(len(keys) - 1):
            ends = sorted((blocks.find(keys[j].name), blocks.find(keys[j + 1].name)))
            for i in range(1, n):
                name = addon.inbetween_name(keys[j].name, keys[j + 1].name, i, n)
                assert ends[0] < blocks.find(name) < ends[1], (case, name, [b.name for b in blocks])
                assert np.allclose(positions(blocks[name]), path.frame(j + i / n), rtol=0, atol=1e-5), (case, name)


def test_cancelled_job_adds_nothing():
    # What Esc does in the modal operator: the worker stops with Cancelled, and no key is added.
    poses, faces = pair(24, 12)
    obj = mesh_object("cancelled", poses, faces, ["Bent"])
    try:
        addon.compute_inbetweens(poses, faces, 3, "BEST", lambda stage, fraction: None, cancel=lambda: True)
    except si.Cancelled:
        pass
    else:
        raise AssertionError("compute_inbetweens() was not cancelled")
    job = addon.InbetweenJob(poses, faces, 3, "BEST", ["Basis", "Bent"])
    job.cancel()
    assert not job.is_running() and job.cancelled and job.frames is None and job.error is None
    finished = addon.InbetweenJob(poses, faces, 1, "DRAFT", ["Basis", "Bent"])
    while finished.is_running():
        time.sleep(0.02)
    assert not finished.cancelled and len(finished.frames) == 1
    assert len(obj.data.shape_keys.key_blocks) == 2


def three_key_object(name, columns=10, rows=5):
    """A strip with the keys Up and Down (rolled the other way), and its faces."""
    poses, faces = pair(columns, rows)
    down = poses[1].copy()
    down[:, 2] *= -1.0
    return mesh_object(name, [poses[0], poses[1], down], faces, ["Up", "Down"]), faces


def mix_weights(sliders):
    """The weights the mixer gives the module: Basis 1 minus the sliders' (float32) values."""
    values = [sliders["Up"].weight, sliders["Down"].weight]
    return [1.0 - math.fsum(values)] + values


def shown_positions(obj):
    """The live key's positions, checked against the mesh Blender evaluates."""
    live = positions(obj.data.shape_keys.key_blocks[addon.LIVE_KEY_NAME])
    bpy.context.view_layer.update()
    mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    evaluated = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", evaluated)
    assert np.allclose(evaluated.reshape(-1, 3), live, rtol=0, atol=1e-6)
    return live


def test_live_mix_follows_the_cursor():
    obj, faces = three_key_object("mixed")
    blocks = obj.data.shape_keys.key_blocks
    cursor = si.Interpolation([positions(b).astype(np.float64) for b in blocks], faces).cursor()
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True
    assert [s.name for s in mixer.sliders] == ["Up", "Down"] and blocks[-1].name == addon.LIVE_KEY_NAME
    assert blocks[-1].value == 1.0 and blocks[-1].relative_key == blocks["Basis"]
    assert np.array_equal(shown_positions(obj), cursor.move_to([1.0, 0.0, 0.0]).astype(np.float32))
    # Every change of a slider moves the cursor once; the last one is a jump (more than jump_distance).
    for name, weight in (("Up", 0.05), ("Up", 0.1), ("Down", 0.05), ("Up", 0.15), ("Down", 0.1), ("Up", 0.6)):
        mixer.sliders[name].weight = weight
        expected = cursor.move_to(mix_weights(mixer.sliders))
        assert np.array_equal(shown_positions(obj), expected.astype(np.float32)), (name, weight)
    # The sliders rest: the mixer's timer (not run in the background: called here) settles the
    # frame in a worker thread and shows it.
    addon.live_mixes[obj.data.name_full].moved_at -= addon.SETTLE_DELAY
    while addon.tend_mixes() is not None:
        time.sleep(0.01)
    assert np.array_equal(shown_positions(obj), cursor.settle().astype(np.float32))
    # A slider moved while the worker settles cancels it (or it is done): no error, the frame moves.
    mixer.sliders["Down"].weight = 0.15
    addon.live_mixes[obj.data.name_full].settle()
    mixer.sliders["Down"].weight = 0.2
    assert obj.data.name_full not in addon.mix_errors
    assert addon.live_mixes[obj.data.name_full].cursor.weights == mix_weights(mixer.sliders)
    mixer.live = False
    assert addon.LIVE_KEY_NAME not in obj.data.shape_keys.key_blocks and obj.data.name_full not in addon.live_mixes


def test_keyframed_weights_play_back():
    obj, faces = three_key_object("played")
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 9
    for frame, up, down in ((1, 0.0, 0.0), (9, 0.8, 0.3)):
        mixer.sliders["Up"].weight, mixer.sliders["Down"].weight = up, down
        mixer.sliders["Up"].keyframe_insert("weight", frame=frame)
        mixer.sliders["Down"].keyframe_insert("weight", frame=frame)

    def play():
        frames, weights = [], []
        for frame in range(scene.frame_start, scene.frame_end + 1):
            scene.frame_set(frame)
            frames.append(shown_positions(obj))
            weights.append(mix_weights(mixer.sliders))
        return frames, weights

    frames, weights = play()
    assert math.isclose(weights[-1][1], 0.8, abs_tol=1e-6) and math.isclose(weights[-1][2], 0.3, abs_tol=1e-6)
    assert 0.0 < weights[4][1] < 0.8  # the keyframes' curve in between
    blocks = obj.data.shape_keys.key_blocks
    cursor = si.Interpolation([positions(blocks[n]).astype(np.float64) for n in ("Basis", "Up", "Down")],
                              faces).cursor()
    for frame, w in zip(frames, weights):
        assert np.array_equal(frame, cursor.move_to(w).astype(np.float32)), w
    again, _ = play()  # from the first frame: the same frames again
    assert all(np.array_equal(a, b) for a, b in zip(frames, again))


def test_bake_mix():
    obj, faces = three_key_object("baked")
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True
    mixer.sliders["Up"].weight = 0.5
    mixer.sliders["Down"].weight = 0.25
    shown = shown_positions(obj)
    assert bpy.ops.object.shape_interpolation_bake_mix() == {'FINISHED'}
    names = [b.name for b in obj.data.shape_keys.key_blocks]
    assert names == ["Basis", "Up", "Down", "Mix Up 0.50 Down 0.25", addon.LIVE_KEY_NAME], names
    baked = obj.data.shape_keys.key_blocks["Mix Up 0.50 Down 0.25"]
    assert np.array_equal(positions(baked), shown) and baked.value == 0.0
    # The baked key is a pose of the mix from then on (weight 0), and of the in-betweens; the live key is not.
    mixer.sliders["Up"].weight = 0.4
    assert [s.name for s in mixer.sliders] == ["Up", "Down", "Mix Up 0.50 Down 0.25"]
    assert addon.live_mixes[obj.data.name_full].key_names == names[:4]
    obj.data.shape_interpolation.mode, obj.data.shape_interpolation.inbetweens = "ALL", 1
    run_operator()
    names = [b.name for b in obj.data.shape_keys.key_blocks]
    assert len(names) == 8 and names[-1] == addon.LIVE_KEY_NAME, names
    mixer.live = False


def test_mixer_errors_are_shown_in_the_panel():
    poses, faces = pair(6, 3)
    extra = [np.vstack([p, [[0.1, -0.5, 0.5]]]) for p in poses]
    obj = mesh_object("mix refused", extra, np.vstack([faces, [[0, 1, 18]]]), ["Bent"])
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True  # refused: no exception, a message for the panel, the mesh unchanged
    assert "not an oriented manifold surface" in addon.mix_errors[obj.data.name_full]
    assert "(poses: 1 = 'Basis', 2 = 'Bent')" in addon.mix_errors[obj.data.name_full]
    assert addon.LIVE_KEY_NAME not in obj.data.shape_keys.key_blocks
    mixer.live = False
    assert obj.data.name_full not in addon.mix_errors
    obj, _ = three_key_object("mix in edit mode")
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True
    bpy.ops.object.mode_set(mode='EDIT')
    mixer.sliders["Up"].weight = 0.5
    assert "switch to Object Mode" in addon.mix_errors[obj.data.name_full]
    bpy.ops.object.mode_set(mode='OBJECT')
    mixer.sliders["Up"].weight = 0.4
    assert obj.data.name_full not in addon.mix_errors
    mixer.live = False
    try:
        bpy.ops.object.shape_interpolation_bake_mix()
    except RuntimeError:  # no live key: the operator's poll refuses
        pass
    else:
        raise AssertionError("Bake Mix ran without a live mix")


def grid(count, size):
    """A flat square grid of count x count vertices, side `size`, centred at the origin, and its triangles."""
    ticks = np.linspace(-size / 2, size / 2, count)
    vertices = np.array([(x, y, 0.0) for y in ticks for x in ticks])
    corners = [(j * count + i, j * count + i + 1, (j + 1) * count + i + 1, (j + 1) * count + i)
               for j in range(count - 1) for i in range(count - 1)]
    return vertices, np.array([t for a, b, c, d in corners for t in ((a, b, c), (a, c, d))])


def test_rendered_animation_shows_the_mix():
    # A glowing plane that fills the camera's view at weight 0 and leaves it at weight 1 (the key
    # "Away"): rendering the animation (Cycles, 16 x 16 pixels) shows the mix of every frame.
    plane, faces = grid(6, 4.0)
    obj = mesh_object("rendered", [plane, plane + [10.0, 0.0, 0.0]], faces, ["Away"])
    material = bpy.data.materials.new("glow")
    material.use_nodes = True
    emission = material.node_tree.nodes.new("ShaderNodeEmission")
    material.node_tree.links.new(emission.outputs[0], material.node_tree.nodes["Material Output"].inputs[0])
    obj.data.materials.append(material)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.data.type, camera.data.ortho_scale, camera.location = 'ORTHO', 3.0, (0.0, 0.0, 5.0)
    scene = bpy.context.scene
    scene.collection.objects.link(camera)
    scene.camera, scene.world = camera, bpy.data.worlds.new("black")
    scene.world.color = (0.0, 0.0, 0.0)
    scene.render.engine, scene.cycles.samples, scene.cycles.use_denoising = 'CYCLES', 1, False
    scene.render.resolution_x = scene.render.resolution_y = 16
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True
    scene.frame_start, scene.frame_end = 1, 3
    for frame, weight in ((1, 0.0), (2, 1.0), (3, 0.0)):
        mixer.sliders["Away"].weight = weight
        mixer.sliders["Away"].keyframe_insert("weight", frame=frame)
    for point in obj.data.animation_data.action.fcurves[0].keyframe_points:
        point.interpolation = 'CONSTANT'
    scene.frame_set(1)
    with tempfile.TemporaryDirectory() as directory:
        scene.render.filepath = os.path.join(directory, "frame_")
        bpy.ops.render.render(animation=True)
        images = [bpy.data.images.load(os.path.join(directory, "frame_%04d.png" % frame)) for frame in (1, 2, 3)]
        brightness = [np.reshape(image.pixels[:], (-1, 4))[:, :3].mean() for image in images]
    assert brightness[0] > 0.5 and brightness[1] < 0.1 and brightness[2] > 0.5, brightness
    mixer.live = False
    bpy.data.objects.remove(obj)
    bpy.data.objects.remove(camera)


bpy.ops.wm.read_factory_settings(use_empty=True)
addon.register()
try:
    for test in (test_two_keys, test_all_keys_keyframed_along_the_path, test_keys_between,
                 test_vertices_in_no_face_are_kept, test_refusals,
                 test_quads_are_triangulated, test_keys_are_read_as_blender_shows_them,
                 test_absolute_keys_and_meshes_without_faces_are_refused, test_muted_keys_and_pinched_meshes,
                 test_long_key_names_keep_their_number,
                 test_random_key_setups, test_cancelled_job_adds_nothing, test_live_mix_follows_the_cursor,
                 test_keyframed_weights_play_back, test_bake_mix, test_mixer_errors_are_shown_in_the_panel,
                 test_rendered_animation_shows_the_mix):
        test()
        print("blender add-on:", test.__name__, "passed")
finally:
    addon.unregister()
print("blender add-on: all tests passed")
