# SPDX-License-Identifier: LGPL-3.0-or-later
# The screenshot doc/figures/blender_panel.png: Blender with the add-on's panel while it makes
# three in-betweens of lion-poses 01 -> 05 (the status bar shows the progress), and a check that
# the interactive (modal, threaded) run of the operator adds them. Needs a display, e.g. Xvfb:
#   xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
#     --python scripts/blender_panel_screenshot.py -- MODULE_DIR DATA_DIR OUT.png
# MODULE_DIR holds the Python module (BUILD_DIR/python), DATA_DIR lion-poses/ (scripts/unpack_data.sh).
import math
import os
import sys

module_dir, data_dir, out = sys.argv[sys.argv.index("--") + 1:]
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir)
sys.path[:0] = [module_dir, os.path.join(root, "blender")]

import bpy
import numpy as np

import shape_interpolation as si
import shape_interpolation_keys as addon

addon.register()
(basis, faces), (pose, _) = (si.read_mesh(os.path.join(data_dir, "lion-poses", n)) for n in ("01.obj", "05.obj"))
for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
mesh = bpy.data.meshes.new("lion")
mesh.from_pydata(basis.tolist(), [], faces.tolist())
obj = bpy.data.objects.new("lion", mesh)
bpy.context.scene.collection.objects.link(obj)
obj.rotation_euler = (math.pi / 2, 0, 0)  # the poses are y-up
obj.shape_key_add(name="Basis")
obj.shape_key_add(name="Pose 05", from_mix=False).data.foreach_set("co", pose.astype(np.float32).ravel())
bpy.context.view_layer.objects.active = obj
obj.select_set(True)
settings = obj.data.shape_interpolation
settings.key_from, settings.key_to, settings.inbetweens = "Basis", "Pose 05", 3

window = bpy.context.window_manager.windows[0]
screen = window.screen
# A wider properties editor: move the edge between the 3D view and the right-hand column.
view3d = next(a for a in screen.areas if a.type == 'VIEW_3D')
with bpy.context.temp_override(window=window, screen=screen):
    bpy.ops.screen.area_move(x=view3d.x + view3d.width, y=view3d.y + view3d.height // 2, delta=-420)
    outliner = next(a for a in screen.areas if a.type == 'OUTLINER')
    bpy.ops.screen.area_move(x=outliner.x + outliner.width // 2, y=outliner.y, delta=150)
for area in screen.areas:
    if area.type == 'PROPERTIES':
        area.spaces[0].context = 'DATA'
properties = next(a for a in screen.areas if a.type == 'PROPERTIES')
state = {"shot": False, "ticks": 0}


def shoot():
    with bpy.context.temp_override(window=window, area=properties):
        bpy.ops.screen.screenshot(filepath=out)


def poll():
    """Started after the operator: screenshot while it runs, then check its result and quit."""
    progress = bpy.context.window_manager.shape_interpolation_progress
    state["ticks"] += 1
    if progress.running and progress.stage == "Coherent path" and not state["shot"]:
        if state.get("redrawn"):
            shoot()
            state["shot"] = True
        else:  # the screenshot on the next tick, once the status bar shows the stage
            for area in screen.areas:
                area.tag_redraw()
            state["redrawn"] = True
    if progress.running or state["ticks"] < 3:
        return 0.1
    names = [k.name for k in obj.data.shape_keys.key_blocks]
    expected = ["Basis", "Pose 05"] + ["Basis > Pose 05 %d/4" % i for i in (1, 2, 3)]
    ok = names == expected and state["shot"]
    print("blender panel: keys", names, "screenshot" if state["shot"] else "no screenshot", "->", out)
    os._exit(0 if ok else 1)


def start():
    window.event_simulate(type='ESC', value='PRESS')  # closes the splash screen
    window.event_simulate(type='ESC', value='RELEASE')
    region = next(r for r in view3d.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=window, area=view3d, region=region):
        bpy.ops.view3d.view_selected()
    with bpy.context.temp_override(window=window, area=properties):
        bpy.ops.object.shape_interpolation_inbetweens('INVOKE_DEFAULT')
    bpy.app.timers.register(poll, first_interval=0.1)


bpy.app.timers.register(start, first_interval=1.0)
