#!/usr/bin/env python3
"""Turns bench/run.sh's results.txt into the tables of docs/benchmark.md.

results.txt holds "key value" lines; a measured key carries its round, "575k.pc2.light.48#2.wall".
Every figure is computed within one round, from runs made side by side, and then summarised
over the rounds by its minimum and its median: a target is met only when both meet it.
Per-frame times of fcdeform runs are marginal, (T(N frames) - T(1 frame)) / (N - 1), so that
reading the mesh, paid once per run, is not counted as work per frame; the Blender script
times its frame loop only, after the import, which is the same treatment."""
import statistics
import sys


def load(path):
    scalars, rounds = {}, {}
    for line in open(path):
        k, _, v = line.strip().partition(" ")
        if not k:
            continue
        try:
            v = float(v)
        except ValueError:
            pass
        if "#" in k:
            base, _, rest = k.partition("#")
            rnd, _, field = rest.partition(".")
            rounds.setdefault(f"{base}.{field}", {})[int(rnd)] = v
        else:
            scalars[k] = v
    return scalars, rounds


S, RD = load(sys.argv[1])
ROUNDS = sorted({n for per in RD.values() for n in per})


def per_round(fn):
    """fn(round) for every round where all the figures it needs exist."""
    out = []
    for n in ROUNDS:
        try:
            out.append(fn(lambda key: RD[key][n]))
        except (KeyError, ZeroDivisionError):
            pass
    return out


def has(key):
    return key in RD


def summary(values):
    return (min(values), statistics.median(values)) if values else None


rows, targets, notes = [], [], []


def marginal(m, one, many, n, field="wall"):
    """Per-frame figure of the runs |one| (1 frame) and |many| (n frames), a list over rounds."""
    return per_round(lambda g: (g(f"{m}.{many}.{field}") - g(f"{m}.{one}.{field}")) / (n - 1))


def row(m, frames, fmt, what, threads, spf, cpf, peak):
    if not spf:
        return
    v = int(S[f"{m}.vertices"])
    lo, med = summary(spf)
    cpu = summary(cpf)[1] if cpf else None
    rows.append((m, v, int(frames), fmt, what, threads, lo, med, cpu, v / med if med > 0 else 0,
                 max(peak) if peak else None))


def target(number, name, values, op, limit, unit=""):
    """A target: |values| over the rounds, met when both their minimum and median are |op| |limit|."""
    if not values:
        return
    lo, med = summary(values)
    ok = all((x <= limit) if op == "<=" else (x >= limit) for x in (lo, med))
    targets.append((number, name, lo, med, f"{op} {limit:g}{unit}", "met" if ok else "missed"))


def peaks(key):
    return list(RD.get(key, {}).values())


