"""Blender's Lattice modifier against fcdeform's lattices (run by run_lattice_check.sh).

blender -b --factory-startup --python lattice_check.py -- write REST.obj DIR
blender -b --factory-startup --python lattice_check.py -- check REST.obj DIR

`write` puts into DIR a few version-2 descriptions (NAME.json) of one deformer with a
"bspline" or "linear" lattice of several resolutions on a box a little smaller than the rest
mesh's (so some vertices lie outside it), whose points are moved by keyed offsets and by
factor curves (degree-1 "values" curves, so that this script can evaluate them from their
definition). `check` builds, for each NAME.json and each frame fcdeform wrote as
DIR/NAME/REST.{frame}.obj, a Blender lattice object fitted to the box with the same points and
interpolation, moves its points to P'_ijk computed here (rest grid, plus the keyed offsets
blended in time, then the channels applied to each offset point as to a vertex), and compares
the Lattice modifier's result on the rest mesh with fcdeform's OBJ frame. Exits 0 when every
position agrees within float32 rounding of the box (TOLERANCE), 1 otherwise, printing one line
per check.
"""
import json
import math
import os
import random
import sys

import bpy

# Blender computes in float32: a few roundings of coordinates of the box's size.
TOLERANCE = 4e-6
FRAMES = [1, 4, 7, 10]

CASES = [
    # name, interpolation, points, channels, keyed offsets
    ("bspline_337", "bspline", [3, 3, 7], True, True),
    ("bspline_453", "bspline", [4, 5, 3], True, False),
    ("bspline_222", "bspline", [2, 2, 2], False, True),
    ("linear_534", "linear", [5, 3, 4], True, True),
    ("linear_222", "linear", [2, 2, 2], True, False),
]


def obj_positions(path):
    with open(path) as f:
        return [tuple(float(t) for t in line.split()[1:4]) for line in f if line.startswith("v ")]


def box_of(points):
    lo = [min(p[a] for p in points) for a in range(3)]
    hi = [max(p[a] for p in points) for a in range(3)]
    # A box 80% of the mesh's about its centre: some vertices lie outside the lattice.
    c = [(lo[a] + hi[a]) / 2 for a in range(3)]
    h = [0.4 * (hi[a] - lo[a]) for a in range(3)]
    return [c[a] - h[a] for a in range(3)], [c[a] + h[a] for a in range(3)]


def linear_curve(values):
    return {"degree": 1, "values": values}


def channels():
    return [
        {"target": "Rz(w)", "keys": [{"frame": 1, "curve": linear_curve([0, 10, -5])},
                                     {"frame": 10, "curve": linear_curve([0, 50, 20])}]},
        {"target": "Sx(w)", "keys": [{"frame": 1, "curve": linear_curve([1, 1.3])}]},
        {"target": "Ty(u)", "keys": [{"frame": 1, "curve": linear_curve([0, 0])},
                                     {"frame": 10, "curve": linear_curve([-0.2, 0.3, 0.1])}]},
    ]


def write(rest_path, folder):
    lo, hi = box_of(obj_positions(rest_path))
    size = max(hi[a] - lo[a] for a in range(3))
    rng = random.Random(15)
    for name, kind, points, with_channels, with_keys in CASES:
        count = points[0] * points[1] * points[2]
        lattice = {"points": points, "interpolation": kind}
        if with_keys:
            lattice["keys"] = [
                {"frame": f, "offsets": [[rng.uniform(-0.1, 0.1) * size for _ in range(3)]
                                         for _ in range(count)]} for f in (1, 8)]
        description = {"version": 2, "frames": {"start": 1, "end": 10},
                       "domain": {"min": lo, "max": hi}, "pivot": [0.5, 0.5, 0.0],
                       "lattice": lattice, "channels": channels() if with_channels else []}
        with open(os.path.join(folder, name + ".json"), "w") as f:
            json.dump(description, f)


def curve_at(values, s):
    """A degree-1 "values" curve: through values[i] at s = i / (n - 1), its ends held outside."""
    n = len(values)
    x = min(max(s, 0.0), 1.0) * (n - 1)
    i = min(int(math.floor(x)), n - 2)
    t = x - i
    return (1 - t) * values[i] + t * values[i + 1]


def channel_at(channel, s, frame):
    keys = channel["keys"]
    if frame <= keys[0]["frame"] or len(keys) == 1:
        return curve_at(keys[0]["curve"]["values"], s) if frame <= keys[0]["frame"] else \
            curve_at(keys[-1]["curve"]["values"], s)
    if frame >= keys[-1]["frame"]:
        return curve_at(keys[-1]["curve"]["values"], s)
    for a, b in zip(keys, keys[1:]):
        if a["frame"] <= frame <= b["frame"]:
            t = (frame - a["frame"]) / (b["frame"] - a["frame"])
            return (1 - t) * curve_at(a["curve"]["values"], s) + t * curve_at(b["curve"]["values"], s)


