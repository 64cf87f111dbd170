"""Blender reads fcdeform's point caches and glb back (run by run_blender_check.sh).

blender -b --factory-startup --python blender_check.py -- REST.obj CACHE.pc2 CACHE.mdd ANIM.glb \
    OBJ_PATTERN START FPS FRAME [FRAME ...]

Loads REST.obj with Blender's own OBJ importer, puts a Mesh Cache modifier pointed at the PC2
on one copy and at the MDD on another, imports the glb, and at each FRAME compares Blender's
evaluated vertex positions with fcdeform's OBJ output for that frame (OBJ_PATTERN with {frame}
replaced by the 4-digit frame number), which this script parses itself. Exits 0 when every
position agrees within 1e-5, 1 otherwise, printing one line per check.
"""
import sys

import bpy

TOLERANCE = 1e-5


def obj_positions(path):
    with open(path) as f:
        return [tuple(float(t) for t in line.split()[1:4]) for line in f if line.startswith("v ")]


def evaluated_positions(obj, frame):
    bpy.context.scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    positions = [tuple(v.co) for v in mesh.vertices]
    evaluated.to_mesh_clear()
    return positions


def worst_difference(actual, expected):
    if len(actual) != len(expected):
        return float("inf"), f"{len(actual)} vertices, expected {len(expected)}"
    worst, where = 0.0, -1
    for i, (a, e) in enumerate(zip(actual, expected)):
        d = max(abs(a[k] - e[k]) for k in range(3))
        if d > worst:
            worst, where = d, i
    return worst, f"max difference {worst:.3g} at vertex {where}"


def import_rest(path):
    bpy.ops.object.select_all(action="DESELECT")
    # Forward Y, up Z: Blender's own axes, so that vertex coordinates arrive unchanged.
    bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
    return bpy.context.selected_objects[0]


def with_mesh_cache(rest, kind, path, start):
    obj = rest.copy()
    obj.data = rest.data.copy()
    bpy.context.scene.collection.objects.link(obj)
    mod = obj.modifiers.new(name=kind, type="MESH_CACHE")
    mod.cache_format = kind
    mod.filepath = path
    mod.time_mode = "FRAME"
    mod.play_mode = "SCENE"
    mod.frame_start = start  # scene frame START shows the cache's first frame
    mod.forward_axis = "POS_Y"
    mod.up_axis = "POS_Z"
    return obj


def import_glb(path):
    # Debian 12's Blender 3.4 glTF importer still uses np.bool, which its NumPy 1.24 removed.
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
    bpy.ops.object.select_all(action="DESELECT")
    bpy.ops.import_scene.gltf(filepath=path)
    return [o for o in bpy.context.selected_objects if o.type == "MESH"][0]


def main(argv):
    rest_path, pc2, mdd, glb, pattern = argv[:5]
    start, fps = int(argv[5]), int(argv[6])
    frames = [int(a) for a in argv[7:]]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = fps
    rest = import_rest(rest_path)
    objects = {
        "pc2": with_mesh_cache(rest, "PC2", pc2, start),
        "mdd": with_mesh_cache(rest, "MDD", mdd, start),
        "glb": import_glb(glb),
    }
    expected_at = {f: obj_positions(pattern.replace("{frame}", f"{f:04d}")) for f in frames}
    # The frames must differ, or a cache stuck on one frame would pass.
    for a, b in zip(frames, frames[1:]):
        if worst_difference(expected_at[a], expected_at[b])[0] <= 100 * TOLERANCE:
            print(f"blender_check: FAIL: frames {a} and {b} of the OBJ output do not differ")
            return 1
    ok = True
    for frame in frames:
        expected = expected_at[frame]
        for name, obj in objects.items():
            actual = evaluated_positions(obj, frame)
            if name == "glb":  # the importer turns glTF's Y-up into Blender's Z-up
                actual = [(x, z, -y) for (x, y, z) in actual]
            worst, message = worst_difference(actual, expected)
            passed = worst <= TOLERANCE
            ok = ok and passed
            print(f"blender_check: frame {frame} {name}: {'ok' if passed else 'FAIL'}: {message}")
    return 0 if ok else 1


if __name__ == "__main__":
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    code = 1
    try:
        code = main(args)
    except Exception:
        import traceback
        traceback.print_exc()
    finally:
        sys.stdout.flush()
        # Blender's -b --python keeps running after the script; leave with our code.
        import os
        os._exit(code)
