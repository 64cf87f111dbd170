"""Blender plays fcdeform's PC2 of subframes (run by run_blender_check.sh).

blender -b --factory-startup --python blender_subframes.py -- REST.obj CACHE.pc2 OBJ_DIR STEM \
    FRAME [FRAME ...]

Reads the PC2 header here (startFrame, sampleRate), points a Mesh Cache modifier at the cache
with Blender's frame mapping set from those two fields alone (frame_scale = 1 / sampleRate,
frame_start = startFrame / sampleRate, so scene time t shows sample (t - startFrame) /
sampleRate), and at each FRAME (a subframe such as 1.25) sets the scene with
scene.frame_set(int, subframe=fraction) and compares Blender's evaluated positions with
fcdeform's OBJ of that frame, OBJ_DIR/STEM.NNNN.DDD.obj, which this script parses itself.
Exits 0 when every position agrees within 1e-5, 1 otherwise, printing one line per check.
"""
import math
import os
import struct
import sys

import bpy

TOLERANCE = 1e-5


def obj_positions(path):
    with open(path) as f:
        return [tuple(float(t) for t in line.split()[1:4]) for line in f if line.startswith("v ")]


def pc2_header(path):
    with open(path, "rb") as f:
        magic, version, points, start, rate, samples = struct.unpack("<12siiffi", f.read(32))
    assert magic == b"POINTCACHE2\0", magic
    return start, rate, samples


def main(argv):
    rest_path, cache, obj_dir, stem = argv[:4]
    frames = [float(f) for f in argv[4:]]
    start, rate, samples = pc2_header(cache)
    print(f"blender_check: subframes: header startFrame {start} sampleRate {rate} samples {samples}")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=rest_path, forward_axis="Y", up_axis="Z")
    obj = bpy.context.selected_objects[0]
    mod = obj.modifiers.new(name="pc2", type="MESH_CACHE")
    mod.cache_format = "PC2"
    mod.filepath = cache
    mod.time_mode = "FRAME"
    mod.play_mode = "SCENE"
    mod.interpolation = "LINEAR"
    mod.frame_scale = 1.0 / rate
    mod.frame_start = start / rate
    mod.forward_axis = "POS_Y"
    mod.up_axis = "POS_Z"
    ok = True
    for frame in frames:
        whole = math.floor(frame)
        bpy.context.scene.frame_set(int(whole), subframe=frame - whole)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        actual = [tuple(v.co) for v in mesh.vertices]
        evaluated.to_mesh_clear()
        expected = obj_positions(os.path.join(obj_dir, f"{stem}.{frame:08.3f}.obj"))
        if len(actual) != len(expected):
            print(f"blender_check: subframes: frame {frame}: FAIL: {len(actual)} vertices, "
                  f"expected {len(expected)}")
            ok = False
            continue
        worst = max(abs(a[k] - e[k]) for a, e in zip(actual, expected) for k in range(3))
        passed = worst <= TOLERANCE
        ok = ok and passed
        print(f"blender_check: subframes: frame {frame}: {'ok' if passed else 'FAIL'}: "
              f"max difference {worst:.3g}")
    return 0 if ok else 1


if __name__ == "__main__":
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    sys.exit(main(argv))
