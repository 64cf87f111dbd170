# The Blender side of the benchmark (bench/run.sh): the same taper-then-twist animation as
# fcd_bench's "light" description, done the way a Blender user would, headless.
#
#   env PATH=/usr/bin:/bin blender -b --factory-startup --python bench/blender_deform.py -- \
#       --mesh MESH.obj --mode export|eval --first 1 --last 48 --step 1 --out DIR --result R.json
#
# The mesh is imported without axis conversion; two Simple Deform modifiers, taper then twist
# about Z, measure z from an empty at the bottom of the bounding box and turn and scale about
# the object's origin, as the description does: scale 1 + a * w and angle a * 180 degrees * w,
# with w the normalised height and a going linearly from 0 at frame 1 to 1 at frame 48.
# "export" writes one OBJ per frame with Blender's OBJ exporter (UVs and normals, as fcdeform
# writes them); "eval" only evaluates the deformed positions (depsgraph -> foreach_get).
# Times exclude Blender's start-up and the import; the result goes to --result as JSON.
import argparse
import json
import math
import os
import sys
import time

import bpy
import numpy as np


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("--mesh", required=True)
    p.add_argument("--mode", choices=["export", "eval"], required=True)
    p.add_argument("--first", type=int, default=1)
    p.add_argument("--last", type=int, default=48)
    p.add_argument("--step", type=int, default=1)
    p.add_argument("--out", default=".")
    p.add_argument("--result", required=True)
    return p.parse_args(argv)


def setup(mesh_path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    t0 = time.perf_counter()
    bpy.ops.wm.obj_import(filepath=mesh_path, forward_axis="Y", up_axis="Z")
    import_s = time.perf_counter() - t0
    ob = bpy.context.selected_objects[0]
    # Blender's fastest equivalent: the importer turns the file's normals into custom split
    # normals, which make every evaluated frame about 30x slower; smooth shading without them
    # exports per-vertex normals recomputed from the deformed faces, as fcdeform's are written.
    with bpy.context.temp_override(object=ob, active_object=ob):
        bpy.ops.mesh.customdata_custom_splitnormals_clear()
    ob.data.use_auto_smooth = False
    ob.data.polygons.foreach_set("use_smooth", np.ones(len(ob.data.polygons), dtype=bool))
    n = len(ob.data.vertices)
    co = np.empty(n * 3, dtype=np.float64)
    ob.data.vertices.foreach_get("co", co)
    zmin = float(co[2::3].min())

    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 48
    origin = bpy.data.objects.new("deform_origin", None)
    scene.collection.objects.link(origin)
    origin.location = (0.0, 0.0, zmin)

    taper = ob.modifiers.new("taper", "SIMPLE_DEFORM")
    taper.deform_method, taper.deform_axis, taper.origin = "TAPER", "Z", origin
    twist = ob.modifiers.new("twist", "SIMPLE_DEFORM")
    twist.deform_method, twist.deform_axis, twist.origin = "TWIST", "Z", origin
    # Blender divides both by the extent along the axis: taper scale = 1 + factor * z / extent,
    # twist angle = angle * z / extent, z measured from the origin empty.
    for frame, a in ((1, 0.0), (48, 1.0)):
        taper.factor = a
        taper.keyframe_insert("factor", frame=frame)
        twist.angle = a * math.pi
        twist.keyframe_insert("angle", frame=frame)
    for fc in ob.animation_data.action.fcurves:
        for kp in fc.keyframe_points:
            kp.interpolation = "LINEAR"
    return ob, n, import_s


def main():
    a = parse_args()
    ob, n, import_s = setup(a.mesh)
    scene = bpy.context.scene
    frames = list(range(a.first, a.last + 1, a.step))
    written = 0
    checksum = 0.0
    t0 = time.perf_counter()
    if a.mode == "export":
        for f in frames:
            scene.frame_set(f)
            path = os.path.join(a.out, "blender.%04d.obj" % f)
            bpy.ops.wm.obj_export(filepath=path, export_selected_objects=False,
                                  apply_modifiers=True, export_uv=True, export_normals=True,
                                  export_materials=False, forward_axis="Y", up_axis="Z")
            written += os.path.getsize(path)
    else:
        buf = np.empty(n * 3, dtype=np.float32)
        for f in frames:
            scene.frame_set(f)
            ob_eval = ob.evaluated_get(bpy.context.evaluated_depsgraph_get())
            ob_eval.data.vertices.foreach_get("co", buf)
            checksum += float(buf[-3])
    loop_s = time.perf_counter() - t0
    result = {"vertices": n, "frames": len(frames), "import_s": import_s, "loop_s": loop_s,
              "per_frame_s": loop_s / len(frames), "bytes": written, "checksum": checksum}
    with open(a.result, "w") as out:
        json.dump(result, out)
    print("blender_deform:", json.dumps(result))


main()
