# SPDX-License-Identifier: LGPL-3.0-or-later
"""In-between shape keys made by Shape_interpolation's multi-scale interpolation.

In the Object Data properties of a mesh, panel Shape Keys, sub-panel Shape Interpolation: pick
two keys (and whether the path passes through the keys listed between them), or all keys in
their order, a number of in-betweens and a quality, and press
"Make In-betweens". The add-on interpolates the keys' shapes as Blender shows them (each
key's offset from its relative key, times its vertex group's weights, added to the reference
key) along one coherent path (no pops between neighbouring in-betweens) with the Python module shape_interpolation,
adds the in-betweens as shape keys, and optionally keyframes the key values so that the
timeline plays the path from the first key to the last. Vertices in no face are kept, near the
linear blend of their positions in the keys (the input requirements of the library's manual). What the
library refuses (a non-manifold edge, an inconsistent orientation, ...) is reported with its
message and changes nothing.

The sub-panel Nonlinear Mix is a live mixer of the same keys: with Live Mix on, a slider per key
(the reference key has 1 minus their sum) drives the mesh through the module's cursor while it is
dragged, the frame settles when the sliders rest, keyframed weights play back along the timeline,
and Bake Mix adds the mix as a shape key. The mesh shows the mix through the key Nonlinear Mix.
"""

bl_info = {
    "name": "Shape Interpolation: In-between Shape Keys",
    "description": "In-between shape keys by multi-scale shape interpolation (edge lengths and dihedral angles)",
    "author": "Shape_interpolation contributors",
    "version": (0, 2, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Object Data > Shape Keys > Shape Interpolation",
    "category": "Animation",
}

import math
import textwrap
import threading
import time

import bpy
import numpy as np

# The refinement of each quality: bpy enum item -> the module's refinement name.
QUALITY_REFINEMENT = {"DRAFT": "none", "GOOD": "wedge", "BEST": "wedge+gauss-newton"}
# The most in-betweens per pair of neighbouring keys.
MAX_INBETWEENS = 64
# At least this many path samples (the library's default) are precomputed.
MIN_PATH_SAMPLES = 41
# The shape key into which the live mixer writes its frames (value 1, relative to the reference
# key); it is no pose of the in-betweens or of the mixer.
LIVE_KEY_NAME = "Nonlinear Mix"


def shape_interpolation_module():
    """The Python module, or an error that says how to install it."""
    try:
        import shape_interpolation
    except ImportError as error:
        raise RuntimeError("the Python module shape_interpolation is not installed (cmake --install build "
                           "--component python puts it into the system's Python site directory): %s" % error)
    return shape_interpolation


# The live mixer's settings (mesh.shape_interpolation.mixer); the mixer itself (LiveMix) follows
# the in-betweens' operator.
def on_weight_changed(slider, context):
    mesh = slider.id_data
    if mesh.shape_interpolation.mixer.live:
        show_mix(mesh, context=context)


def on_live_changed(mixer, context):
    if mixer.live:
        show_mix(mixer.id_data, restart=True, context=context)
    else:
        stop_mix(mixer.id_data, context)


class ShapeInterpolationMixSlider(bpy.types.PropertyGroup):
    """The weight of the pose key named `name` in the live mix."""
    weight: bpy.props.FloatProperty(
        name="Weight", description="The key's weight in the nonlinear mix (the reference key has 1 minus the sum)",
        default=0.0, min=-1.0, max=2.0, soft_min=0.0, soft_max=1.0, update=on_weight_changed)


class ShapeInterpolationMixer(bpy.types.PropertyGroup):
    live: bpy.props.BoolProperty(
        name="Live Mix", description="Show the mesh at the nonlinear mix of its shape keys at the sliders' weights",
        default=False, update=on_live_changed)
    sliders: bpy.props.CollectionProperty(type=ShapeInterpolationMixSlider)


class ShapeInterpolationSettings(bpy.types.PropertyGroup):
    mode: bpy.props.EnumProperty(
        name="Keys", description="Which shape keys are interpolated",
        items=[("PAIR", "From - To", "From one key to another (and through the keys between them)"),
               ("ALL", "All Keys", "Through all keys in their order, Basis first")],
        default="PAIR")
    key_from: bpy.props.StringProperty(name="From", description="The first key of the in-betweens (empty: the first key)")
    key_to: bpy.props.StringProperty(name="To", description="The last key of the in-betweens (empty: the second key)")
    through_between: bpy.props.BoolProperty(
        name="Through Keys Between",
        description="Also pass through the keys listed between From and To, in the list's order", default=False)
    inbetweens: bpy.props.IntProperty(
        name="In-betweens", description="New shape keys between every two neighbouring keys",
        default=3, min=1, max=MAX_INBETWEENS)
    quality: bpy.props.EnumProperty(
        name="Quality", description="How far each in-between is refined towards the blended lengths and angles",
        items=[("DRAFT", "Draft", "The hierarchy's frames, not refined (fastest)"),
               ("GOOD", "Good", "Wedge refinement"),
               ("BEST", "Best", "Wedge and Gauss-Newton refinement (the library's default)")],
        default="BEST")
    animate: bpy.props.BoolProperty(
        name="Keyframe Values",
        description="Keyframe the key values over the scene's frame range so that the timeline plays the path",
        default=False)
    mixer: bpy.props.PointerProperty(type=ShapeInterpolationMixer)



def pose_keys(mesh):
    """The key blocks that are poses, in the list's order (the reference key first): all but the
    live mixer's key."""
    return [block for block in mesh.shape_keys.key_blocks if block.name != LIVE_KEY_NAME]


def chosen_keys(mesh, settings):
    """The key blocks to interpolate, in path order."""
    blocks = pose_keys(mesh)
    if len(blocks) < 2:
        raise ValueError("the mesh needs at least two shape keys (Basis and one more)")
    if settings.mode == "ALL":
        return blocks
    names = [block.name for block in blocks]
    chosen = (settings.key_from or names[0], settings.key_to or names[1])
    for name in chosen:
        if name not in names:
            raise ValueError("there is no shape key '%s': pick two keys" % name)
    if chosen[0] == chosen[1]:
        raise ValueError("pick two different shape keys")
    first, last = names.index(chosen[0]), names.index(chosen[1])
    if not settings.through_between:
        return [blocks[first], blocks[last]]
    step = 1 if first < last else -1
    return [blocks[i] for i in range(first, last + step, step)]


def key_positions(block):
    """The positions stored in a key block."""
    co = np.empty(len(block.data) * 3, dtype=np.float32)
    block.data.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def group_weights(obj, name):
    """The weight of every vertex in the vertex group `name` (0 outside it; 1 everywhere when
    the object has no such group, as Blender evaluates a key whose group is missing)."""
    group = obj.vertex_groups.get(name)
    count = len(obj.data.vertices)
    if group is None:
        return np.ones(count)
    weights = np.zeros(count)
    for vertex in obj.data.vertices:
        for element in vertex.groups:
            if element.group == group.index:
                weights[vertex.index] = element.weight
    return weights


def visible_positions(obj, block):
    """The positions Blender shows for `block` at value 1 with every other key at 0: the
    reference key's positions plus the key's offset from its relative key, scaled by the weights
    of its vertex group (the reference key itself: its own positions)."""
    reference = obj.data.shape_keys.reference_key
    if block == reference:
        return key_positions(block)
    offset = key_positions(block) - key_positions(block.relative_key)
    if block.vertex_group:
        offset *= group_weights(obj, block.vertex_group)[:, np.newaxis]
    return key_positions(reference) + offset


def mesh_triangles(mesh):
    mesh.calc_loop_triangles()
    triangles = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int64)
    mesh.loop_triangles.foreach_get("vertices", triangles)
    return triangles.reshape(-1, 3)


