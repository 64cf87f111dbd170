#!/usr/bin/env python3
"""Turns bench/run.sh's results.txt ("key value" lines) into the Markdown table and ratios of
docs/benchmark.md. Per-frame times of fcdeform runs are marginal: (T(N frames) - T(1 frame)) /
(N - 1), so that reading the mesh, paid once per run, is not counted as per-frame work; the
Blender script times its frame loop only, after the import, which is the same treatment."""
import sys


def load(path):
    r = {}
    for line in open(path):
        k, _, v = line.strip().partition(" ")
        if k:
            try:
                r[k] = float(v)
            except ValueError:
                r[k] = v
    return r


def main():
    r = load(sys.argv[1])
    rows, ratios, notes = [], [], []
    meshes = [m for m in ("30k", "1m") if f"{m}.vertices" in r]

    def marginal(m, a, b, n):
        if n <= 1:
            return r[f"{m}.{b}.wall"], r[f"{m}.{b}.cpu"]
        return ((r[f"{m}.{b}.wall"] - r[f"{m}.{a}.wall"]) / (n - 1),
                (r[f"{m}.{b}.cpu"] - r[f"{m}.{a}.cpu"]) / (n - 1))

    def row(m, frames, fmt, what, threads, spf, cpf, peak):
        v = int(r[f"{m}.vertices"])
        rows.append((m, v, int(frames), fmt, what, threads, spf, cpf, v / spf if spf > 0 else 0,
                     peak))
        return spf

    def ratio(name, value, target, ok, cpu=None):
        ratios.append((name, value, cpu, target, "met" if ok else "missed"))

    for m in meshes:
        n_obj, n_seq = int(r[f"{m}.obj.frames"]), int(r[f"{m}.seq.frames"])
        cpu_of = {}
        obj, obj_cpu = marginal(m, "obj1", "obj", n_obj)
        cpu_of["obj"] = obj_cpu
        row(m, n_obj, "OBJ", "fcdeform", 1, obj, obj_cpu, r[f"{m}.obj.peak"])
        obj2 = None
        if f"{m}.obj.t2.wall" in r:
            obj2, obj2_cpu = marginal(m, "obj1", "obj.t2", n_obj)
            row(m, n_obj, "OBJ", "fcdeform --threads 2", 2, obj2, obj2_cpu, r[f"{m}.obj.t2.peak"])
        cat = r[f"{m}.cat.wall"] / n_obj
        row(m, n_obj, "OBJ bytes", "cat", 1, cat, r[f"{m}.cat.cpu"] / n_obj, r[f"{m}.cat.peak"])
        ddobj = r.get(f"{m}.ddobj.wall")
        if ddobj:
            ddobj /= n_obj
            row(m, n_obj, "OBJ bytes", "dd, 1 MB writes, a file a frame", 1, ddobj,
                r[f"{m}.ddobj.cpu"] / n_obj, r[f"{m}.ddobj.peak"])
        bl_exp = r.get(f"{m}.blender.export.per_frame")
        if bl_exp:
            row(m, r[f"{m}.blender.export.frames"], "OBJ", "Blender 3.4 export", "auto", bl_exp, 0,
                r[f"{m}.blender.export.process.peak"])
        pc2_name = "fcdeform" if r.get("has_pc2") == 1 else "PC2 stand-in (fcd_bench)"
        pc2_threads = 2 if r.get("has_pc2") == 1 and r.get("has_threads") == 1 else 1
        pc2 = {}
        for kind in ("light", "heavy"):
            pc2[kind], cpu = marginal(m, f"pc2.{kind}.1", f"pc2.{kind}.{n_seq}", n_seq)
            cpu_of[f"pc2.{kind}"] = cpu
            row(m, n_seq, "PC2", f"{pc2_name}, {kind}", pc2_threads, pc2[kind], cpu,
                r[f"{m}.pc2.{kind}.{n_seq}.peak"])
        dd = r[f"{m}.dd.wall"] / n_seq
        row(m, n_seq, "PC2 bytes", "dd", 1, dd, r[f"{m}.dd.cpu"] / n_seq, r[f"{m}.dd.peak"])
        ev = {}
        for kind in ("light", "heavy"):
            for t in (1, 2):
                ev[kind, t] = r[f"{m}.eval.{kind}.t{t}.steady"]
                row(m, n_seq, "positions only", f"fcdeform kernel, {kind}", t, ev[kind, t],
                    r[f"{m}.eval.{kind}.t{t}.cpu"], r[f"{m}.eval.{kind}.t{t}.peak"])
        bl_ev = r.get(f"{m}.blender.eval.per_frame")
        if bl_ev:
            row(m, r[f"{m}.blender.eval.frames"], "positions only", "Blender 3.4 depsgraph", "auto",
                bl_ev, 0, r[f"{m}.blender.eval.process.peak"])

        big = m == "1m" or len(meshes) == 1
        if bl_exp:
            x = bl_exp / min(obj, obj2 or obj)
            ratio(f"{m}: Blender OBJ export / fcdeform OBJ", x, ">= 20 (1M)", x >= 20 or not big)
        x = min(obj, obj2 or obj) / cat
        ratio(f"{m}: fcdeform OBJ / cat of its bytes", x, "<= 1.5", x <= 1.5,
              cpu_of["obj"] / (r[f"{m}.cat.cpu"] / n_obj))
        if ddobj:
            x = min(obj, obj2 or obj) / ddobj
            ratio(f"{m}: fcdeform OBJ / dd of its bytes (write(), a file a frame)", x,
                  "(<= 1.5 against cat)", x <= 1.5)
        x = pc2["light"] / dd
        ratio(f"{m}: PC2 / dd of the same bytes", x, "<= 1.5", x <= 1.5,
              cpu_of["pc2.light"] / (r[f"{m}.dd.cpu"] / n_seq))
        if bl_ev:
            x = bl_ev / min(ev["light", 1], ev["light", 2])
            ratio(f"{m}: Blender positions / fcdeform kernel", x, ">= 30", x >= 30)
        x = ev["light", 1] / ev["light", 2]
        ratio(f"{m}: kernel 1 thread / 2 threads", x, ">= 1.8", x >= 1.8)
        if obj2:
            x = obj / obj2
            ratio(f"{m}: OBJ 1 thread / --threads 2", x, ">= 1.8", x >= 1.8)
        x = ev["heavy", 1] / ev["light", 1]
        ratio(f"{m}: heavy / light, kernel per frame after the first", x, "<= 1.2", x <= 1.2,
              r[f"{m}.eval.heavy.t1.cpu"] / r[f"{m}.eval.light.t1.cpu"])
        x = pc2["heavy"] / pc2["light"]
        ratio(f"{m}: heavy / light, PC2 per frame (tables built on the way)", x, "<= 1.2", x <= 1.2,
              cpu_of["pc2.heavy"] / cpu_of["pc2.light"])
        notes.append(f"{m}: heavy description, first pass (builds its "
                     f"{r[f'{m}.eval.heavy.t1.tables']:.0f} key tables): "
                     f"{r[f'{m}.eval.heavy.t1.first']:.3f} s/frame, then "
                     f"{ev['heavy', 1]:.4f}; resident after loading: light "
                     f"{r[f'{m}.eval.light.t1.rss']:.0f} MB, heavy "
                     f"{r[f'{m}.eval.heavy.t1.rss']:.0f} MB (peak while reading the mesh "
                     f"{r[f'{m}.eval.light.t1.peak']:.0f} MB)")
        # Version 2: what a space and each further deformer of a stack add per frame.
        if f"{m}.eval.stack3.t1.steady" in r:
            base = ev["light", 1]
            sp, s2, s3 = (r[f"{m}.eval.{k}.t1.steady"] for k in ("space", "stack2", "stack3"))
            notes.append(f"{m}: version 2, kernel per frame on one thread: light {base:.4f} s, "
                         f"in a tilted space {sp:.4f} s ({sp / base:.2f}x), with a second "
                         f"deformer {s2:.4f} s (+{s2 - base:.4f}), with a third measuring its "
                         f"input {s3:.4f} s (+{s3 - s2:.4f}); later deformers evaluate their "
                         f"curves at every vertex and frame")
        p1, pn = r[f"{m}.pc2.light.1.peak"], r[f"{m}.pc2.light.{n_seq}.peak"]
        ratio(f"{m}: PC2 peak MB, 1 frame -> {n_seq} frames", f"{p1:.0f} -> {pn:.0f}", "< 400",
              pn < 400 and pn <= p1 * 1.05 + 5)

    # Linear fit of the PC2 runs: T = a + b V + c V F.
    pts = []
    for m in meshes:
        v = r[f"{m}.vertices"]
        for n in (1, int(r[f"{m}.seq.frames"])):
            pts.append((v, n, r[f"{m}.pc2.light.{n}.wall"]))
    fit = fitLinear(pts)

    print(f"Load average at start: {r.get('load')} (2 cores). s/frame is wall time; CPU s/frame "
          "counts all threads.\n")
    print("| mesh | vertices | frames | format | program | threads | s/frame | CPU s/frame "
          "| vertex-frames/s | peak MB |")
    print("|---|---:|---:|---|---|---:|---:|---:|---:|---:|")
    for m, v, f, fmt, what, t, spf, cpf, vfs, peak in rows:
        cpu = f"{cpf:.4f}" if cpf else "-"
        print(f"| {m} | {v} | {f} | {fmt} | {what} | {t} | {spf:.4f} | {cpu} | {vfs:.3g} "
              f"| {peak:.0f} |")
    print("\n| ratio | measured (wall) | same in CPU time | target | |\n|---|---:|---:|---|---|")
    for name, value, cpu, target, verdict in ratios:
        val = f"{value:.2f}" if isinstance(value, float) else value
        c = f"{cpu:.2f}" if cpu else "-"
        print(f"| {name} | {val} | {c} | {target} | {verdict} (wall) |")
    for note in notes:
        print(f"\n{note}.")
    if fit:
        a, b, c, worst = fit
        print(f"\nLinear fit of the PC2 runs, T = a + b*V + c*V*F: a = {a:.3f} s, "
              f"b = {b * 1e9:.0f} ns per vertex (reading the mesh), c = {c * 1e9:.1f} ns per "
              f"vertex-frame; largest residual {worst:.1%} of T.")


