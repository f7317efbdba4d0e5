#!/usr/bin/env python3
"""The tables of scripts/speed-table.sh, from the raw outputs its run left in one folder.

usage: speed_table.py table   RAW_DIR META_FILE OUT.md OUT.csv
       speed_table.py scaling RAW_DIR META_FILE OUT.md OUT.csv PLOT_PREFIX

RAW_DIR holds one file per process run, named TOOL__SCENE__WxH__REP.out, where TOOL is
  luz          `luz render ... --stats` (Whitted): the last stdout line is the --stats JSON
  luzprim      the same with `luz render --primary-only` (eye rays only)
  inproc       luz_file_bench's Google Benchmark JSON (--benchmark_out): the same render in one
               process, each iteration timed by its render seconds; an entry's real_time is the
               mean over its iterations, and the least entry counts (as the best round does)
  anchor       `embree_anchor --mode whitted`: the last line `mode=... rays=... seconds=...`
  anchorprim   `embree_anchor --mode primary --packets`
  pov          `povray ...`: its "Trace Time" line
  verify       `luz verify ...` (REP 0): its "max abs error" and "PSNR" lines
  scale-luz, scale-anchor   the --scaling runs (SCENE is then SERIES:PRIMITIVES, e.g. tetra:4096)
META_FILE: the Markdown header (command, date, commit, machine) the script wrote.
Every figure is the best (minimum time) of the repetitions; ray counts are those of that run.
Only the standard library (json, math, re).
"""
import csv
import json
import math
import os
import re
import sys
from collections import defaultdict

# Luz and the anchor trace the same ray tree; more than this fraction apart, the row is marked
# and the script fails (the ratio would compare different work).
RAY_TOLERANCE = 0.01


def last_line(path, pred):
    lines = [l for l in open(path, errors="replace").read().splitlines() if pred(l)]
    if not lines:
        raise SystemExit(f"speed_table.py: {path}: no result line (see the file for what the run said)")
    return lines[-1]


def parse_luz(path):
    j = json.loads(last_line(path, lambda l: l.startswith("{")))
    return {"rays": j["rays"]["total"], "seconds": j["seconds"]["render"], "mrays": j["mrays_per_s"],
            "bvh": j["seconds"].get("bvh"), "device": j.get("device", "")}


def parse_inproc(path):
    runs = [b for b in json.load(open(path))["benchmarks"]
            if b.get("run_type", "iteration") == "iteration" and not b.get("error_occurred")]
    if not runs:
        raise SystemExit(f"speed_table.py: {path}: no timed render (see the inproc-log file beside it)")
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    seconds = min(b["real_time"] * scale[b["time_unit"]] for b in runs)
    if not seconds > 0:
        raise SystemExit(f"speed_table.py: {path}: a render of no measurable time (too small to time)")
    rays = int(runs[0]["rays"])
    return {"rays": rays, "seconds": seconds, "mrays": rays / seconds / 1e6}


def parse_anchor(path):
    kv = dict(w.split("=", 1) for w in last_line(path, lambda l: l.startswith("mode=")).split())
    # Mrays/s from rays and seconds (the printed rate has two decimals only).
    return {"rays": int(kv["rays"]), "seconds": float(kv["seconds"]), "mrays": int(kv["rays"]) / float(kv["seconds"]) / 1e6,
            "build_ms": float(kv["build_ms"]), "threads": kv.get("threads", "")}


def parse_pov(path):
    m = re.findall(r"Trace Time:.*\(\s*([0-9.]+) seconds\)", open(path, errors="replace").read())
    if not m:
        raise SystemExit(f"speed_table.py: {path}: no 'Trace Time' line")
    return {"seconds": float(m[-1])}


def parse_verify(path):
    text = open(path, errors="replace").read()
    mx = re.search(r"max abs error: (\S+)", text)
    ps = re.search(r"PSNR: (\S+) dB over the sample", text)
    if not mx or not ps:
        raise SystemExit(f"speed_table.py: {path}: no 'max abs error' / 'PSNR' line")
    return {"max_abs": float(mx.group(1)), "psnr": float(ps.group(1)) if ps.group(1) != "inf" else math.inf,
            "verdict": "PASS" if re.search(r"^PASS", text, re.M) else "FAIL"}