def inbetween_parameters(segments, inbetweens):
    """The path parameters of the in-betweens: `inbetweens` evenly spaced inside every segment
    [j, j + 1] of a path through segments + 1 keys (key j at parameter j)."""
    return [j + i / (inbetweens + 1) for j in range(segments) for i in range(1, inbetweens + 1)]


def path_samples(segments, inbetweens):
    """Evenly spaced samples that include every in-between's parameter (so that in-betweens are
    samples, not blends of samples), at least MIN_PATH_SAMPLES of them."""
    per_gap = max(1, math.ceil((MIN_PATH_SAMPLES - 1) / (segments * (inbetweens + 1))))
    return per_gap * segments * (inbetweens + 1) + 1


def refusal(error, keys):
    """The library's message, with the key of each pose number it may name."""
    return "%s (poses: %s)" % (error, ", ".join("%d = '%s'" % (i + 1, k) for i, k in enumerate(keys)))


def compute_inbetweens(poses, faces, inbetweens, quality, progress, cancel=None):
    """The in-between frames of the path through `poses` ((n, 3) arrays), with `progress(stage,
    fraction)` called between the stages. May run in another thread: it touches no Blender data.
    `cancel` (None, or a callable) is asked about every 20 ms whether to stop; when it returns
    True, the module's Cancelled is raised within about a second."""
    si = shape_interpolation_module()
    segments = len(poses) - 1
    progress("Preprocessing", 0.05)
    interpolation = si.Interpolation(poses, faces, refinement=QUALITY_REFINEMENT[quality], cancel=cancel)
    progress("Coherent path", 0.35)
    weights = np.eye(len(poses)).tolist()
    path = interpolation.path(weights=weights, samples=path_samples(segments, inbetweens), cancel=cancel)
    progress("In-betweens", 0.9)
    return [path.frame(s) for s in inbetween_parameters(segments, inbetweens)]


