# SPDX-License-Identifier: LGPL-3.0-or-later
# The screenshot doc/figures/blender_mixer.png: the add-on's Nonlinear Mix panel on lion-poses
# 01 (Basis), 05 and 09, after a drag of the slider of Pose 05 from 0 to 0.5 and then of Pose 09
# to 0.3 (DRAG_STEPS steps each, one step a timer tick, so that Blender redraws the window after
# each), the weights keyframed and the frame settled. Prints the median time of a step of the drag
# (the mix's move, Blender's evaluation and the redraw), and that of the same drag of Blender's own
# key values (its linear mix) before. Needs a display, e.g. Xvfb:
#   xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
#     --python scripts/blender_mixer_screenshot.py -- MODULE_DIR DATA_DIR OUT.png
# MODULE_DIR holds the Python module (BUILD_DIR/python), DATA_DIR lion-poses/ (scripts/unpack_data.sh).
import os
import statistics
import sys
import time

module_dir, data_dir, out = sys.argv[sys.argv.index("--") + 1:]
here = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [module_dir, os.path.join(here, os.pardir, "blender"), here]

import bpy

import blender_screenshots as screenshots
import shape_interpolation_keys as addon

DRAG_STEPS = 25
DRAG = (("Pose 05", 0.5), ("Pose 09", 0.3))
SCROLL_PIXELS = 400

addon.register()
obj = screenshots.lion_object(data_dir, ["01", "05", "09"])
mixer = obj.data.shape_interpolation.mixer
window = bpy.context.window_manager.windows[0]
view3d, properties = screenshots.data_properties_layout(window)
fractions = [step / DRAG_STEPS for step in range(1, DRAG_STEPS + 1)]
# The same drags of Blender's own (linear) key values first, for comparison, then of the mixer's weights.
linear_steps = [(obj.data.shape_keys.key_blocks[name], "value", weight * f) for name, weight in DRAG for f in fractions]
state = {"ticks": {"linear": [], "nonlinear": []}}


def drag(kind, steps, then):
    """A timer that makes one step of `steps` ((struct, property, value)) a tick, so that Blender
    redraws after each, then calls `then`."""
    def tick():
        state["ticks"][kind].append(time.perf_counter())
        if len(state["ticks"][kind]) > len(steps):
            then()
            return None
        struct, name, value = steps[len(state["ticks"][kind]) - 1]
        setattr(struct, name, value)
        return 0.001
    return tick


def median_step(kind):
    """The median time between two ticks of a drag, but for the first step (the mixer's first move is a jump)."""
    ticks = state["ticks"][kind]
    return statistics.median(b - a for a, b in zip(ticks[1:], ticks[2:]))


def start_nonlinear_drag():
    for block in obj.data.shape_keys.key_blocks:
        block.value = 0.0
    mixer.live = True  # preprocesses the keys
    steps = [(mixer.sliders[name], "weight", weight * f) for name, weight in DRAG for f in fractions]
    bpy.app.timers.register(drag("nonlinear", steps, keyframe_and_settle), first_interval=0.5)


def keyframe_and_settle():
    for slider in mixer.sliders:
        slider.keyframe_insert("weight", frame=bpy.context.scene.frame_current)
    bpy.app.timers.register(shoot_when_settled, first_interval=0.2)


def shoot_when_settled():
    if bpy.app.timers.is_registered(addon.tend_mixes):
        return 0.2
    region = next(r for r in properties.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=window, area=properties, region=region):
        bpy.ops.view2d.scroll_down(deltax=0, deltay=SCROLL_PIXELS)  # the panel Nonlinear Mix in view
    for area in window.screen.areas:
        area.tag_redraw()
    bpy.app.timers.register(shoot, first_interval=0.3)  # after the redraw
    return None


def shoot():
    screenshots.screenshot(window, properties, out)
    ok = addon.LIVE_KEY_NAME in obj.data.shape_keys.key_blocks and obj.data.name_full not in addon.mix_errors
    linear, nonlinear = median_step("linear"), median_step("nonlinear")
    print("blender mixer: a drag on %d vertices, median step %.1f ms (%.1f a second); Blender's own key values: "
          "%.1f ms (%.1f a second); %s -> %s" % (len(obj.data.vertices), 1000 * nonlinear, 1 / nonlinear,
                                                1000 * linear, 1 / linear, "ok" if ok else "failed", out))
    os._exit(0 if ok else 1)


def start():
    screenshots.frame_selected(view3d)
    bpy.app.timers.register(drag("linear", linear_steps, start_nonlinear_drag), first_interval=0.5)


bpy.app.timers.register(start, first_interval=1.0)