PARSERS = {"luz": parse_luz, "luzprim": parse_luz, "inproc": parse_inproc, "anchor": parse_anchor, "anchorprim": parse_anchor,
           "pov": parse_pov, "verify": parse_verify, "scale-luz": parse_luz, "scale-anchor": parse_anchor}


def load(raw):
    """{(tool, scene, size): best run} with size a (w, h) tuple; the best run has the least seconds."""
    best = {}
    order = []
    # In the order the runs were made (the script's scene order), not by name.
    for name in sorted(os.listdir(raw), key=lambda n: (os.path.getmtime(os.path.join(raw, n)), n)):
        m = re.fullmatch(r"(.+?)__(.+?)__(\d+)x(\d+)__(\d+)\.out", name)
        if not m or m.group(1) not in PARSERS:
            continue
        tool, scene, w, h = m.group(1), m.group(2), int(m.group(3)), int(m.group(4))
        r = PARSERS[tool](os.path.join(raw, name))
        key = (tool, scene, (w, h))
        if key not in best:
            order.append(key)
        if key not in best or r.get("seconds", 0) < best[key].get("seconds", 0):
            best[key] = r
    return best, order


def geomean(xs):
    xs = [x for x in xs if x and x > 0 and math.isfinite(x)]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def f(x, fmt="{:.2f}"):
    return "n/a" if x is None else fmt.format(x)


def size_name(s):
    return f"{s[0]}²" if s[0] == s[1] else f"{s[0]}×{s[1]}"


