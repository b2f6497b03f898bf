# SPDX-License-Identifier: LGPL-3.0-or-later
# The screenshot doc/figures/blender_panel.png: Blender with the add-on's panel while it makes
# three in-betweens of lion-poses 01 -> 05 (the status bar shows the progress), and a check that
# the interactive (modal, threaded) run of the operator adds them between the two keys. Needs a
# display, e.g. Xvfb:
#   xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
#     --python scripts/blender_panel_screenshot.py -- MODULE_DIR DATA_DIR OUT.png
# MODULE_DIR holds the Python module (BUILD_DIR/python), DATA_DIR lion-poses/ (scripts/unpack_data.sh).
import os
import sys

module_dir, data_dir, out = sys.argv[sys.argv.index("--") + 1:]
here = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [module_dir, os.path.join(here, os.pardir, "blender"), here]

import bpy

import blender_screenshots as screenshots
import shape_interpolation_keys as addon

addon.register()
obj = screenshots.lion_object(data_dir, ["01", "05"])
settings = obj.data.shape_interpolation
settings.key_from, settings.key_to, settings.inbetweens = "Basis", "Pose 05", 3
window = bpy.context.window_manager.windows[0]
view3d, properties = screenshots.data_properties_layout(window)
state = {"shot": False, "ticks": 0}


def poll():
    """Started after the operator: screenshot while it runs, then check its result and quit."""
    progress = bpy.context.window_manager.shape_interpolation_progress
    state["ticks"] += 1
    if progress.running and progress.stage == "Coherent path" and not state["shot"]:
        if state.get("redrawn"):
            screenshots.screenshot(window, properties, out)
            state["shot"] = True
        else:  # the screenshot on the next tick, once the status bar shows the stage
            for area in window.screen.areas:
                area.tag_redraw()
            state["redrawn"] = True
    if progress.running or state["ticks"] < 3:
        return 0.1
    names = [k.name for k in obj.data.shape_keys.key_blocks]
    expected = ["Basis"] + ["Basis > Pose 05 %d/4" % i for i in (1, 2, 3)] + ["Pose 05"]
    ok = names == expected and state["shot"]
    print("blender panel: keys", names, "screenshot" if state["shot"] else "no screenshot", "->", out)
    os._exit(0 if ok else 1)


def start():
    screenshots.frame_selected(view3d)
    with bpy.context.temp_override(window=window, area=properties):
        bpy.ops.object.shape_interpolation_inbetweens('INVOKE_DEFAULT')
    bpy.app.timers.register(poll, first_interval=0.1)


bpy.app.timers.register(start, first_interval=1.0)