def main():
    meshes = [m for m in ("30k", "575k", "1m", "10m") if f"{m}.vertices" in S]
    for m in meshes:
        n_obj = int(S.get(f"{m}.obj.frames", 0))
        n_seq = int(S[f"{m}.seq.frames"])
        mb = S[f"{m}.obj.size"] / 1e6
        read = per_round(lambda g: mb / g(f"{m}.info.obj.wall"))
        big = m in ("575k", "1m")
        if big or m == "10m":
            target(1, f"{m}: OBJ read and checked ({mb:.0f} MB), MB/s", read, ">=", 200)
        if has(f"{m}.info.ply.wall"):
            pmb = S[f"{m}.ply.size"] / 1e6
            ply = per_round(lambda g: pmb / g(f"{m}.info.ply.wall"))
            if big:
                target(1, f"{m}: binary PLY read and checked ({pmb:.0f} MB), MB/s", ply, ">=", 1000)

        if has(f"{m}.obj.wall"):
            obj = marginal(m, "obj1", "obj", n_obj)
            row(m, n_obj, "OBJ", "fcdeform", 1, obj, marginal(m, "obj1", "obj", n_obj, "cpu"),
                peaks(f"{m}.obj.peak"))
            obj2 = marginal(m, "obj1.t2", "obj.t2", n_obj)
            row(m, n_obj, "OBJ", "fcdeform --threads 2", 2, obj2,
                marginal(m, "obj1.t2", "obj.t2", n_obj, "cpu"), peaks(f"{m}.obj.t2.peak"))
            row(m, n_obj, "OBJ bytes", "cat", 1, per_round(lambda g: g(f"{m}.cat.wall") / n_obj),
                per_round(lambda g: g(f"{m}.cat.cpu") / n_obj), peaks(f"{m}.cat.peak"))
            row(m, n_obj, "OBJ bytes", "dd, 1 MB writes, a file a frame", 1,
                per_round(lambda g: g(f"{m}.ddobj.wall") / n_obj),
                per_round(lambda g: g(f"{m}.ddobj.cpu") / n_obj), peaks(f"{m}.ddobj.peak"))
            if m == "575k":
                job = per_round(lambda g: g(f"{m}.obj.t2.wall"))
                target(2, f"{m}: a {n_obj}-frame OBJ chunk, whole job, --threads 2, s", job, "<=",
                       0.5)
                steady = lambda g: (g(f"{m}.obj.t2.wall") - g(f"{m}.obj1.t2.wall")) / (n_obj - 1)
                setup = per_round(lambda g: (g(f"{m}.obj1.t2.wall") - g(f"{m}.info.obj.wall") -
                                             steady(g)) / steady(g))
                target(2, f"{m}: set-up before the first frame, in steady frames", setup, "<=", 2)
                if has(f"{m}.blender.export.process.wall"):
                    target(2, f"{m}: Blender's whole job / fcdeform's (same {n_obj} frames)",
                           per_round(lambda g: g(f"{m}.blender.export.process.wall") /
                                     g(f"{m}.obj.t2.wall")), ">=", 40)
        bl_exp = per_round(lambda g: g(f"{m}.blender.export.per_frame"))
        if bl_exp:
            row(m, RD[f"{m}.blender.export.frames"][ROUNDS[0]], "OBJ", "Blender 3.4 export",
                "auto", bl_exp, None, peaks(f"{m}.blender.export.process.peak"))

        pc2 = {}
        for kind in ("light", "heavy", "heavy_unique"):
            if has(f"{m}.pc2.{kind}.{n_seq}.wall"):
                pc2[kind] = marginal(m, f"pc2.{kind}.1", f"pc2.{kind}.{n_seq}", n_seq)
                row(m, n_seq, "PC2", f"fcdeform, {kind}", 2, pc2[kind],
                    marginal(m, f"pc2.{kind}.1", f"pc2.{kind}.{n_seq}", n_seq, "cpu"),
                    peaks(f"{m}.pc2.{kind}.{n_seq}.peak"))
        if has(f"{m}.pc2sync.light.{n_seq}.wall"):
            row(m, n_seq, "PC2", f"fcdeform, light, {S.get('sync_option')}", 2,
                marginal(m, "pc2sync.light.1", f"pc2sync.light.{n_seq}", n_seq),
                marginal(m, "pc2sync.light.1", f"pc2sync.light.{n_seq}", n_seq, "cpu"),
                peaks(f"{m}.pc2sync.light.{n_seq}.peak"))
        if has(f"{m}.mdd.light.{n_seq}.wall"):
            row(m, n_seq, "MDD", "fcdeform, light", 2,
                marginal(m, "mdd.light.1", f"mdd.light.{n_seq}", n_seq),
                marginal(m, "mdd.light.1", f"mdd.light.{n_seq}", n_seq, "cpu"),
                peaks(f"{m}.mdd.light.{n_seq}.peak"))
        dd = per_round(lambda g: g(f"{m}.dd.wall") / n_seq)
        row(m, n_seq, "PC2 bytes", "dd", 1, dd, per_round(lambda g: g(f"{m}.dd.cpu") / n_seq),
            peaks(f"{m}.dd.peak"))
        per_frame = lambda g, run: (g(f"{m}.{run}.{n_seq}.wall") - g(f"{m}.{run}.1.wall")) / (
            n_seq - 1)
        if big:
            target(3, f"{m}: PC2 per frame / dd of the same bytes", per_round(
                lambda g: per_frame(g, "pc2.light") / (g(f"{m}.dd.wall") / n_seq)), "<=", 1.5)
            target(3, f"{m}: MDD per frame / dd of the same bytes", per_round(
                lambda g: per_frame(g, "mdd.light") / (g(f"{m}.dd.wall") / n_seq)), "<=", 1.5)
            if has(f"{m}.eval.light.t2.cpu"):
                # What two cores cannot beat: the kernel's CPU and dd's own copy, shared by both.
                floor = summary(per_round(lambda g: (g(f"{m}.eval.light.t2.cpu") + g(
                    f"{m}.dd.cpu") / n_seq) / 2 / (g(f"{m}.dd.wall") / n_seq)))
                notes.append(f"{m}: a point cache's floor on 2 cores, (the light kernel's CPU a "
                             f"frame + dd's CPU a frame) / 2, against dd's wall a frame: "
                             f"{floor[0]:.2f} / {floor[1]:.2f} (min / median; target 3 is 1.5)")
            target(5, f"{m}: heavy / light, PC2 per frame, tables included", per_round(
                lambda g: per_frame(g, "pc2.heavy") / per_frame(g, "pc2.light")), "<=", 1.5)
            if has(f"{m}.pc2.heavy_unique.{n_seq}.wall"):
                target(5, f"{m}: heavy, an abscissa set per key / light, PC2 per frame", per_round(
                    lambda g: per_frame(g, "pc2.heavy_unique") / per_frame(g, "pc2.light")),
                       "<=", 1.5)

        ev = {}
        for kind in ("light", "heavy"):
            for t in (1, 2):
                key = f"{m}.eval.{kind}.t{t}"
                if has(f"{key}.steady"):
                    ev[kind, t] = per_round(lambda g: g(f"{key}.steady"))
                    row(m, n_seq, "positions only", f"fcdeform kernel, {kind}", t, ev[kind, t],
                        per_round(lambda g: g(f"{key}.cpu")), peaks(f"{key}.peak"))
        for p in str(S.get("kernels", "none")).split():
            for t in (1, 2):
                key = f"{m}.eval.light.t{t}.{p}"
                if has(f"{key}.steady"):
                    row(m, n_seq, "positions only", f"fcdeform kernel, light, {p} path", t,
                        per_round(lambda g: g(f"{key}.steady")),
                        per_round(lambda g: g(f"{key}.cpu")), peaks(f"{key}.peak"))
        bl_ev = per_round(lambda g: g(f"{m}.blender.eval.per_frame"))
        if bl_ev:
            row(m, RD[f"{m}.blender.eval.frames"][ROUNDS[0]], "positions only",
                "Blender 3.4 depsgraph", "auto", bl_ev, None, peaks(f"{m}.blender.eval.process.peak"))
        if m == "1m" and ev:
            target(4, f"{m}: light kernel, 2 threads, ms a frame",
                   [x * 1e3 for x in ev["light", 2]], "<=", 4)
            if bl_ev:
                target(4, f"{m}: Blender's evaluation / the kernel's (2 threads)", per_round(
                    lambda g: g(f"{m}.blender.eval.per_frame") / g(f"{m}.eval.light.t2.steady")),
                       ">=", 75)
        if has(f"{m}.eval.lattice337.t1.steady") and big:
            target("15", f"{m}: 3x3x7 lattice / plain taper-twist, kernel per frame, 1 thread",
                   per_round(lambda g: g(f"{m}.eval.lattice337.t1.steady") /
                             g(f"{m}.eval.light.t1.steady")), "<=", 3)
        if m == "1m":
            target(6, f"{m}: PC2 run, peak MB", peaks(f"{m}.pc2.light.{n_seq}.peak"), "<=", 300)
        if m == "10m":
            target(6, f"{m}: OBJ read and PC2 ({n_seq} frames), peak MB",
                   peaks(f"{m}.pc2.light.{n_seq}.peak"), "<=", 3000)

        if has(f"{m}.eval.heavy.t1.first"):
            first = summary(per_round(lambda g: g(f"{m}.eval.heavy.t1.first")))[1]
            tables = RD[f"{m}.eval.heavy.t1.tables"][ROUNDS[0]]
            rss = {k: summary(per_round(lambda g: g(f"{m}.eval.{k}.t1.rss")))[1]
                   for k in ("light", "heavy")}
            notes.append(f"{m}: heavy description, first pass (builds its {tables:.0f} key "
                         f"tables): {first:.4f} s/frame (median); resident after loading: "
                         f"light {rss['light']:.0f} MB, heavy {rss['heavy']:.0f} MB")
        if has(f"{m}.eval.stack3.t1.steady"):
            base = summary(ev["light", 1])[1]
            sp, s2, s3 = (summary(per_round(lambda g: g(f"{m}.eval.{k}.t1.steady")))[1]
                          for k in ("space", "stack2", "stack3"))
            notes.append(f"{m}: version 2, kernel per frame on one thread (medians): light "
                         f"{base:.4f} s, in a tilted space {sp:.4f} s ({sp / base:.2f}x), with a "
                         f"second deformer {s2:.4f} s (+{s2 - base:.4f}), with a third measuring "
                         f"its input {s3:.4f} s (+{s3 - s2:.4f})")
        if has(f"{m}.eval.lattice16.t1.steady"):
            l337, l16 = (summary(per_round(lambda g: g(f"{m}.eval.{k}.t1.steady")))[1]
                         for k in ("lattice337", "lattice16"))
            notes.append(f"{m}: lattices, kernel per frame on one thread (medians): 3x3x7 "
                         f"{l337:.4f} s, 16x16x16 {l16:.4f} s")

    # Linear fit of the light PC2 runs: T = a + b V + c V F (medians, each run weighted by 1/T:
    # the target is a relative residual), over the meshes of one make (v, vt, vn): 575k,
    # positions and faces only, reads at another cost per vertex.
    pts = []
    for m in (m for m in meshes if m != "575k"):
        for n in (1, int(S[f"{m}.seq.frames"])):
            walls = list(RD.get(f"{m}.pc2.light.{n}.wall", {}).values())
            if walls:
                pts.append((S[f"{m}.vertices"], n, statistics.median(walls)))
    fit = fitLinear(pts)
    if fit:
        a, b, c, worst = fit
        notes.append(f"Linear fit of the light PC2 runs (medians; 30k, 1m, 10m), "
                     f"T = a + b*V + c*V*F: "
                     f"a = {a:.3f} s, b = {b * 1e9:.0f} ns per vertex (reading the mesh), "
                     f"c = {c * 1e9:.1f} ns per vertex-frame, fitted to relative residuals; largest "
                     f"residual {worst:.1%} of T (plain least squares: "
                     f"{fitLinear(pts, relative=False)[3]:.1%})")
        if "10m" in meshes:
            target(6, "linear fit T = a + b V + c V F up to 10M vertices, largest residual %",
                   [worst * 100], "<=", 10)

    dirty = [v for k, per in RD.items() if k.endswith(".dirty") for v in per.values()]
    print(f"Rounds: {len(ROUNDS)}, interleaved. Load average at start: {S.get('load')} "
          f"(2 cores); dirty + writeback at start: {S.get('dirty_start', 0):.0f} kB, before "
          f"each run (after sync) at most {max(dirty) if dirty else 0:.0f} kB. CPU: "
          f"{str(S.get('cpu', '?')).replace('_', ' ')}.\n")
    print("| mesh | vertices | frames | format | program | threads | s/frame min | median "
          "| CPU s/frame | vertex-frames/s | peak MB |")
    print("|---|---:|---:|---|---|---:|---:|---:|---:|---:|---:|")
    for m, v, f, fmt, what, t, lo, med, cpf, vfs, peak in rows:
        cpu = f"{cpf:.4f}" if cpf else "-"
        pk = f"{peak:.0f}" if peak else "-"
        print(f"| {m} | {v} | {f} | {fmt} | {what} | {t} | {lo:.4f} | {med:.4f} | {cpu} "
              f"| {vfs:.3g} | {pk} |")
    print("\n| # | target | min | median | target | |\n|---|---|---:|---:|---|---|")
    for number, name, lo, med, limit, verdict in targets:
        print(f"| {number} | {name} | {lo:.3g} | {med:.3g} | {limit} | {verdict} |")
    for note in notes:
        print(f"\n{note}.")


def fitLinear(pts, relative=True):
    """Least squares for T = a + b V + c V F (or T = a + c V F with one mesh).

    relative: minimise the residuals as fractions of T (each row divided by its T), since the
    target judges the fit by its largest relative residual; plain least squares lets the 10M
    runs (seconds) decide the line and leaves the 30k runs (tens of ms) to fit as they may."""
    one_mesh = len({p[0] for p in pts}) == 1
    cols = (lambda v, f: [1.0, v * f]) if one_mesh else (lambda v, f: [1.0, v, v * f])
    a = [cols(v, f) for v, f, _ in pts]
    y = [t for _, _, t in pts]
    if not a or len(pts) < len(a[0]):
        return None
    k = len(a[0])
    w = [1.0 / t if relative else 1.0 for t in y]
    aw = [[x * wi for x in row] for row, wi in zip(a, w)]
    yw = [t * wi for t, wi in zip(y, w)]
    # Normal equations, solved by Gaussian elimination.
    ata = [[sum(aw[i][p] * aw[i][q] for i in range(len(aw))) for q in range(k)] for p in range(k)]
    aty = [sum(aw[i][p] * yw[i] for i in range(len(aw))) for p in range(k)]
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