class InbetweenJob:
    """compute_inbetweens() in a worker thread (the module releases the GIL), for the modal
    operator: it reads `progress` and, once `is_running()` is false, `frames`, `error` (a
    refusal) or `cancelled`. `cancel()` stops the computation within about a second."""

    def __init__(self, poses, faces, inbetweens, quality, key_names):
        self.progress = ("Starting", 0.0)
        self.frames = None
        self.error = None
        self.cancelled = False
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._work, args=(poses, faces, inbetweens, quality, key_names),
                                        daemon=True)
        self._thread.start()

    def _work(self, poses, faces, inbetweens, quality, key_names):
        si = shape_interpolation_module()

        def progress(stage, fraction):
            self.progress = (stage, 100.0 * fraction)

        try:
            self.frames = compute_inbetweens(poses, faces, inbetweens, quality, progress, cancel=self._stop.is_set)
        except si.Cancelled:
            self.cancelled = True
        except (ValueError, RuntimeError) as error:
            self.error = refusal(error, key_names)

    def is_running(self):
        return self._thread.is_alive()

    def cancel(self, timeout=None):
        """Asks the computation to stop and waits for it (at most `timeout` seconds if given)."""
        self._stop.set()
        self._thread.join(timeout)


# The longest name Blender keeps, in UTF-8 bytes (longer names are cut).
MAX_NAME_BYTES = 63


def fitted_name(stem, suffix):
    """stem + suffix, the stem shortened (with '...') so that the whole name fits in
    MAX_NAME_BYTES and keeps its suffix."""
    budget = MAX_NAME_BYTES - len(suffix.encode())
    if len(stem.encode()) > budget:
        stem = stem.encode()[:budget - 3].decode("utf-8", "ignore") + "..."
    return stem + suffix


def inbetween_name(first, last, number, count):
    """'first > last number/count', the keys' names shortened so that it fits and keeps its number."""
    return fitted_name("%s > %s" % (first, last), " %d/%d" % (number, count))


def order_keys(obj, order):
    """Puts the object's key blocks in the order of the names `order` (all of them, the reference
    key first) with Blender's Move to Bottom, moving only the blocks from the first one out of
    place on. The active key stays active."""
    blocks = obj.data.shape_keys.key_blocks
    misplaced = next((i for i, (block, name) in enumerate(zip(blocks, order)) if block.name != name), len(order))
    active = obj.active_shape_key.name if obj.active_shape_key else None
    with bpy.context.temp_override(object=obj, active_object=obj):
        for name in order[misplaced:]:
            obj.active_shape_key_index = blocks.find(name)
            bpy.ops.object.shape_key_move(type='BOTTOM')
    if active is not None:
        obj.active_shape_key_index = blocks.find(active)


def inbetween_order(blocks, keys, new_keys, inbetweens):
    """The names of `blocks` in the list's order with the in-betweens of each pair of keys just
    before the pair's later-listed key, from the earlier-listed key to it, as an animator's
    in-between keys stand between their two keys."""
    new_names = {block.name for block in new_keys}
    order = [block.name for block in blocks if block.name not in new_names]
    for j in range(len(keys) - 1):
        group = [block.name for block in new_keys[j * inbetweens:(j + 1) * inbetweens]]
        earlier, later = keys[j].name, keys[j + 1].name
        if order.index(earlier) > order.index(later):
            earlier, later = later, earlier
            group.reverse()
        at = order.index(later)
        order[at:at] = group
    return order


def add_inbetween_keys(obj, keys, frames, inbetweens):
    """Adds the in-betweens as shape keys between their neighbours, named after them."""
    new_keys = []
    for index, frame in enumerate(frames):
        j, i = divmod(index, inbetweens)
        name = inbetween_name(keys[j].name, keys[j + 1].name, i + 1, inbetweens + 1)
        block = obj.shape_key_add(name=name, from_mix=False)
        block.data.foreach_set("co", frame.astype(np.float32).ravel())
        block.value = 0.0
        new_keys.append(block)
    order_keys(obj, inbetween_order(obj.data.shape_keys.key_blocks, keys, new_keys, inbetweens))
    obj.data.update()
    return new_keys


