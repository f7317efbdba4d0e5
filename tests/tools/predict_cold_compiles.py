#!/usr/bin/env python3
"""Not a test: the prediction made for stop 26 (docs/testing.md, "Stop 26"): what the cold suite
would compile after tests build only the kernels they run, from the build log of a cold run
before it (stop 25's, on a quiet machine, where a build's wall seconds are about its CPU
seconds) and two ratios measured with LUZ_CL_BUILD_DETAILS on one scene (spd_teapot_s3): a
render-only packet program's CPU against the program with the stages, and the stages with
luz_render per pixel against it.

    tests/tools/predict_cold_compiles.py /work/notes/builds-stop25.log 0.905 0.384

It knows which tests use which settings by their names (STAGE, KEEP below): a guess to check
against the next cold run's log, not a measurement.
"""
import collections, re, sys
log = sys.argv[1]; r_ro = float(sys.argv[2]); r_stage = float(sys.argv[3])
rows = []
for line in open(log, errors="replace"):
    p = line.rstrip("\n").split(" ", 7)
    if len(p) < 8: continue
    rows.append(dict(s=float(p[0]), e=float(p[1]), k=p[2], h=p[3], pid=p[4], t=p[7]))
extra = collections.defaultdict(float)
for r in rows:
    if r["k"] == "binaries": extra[(r["pid"], r["h"])] += r["e"] - r["s"]
by_hash, users = {}, collections.defaultdict(set)
for r in rows:
    if r["k"] != "source": continue
    c = r["e"] - r["s"] + extra.get((r["pid"], r["h"]), 0)
    users[r["h"]].add(r["t"])
    if r["h"] not in by_hash or c > by_hash[r["h"]]["c"]:
        by_hash[r["h"]] = dict(c=c, t=r["t"])
# stage_settings(): the stages with luz_render per pixel.
STAGE = re.compile(r"^(Features/ShadingCrossCheck|Scenes/StageCrossCheck|Ties\.|Cameras/RayGeneration|Cases/ExtremeSpheres|"
                   r"NonFiniteRays\.TerminateAndShade|Meshes/Watertight)")
# Programs of their own, unchanged: full_program_settings(), EngineDevice's and ColdStart's settings, tests/cl.
KEEP = re.compile(r"^(Scales/SelfIntersection\.(SpawnedRays|ShadowMask)|EngineDevice|ColdStart|LayoutProbe|ProgramCache|"
                  r"Launch|PoclBinary|BuildProgram|CreateKernel|Api|Interrupt)")
in_process = lambda t: not t.startswith("/") and not t.startswith("luz ") and not t.startswith("python")
total = sum(b["c"] for b in by_hash.values())
saved = collections.defaultdict(float)
for h, b in by_hash.items():
    us = users[h]
    ip = [t for t in us if in_process(t)]
    if not ip or any(KEEP.match(t) for t in ip) or any(not in_process(t) for t in us):
        continue  # not an in-process test's, or still needed whole (a bench tool, EngineDevice, ...)
    if any(t.startswith("Mutations/BrokenKernels") for t in ip):
        # Render-only now, the mutated program luz verify builds for VerifyCliBroken (same
        # source, #line names relative to the kernel folder, same scene and options).
        saved["broken kernels' full programs: now the render-only ones VerifyCliBroken builds"] += b["c"]
        continue
    cat = [t for t in ip if t.startswith("Catalogue/ImageCrossCheck")]
    stage = [t for t in ip if STAGE.match(t)]
    scene = cat[0].split("/")[-1] if cat else None
    if scene and scene not in ("default", "spd_tetra_s6"):
        saved["catalogue scenes' full programs: now the render-only ones their CLI tests build"] += b["c"]
        if stage or scene == "spd_teapot_s3":  # StageCrossCheck's scene: now a stage program of its own
            saved["stage programs per pixel that a catalogue program used to serve"] -= b["c"] * r_stage
    elif stage:
        saved["stage-only tests' programs per pixel"] += b["c"] * (1 - r_stage)
    else:
        saved["the stage kernels' share of the other image tests' programs"] += b["c"] * (1 - r_ro)
for h, b in by_hash.items():
    if "--dump-kernel" in b["t"] and "--general" in b["t"]:
        saved["Cli.DumpKernel's general kernel: now EngineDevice's"] += b["c"]
print(f"stop 25: {total:.0f} s of compiles, {len(by_hash)} programs")
for k, v in sorted(saved.items(), key=lambda kv: -kv[1]): print(f"  {-v:+7.0f} s  {k}")
after = total - sum(saved.values())
print(f"predicted: {after:.0f} s of compiles ({after / total:.0%}); scaled as stop 25's wall: {874 * after / total:.0f} s")
