# SPDX-License-Identifier: LGPL-3.0-or-later
"""The Blender add-on from a script, with Blender in the background: a nonlinear mix and
in-between shape keys.

    blender -b --factory-startup --python examples/blender/shape_keys.py -- \\
        BASIS KEY [KEY ...] [--mix W [W ...]] [--inbetweens N] [--save OUT.blend]

Reads the poses (OBJ, OFF or PLY files of the same vertices and faces) with the Python module
and makes a mesh whose Basis is BASIS and whose further shape keys are the KEYs. It enables the
add-on for this run (--factory-startup starts with no add-on enabled; addon_utils.enable() turns
it on). With --mix (one weight per KEY), it drags the sliders of the live mixer from 0 to the
weights, one after the other in 20 steps each, prints the time of a step, settles the frame and bakes it as a shape key.
With --inbetweens, it makes N in-between keys between every two neighbouring keys of the path
BASIS, KEY, ... and prints the keys in their list's order. --save writes the scene to a .blend.

The add-on and the module are imported from Blender's add-on directory and Python path: install
them, or run Blender with --python-use-system-env and their directories in PYTHONPATH.
"""
import argparse
import os
import statistics
import sys
import time

import addon_utils
import bpy
import numpy as np

import shape_interpolation as si

DRAG_STEPS = 20


def arguments():
    parser = argparse.ArgumentParser(prog="blender -b --factory-startup --python shape_keys.py --",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("basis")
    parser.add_argument("keys", nargs="+")
    parser.add_argument("--mix", type=float, nargs="+", metavar="W", help="a weight per KEY")
    parser.add_argument("--inbetweens", type=int, metavar="N")
    parser.add_argument("--save", metavar="OUT.blend")
    args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    if args.mix is not None and len(args.mix) != len(args.keys):
        parser.error("--mix needs one weight per KEY (%d), got %d" % (len(args.keys), len(args.mix)))
    return args


def object_with_shape_keys(paths):
    """A mesh object of the poses in `paths`: the first the Basis, each other a shape key named
    after its file."""
    poses = [si.read_mesh(path) for path in paths]
    basis, faces = poses[0]
    mesh = bpy.data.meshes.new("poses")
    mesh.from_pydata(basis.tolist(), [], faces.tolist())
    obj = bpy.data.objects.new("poses", mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.shape_key_add(name="Basis")
    for path, (vertices, _) in zip(paths[1:], poses[1:]):
        key = obj.shape_key_add(name=os.path.splitext(os.path.basename(path))[0], from_mix=False)
        key.data.foreach_set("co", vertices.astype(np.float32).ravel())
    bpy.context.view_layer.objects.active = obj
    return obj


def drag_and_bake(obj, weights):
    """Drags the mixer's sliders to `weights` (one per shape key but the Basis), then settles and
    bakes the mix."""
    mixer = obj.data.shape_interpolation.mixer
    mixer.live = True  # preprocesses the keys (the sliders appear, all at 0)
    if obj.data.name_full in addon.mix_errors:  # what the panel shows
        sys.exit("the mix is refused: " + addon.mix_errors[obj.data.name_full])
    key_names = [slider.name for slider in mixer.sliders]
    times = []
    for name, weight in zip(key_names, weights):  # one slider after the other
        for step in range(1, DRAG_STEPS + 1):
            started = time.perf_counter()
            mixer.sliders[name].weight = weight * step / DRAG_STEPS
            bpy.context.view_layer.update()  # Blender evaluates the mesh, as it does before a redraw
            times.append(time.perf_counter() - started)
    median = statistics.median(times)
    print("slider drag: %d steps of %d vertices, %.1f ms a step (%.0f a second)" %
          (len(times), len(obj.data.vertices), 1000 * median, 1 / median))
    started = time.perf_counter()
    addon.live_mixes[obj.data.name_full].settle(wait=True)  # what a timer does once the sliders rest
    print("settled in %.2f s" % (time.perf_counter() - started))
    bpy.ops.object.shape_interpolation_bake_mix()
    mixer.live = False  # Blender's own mix of the keys shows again


def make_inbetweens(obj, inbetweens, first, last):
    settings = obj.data.shape_interpolation
    settings.key_from, settings.key_to, settings.through_between = first, last, True
    settings.inbetweens = inbetweens
    bpy.ops.object.shape_interpolation_inbetweens()
    print("keys:", ", ".join(block.name for block in obj.data.shape_keys.key_blocks))


args = arguments()
bpy.ops.wm.read_factory_settings(use_empty=True)
addon = addon_utils.enable("shape_interpolation_keys", default_set=True)
if addon is None:
    sys.exit("the add-on shape_interpolation_keys is not installed (see doc/python.md, 'The Blender add-on')")
obj = object_with_shape_keys([args.basis] + args.keys)
key_names = [block.name for block in obj.data.shape_keys.key_blocks]
if args.mix is not None:
    drag_and_bake(obj, args.mix)
if args.inbetweens is not None:
    make_inbetweens(obj, args.inbetweens, key_names[0], key_names[-1])
if args.save:
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.save))
    print("saved", args.save)