def table(raw, meta, out_md, out_csv):
    best, order = load(raw)
    scenes = []
    sizes = []
    for tool, scene, size in order:
        if tool == "luz":
            if scene not in scenes:
                scenes.append(scene)
            if size not in sizes:
                sizes.append(size)
    sizes.sort(key=lambda s: s[0] * s[1])
    rows = []
    bad_rays = []
    for size in sizes:
        for scene in scenes:
            luz = best.get(("luz", scene, size))
            anc = best.get(("anchor", scene, size))
            if not luz or not anc:
                continue
            ver = best.get(("verify", scene, size), {})
            diff = luz["rays"] / anc["rays"] - 1
            if abs(diff) > RAY_TOLERANCE:
                bad_rays.append(f"{scene} {size_name(size)}: Luz {luz['rays']:,} rays, the anchor {anc['rays']:,}")
            inp = best.get(("inproc", scene, size))
            if inp and inp["rays"] != luz["rays"]:
                bad_rays.append(f"{scene} {size_name(size)}: luz render {luz['rays']:,} rays, in process {inp['rays']:,}")
            lp = best.get(("luzprim", scene, size))
            ap = best.get(("anchorprim", scene, size))
            pov = best.get(("pov", scene, size))
            rows.append({
                "scene": scene, "width": size[0], "height": size[1],
                "luz_mrays": luz["mrays"], "anchor_mrays": anc["mrays"], "ratio": luz["mrays"] / anc["mrays"],
                "luz_rays": luz["rays"], "anchor_rays": anc["rays"], "rays_diff_pct": 100 * diff,
                "luz_seconds": luz["seconds"], "anchor_seconds": anc["seconds"],
                "inproc_mrays": inp["mrays"] if inp else None,
                "cli_over_inproc": luz["seconds"] / inp["seconds"] if inp else None,
                "luz_primary_mrays": lp["mrays"] if lp else None,
                "anchor_packets_primary_mrays": ap["mrays"] if ap else None,
                "primary_ratio": lp["mrays"] / ap["mrays"] if lp and ap else None,
                "pov_trace_seconds": pov["seconds"] if pov else None,
                "pov_over_luz": pov["seconds"] / luz["seconds"] if pov else None,
                "psnr_db": ver.get("psnr"), "max_abs": ver.get("max_abs"), "verify": ver.get("verdict"),
            })
    if not rows:
        raise SystemExit("speed_table.py: no Luz / anchor pair of runs in " + raw)

    with open(out_csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})

    L = [open(meta).read().rstrip(), ""]
    L.append("### Whitted: `luz render` against the anchor (Mrays/s, best of the repetitions)")
    L.append("")
    L.append("\"in process\": the same file and size rendered by `luz_file_bench` (the public API in one")
    L.append("process, one warm-up render, then timed renders); \"CLI s / in-process s\": `luz render`'s")
    L.append("render seconds over the in-process render's, best of each (what a one-shot render pays that")
    L.append("the renders after it do not).")
    L.append("")
    L.append("| scene | size | Luz Mrays/s | anchor Mrays/s | Luz / anchor | in process Mrays/s | CLI s / in-process s "
             "| rays Luz | rays anchor | Δ rays | Luz PSNR dB | max abs |")
    L.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for size in sizes:
        rs = [r for r in rows if (r["width"], r["height"]) == size]
        for r in rs:
            L.append(f"| {r['scene']} | {size_name(size)} | {r['luz_mrays']:.2f} | {r['anchor_mrays']:.2f} | {r['ratio']:.2f} | "
                     f"{f(r['inproc_mrays'])} | {f(r['cli_over_inproc'])} | {r['luz_rays']:,} | {r['anchor_rays']:,} | {r['rays_diff_pct']:+.2f} % | "
                     f"{f(r['psnr_db'], '{:.1f}')}{' (verify: FAIL)' if r['verify'] == 'FAIL' else ''} | {f(r['max_abs'], '{:.2g}')} |")
        g = geomean([r["ratio"] for r in rs])
        L.append(f"| **geometric mean** | {size_name(size)} | | | **{f(g)}** | | "
                 f"{f(geomean([r['cli_over_inproc'] for r in rs]))} | | | | | |")
    L.append(f"| **geometric mean, all** | | | | **{f(geomean([r['ratio'] for r in rows]))}** | | "
             f"{f(geomean([r['cli_over_inproc'] for r in rows]))} | | | | | |")
    L.append("")
    prim = [r for r in rows if r["anchor_packets_primary_mrays"] is not None]
    if prim:
        L.append("### Primary rays only (Mrays/s)")
        L.append("")
        L.append("| scene | size | Luz primary | anchor packets (`--packets`) | Luz / packets |")
        L.append("|---|---|---:|---:|---:|")
        for r in prim:
            L.append(f"| {r['scene']} | {size_name((r['width'], r['height']))} | {f(r['luz_primary_mrays'])} | "
                     f"{r['anchor_packets_primary_mrays']:.2f} | {f(r['primary_ratio'])} |")
        g = geomean([r["primary_ratio"] for r in prim])
        L.append(f"| **geometric mean** | | | | **{f(g)}** |")
        if all(r["luz_primary_mrays"] is None for r in prim):
            L.append("")
            L.append("Luz has no primary-only render option yet: its column stays n/a until one exists and")
            L.append("`--luz-primary-args` (or `LUZ_PRIMARY_ARGS`) names it.")
        L.append("")
    pov = [r for r in rows if r["pov_trace_seconds"] is not None]
    if pov:
        L.append("### POV-Ray 3.7 on the same scenes (NFF → POV by `nff2pov.py`)")
        L.append("")
        L.append("| scene | size | POV-Ray trace s | Luz render s | POV-Ray / Luz |")
        L.append("|---|---|---:|---:|---:|")
        for r in pov:
            L.append(f"| {r['scene']} | {size_name((r['width'], r['height']))} | {r['pov_trace_seconds']:.3f} | "
                     f"{r['luz_seconds']:.3f} | {r['pov_over_luz']:.1f} |")
        L.append("")
    if bad_rays:
        L.append("**Ray counts differ** (Luz and the anchor by more than %.0f %%, or `luz render` and the same "
                 "render in process at all: not the same ray tree, so the ratio is not like for like):"
                 % (100 * RAY_TOLERANCE))
        L.extend(f"- {b}" for b in bad_rays)
        L.append("")
    open(out_md, "w").write("\n".join(L) + "\n")
    return 4 if bad_rays else 0