def apply_channels(description, q, frame):
    """The paper's combine at local point q: p' = pivot + R(r) (s * (q - pivot)) + t."""
    lo, hi = description["domain"]["min"], description["domain"]["max"]
    ext = [hi[a] - lo[a] for a in range(3)]
    coords = [(q[a] - lo[a]) / ext[a] for a in range(3)]
    pivot = [lo[a] + description["pivot"][a] * ext[a] for a in range(3)]
    t, s, r = [0.0] * 3, [1.0] * 3, [0.0] * 3
    for ch in description["channels"]:
        op, axis, coord = ch["target"][0], "xyz".index(ch["target"][1]), "uvw".index(ch["target"][3])
        value = channel_at(ch, coords[coord], frame)
        if op == "T":
            t[axis] += value
        elif op == "S":
            s[axis] *= value
        else:
            r[axis] += math.radians(value)
    d = [s[a] * (q[a] - pivot[a]) for a in range(3)]
    for axis in range(3):  # x first, then y, then z: R = Rz Ry Rx
        c, n = math.cos(r[axis]), math.sin(r[axis])
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        d[i], d[j] = c * d[i] - n * d[j], n * d[i] + c * d[j]
    return [pivot[a] + d[a] + t[a] for a in range(3)]


def offsets_at(lattice, frame, count):
    keys = lattice.get("keys")
    if not keys:
        return [[0.0] * 3] * count
    if frame <= keys[0]["frame"]:
        return keys[0]["offsets"]
    if frame >= keys[-1]["frame"]:
        return keys[-1]["offsets"]
    for a, b in zip(keys, keys[1:]):
        if a["frame"] <= frame <= b["frame"]:
            t = (frame - a["frame"]) / (b["frame"] - a["frame"])
            return [[(1 - t) * x + t * y for x, y in zip(oa, ob)]
                    for oa, ob in zip(a["offsets"], b["offsets"])]


def evaluated_positions(obj):
    bpy.context.view_layer.update()
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    positions = [tuple(v.co) for v in mesh.vertices]
    evaluated.to_mesh_clear()
    return positions


def check(rest_path, folder):
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()
    bpy.ops.wm.obj_import(filepath=rest_path, forward_axis="Y", up_axis="Z")
    rest = bpy.context.selected_objects[0]
    stem = os.path.splitext(os.path.basename(rest_path))[0]
    failures = 0
    for name, kind, points, _, _ in CASES:
        with open(os.path.join(folder, name + ".json")) as f:
            description = json.load(f)
        lo, hi = description["domain"]["min"], description["domain"]["max"]
        ext = [hi[a] - lo[a] for a in range(3)]
        size = max(ext)
        data = bpy.data.lattices.new(name)
        data.points_u, data.points_v, data.points_w = points
        blender_kind = {"bspline": "KEY_BSPLINE", "linear": "KEY_LINEAR"}[kind]
        data.interpolation_type_u = data.interpolation_type_v = data.interpolation_type_w = \
            blender_kind
        lattice = bpy.data.objects.new(name, data)
        bpy.context.scene.collection.objects.link(lattice)
        # Fit the lattice object to the box. Blender spaces a lattice resized without an object
        # by 1 in its own space (a new one spans [-0.5, 0.5]), so its rest grid is read here.
        co_lo = [min(p.co[a] for p in data.points) for a in range(3)]
        co_hi = [max(p.co[a] for p in data.points) for a in range(3)]
        scale = [ext[a] / (co_hi[a] - co_lo[a]) for a in range(3)]
        lattice.scale = scale
        lattice.location = [lo[a] - scale[a] * co_lo[a] for a in range(3)]
        obj = rest.copy()
        obj.data = rest.data.copy()
        bpy.context.scene.collection.objects.link(obj)
        mod = obj.modifiers.new(name="Lattice", type="LATTICE")
        mod.object = lattice
        count = points[0] * points[1] * points[2]
        for frame in FRAMES:
            offsets = offsets_at(description["lattice"], frame, count)
            index = 0
            for k in range(points[2]):
                for j in range(points[1]):
                    for i in range(points[0]):
                        unit = [i / (points[0] - 1), j / (points[1] - 1), k / (points[2] - 1)]
                        rest_point = [lo[a] + unit[a] * ext[a] for a in range(3)]
                        moved = apply_channels(
                            description, [rest_point[a] + offsets[index][a] for a in range(3)],
                            frame)
                        rest_co = data.points[index].co
                        data.points[index].co_deform = [
                            rest_co[a] + (moved[a] - rest_point[a]) / scale[a] for a in range(3)]
                        index += 1
            actual = evaluated_positions(obj)
            expected = obj_positions(os.path.join(folder, name, f"{stem}.{frame:04d}.obj"))
            worst, where = 0.0, -1
            for n, (a, e) in enumerate(zip(actual, expected)):
                d = max(abs(a[c] - e[c]) for c in range(3))
                if d > worst:
                    worst, where = d, n
            ok = len(actual) == len(expected) and worst <= TOLERANCE * size
            failures += not ok
            print(f"blender_check: lattice {name} frame {frame}: {'ok' if ok else 'FAIL'} "
                  f"(max difference {worst:.3g} of a box of {size:.3g} at vertex {where}, "
                  f"{len(actual)} vertices)")
    return failures


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    if args[0] == "write":
        write(args[1], args[2])
        sys.exit(0)
    sys.exit(1 if check(args[1], args[2]) else 0)


main()
