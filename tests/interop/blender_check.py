"""Blender reads fcdeform's point caches and glb back (run by run_blender_check.sh).

blender -b --factory-startup --python blender_check.py -- REST.obj CACHE.pc2 CACHE.mdd ANIM.glb \
    OBJ_PATTERN START FPS FRAME [FRAME ...]
blender -b --factory-startup --python blender_check.py -- attributes REST.obj ANIM.glb \
    OBJ_PATTERN FPS FRAME [FRAME ...]

Loads REST.obj with Blender's own OBJ importer, puts a Mesh Cache modifier pointed at the PC2
on one copy and at the MDD on another, imports the glb, and at each FRAME compares Blender's
evaluated vertex positions with fcdeform's OBJ output for that frame (OBJ_PATTERN with {frame}
replaced by the 4-digit frame number), which this script parses itself. Exits 0 when every
position agrees within 1e-5, 1 otherwise, printing one line per check.

The `attributes` form checks a glb made from a mesh with texture coordinates and normals: the
imported mesh has one vertex per distinct (position, uv, normal) corner (worked out here from
the OBJ files), its UV map matches the OBJ's texture coordinates within float32, and its split
normals match: at the rest pose (shape keys off) the rest mesh's normals (Blender keeps custom
normals as 16-bit angles, hence 2e-3), at each FRAME fcdeform's OBJ normals for that frame
(Blender's shape keys carry no normals; it re-derives them from the deformed faces with the
custom normals on top, hence the looser NORMAL_FRAME_TOLERANCE). The glb's morph target
normals, which Blender does not import, are read from the file here and checked against the
OBJ normals of each FRAME.
"""
import sys

import bpy

TOLERANCE = 1e-5
UV_TOLERANCE = 1e-6
NORMAL_REST_TOLERANCE = 2e-3
# Blender turns the rest normals into custom normals relative to its own per-corner spaces and,
# when a shape key plays, turns those spaces with the deformed faces, not by the deformation's
# cofactor as fcdeform does: fuze under taper_twist drifts by up to 0.25 (about 14 degrees) at
# frame 48, 0.03 on average.
NORMAL_FRAME_TOLERANCE = 0.3
# The glb's own morph target normals, read here from the file: rest + target k is frame k's
# unit normal (fcdeform's OBJ prints 6 digits).
TARGET_NORMAL_TOLERANCE = 2e-6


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


def obj_corners(path):
    """The OBJ's triangle corners (faces fanned around their first corner, as the glb's), each
    as (v, vt, vn) 0-based indices, with its positions, texture coordinates and normals."""
    v, vt, vn, corners = [], [], [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                v.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "vt":
                vt.append(tuple(float(x) for x in t[1:3]))
            elif t[0] == "vn":
                vn.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "f":
                face = []
                for tok in t[1:]:
                    parts = (tok.split("/") + ["", ""])[:3]
                    face.append(tuple(int(p) - 1 if p else -1 for p in parts))
                for k in range(1, len(face) - 1):
                    corners += [face[0], face[k], face[k + 1]]
    return v, vt, vn, corners


def gltf_vertex_count(positions, corners):
    """glTF vertices the writer makes: one per position (its first corner's pair), plus one per
    further distinct (uv, normal) pair at a position; Blender drops the ones no face uses."""
    first, extra = {}, set()
    for c in corners:
        pair = c[1:]
        if first.setdefault(c[0], pair) != pair:
            extra.add(c)
    return len(first) + len(extra)


def unit(n):
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def loop_attributes(obj, frame):
    """Per loop: the vertex position, uv and split normal of the evaluated mesh, in glTF axes;
    frame None for the rest pose (the shape key animation off)."""
    keys = obj.data.shape_keys
    if frame is None:
        action = keys.animation_data.action
        keys.animation_data.action = None
        for block in keys.key_blocks[1:]:
            block.value = 0.0
        bpy.context.view_layer.update()
    else:
        bpy.context.scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    mesh.calc_normals_split()
    uv = mesh.uv_layers[0].data if len(mesh.uv_layers) == 1 else None
    to_gltf = lambda a: (a[0], a[2], -a[1])
    out = {
        "vertices": len(mesh.vertices),
        "uv_layers": len(mesh.uv_layers),
        "positions": [to_gltf(mesh.vertices[l.vertex_index].co) for l in mesh.loops],
        "normals": [to_gltf(l.normal) for l in mesh.loops],
        "uvs": [tuple(uv[i].uv) for i in range(len(mesh.loops))] if uv else [],
    }
    evaluated.to_mesh_clear()
    if frame is None:
        keys.animation_data.action = action
    return out


def max_error(actual, expected):
    worst, where, total = 0.0, -1, 0.0
    for i, (a, e) in enumerate(zip(actual, expected)):
        d = max(abs(a[k] - e[k]) for k in range(len(e)))
        total += d
        if d > worst:
            worst, where = d, i
    return worst, where, total / max(1, len(expected))


def check(label, actual, expected, tolerance):
    if len(actual) != len(expected):
        print(f"blender_check: {label}: FAIL: {len(actual)} loops, expected {len(expected)}")
        return False
    worst, where, mean = max_error(actual, expected)
    passed = worst <= tolerance
    print(f"blender_check: {label}: {'ok' if passed else 'FAIL'}: max difference {worst:.3g} "
          f"at loop {where}, mean {mean:.3g} (tolerance {tolerance:g})")
    return passed


def read_glb(path):
    """The glb's JSON and a reader of its float and uint32 accessors (parsed here, not by a
    glTF library: the check does not trust the library fcdeform writes with)."""
    import json
    import struct
    with open(path, "rb") as f:
        data = f.read()
    json_length = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + json_length])
    binary = data[20 + json_length + 8:]
    sizes = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}

    def accessor(index):
        a = gltf["accessors"][index]
        view = gltf["bufferViews"][a["bufferView"]]
        n = a["count"] * sizes[a["type"]]
        code = "I" if a["componentType"] == 5125 else "f"
        values = struct.unpack_from(f"<{n}{code}", binary,
                                    view.get("byteOffset", 0) + a.get("byteOffset", 0))
        k = sizes[a["type"]]
        return [values[i:i + k] for i in range(0, n, k)] if k > 1 else list(values)

    return gltf, accessor