def keyframe_path(obj, keys, new_keys, inbetweens, scene):
    """Keyframes the values of the keys of the path over the scene's frame range: each key of the
    sequence (key 1, its in-betweens, key 2, ...) rises linearly to 1 at its frame and falls to 0
    at its neighbours', so that the mix follows the path; the reference key (Basis) is the mix of
    all values 0. Keys not on the path are left alone."""
    sequence = []
    for j in range(len(keys) - 1):
        sequence.append(keys[j])
        sequence.extend(new_keys[j * inbetweens:(j + 1) * inbetweens])
    sequence.append(keys[-1])
    reference = obj.data.shape_keys.reference_key
    start, end = scene.frame_start, scene.frame_end
    times = [start + (end - start) * i / (len(sequence) - 1) for i in range(len(sequence))]
    keyed = set()
    for block in sequence:
        if block == reference or block.name in keyed:
            continue
        keyed.add(block.name)
        for t, b in zip(times, sequence):
            block.value = 1.0 if b == block else 0.0
            block.keyframe_insert("value", frame=t)
        block.value = 0.0
    paths = {'key_blocks["%s"].value' % bpy.utils.escape_identifier(name) for name in keyed}
    for curve in obj.data.shape_keys.animation_data.action.fcurves:
        if curve.data_path in paths:
            for point in curve.keyframe_points:
                point.interpolation = "LINEAR"


def apply_inbetweens(context, obj, keys, frames, inbetweens, animate):
    new_keys = add_inbetween_keys(obj, keys, frames, inbetweens)
    if animate:
        keyframe_path(obj, keys, new_keys, inbetweens, context.scene)
    return new_keys


def check_mesh(obj):
    """Raises ValueError (or RuntimeError when the module is missing) with what keeps the
    object's shape keys from being interpolated."""
    if obj is None or obj.type != 'MESH':
        raise ValueError("the active object is not a mesh")
    if obj.mode == 'EDIT':
        raise ValueError("the mesh is in Edit Mode: switch to Object Mode to interpolate its shape keys")
    shape_interpolation_module()  # says how to install it if it is missing
    mesh = obj.data
    if mesh.shape_keys is None:
        raise ValueError("the mesh has no shape keys")
    if not mesh.shape_keys.use_relative:
        raise ValueError("the shape keys are absolute (Relative is off): Blender blends them by Evaluation Time, "
                         "not by their values; turn Relative on in the Shape Keys panel to interpolate them")
    if len(mesh.polygons) == 0:
        raise ValueError("the mesh has %d vertices but no faces: shape interpolation blends the edge lengths "
                         "and the angles between faces of a surface" % len(mesh.vertices))


def gather_input(obj, settings):
    """The chosen keys, their positions and the mesh's triangles, read on the main thread."""
    check_mesh(obj)
    mesh = obj.data
    keys = chosen_keys(mesh, settings)
    muted = [k.name for k in keys if k.mute and k != mesh.shape_keys.reference_key]
    if muted:
        raise ValueError("the shape key '%s' is muted: Blender shows none of it; unmute it to interpolate it"
                         % muted[0])
    return keys, [visible_positions(obj, k) for k in keys], mesh_triangles(mesh)