def fitLinear(pts):
    """Least squares for T = a + b V + c V F (or T = a + c V F with one mesh)."""
    one_mesh = len({p[0] for p in pts}) == 1
    cols = (lambda v, f: [1.0, v * f]) if one_mesh else (lambda v, f: [1.0, v, v * f])
    a = [cols(v, f) for v, f, _ in pts]
    y = [t for _, _, t in pts]
    k = len(a[0])
    if len(pts) < k:
        return None
    # Normal equations, solved by Gaussian elimination.
    ata = [[sum(a[i][p] * a[i][q] for i in range(len(a))) for q in range(k)] for p in range(k)]
    aty = [sum(a[i][p] * y[i] for i in range(len(a))) for p in range(k)]
    for p in range(k):
        piv = ata[p][p]
        for q in range(p + 1, k):
            f = ata[q][p] / piv
            ata[q] = [x - f * z for x, z in zip(ata[q], ata[p])]
            aty[q] -= f * aty[p]
    x = [0.0] * k
    for p in reversed(range(k)):
        x[p] = (aty[p] - sum(ata[p][q] * x[q] for q in range(p + 1, k))) / ata[p][p]
    worst = max(abs(sum(ai * xi for ai, xi in zip(row, x)) - t) / t for row, t in zip(a, y))
    if one_mesh:
        return x[0], 0.0, x[1], worst
    return x[0], x[1], x[2], worst


main()
