"""Blender's Simple Deform modifier with an origin object against fcdeform's description version 2
(run by run_simple_deform_check.sh).

  blender -b --factory-startup --python simple_deform_check.py -- blender OUT MESH.obj [MESH.obj ...]
      Builds one object per case (Twist, Taper and Bend about X, Y and Z, each with its own
      moved and rotated origin empty, without and with limits, the angle or factor keyframed;
      a few lock cases; stacks of two Simple Deforms with different origins, the first static
      or animated), evaluates every
      frame and writes, per case, OUT/CASE.f32 (Blender's evaluated positions, float32,
      frames x vertices x 3), OUT/CASE.json (the version-2 description that should reproduce
      them, made by the generator functions below) and OUT/cases.json (the list of cases).
  python3 simple_deform_check.py reference OUT
      Evaluates every description with the numpy implementation of the version-2 formulas
      below (written from the format's specification, not from fcdeform) and compares it with
      Blender's positions: this checks the mapping independently of fcdeform.
  python3 simple_deform_check.py compare OUT FCD_DIR
      Compares fcdeform's OBJ frames (FCD_DIR/CASE/<stem>.<frame:04>.obj) with Blender's.

Every comparison passes when each vertex at each frame is within TOLERANCE times the size
(largest bounding-box extent) of the rest mesh of Blender's position, and prints the worst
vertex of each case. Exit 0 when all pass, 1 otherwise.

Blender's numbers (learnt from its MOD_simpledeform.cc; the mesh object sits at identity, the
origin is an unscaled empty with location o and XYZ Euler rotation, R = Rz Ry Rx):
  * a vertex p is taken into the origin's space, q = R^T (p - o), deformed there and taken back;
  * the limit axis is the deform axis for Twist and Taper; for Bend it is Z for deform axes X
    and Y and X for deform axis Z;
  * lower/upper are the extremes of the modifier's *input* vertices along the limit axis in the
    origin's space; the limits [l0, l1] (l0 clamped to [0, 1] and to <= l1) become
    a0 = lower + (upper - lower) l0, a1 = lower + (upper - lower) l1, and the factor
    k = angle (or taper factor) / max(FLT_EPSILON, a1 - a0);
  * the limit-axis coordinate z is clamped to [a0, a1] (the cut d = z - clamp(z) is added back
    at the end, along the deformed direction for Bend); locked axes other than the deform axis
    are set to 0 before the deformation and their coordinate added back unchanged after it;
  * Twist about Z: rotate (x, y) by theta = k clamp(z), right-handed about +Z; deform axes X
    and Y cycle the axes (X: (y, z, x), Y: (z, x, y)), so each is a right-handed rotation
    about its own axis;
  * Taper about Z: x, y scaled by 1 + k clamp(z); X scales y and z, Y scales z and x;
  * Bend Z: theta = k clamp(x), (x, y) -> (-(y - 1/k) sin theta, y cos theta + (1 - cos theta)/k),
    plus the cut along (cos theta, sin theta): the spine (x, 0) follows the arc whose tangent is
    e_x turned by theta about +Z and the cross-section offset y is turned with it, which is the
    version-2 bend Bz(u) with theta(x) = k clamp(x); Bend Y is By(w) with theta = k clamp(z);
    Bend X turns e_z to (0, sin theta, cos theta), which is e_z turned by -theta about +X: it is
    Bx(w) with theta = -k clamp(z).
"""
import json
import math
import os
import struct
import sys

import numpy as np

TOLERANCE = 2e-6  # times the rest mesh's size: float32 rounding of Blender's arithmetic
FRAMES = (1, 5)  # evaluated frames, inclusive
AXES = "xyz"
COORDS = "uvw"


# --------------------------------------------------------------------------------------------
# Rotations, as the version-2 format defines them.