class OBJECT_OT_shape_interpolation_inbetweens(bpy.types.Operator):
    """Add in-between shape keys interpolated along a coherent path by Shape_interpolation"""
    bl_idname = "object.shape_interpolation_inbetweens"
    bl_label = "Make In-betweens"
    bl_options = {'REGISTER', 'UNDO'}

    _timer = None
    _job = None

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.type == 'MESH' and obj.data.shape_keys is not None

    def execute(self, context):
        """Runs to completion (scripts, background mode)."""
        obj = context.object
        settings = obj.data.shape_interpolation
        try:
            keys, poses, faces = gather_input(obj, settings)
        except (ValueError, RuntimeError) as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        wm = context.window_manager
        wm.progress_begin(0, 100)
        try:
            frames = compute_inbetweens(poses, faces, settings.inbetweens, settings.quality,
                                        lambda stage, fraction: wm.progress_update(int(100 * fraction)))
        except (ValueError, RuntimeError) as error:
            self.report({'ERROR'}, refusal(error, [k.name for k in keys]))
            return {'CANCELLED'}
        finally:
            wm.progress_end()
        new_keys = apply_inbetweens(context, obj, keys, frames, settings.inbetweens, settings.animate)
        self.report({'INFO'}, "%d in-between shape keys added" % len(new_keys))
        return {'FINISHED'}

    def invoke(self, context, event):
        """Computes in a worker thread (InbetweenJob) while the interface stays live and the
        status bar shows the progress; Esc cancels, and nothing is added."""
        if context.window is None:
            return self.execute(context)
        obj = context.object
        settings = obj.data.shape_interpolation
        try:
            keys, poses, faces = gather_input(obj, settings)
        except (ValueError, RuntimeError) as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        self._object_name = obj.name
        self._key_names = [k.name for k in keys]
        state = context.window_manager.shape_interpolation_progress
        state.stage, state.percent, state.running = "Starting", 0.0, True
        # The settings as they were when the operator started (the panel stays editable).
        self._inbetweens, self._animate = settings.inbetweens, settings.animate
        self._start = time.monotonic()
        self._job = InbetweenJob(poses, faces, settings.inbetweens, settings.quality, self._key_names)
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        if event.type == 'ESC':
            self.cancel(context)
            self.report({'WARNING'}, "in-betweens cancelled: nothing added")
            return {'CANCELLED'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}
        state = context.window_manager.shape_interpolation_progress
        state.stage, state.percent = self._job.progress
        # Setting the status text redraws the status bar (a global area, not in screen.areas).
        context.workspace.status_text_set("Shape Interpolation: %s, %.0f s (Esc cancels)" %
                                          (state.stage, time.monotonic() - self._start))
        for area in context.screen.areas:
            if area.type == 'PROPERTIES':
                area.tag_redraw()
        if self._job.is_running():
            return {'RUNNING_MODAL'}
        self._finish(context)
        if self._job.error is not None:
            self.report({'ERROR'}, self._job.error)
            return {'CANCELLED'}
        # The scene may have changed while the worker ran: look the object and its keys up again.
        obj = bpy.data.objects.get(self._object_name)
        shape_keys = obj.data.shape_keys if obj is not None and obj.type == 'MESH' else None
        keys = [shape_keys.key_blocks.get(name) for name in self._key_names] if shape_keys is not None else [None]
        frames = self._job.frames
        if None in keys:
            self.report({'ERROR'}, "the object or its shape keys were removed while the in-betweens were computed")
            return {'CANCELLED'}
        if obj.mode == 'EDIT' or len(obj.data.vertices) != len(frames[0]):
            self.report({'ERROR'}, "the mesh was edited while the in-betweens were computed: nothing added")
            return {'CANCELLED'}
        new_keys = apply_inbetweens(context, obj, keys, frames, self._inbetweens, self._animate)
        self.report({'INFO'}, "%d in-between shape keys added" % len(new_keys))
        return {'FINISHED'}

    def cancel(self, context):
        """Stops the worker (Esc, or Blender ending the operator) and leaves the mesh as it was."""
        self._job.cancel()
        self._finish(context)

    def _finish(self, context):
        context.window_manager.event_timer_remove(self._timer)
        context.workspace.status_text_set(None)
        context.window_manager.shape_interpolation_progress.running = False


# The live mixer: one weight per pose key, and the mesh shown at the multi-scale interpolation
# of the keys' shapes at those weights through a cursor (Interpolation.cursor()): each change of
# a weight continues the last frame (cheap, while a slider is dragged), and once the weights rest
# for SETTLE_DELAY seconds the cursor settles on the independent frame in a worker thread. The
# frames are written into the live key (LIVE_KEY_NAME, value 1, relative to the reference key).

# Seconds the weights rest before the mixer settles its frame.
SETTLE_DELAY = 0.4
# Seconds between two looks of the mixer's timer at the resting mixes.
MIX_TIMER_INTERVAL = 0.1


class LiveMix:
    """The interpolation of a mesh's pose keys and its cursor, built from the object `obj`
    (check_mesh() passed); `signature` is mix_signature(obj) at the time."""

    def __init__(self, obj, signature):
        keys = pose_keys(obj.data)
        self.signature = signature
        self.object_name, self.mesh_name = obj.name, obj.data.name_full
        self.key_names = [key.name for key in keys]
        poses = [visible_positions(obj, key) for key in keys]
        refinement = QUALITY_REFINEMENT[obj.data.shape_interpolation.quality]
        try:
            self.interpolation = shape_interpolation_module().Interpolation(poses, mesh_triangles(obj.data),
                                                                            refinement=refinement)
        except (ValueError, RuntimeError) as error:
            raise ValueError(refusal(error, self.key_names))
        self.cursor = self.interpolation.cursor()
        self.moved_at = None  # when the weights last changed, while the frame is not settled
        self._settling = None  # (thread, stop event, [settled frame or error]) while a worker settles

    def move(self, weights, restart=False):
        """Shows the frame at `weights`, continued from the last one; with `restart`, the
        independent frame (a new cursor's first move)."""
        self.stop_settling()
        if restart:
            self.cursor = self.interpolation.cursor()
        elif list(self.cursor.weights) == weights:
            return
        self.write(self.cursor.move_to(weights))
        self.moved_at = time.monotonic()
        start_mix_timer()

    def write(self, frame):
        obj = bpy.data.objects.get(self.object_name)
        if obj is None or obj.type != 'MESH' or obj.mode == 'EDIT' or len(obj.data.vertices) != len(frame):
            return
        live_key(obj).data.foreach_set("co", frame.astype(np.float32).ravel())
        obj.data.update()

    def settle(self, wait=False):
        """Starts settling the frame in a worker thread (the module releases the GIL); with
        `wait`, finishes it and shows the settled frame."""
        self.stop_settling()
        stop, result = threading.Event(), []

        def work():
            try:
                result.append(self.cursor.settle(cancel=stop.is_set))
            except shape_interpolation_module().Cancelled:
                pass
            except (ValueError, RuntimeError, MemoryError) as error:
                result.append(error)

        self._settling = (threading.Thread(target=work, daemon=True), stop, result)
        self._settling[0].start()
        self.moved_at = None
        if wait:
            self._settling[0].join()
            self.tend()

    def stop_settling(self):
        """Cancels a settling worker (the cursor stays where it was) and waits for it."""
        if self._settling is not None:
            thread, stop, _ = self._settling
            stop.set()
            thread.join()
            self._settling = None

    def tend(self):
        """The timer's look at the mix: settles it once its weights rest, shows a settled frame
        once the worker has it. Whether the mix still needs the timer."""
        if self._settling is not None:
            thread, _, result = self._settling
            if thread.is_alive():
                return True
            self._settling = None
            if result and isinstance(result[0], Exception):
                mix_errors[self.mesh_name] = "the frame could not be settled: %s" % result[0]
                redraw_properties()
            elif result:
                self.write(result[0])
            return False
        if self.moved_at is not None and time.monotonic() - self.moved_at >= SETTLE_DELAY:
            self.settle()
        return self.moved_at is not None or self._settling is not None