def scaling(raw, meta, out_md, out_csv, plot_prefix):
    best, order = load(raw)
    img, prim = [], []
    for tool, scene, size in order:
        if tool != "scale-luz":
            continue
        luz = best[(tool, scene, size)]
        anc = best.get(("scale-anchor", scene, size))
        series, _, count = scene.partition(":")
        row = {"series": series, "primitives": int(count) if count else None, "width": size[0], "height": size[1],
               "pixels": size[0] * size[1], "luz_seconds": luz["seconds"], "luz_mrays": luz["mrays"],
               "luz_rays": luz["rays"], "luz_bvh_seconds": luz["bvh"],
               "anchor_seconds": anc["seconds"] if anc else None, "anchor_mrays": anc["mrays"] if anc else None,
               "anchor_build_seconds": anc["build_ms"] / 1000 if anc else None}
        (prim if count else img).append(row)
    rows = img + prim
    if not rows:
        raise SystemExit("speed_table.py: no scaling runs in " + raw)
    with open(out_csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})

    L = [open(meta).read().rstrip(), ""]
    L.append("### Render time against image size")
    L.append("")
    L.append("| scene | size | rays | Luz render s | Luz Mrays/s | s per Mpixel | anchor s | anchor Mrays/s |")
    L.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in sorted(img, key=lambda r: (r["series"], r["pixels"])):
        L.append(f"| {r['series']} | {size_name((r['width'], r['height']))} | {r['luz_rays']:,} | {r['luz_seconds']:.3f} | "
                 f"{r['luz_mrays']:.2f} | {r['luz_seconds'] / (r['pixels'] / 1e6):.3f} | {f(r['anchor_seconds'], '{:.3f}')} | "
                 f"{f(r['anchor_mrays'])} |")
    L.append("")
    L.append("### Render time and BVH build against scene size (the same surface, its triangles split 4^k times)")
    L.append("")
    L.append("| series | triangles | size | rays | Luz render s | Luz Mrays/s | Luz BVH ms | Luz BVH Mprims/s | Embree build ms | Embree Mprims/s |")
    L.append("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in sorted(prim, key=lambda r: (r["series"], r["primitives"])):
        n = r["primitives"]
        bvh, eb = r["luz_bvh_seconds"], r["anchor_build_seconds"]
        L.append(f"| {r['series']} | {n:,} | {size_name((r['width'], r['height']))} | {r['luz_rays']:,} | {r['luz_seconds']:.3f} | "
                 f"{r['luz_mrays']:.2f} | {f(bvh * 1e3 if bvh else None, '{:.1f}')} | {f(n / bvh / 1e6 if bvh else None)} | "
                 f"{f(eb * 1e3 if eb else None, '{:.1f}')} | "
                 f"{f(n / eb / 1e6 if eb else None)} |")
    L.append("")
    L.append(f"![render time against image size and scene size]({os.path.basename(plot_prefix)}.png)")
    open(out_md, "w").write("\n".join(L) + "\n")

    # gnuplot data: one block per series (sorted by name), two blank lines between blocks (not
    # after the last: gnuplot would count an empty block), for `index`.
    def blocks(rows, key, line):
        return "\n\n".join(f"# {s}\n" + "".join(line(r) + "\n" for r in sorted((r for r in rows if r["series"] == s), key=key))
                           for s in sorted({r["series"] for r in rows}))
    with open(plot_prefix + "-pixels.dat", "w") as fh:
        fh.write(blocks(img, lambda r: r["pixels"], lambda r: f"{r['pixels']} {r['luz_seconds']} {r['anchor_seconds'] or 'NaN'}"))
    with open(plot_prefix + "-prims.dat", "w") as fh:
        fh.write(blocks(prim, lambda r: r["primitives"],
                        lambda r: f"{r['primitives']} {r['luz_seconds']} {r['anchor_seconds'] or 'NaN'} "
                                  f"{r['luz_bvh_seconds'] or 'NaN'} {r['anchor_build_seconds'] or 'NaN'}"))
    return 0


if __name__ == "__main__":
    a = sys.argv[1:]
    if len(a) == 5 and a[0] == "table":
        sys.exit(table(*a[1:]))
    if len(a) == 6 and a[0] == "scaling":
        sys.exit(scaling(*a[1:]))
    sys.exit(__doc__.strip().splitlines()[2] + "\n" + __doc__.strip().splitlines()[3])