def check_target_normals(glb, pattern, frames):
    gltf, accessor = read_glb(glb)
    mesh = gltf["meshes"][0]
    prim = mesh["primitives"][0]
    names = mesh["extras"]["targetNames"]
    indices = accessor(prim["indices"])
    rest = accessor(prim["attributes"]["NORMAL"])
    ok = True
    for frame in frames:
        v, vt, vn, corners = obj_corners(pattern.replace("{frame}", f"{frame:04d}"))
        delta = accessor(prim["targets"][names.index(f"frame {frame}")]["NORMAL"])
        actual = [tuple(rest[g][k] + delta[g][k] for k in range(3)) for g in indices]
        ok = check(f"frame {frame} glb morph target normals (from the file)", actual,
                   [unit(vn[c[2]]) for c in corners], TARGET_NORMAL_TOLERANCE) and ok
        lengths = [sum(x * x for x in n) ** 0.5 for n in actual]
        ok = check(f"frame {frame} glb morph target normals' length", [(x,) for x in lengths],
                   [(1.0,) for _ in lengths], 1e-6) and ok
    return ok


def main_attributes(argv):
    rest_path, glb, pattern = argv[:3]
    fps = int(argv[3])
    frames = [int(a) for a in argv[4:]]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = fps
    obj = import_glb(glb)
    ok = True
    for frame in [None] + frames:
        path = rest_path if frame is None else pattern.replace("{frame}", f"{frame:04d}")
        v, vt, vn, corners = obj_corners(path)
        label = "rest" if frame is None else f"frame {frame}"
        got = loop_attributes(obj, frame)
        want_vertices = gltf_vertex_count(v, corners)
        counted = got["vertices"] == want_vertices and got["uv_layers"] == 1
        print(f"blender_check: {label} glb attributes: {'ok' if counted else 'FAIL'}: "
              f"{got['vertices']} vertices (expected {want_vertices}), "
              f"{got['uv_layers']} UV map(s), {len(got['uvs'])} UVs for {len(corners)} corners")
        ok = ok and counted
        ok = check(f"{label} glb positions", got["positions"], [v[c[0]] for c in corners],
                   TOLERANCE) and ok
        ok = check(f"{label} glb uvs", got["uvs"], [vt[c[1]] for c in corners], UV_TOLERANCE) and ok
        tolerance = NORMAL_REST_TOLERANCE if frame is None else NORMAL_FRAME_TOLERANCE
        ok = check(f"{label} glb normals", got["normals"], [unit(vn[c[2]]) for c in corners],
                   tolerance) and ok
    ok = check_target_normals(glb, pattern, frames) and ok
    return 0 if ok else 1


def main(argv):
    if argv and argv[0] == "attributes":
        return main_attributes(argv[1:])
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
