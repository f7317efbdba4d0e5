#!/usr/bin/env python3
"""Not a test: reads the log of tests/tools/cl_build_log.cpp (every clBuildProgram of a ctest run)
and says what the run compiled: programs built from source, how many distinct, those built more
than once (by which tests), those two processes built at the same time, and the tests that spent
the most seconds compiling (a build's seconds: clBuildProgram plus PoCL's work-group functions
when the binary was first asked for).

    tests/tools/build_log_summary.py /tmp/builds.log [--top 25]
"""
import argparse
import collections


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--top", type=int, default=25)
    a = ap.parse_args()
    rows = []
    for line in open(a.log, errors="replace"):
        p = line.rstrip("\n").split(" ", 7)
        if len(p) < 8:
            continue
        rows.append(dict(start=float(p[0]), end=float(p[1]), kind=p[2], hash=p[3], pid=p[4], test=p[7]))
    src = [r for r in rows if r["kind"] == "source"]
    # The binaries step of a source build belongs to the same (pid, hash).
    extra = collections.defaultdict(float)
    for r in rows:
        if r["kind"] == "binaries":
            extra[(r["pid"], r["hash"])] += r["end"] - r["start"]
    for r in src:
        r["seconds"] = r["end"] - r["start"] + extra.get((r["pid"], r["hash"]), 0.0)
    total = sum(r["seconds"] for r in src)
    by_hash = collections.defaultdict(list)
    for r in src:
        by_hash[r["hash"]].append(r)
    binary = sum(1 for r in rows if r["kind"] == "binary")
    print(f"builds from source: {len(src)} ({total:.0f} s), distinct programs: {len(by_hash)}, "
          f"programs made from a cached binary: {binary}")
    dup = {h: rs for h, rs in by_hash.items() if len(rs) > 1}
    dup_s = sum(sum(r["seconds"] for r in rs[1:]) for rs in dup.values())
    print(f"programs built more than once: {len(dup)} (the repeats: {sum(len(rs) - 1 for rs in dup.values())} builds, {dup_s:.0f} s)")
    for h, rs in sorted(dup.items(), key=lambda kv: -sum(r["seconds"] for r in kv[1][1:])):
        rs = sorted(rs, key=lambda r: r["start"])
        overlap = any(rs[i + 1]["start"] < rs[i]["end"] for i in range(len(rs) - 1))
        print(f"  {h} x{len(rs)} {'(at the same time) ' if overlap else ''}"
              + ", ".join(f"{r['test'][:70]} {r['seconds']:.1f}s" for r in rs))
    per_test = collections.defaultdict(lambda: [0, 0.0])
    for r in src:
        per_test[r["test"]][0] += 1
        per_test[r["test"]][1] += r["seconds"]
    print(f"tests that compiled the most (of {len(per_test)}):")
    for t, (n, s) in sorted(per_test.items(), key=lambda kv: -kv[1][1])[: a.top]:
        print(f"  {s:7.1f} s {n:3d} builds  {t[:110]}")


if __name__ == "__main__":
    main()
