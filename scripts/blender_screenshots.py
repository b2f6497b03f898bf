# SPDX-License-Identifier: LGPL-3.0-or-later
"""What the add-on's screenshot scripts share (scripts/blender_panel_screenshot.py,
scripts/blender_mixer_screenshot.py): the lion's poses as shape keys, a wider properties editor
showing the Object Data tab, and a screenshot of the window. Imported by them inside Blender,
with the module's and the add-on's directories on sys.path."""
import math
import os

import bpy
import numpy as np

import shape_interpolation as si


def lion_object(data_dir, names):
    """The object 'lion' whose Basis is lion-poses/names[0] and whose further shape keys,
    'Pose NN', are the other poses; active and selected, alone in the scene."""
    poses = [si.read_mesh(os.path.join(data_dir, "lion-poses", name + ".obj")) for name in names]
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    basis, faces = poses[0]
    mesh = bpy.data.meshes.new("lion")
    mesh.from_pydata(basis.tolist(), [], faces.tolist())
    obj = bpy.data.objects.new("lion", mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.rotation_euler = (math.pi / 2, 0, 0)  # the poses are y-up
    obj.shape_key_add(name="Basis")
    for name, (vertices, _) in zip(names[1:], poses[1:]):
        key = obj.shape_key_add(name="Pose " + name, from_mix=False)
        key.data.foreach_set("co", vertices.astype(np.float32).ravel())
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    return obj


def data_properties_layout(window):
    """Widens the properties editor (moves the edge between the 3D view and the right-hand
    column), shows its Object Data tab and no splash screen; the 3D view and the properties
    editor."""
    screen = window.screen
    view3d = next(a for a in screen.areas if a.type == 'VIEW_3D')
    with bpy.context.temp_override(window=window, screen=screen):
        bpy.ops.screen.area_move(x=view3d.x + view3d.width, y=view3d.y + view3d.height // 2, delta=-420)
        outliner = next(a for a in screen.areas if a.type == 'OUTLINER')
        bpy.ops.screen.area_move(x=outliner.x + outliner.width // 2, y=outliner.y, delta=150)
    for area in screen.areas:
        if area.type == 'PROPERTIES':
            area.spaces[0].context = 'DATA'
    bpy.context.preferences.view.show_splash = False  # no splash screen after the script
    return view3d, next(a for a in screen.areas if a.type == 'PROPERTIES')


def frame_selected(view3d):
    """Frames the selected object in the 3D view."""
    region = next(r for r in view3d.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(area=view3d, region=region):
        bpy.ops.view3d.view_selected()


def screenshot(window, area, out):
    """The whole window into `out` (PNG)."""
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.screen.screenshot(filepath=out)