# The live mixes by mesh name, and the last error of each mesh's mixer (shown in its panel).
live_mixes = {}
mix_errors = {}


def mix_signature(obj):
    """What a mix is built from, but for the keys' shapes: a change rebuilds it."""
    mesh = obj.data
    keys = tuple((k.name, k.relative_key.name, k.vertex_group) for k in pose_keys(mesh))
    return obj.name, len(mesh.vertices), len(mesh.polygons), mesh.shape_interpolation.quality, keys


def live_key(obj):
    """The key block the mixer writes into, added (value 1, relative to the reference key) when missing."""
    shape_keys = obj.data.shape_keys
    block = shape_keys.key_blocks.get(LIVE_KEY_NAME)
    if block is None:
        block = obj.shape_key_add(name=LIVE_KEY_NAME, from_mix=False)
        block.relative_key = shape_keys.reference_key
        block.value = 1.0
    return block


def object_showing(mesh, context=None):
    """The object that shows `mesh`: the active one when it does, else the first."""
    active = getattr(context, "object", None)
    if active is not None and active.data == mesh:
        return active
    return next((obj for obj in bpy.data.objects if obj.data == mesh), None)


def sync_sliders(mesh):
    """A slider for every pose key but the reference key (weight 0 for a new one)."""
    sliders = mesh.shape_interpolation.mixer.sliders
    for key in pose_keys(mesh)[1:]:
        if key.name not in sliders:
            sliders.add().name = key.name


def animated_weight(slider, frame):
    """The slider's weight at `frame` by the keyframes of its mesh's action (as Blender stores
    it: a 32-bit float within the property's range), or its value when it has none or `frame`
    is None."""
    animation = slider.id_data.animation_data
    action = animation.action if animation is not None and frame is not None else None
    curve = action.fcurves.find(slider.path_from_id("weight")) if action is not None else None
    if curve is None or curve.mute:
        return slider.weight
    value = min(max(curve.evaluate(frame), slider.bl_rna.properties["weight"].hard_min),
                slider.bl_rna.properties["weight"].hard_max)
    return float(np.float32(value))


def slider_weights(mesh, key_names, frame=None):
    """The weight of every pose key: its slider's (0 without one; at `frame` by its keyframes when
    given), the reference key's 1 minus their sum."""
    sliders = mesh.shape_interpolation.mixer.sliders
    weights = [animated_weight(sliders[name], frame) if name in sliders else 0.0 for name in key_names[1:]]
    return [1.0 - math.fsum(weights)] + weights


def live_mix(obj):
    """The object's mix, built (or rebuilt, when its keys changed) on demand."""
    signature = mix_signature(obj)
    mix = live_mixes.get(obj.data.name_full)
    if mix is None or mix.signature != signature:
        drop_mix(obj.data.name_full)
        sync_sliders(obj.data)
        mix = LiveMix(obj, signature)
        live_mixes[obj.data.name_full] = mix
    return mix


def drop_mix(mesh_name):
    mix = live_mixes.pop(mesh_name, None)
    if mix is not None:
        mix.stop_settling()