def axis_rotation(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def axis_rotations(axis, angles):
    """axis_rotation for each of the angles, as an (n, 3, 3) array."""
    c, s = np.cos(angles), np.sin(angles)
    m = np.zeros((len(angles), 3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]  # the plane turned, right-handed
    m[:, axis, axis] = 1
    m[:, i, i], m[:, i, j], m[:, j, i], m[:, j, j] = c, -s, s, c
    return m


def euler_matrix(angles, order="xyz"):
    """The rotation that applies the axes in `order` (so "xyz" is Rz Ry Rx)."""
    m = np.eye(3)
    for letter in order:
        a = AXES.index(letter)
        m = axis_rotation(a, angles[a]) @ m
    return m


def to_local(points, space):
    """Rows q = R^T (p - origin) for rows p."""
    r = euler_matrix(space["rotation"], space.get("rotation_order", "xyz"))
    return (np.asarray(points, dtype=np.float64) - np.array(space["origin"])) @ r


# --------------------------------------------------------------------------------------------
# The generator: Blender's Simple Deform parameters -> one version-2 deformer.
#
# A case's modifier is a dict: method TWIST|TAPER|BEND, axis X|Y|Z, keys [[frame, angle or
# factor], ...] (Blender's float32 keyframe values, linear interpolation), limits [l0, l1]
# (float32), lock [x, y, z], origin {"location": [...], "rotation": [...]} (float32, radians,
# XYZ Euler). `box` is the bounding box (lo, hi) of the modifier's input in the origin's space:
# for the first modifier the rest mesh's, which is the deformer's default domain; for a later
# one its input's, which is what "domain": "input" uses.
#
# Derivation. All angles are radians ("angle_unit": "radians"; `in_degrees` converts some cases'
# descriptions to degrees), the space is the origin's ("origin" = location, "rotation" = the
# Euler angles, "rotation_order" = Blender's rotation mode in lower case: both name the axes in
# the order they are applied, so XYZ is Rz Ry Rx in both). Along the
# limit axis a normalised coordinate s = (z - lo)/(hi - lo), so the origin (z = 0) sits at
# s0 = -lo/(hi - lo), and the limits' absolute values a0, a1 at s = l0, l1 exactly. Blender's
# theta = A clamp(z, a0, a1)/(a1 - a0) with z = (s - s0)(hi - lo) and a1 - a0 = (l1 - l0)(hi - lo)
# is theta(s) = A (clamp(s, l0, l1) - s0)/(l1 - l0): a degree-1 `points` curve through
# (l0, A (l0 - s0)/(l1 - l0)) and (l1, A (l1 - s0)/(l1 - l0)), held outside, which is how a
# points curve behaves beyond its ends. Blender keys A linearly in time and theta is linear in
# A, so one key per Blender keyframe, blended linearly, is exact. The pivot is the origin's
# normalised position on all three axes (rotation, scaling and the bend's cross-section are
# about the origin's axis). Taper's scale is 1 + the same expression with the factor.

def _normalised_origin(box):
    lo, hi = box
    return [float(-l / (h - l)) if h != l else 0.0 for l, h in zip(lo, hi)]


def _limits(mod):
    l0, l1 = mod["limits"]
    l0 = min(max(l0, 0.0), 1.0)
    return min(l0, l1), l1


class NotExpressible(Exception):
    pass


def _curve(mod, axis, domain, measured, value):
    """Keys of the degree-1 curve theta(s) (or what `value` makes of it) along `axis`, and the
    limits' normalised positions of each key. With `measured` None the domain is the box Blender
    measures, one key per keyframe; otherwise measured[frame] = (box, amount) at each frame, and
    the limits are placed in the fixed domain's coordinates, a key per frame."""
    l0, l1 = _limits(mod)
    if l1 <= l0:
        raise NotExpressible("empty limits: Blender divides by FLT_EPSILON")
    s0 = _normalised_origin(domain)[axis]
    if measured is None:
        entries = [(frame, amount, l0, l1) for frame, amount in mod["keys"]]
    else:
        lo_d, hi_d = domain[0][axis], domain[1][axis]
        entries = []
        for frame, (box, amount) in sorted(measured.items()):
            lo, hi = box[0][axis], box[1][axis]
            a0, a1 = lo + (hi - lo) * l0, lo + (hi - lo) * l1
            entries.append((frame, amount, (a0 - lo_d) / (hi_d - lo_d), (a1 - lo_d) / (hi_d - lo_d)))
    keys = []
    for frame, amount, n0, n1 in entries:
        k = amount / (n1 - n0)
        keys.append({"frame": frame, "curve": {"degree": 1, "points": [
            [n0, value(k * (n0 - s0))], [n1, value(k * (n1 - s0))]]}})
    return keys, [(n0, n1) for _, _, n0, n1 in entries]


def _space(mod):
    return {"origin": list(mod["origin"]["location"]), "rotation": list(mod["origin"]["rotation"]),
            "rotation_order": mod["origin"].get("order", "XYZ").lower()}


def twist_deformer(mod, domain, measured=None):
    a = "XYZ".index(mod["axis"])
    if any(mod["lock"][i] for i in range(3) if i != a):
        # Twist with a locked axis keeps that coordinate unturned while the other one turns
        # (x' = x - y sin theta, y' = y cos theta for Z with X locked): no rotation, scale or
        # translation of the format makes that.
        raise NotExpressible("twist with a locked axis is not a rotation")
    keys, _ = _curve(mod, a, domain, measured, lambda t: t)
    return {"space": _space(mod), "angle_unit": "radians", "pivot": _normalised_origin(domain),
            "channels": [{"target": f"R{AXES[a]}({COORDS[a]})", "keys": keys}]}


def taper_deformer(mod, domain, measured=None):
    a = "XYZ".index(mod["axis"])
    # The two axes other than the deform axis scale by 1 + k clamp(z); a locked one keeps its
    # coordinate (Blender zeroes it before the scale and adds it back), so it has no channel.
    keys, _ = _curve(mod, a, domain, measured, lambda t: 1.0 + t)
    channels = [{"target": f"S{AXES[b]}({COORDS[a]})", "keys": keys}
                for b in range(3) if b != a and not mod["lock"][b]]
    return {"space": _space(mod), "angle_unit": "radians", "pivot": _normalised_origin(domain),
            "channels": channels}


def _amount_at(mod, frame):
    """Blender's linearly interpolated angle or factor at `frame` (held beyond the keys)."""
    frames = [f for f, _ in mod["keys"]]
    return float(np.interp(frame, frames, [v for _, v in mod["keys"]]))


def bend_deformer(mod, domain, measured=None):
    # Blender's bend ignores the lock axes. bend_axis: where the spine curves to.
    target, limit_axis, bend_axis, sign = {"X": ("Bx(w)", 2, 1, -1.0), "Y": ("By(w)", 2, 0, 1.0),
                                           "Z": ("Bz(u)", 0, 1, 1.0)}[mod["axis"]]
    pivot = _normalised_origin(domain)
    keys, limits = _curve(mod, limit_axis, domain, measured, lambda t: sign * t)
    d = {"space": _space(mod), "angle_unit": "radians", "pivot": pivot,
         "channels": [{"target": target, "keys": keys}]}
    if all(n0 <= pivot[limit_axis] <= n1 for n0, n1 in limits):
        return d
    # The origin lies outside the limits. Blender's spine is the arc through the origin (angle
    # 0 there), continued analytically to the nearer limit n and straight beyond it; the
    # format's spine starts at the pivot and follows the curve's angle, held at theta(n) up to
    # n. With the pivot's spine coordinate at n both turn every cross-section alike and the
    # spines differ by a constant: Blender's arc point at n, (sin theta_n / k along the limit
    # axis, (1 - cos theta_n) / k along the bend's direction) with k = A / (a1 - a0) and
    # theta_n = k z_n, minus the pivot (z_n on the limit axis). A translation deformer adds it;
    # it is not linear in A, hence a key per frame (exact at the frames only).
    if measured is not None or len({lim for lim in limits}) != 1:
        raise NotExpressible("bend with its origin outside limits that move")
    n0, n1 = limits[0]
    n = n0 if pivot[limit_axis] < n0 else n1
    pivot[limit_axis] = n
    lo, hi = domain[0][limit_axis], domain[1][limit_axis]
    z_n = lo + (hi - lo) * n
    extent = (hi - lo) * (n1 - n0)
    offsets = {b: [] for b in (limit_axis, bend_axis)}
    for frame in range(FRAMES[0], FRAMES[1] + 1):
        k = _amount_at(mod, frame) / extent
        theta = k * z_n
        along = math.sin(theta) / k if k != 0 else z_n
        across = (1 - math.cos(theta)) / k if k != 0 else 0.0
        for b, value in ((limit_axis, along - z_n), (bend_axis, across)):
            offsets[b].append({"frame": frame, "curve": {"degree": 1, "values": [value, value]}})
    d["_then"] = {"name": f"bend {mod['axis']} spine offset", "space": _space(mod),
                  "angle_unit": "radians",  # of the space's rotation
                  "channels": [{"target": f"T{AXES[b]}(u)", "keys": keys_b}
                               for b, keys_b in offsets.items()]}
    return d


GENERATORS = {"TWIST": twist_deformer, "TAPER": taper_deformer, "BEND": bend_deformer}


def in_degrees(d):
    """The same deformer with "angle_unit": "degrees": its space's rotation and its R and B
    channels' values converted."""
    d = json.loads(json.dumps(d))
    if d.get("angle_unit") != "radians":
        return d
    d["angle_unit"] = "degrees"
    d["space"]["rotation"] = [math.degrees(a) for a in d["space"]["rotation"]]
    for ch in d["channels"]:
        if ch["target"][0] in "RB":
            for key in ch["keys"]:
                key["curve"]["points"] = [[x, math.degrees(f)] for x, f in key["curve"]["points"]]
    return d


def description(case, rest, measured):
    """The version-2 description of a case. measured[i][frame] = (box, amount): modifier i's
    input box in its origin's space and its angle or factor, as Blender evaluated them.

    A later modifier whose earlier ones are static has the same input box at every frame: it
    gets "domain": "input", which is what Blender measures, pivot and limits from that box, and
    a key per keyframe. When an earlier one is animated the input box moves; the pivot, in
    normalised coordinates, could not follow the origin in it, so the deformer gets a fixed
    explicit domain (the rest mesh's box in its space) instead, with the limits as Blender
    measured them at each frame placed in it: a key per frame, exact at those frames only."""
    deformers = []
    for i, mod in enumerate(case["modifiers"]):
        q = to_local(rest, _space(mod))
        rest_box = (q.min(axis=0), q.max(axis=0))
        d = {"name": f"{mod['method'].lower()} {mod['axis']}"}
        generate = GENERATORS[mod["method"]]
        if i == 0:
            d.update(generate(mod, rest_box))
            if case.get("first_input"):
                d["domain"] = "input"  # the rest mesh itself: the same box as the default
        elif all(len(m["keys"]) == 1 for m in case["modifiers"][:i]):
            lo, hi = measured[i][FRAMES[0]][0]
            d.update(generate(mod, (np.array(lo), np.array(hi))))
            d["domain"] = "input"  # Blender measures a later modifier on its input
        else:
            d.update(generate(mod, rest_box, {f: ((np.array(b[0]), np.array(b[1])), amount)
                                              for f, (b, amount) in measured[i].items()}))
            d["domain"] = {"min": rest_box[0].tolist(), "max": rest_box[1].tolist()}
        then = d.pop("_then", None)
        deformers.append(in_degrees(d) if case.get("degrees") else d)
        if then:
            deformers.append(in_degrees(then) if case.get("degrees") else then)
    return {"version": 2, "name": case["name"],
            "frames": {"start": FRAMES[0], "end": FRAMES[1]}, "deformers": deformers}


# --------------------------------------------------------------------------------------------
# The independent reference: the version-2 formulas, in numpy, for what the generator emits.

def curve_value(curve, s):
    if curve.get("degree", 3) != 1 or "weights" in curve or "knots" in curve:
        raise ValueError("the reference evaluates degree-1 curves only")
    if "points" in curve:
        xs = [p[0] for p in curve["points"]]
        fs = [p[1] for p in curve["points"]]
    else:
        fs = curve["values"]
        xs = list(np.linspace(0.0, 1.0, len(fs)))
    return np.interp(s, xs, fs)  # held beyond the ends


def channel_value(channel, s, frame):
    if "time_curve" in channel or channel.get("interpolation", "linear") != "linear":
        raise ValueError("the reference blends keys linearly, without a time curve")
    keys = channel["keys"]
    frames = [k["frame"] for k in keys]
    amplitude = channel.get("amplitude", 1.0)
    if frame <= frames[0]:
        return amplitude * curve_value(keys[0]["curve"], s)
    if frame >= frames[-1]:
        return amplitude * curve_value(keys[-1]["curve"], s)
    j = max(i for i, f in enumerate(frames) if f <= frame)
    t1, t2 = frames[j], frames[j + 1]
    f1, f2 = curve_value(keys[j]["curve"], s), curve_value(keys[j + 1]["curve"], s)
    return amplitude * ((t2 - frame) * f1 + (frame - t1) * f2) / (t2 - t1)


def _bend_spine(theta_keys_curve_xs, thetas_at, s, sc):
    """L-free spine integral I(s) = int_{sc}^{s} (cos theta, sin theta) dsigma for a piecewise
    linear theta (breakpoints xs with values th, held outside), per vertex."""
    xs, th = theta_keys_curve_xs, thetas_at
    # Breakpoints: the curve's abscissas; integrate from sc to s over the pieces.
    def primitive(x):
        # int_{-inf-ish}^{x}: done relative to xs[0], with the held part before it.
        x = np.asarray(x, dtype=np.float64)
        total_c = np.zeros_like(x)
        total_s = np.zeros_like(x)
        # before xs[0]: theta = th[0]
        seg = np.minimum(x, xs[0]) - xs[0]
        total_c += seg * math.cos(th[0])
        total_s += seg * math.sin(th[0])
        for i in range(len(xs) - 1):
            a, b = xs[i], xs[i + 1]
            e = np.clip(x, a, b)
            slope = (th[i + 1] - th[i]) / (b - a)
            t0 = th[i]
            t1 = th[i] + slope * (e - a)
            if abs(slope) < 1e-12:
                total_c += (e - a) * math.cos(t0)
                total_s += (e - a) * math.sin(t0)
            else:
                # sin t1 - sin t0 = 2 cos((t0+t1)/2) sin((t1-t0)/2), stable for small steps
                half = (t1 - t0) / 2
                mid = (t0 + t1) / 2
                total_c += 2 * np.cos(mid) * np.sin(half) / slope
                total_s += 2 * np.sin(mid) * np.sin(half) / slope
        seg = np.maximum(x, xs[-1]) - xs[-1]
        total_c += seg * math.cos(th[-1])
        total_s += seg * math.sin(th[-1])
        return total_c, total_s
    c1, s1 = primitive(s)
    c0, s0 = primitive(np.array(sc))
    return c1 - c0, s1 - s0


def reference_deformer(d, rest, points, frame):
    space = d.get("space", {})
    if "up" in d:
        raise ValueError("the reference does not read `up`")
    unit = d.get("angle_unit", "degrees")
    to_rad = (lambda x: x) if unit == "radians" else np.radians
    space = {"origin": space.get("origin", [0, 0, 0]),
             "rotation": [to_rad(a) for a in space.get("rotation", [0, 0, 0])],
             "rotation_order": space.get("rotation_order", "xyz")}
    r = euler_matrix(space["rotation"], space["rotation_order"])
    q = to_local(points, space)
    domain = d.get("domain")
    if domain is None:
        ql = to_local(rest, space)
        lo, hi = ql.min(axis=0), ql.max(axis=0)
    elif domain == "input":
        lo, hi = q.min(axis=0), q.max(axis=0)
    else:
        lo, hi = np.array(domain["min"], float), np.array(domain["max"], float)
    ext = hi - lo
    uvw = np.where(ext != 0, (q - lo) / np.where(ext != 0, ext, 1), 0.0)
    pivot = np.array(d.get("pivot", [0.5, 0.5, 0.5]), float)
    c = lo + pivot * ext
    n = len(q)
    t, s, rot, mask = np.zeros((n, 3)), np.ones((n, 3)), np.zeros((n, 3)), np.ones(n)
    bends = []
    for ch in d["channels"]:
        op, a, coord = ch["target"][0], AXES.index(ch["target"][1]), COORDS.index(ch["target"][3])
        if op == "M":
            mask *= channel_value(ch, uvw[:, COORDS.index(ch["target"][2])], frame)
            continue
        value = channel_value(ch, uvw[:, coord], frame)
        if op == "T":
            t[:, a] += value
        elif op == "S":
            s[:, a] *= value
        elif op == "R":
            rot[:, a] += to_rad(value)
        elif op == "B":
            bends.append((ch, a, coord))
    if bends:
        if len(bends) > 1 or len(d["channels"]) - sum(1 for ch in d["channels"]
                                                     if ch["target"][0] == "M") > 1:
            raise ValueError("the reference bends with one B channel and nothing else")
        ch, a, coord = bends[0]
        # theta as a piecewise linear function of s: sample the keys' common abscissas.
        xs = sorted({p[0] for k in ch["keys"] for p in k["curve"]["points"]})
        th = [to_rad(float(channel_value(ch, np.array([x]), frame)[0])) for x in xs]
        theta = np.array([to_rad(v) for v in channel_value(ch, uvw[:, coord], frame)])
        e_c = np.eye(3)[coord]
        e_a = np.eye(3)[a]
        e_n = np.cross(e_a, e_c)  # R_a(theta) e_c = cos theta e_c + sin theta e_n
        ic, is_ = _bend_spine(xs, th, uvw[:, coord], pivot[coord])
        length = ext[coord]
        spine = c + length * (np.outer(ic, e_c) + np.outer(is_, e_n))
        off = q - c
        off = off - np.outer(off @ e_c, e_c)
        qd = spine + np.einsum("nij,nj->ni", axis_rotations(a, theta), off)
    else:
        m = np.broadcast_to(np.eye(3), (n, 3, 3))
        for letter in d.get("rotation_order", "xyz"):
            m = axis_rotations(AXES.index(letter), rot[:, AXES.index(letter)]) @ m
        qd = c + np.einsum("nij,nj->ni", m, s * (q - c)) + t
    qd = q + mask[:, None] * (qd - q)
    return space["origin"] + qd @ r.T


def reference(desc, rest, frame):
    deformers = desc["deformers"] if "deformers" in desc else [desc]
    p = np.asarray(rest, dtype=np.float64)
    for d in deformers:
        p = reference_deformer(d, rest, p, frame)
    return p


# --------------------------------------------------------------------------------------------
# The cases.

def cases(size, centre):
    """The case list for a mesh with bounding-box centre `centre` and largest extent `size`."""
    out = []
    rotations = [(0.35, -0.6, 0.9), (-0.7, 0.25, -0.45), (1.1, 0.5, 0.3)]
    shifts = [(0.12, -0.08, 0.1), (-0.1, 0.15, -0.06), (0.07, 0.05, -0.13)]
    keys = {"TWIST": [[1, 0.4], [3, 2.2], [5, -1.3]], "BEND": [[1, 0.5], [3, 2.6], [5, -1.7]],
            "TAPER": [[1, 0.3], [3, 1.4], [5, -0.6]]}
    for method in ("TWIST", "TAPER", "BEND"):
        for ai, axis in enumerate("XYZ"):
            for limits in ((0.0, 1.0), (0.2, 0.8)):
                i = len(out)
                shift = np.array(shifts[(ai + i) % 3]) * size
                if method != "BEND" and limits == (0.0, 1.0):
                    shift = shift * 5  # origin well off the mesh's centre, even outside it
                elif method == "BEND":
                    shift = shift * 0.5  # the bend's origin must lie within its limits
                out.append({
                    "name": f"{method.lower()}_{axis.lower()}"
                            f"{'_limits' if limits != (0.0, 1.0) else ''}",
                    "bend": method == "BEND",
                    "modifiers": [{
                        "method": method, "axis": axis, "keys": keys[method], "limits": limits,
                        "lock": [False, False, False],
                        "origin": {"location": list(centre + shift),
                                   "rotation": list(rotations[(ai + i) % 3])}}]})
    # Bend with its origin outside the limits (below them, and above them).
    for axis, limits, j in (("Z", (0.75, 0.97), 0), ("X", (0.05, 0.35), 1), ("Y", (0.7, 1.0), 2)):
        out.append({"name": f"bend_{axis.lower()}_origin_outside_limits", "bend": True,
                    "modifiers": [{
                        "method": "BEND", "axis": axis, "keys": keys["BEND"], "limits": limits,
                        "lock": [False, False, False],
                        "origin": {"location": list(centre + np.array(shifts[j]) * size * 0.3),
                                   "rotation": list(rotations[j])}}]})
    # Taper with a locked axis (the locked coordinate is not scaled).
    for axis, lock in (("Z", [True, False, False]), ("X", [False, True, True])):
        out.append({"name": f"taper_{axis.lower()}_lock_{''.join(a for a, l in zip('xyz', lock) if l)}",
                    "bend": False, "modifiers": [{
                        "method": "TAPER", "axis": axis, "keys": keys["TAPER"], "limits": (0.1, 0.9),
                        "lock": lock, "origin": {"location": list(centre + np.array(shifts[0]) * size),
                                                 "rotation": list(rotations[1])}}]})
    # Stacks: a static first modifier (so the second's input box is the same at every frame),
    # then an animated one with another origin, measured on its input ("domain": "input").
    stacks = [("stack_taper_twist", ("TAPER", "Y", [[1, 0.8]], (0.0, 1.0)),
               ("TWIST", "Z", keys["TWIST"], (0.2, 0.8)), False),
              ("stack_twist_bend", ("TWIST", "X", [[1, 1.9]], (0.1, 0.9)),
               ("BEND", "Z", keys["BEND"], (0.2, 0.8)), True)]
    # An animated first modifier: the second's input box moves from frame to frame.
    stacks += [("stack_animated_twist_taper", ("TWIST", "Z", keys["TWIST"], (0.0, 1.0)),
                ("TAPER", "X", keys["TAPER"], (0.1, 0.7)), False),
               ("stack_animated_taper_bend", ("TAPER", "Z", keys["TAPER"], (0.0, 1.0)),
                ("BEND", "Y", keys["BEND"], (0.15, 0.85)), True)]
    for name, first, second, bend in stacks:
        mods = []
        for j, (method, axis, k, limits) in enumerate((first, second)):
            mods.append({"method": method, "axis": axis, "keys": k, "limits": limits,
                         "lock": [False, False, False],
                         "origin": {"location": list(centre + np.array(shifts[j + 1]) * size),
                                    "rotation": list(rotations[j])}})
        out.append({"name": name, "bend": bend, "modifiers": mods})
    # Every Euler order of the origins in turn; limits cases and animated stacks in degrees;
    # the static taper-twist stack's first deformer on "domain": "input" (its rest mesh).
    orders = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
    count = 0
    for case in out:
        for mod in case["modifiers"]:
            mod["origin"]["order"] = orders[count % len(orders)]
            count += 1
        case["degrees"] = "_limits" in case["name"] or "animated" in case["name"]
        case["first_input"] = case["name"] == "stack_taper_twist"
    return out


# --------------------------------------------------------------------------------------------
# Blender side.

def blender_main(out_dir, meshes):
    import bpy
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FRAMES
    listing = []
    objects = []
    for mesh_path in meshes:
        stem = os.path.splitext(os.path.basename(mesh_path))[0]
        bpy.ops.object.select_all(action="DESELECT")
        # Forward Y, up Z: Blender's own axes, so that vertex coordinates arrive unchanged.
        bpy.ops.wm.obj_import(filepath=mesh_path, forward_axis="Y", up_axis="Z")
        rest_obj = bpy.context.selected_objects[0]
        n = len(rest_obj.data.vertices)
        co = np.empty(n * 3, dtype=np.float32)
        rest_obj.data.vertices.foreach_get("co", co)
        rest = co.reshape(n, 3).astype(np.float64)
        lo, hi = rest.min(axis=0), rest.max(axis=0)
        size = float((hi - lo).max())
        for case in cases(size, (lo + hi) / 2):
            name = f"{stem}_{case['name']}"
            obj = rest_obj.copy()
            obj.name = name
            scene.collection.objects.link(obj)
            for j, mod in enumerate(case["modifiers"]):
                empty = bpy.data.objects.new(f"{name}_origin{j}", None)
                scene.collection.objects.link(empty)
                empty.rotation_mode = mod["origin"].get("order", "XYZ")
                empty.location = mod["origin"]["location"]
                empty.rotation_euler = mod["origin"]["rotation"]
                m = obj.modifiers.new(f"deform{j}", "SIMPLE_DEFORM")
                m.deform_method = mod["method"]
                m.deform_axis = mod["axis"]
                m.origin = empty
                m.limits = mod["limits"]
                m.lock_x, m.lock_y, m.lock_z = mod["lock"]
                prop = "factor" if mod["method"] == "TAPER" else "angle"
                for frame, value in mod["keys"]:
                    setattr(m, prop, value)
                    m.keyframe_insert(prop, frame=frame)
                # What Blender holds: float32 values, in the description as they are.
                mod["origin"] = {"location": [float(x) for x in empty.location],
                                 "rotation": [float(x) for x in empty.rotation_euler],
                                 "order": empty.rotation_mode}
                mod["limits"] = [float(x) for x in m.limits]
            for fc in obj.animation_data.action.fcurves:
                for kp in fc.keyframe_points:
                    kp.interpolation = "LINEAR"
                j = int(fc.data_path.split('"')[1][len("deform"):])
                case["modifiers"][j]["keys"] = [[int(round(kp.co[0])), float(kp.co[1])]
                                                for kp in fc.keyframe_points]
            objects.append((obj, case, rest, stem, name, mesh_path, size))
    bpy.context.view_layer.update()

    def evaluated(obj):
        ob_eval = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        buf = np.empty(len(ob_eval.data.vertices) * 3, dtype=np.float32)
        ob_eval.data.vertices.foreach_get("co", buf)
        return buf.reshape(-1, 3)

    # Each modifier's input box in its origin's space (the later ones switched off) and its
    # angle or factor, as Blender evaluates them at each frame.
    measured = {}
    for frame in range(FRAMES[0], FRAMES[1] + 1):
        scene.frame_set(frame)
        for obj, case, rest, stem, name, mesh_path, size in objects:
            per_mod = measured.setdefault(name, [{} for _ in case["modifiers"]])
            if len(case["modifiers"]) == 1:
                continue
            for j, mod in enumerate(case["modifiers"]):
                if j == 0:
                    continue  # the first modifier's box is the rest mesh's
                for k, m in enumerate(obj.modifiers):
                    m.show_viewport = k < j
                bpy.context.view_layer.update()
                q = to_local(evaluated(obj).astype(np.float64), _space(mod))
                ob_eval = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
                m = ob_eval.modifiers[j]
                amount = float(m.factor if mod["method"] == "TAPER" else m.angle)
                per_mod[j][frame] = ((q.min(axis=0).tolist(), q.max(axis=0).tolist()), amount)
            for m in obj.modifiers:
                m.show_viewport = True
            bpy.context.view_layer.update()
    positions = {name: [] for _, _, _, _, name, _, _ in objects}
    for frame in range(FRAMES[0], FRAMES[1] + 1):
        scene.frame_set(frame)
        for obj, _, _, _, name, _, _ in objects:
            positions[name].append(evaluated(obj).copy())
    for obj, case, rest, stem, name, mesh_path, size in objects:
        entry = {"name": name, "mesh": mesh_path, "stem": stem, "bend": case["bend"],
                 "size": size, "frames": list(FRAMES), "vertices": len(rest),
                 "modifiers": case["modifiers"]}
        try:
            desc = description(case, rest, measured[name])
            with open(os.path.join(out_dir, name + ".json"), "w") as f:
                json.dump(desc, f, indent=1)
        except NotExpressible as e:
            entry["not_expressible"] = str(e)
        np.stack(positions[name]).astype("<f4").tofile(os.path.join(out_dir, name + ".f32"))
        with open(os.path.join(out_dir, name + ".rest.f32"), "wb") as f:
            rest.astype("<f4").tofile(f)
        listing.append(entry)
    with open(os.path.join(out_dir, "cases.json"), "w") as f:
        json.dump(listing, f, indent=1)
    print(f"simple_deform_check: wrote {len(listing)} cases to {out_dir}")
    return 0


# --------------------------------------------------------------------------------------------
# Comparisons.

def blender_positions(out_dir, entry):
    a = np.fromfile(os.path.join(out_dir, entry["name"] + ".f32"), dtype="<f4")
    return a.reshape(-1, entry["vertices"], 3).astype(np.float64)


def report(label, entry, frames, got_of, blender):
    """got_of(frame) -> positions; prints the worst vertex; True when within tolerance."""
    tolerance = TOLERANCE * entry["size"]
    worst = (-1.0, 0, 0, None, None)
    for fi, frame in enumerate(frames):
        got = got_of(frame)
        if got.shape != blender[fi].shape:
            print(f"{label}: {entry['name']}: FAIL: frame {frame}: {got.shape[0]} vertices, "
                  f"Blender has {blender[fi].shape[0]}")
            return False
        d = np.abs(got - blender[fi]).max(axis=1)
        i = int(d.argmax())
        if d[i] > worst[0]:
            worst = (float(d[i]), frame, i, got[i], blender[fi][i])
    err, frame, i, g, b = worst
    ok = err <= tolerance
    tag = " [bend]" if entry["bend"] else ""
    print(f"{label}: {entry['name']}{tag}: {'ok' if ok else 'FAIL'}: worst {err:.3g} "
          f"({err / entry['size']:.3g} x size) at frame {frame} vertex {i}: "
          f"got {np.array2string(g, precision=9)}, Blender {np.array2string(b, precision=9)} "
          f"(tolerance {tolerance:.3g})")
    return ok


def load_cases(out_dir):
    with open(os.path.join(out_dir, "cases.json")) as f:
        return json.load(f)


def check_expressible(label, entry):
    if "not_expressible" in entry:
        print(f"{label}: {entry['name']}: FAIL: no version-2 description: "
              f"{entry['not_expressible']}")
        return False
    return True


def reference_main(out_dir):
    ok = True
    for entry in load_cases(out_dir):
        if not check_expressible("reference", entry):
            ok = False
            continue
        with open(os.path.join(out_dir, entry["name"] + ".json")) as f:
            desc = json.load(f)
        rest = np.fromfile(os.path.join(out_dir, entry["name"] + ".rest.f32"),
                           dtype="<f4").reshape(-1, 3).astype(np.float64)
        frames = range(entry["frames"][0], entry["frames"][1] + 1)
        ok = report("reference", entry, frames, lambda f: reference(desc, rest, f),
                    blender_positions(out_dir, entry)) and ok
    print(f"reference: {'all cases agree' if ok else 'FAILED'}")
    return 0 if ok else 1


def obj_positions(path):
    with open(path) as f:
        return np.array([[float(t) for t in line.split()[1:4]] for line in f
                         if line.startswith("v ")])


def compare_main(out_dir, fcd_dir, only=None):
    ok = True
    for entry in load_cases(out_dir):
        if only and entry["name"] not in only:
            continue
        if not check_expressible("fcdeform", entry):
            ok = False
            continue
        case_dir = os.path.join(fcd_dir, entry["name"])
        if not os.path.isdir(case_dir):
            print(f"fcdeform: {entry['name']}: FAIL: fcdeform wrote nothing (see its message above)")
            ok = False
            continue
        frames = range(entry["frames"][0], entry["frames"][1] + 1)
        got = lambda f: obj_positions(os.path.join(case_dir, f"{entry['stem']}.{f:04d}.obj"))
        try:
            ok = report("fcdeform", entry, frames, got, blender_positions(out_dir, entry)) and ok
        except OSError as e:
            print(f"fcdeform: {entry['name']}: FAIL: {e}")
            ok = False
    print(f"fcdeform: {'all cases agree with Blender' if ok else 'FAILED'}")
    return 0 if ok else 1


def main(argv):
    if argv and argv[0] == "blender":
        return blender_main(argv[1], argv[2:])
    if argv and argv[0] == "reference":
        return reference_main(argv[1])
    if argv and argv[0] == "compare":
        return compare_main(argv[1], argv[2], argv[3:])
    print(__doc__)
    return 2


if __name__ == "__main__":
    if "--" in sys.argv:  # inside Blender
        args = sys.argv[sys.argv.index("--") + 1:]
        code = 1
        try:
            code = main(args)
        except Exception:
            import traceback
            traceback.print_exc()
        finally:
            sys.stdout.flush()
            os._exit(code)  # Blender's -b --python keeps running after the script
    sys.exit(main(sys.argv[1:]))
