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


def shape_interpolation_module():
    """The Python module, or an error that says how to install it."""
    try:
        import shape_interpolation
    except ImportError as error:
        raise RuntimeError("the Python module shape_interpolation is not installed (cmake --install build "
                           "--component python puts it into the system's Python site directory): %s" % error)
    return shape_interpolation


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


def chosen_keys(mesh, settings):
    """The key blocks to interpolate, in path order."""
    blocks = mesh.shape_keys.key_blocks
    if len(blocks) < 2:
        raise ValueError("the mesh needs at least two shape keys (Basis and one more)")
    if settings.mode == "ALL":
        return list(blocks)
    names = (settings.key_from or blocks[0].name, settings.key_to or blocks[1].name)
    for name in names:
        if name not in blocks:
            raise ValueError("there is no shape key '%s': pick two keys" % name)
    if names[0] == names[1]:
        raise ValueError("pick two different shape keys")
    first, last = blocks.find(names[0]), blocks.find(names[1])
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


def inbetween_name(first, last, number, count):
    """'first > last number/count', the keys' names shortened (with '...') so that the whole
    name fits in MAX_NAME_BYTES and keeps its number."""
    suffix = " %d/%d" % (number, count)
    stem = "%s > %s" % (first, last)
    budget = MAX_NAME_BYTES - len(suffix.encode())
    if len(stem.encode()) > budget:
        stem = stem.encode()[:budget - 3].decode("utf-8", "ignore") + "..."
    return stem + suffix


def add_inbetween_keys(obj, keys, frames, inbetweens):
    """Adds the in-betweens as shape keys after the last key, named after their neighbours."""
    new_keys = []
    for index, frame in enumerate(frames):
        j, i = divmod(index, inbetweens)
        name = inbetween_name(keys[j].name, keys[j + 1].name, i + 1, inbetweens + 1)
        block = obj.shape_key_add(name=name, from_mix=False)
        block.data.foreach_set("co", frame.astype(np.float32).ravel())
        block.value = 0.0
        new_keys.append(block)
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


def gather_input(obj, settings):
    """The chosen keys, their positions and the mesh's triangles, read on the main thread."""
    if obj is None or obj.type != 'MESH':
        raise ValueError("the active object is not a mesh")
    if obj.mode == 'EDIT':
        raise ValueError("the mesh is in Edit Mode: switch to Object Mode to add shape keys")
    shape_interpolation_module()  # says how to install it if it is missing
    mesh = obj.data
    if mesh.shape_keys is None:
        raise ValueError("the mesh has no shape keys")
    if not mesh.shape_keys.use_relative:
        raise ValueError("the shape keys are absolute (Relative is off): Blender blends them by Evaluation Time, "
                         "not by their values; turn Relative on in the Shape Keys panel to make in-betweens")
    if len(mesh.polygons) == 0:
        raise ValueError("the mesh has %d vertices but no faces: in-betweens interpolate the edge lengths and "
                         "the angles between faces of a surface" % len(mesh.vertices))
    keys = chosen_keys(mesh, settings)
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


classes = (ShapeInterpolationSettings, ShapeInterpolationProgress, OBJECT_OT_shape_interpolation_inbetweens,
           DATA_PT_shape_interpolation)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Mesh.shape_interpolation = bpy.props.PointerProperty(type=ShapeInterpolationSettings)
    bpy.types.WindowManager.shape_interpolation_progress = bpy.props.PointerProperty(type=ShapeInterpolationProgress)
    bpy.types.STATUSBAR_HT_header.append(draw_status_bar)


def unregister():
    bpy.types.STATUSBAR_HT_header.remove(draw_status_bar)
    del bpy.types.WindowManager.shape_interpolation_progress
    del bpy.types.Mesh.shape_interpolation
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