def show_mix(mesh, restart=False, context=None, frame=None):
    """Moves the mix of `mesh` to its sliders' weights (at `frame`, when given, by their
    keyframes); what fails is shown in the panel."""
    had_error = mix_errors.pop(mesh.name_full, None) is not None
    try:
        obj = object_showing(mesh, context)
        check_mesh(obj)
        mix = live_mix(obj)
        mix.move(slider_weights(mesh, mix.key_names, frame), restart)
    except (ValueError, RuntimeError, MemoryError) as error:
        mix_errors[mesh.name_full] = str(error) or type(error).__name__
    if had_error or mesh.name_full in mix_errors:
        redraw_properties()


def stop_mix(mesh, context=None):
    """Drops the mix of `mesh` and removes its live key: Blender's own mix shows again."""
    drop_mix(mesh.name_full)
    mix_errors.pop(mesh.name_full, None)
    obj = object_showing(mesh, context)
    block = mesh.shape_keys.key_blocks.get(LIVE_KEY_NAME) if mesh.shape_keys else None
    if obj is not None and block is not None:
        obj.shape_key_remove(block)


@bpy.app.handlers.persistent
def forget_mixes(*_):
    """Drops every mix and error (a file is loaded, or the add-on is disabled)."""
    for mesh_name in list(live_mixes):
        drop_mix(mesh_name)
    mix_errors.clear()


def tend_mixes():
    """The timer of the mixes (bpy.app.timers): settles the resting ones."""
    busy = [mix.tend() for mix in list(live_mixes.values())]
    return MIX_TIMER_INTERVAL if any(busy) else None


def start_mix_timer():
    if not bpy.app.timers.is_registered(tend_mixes):
        bpy.app.timers.register(tend_mixes, first_interval=MIX_TIMER_INTERVAL)


def redraw_properties():
    for window in getattr(bpy.context.window_manager, "windows", []):
        for area in window.screen.areas:
            if area.type == 'PROPERTIES':
                area.tag_redraw()


@bpy.app.handlers.persistent
def follow_timeline(scene, *_):
    """Moves the live mixes of the scene to their weights of the new frame, by their keyframes,
    before Blender evaluates the frame (frame_change_pre: so that renders show it too); at the
    scene's first frame a mix restarts with the independent frame, so that playing from there
    gives the same frames every time."""
    restart = scene.frame_current == scene.frame_start
    frame = scene.frame_current + scene.frame_subframe
    meshes = {obj.data.name_full: obj.data for obj in scene.objects if obj.type == 'MESH'}
    for mesh in meshes.values():
        if mesh.shape_interpolation.mixer.live:
            show_mix(mesh, restart, frame=frame)


def mix_name(mesh, key_names):
    """'Mix key 0.30 key 0.20' of the nonzero weights but the reference key's."""
    weights = slider_weights(mesh, key_names)
    terms = ["%s %.2f" % (name, w) for name, w in zip(key_names[1:], weights[1:]) if w != 0.0]
    return fitted_name("Mix " + " ".join(terms) if terms else "Mix " + key_names[0], "")


class OBJECT_OT_shape_interpolation_bake_mix(bpy.types.Operator):
    """Add the live nonlinear mix, as shown, as a new shape key"""
    bl_idname = "object.shape_interpolation_bake_mix"
    bl_label = "Bake Mix"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        obj = context.object
        return (obj is not None and obj.type == 'MESH' and obj.data.shape_keys is not None and
                LIVE_KEY_NAME in obj.data.shape_keys.key_blocks)

    def execute(self, context):
        obj = context.object
        mix = live_mixes.get(obj.data.name_full)
        if mix is None or obj.mode == 'EDIT':
            self.report({'ERROR'}, "no live mix to bake: turn Live Mix on (in Object Mode) and move a slider")
            return {'CANCELLED'}
        mix.tend()  # a settled frame the worker has finished is shown first
        frame = key_positions(obj.data.shape_keys.key_blocks[LIVE_KEY_NAME])
        block = obj.shape_key_add(name=mix_name(obj.data, mix.key_names), from_mix=False)
        block.data.foreach_set("co", frame.astype(np.float32).ravel())
        block.value = 0.0
        order = [b.name for b in obj.data.shape_keys.key_blocks if b.name != LIVE_KEY_NAME] + [LIVE_KEY_NAME]
        order_keys(obj, order)  # the live key stays last
        obj.data.update()
        self.report({'INFO'}, "shape key '%s' added" % block.name)
        return {'FINISHED'}


class ShapeInterpolationProgress(bpy.types.PropertyGroup):
    running: bpy.props.BoolProperty(default=False)
    stage: bpy.props.StringProperty(default="")
    percent: bpy.props.FloatProperty(name="Progress", subtype='PERCENTAGE', min=0.0, max=100.0, precision=0)


def draw_status_bar(self, context):
    state = context.window_manager.shape_interpolation_progress
    if state.running:
        self.layout.prop(state, "percent", text="", slider=True)


class DATA_PT_shape_interpolation(bpy.types.Panel):
    bl_label = "Shape Interpolation"
    bl_space_type = 'PROPERTIES'
    bl_region_type = 'WINDOW'
    bl_context = "data"
    bl_parent_id = "DATA_PT_shape_keys"  # inside the Shape Keys panel

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.type == 'MESH'

    def draw(self, context):
        layout = self.layout
        mesh = context.object.data
        if mesh.shape_keys is None or len(mesh.shape_keys.key_blocks) < 2:
            layout.label(text="Add at least two shape keys (Basis and one more)", icon='INFO')
            return
        settings = mesh.shape_interpolation
        layout.use_property_split = True
        layout.prop(settings, "mode")
        if settings.mode == "PAIR":
            layout.prop_search(settings, "key_from", mesh.shape_keys, "key_blocks")
            layout.prop_search(settings, "key_to", mesh.shape_keys, "key_blocks")
            layout.prop(settings, "through_between")
        layout.prop(settings, "inbetweens")
        layout.prop(settings, "quality")
        layout.prop(settings, "animate")
        state = context.window_manager.shape_interpolation_progress
        if state.running:
            layout.prop(state, "percent", text=state.stage, slider=True)
        else:
            layout.operator(OBJECT_OT_shape_interpolation_inbetweens.bl_idname, icon='SHAPEKEY_DATA')


def draw_message(layout, text, icon, width=60):
    """`text` in lines of about `width` characters, the first with `icon`."""
    for number, line in enumerate(textwrap.wrap(text, width)):
        layout.label(text=line, icon=icon if number == 0 else 'BLANK1')


class DATA_PT_shape_interpolation_mixer(bpy.types.Panel):
    bl_label = "Nonlinear Mix"
    bl_space_type = 'PROPERTIES'
    bl_region_type = 'WINDOW'
    bl_context = "data"
    bl_parent_id = "DATA_PT_shape_keys"

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.type == 'MESH'

    def draw_header(self, context):
        self.layout.prop(context.object.data.shape_interpolation.mixer, "live", text="")

    def draw(self, context):
        layout = self.layout
        mesh = context.object.data
        if mesh.shape_keys is None or len(pose_keys(mesh)) < 2:
            layout.label(text="Add at least two shape keys (Basis and one more)", icon='INFO')
            return
        mixer = mesh.shape_interpolation.mixer
        if mesh.name_full in mix_errors:
            draw_message(layout, mix_errors[mesh.name_full], 'ERROR')
        keys = pose_keys(mesh)
        column = layout.column()
        column.active = mixer.live
        reference_weight = slider_weights(mesh, [key.name for key in keys])[0]
        column.label(text="%s: %.3f (1 minus the sum of the weights)" % (keys[0].name, reference_weight))
        for key in keys[1:]:
            slider = mixer.sliders.get(key.name)
            if slider is None:
                column.label(text="%s: a slider once Live Mix is on" % key.name)
            else:
                column.prop(slider, "weight", text=key.name, slider=True)
        if mixer.live and any(k.value != 0.0 for k in keys[1:]):
            draw_message(layout, "Blender adds the keys' own values linearly on top of the mix: set them to 0",
                         'INFO')
        layout.operator(OBJECT_OT_shape_interpolation_bake_mix.bl_idname, icon='SHAPEKEY_DATA')


classes = (ShapeInterpolationMixSlider, ShapeInterpolationMixer, ShapeInterpolationSettings,
           ShapeInterpolationProgress, OBJECT_OT_shape_interpolation_inbetweens,
           OBJECT_OT_shape_interpolation_bake_mix, DATA_PT_shape_interpolation, DATA_PT_shape_interpolation_mixer)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Mesh.shape_interpolation = bpy.props.PointerProperty(type=ShapeInterpolationSettings)
    bpy.types.WindowManager.shape_interpolation_progress = bpy.props.PointerProperty(type=ShapeInterpolationProgress)
    bpy.types.STATUSBAR_HT_header.append(draw_status_bar)
    bpy.app.handlers.frame_change_pre.append(follow_timeline)
    bpy.app.handlers.load_post.append(forget_mixes)


def unregister():
    bpy.app.handlers.load_post.remove(forget_mixes)
    bpy.app.handlers.frame_change_pre.remove(follow_timeline)
    if bpy.app.timers.is_registered(tend_mixes):
        bpy.app.timers.unregister(tend_mixes)
    forget_mixes()
    bpy.types.STATUSBAR_HT_header.remove(draw_status_bar)
    del bpy.types.WindowManager.shape_interpolation_progress
    del bpy.types.Mesh.shape_interpolation
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
