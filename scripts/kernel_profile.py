#!/usr/bin/env python3
"""Where a luz_render kernel's time goes, by kernel function and source line (scripts/kernel-profile.sh).

PoCL compiles the render kernel twice into one shared object: `_pocl_kernel_luz_render` (one
work-item, with the -g line table) and `_pocl_kernel_luz_render_workgroup` (the work-group loop
that actually runs, without line information). The two bodies are the same code compiled
separately, so their instruction sequences align almost everywhere: this script aligns the
mnemonic sequences (difflib), maps each perf sample in the work-group function to the aligned
instruction of the one-work-item function, and asks addr2line for its inline chain there.

  kernel_profile.py SHARED_OBJECT MAP_START MAP_FILE_OFFSET SAMPLE_IPS [TOP]
SAMPLE_IPS: one hexadecimal instruction pointer per line (perf script -F ip), all in the mapping
that starts at MAP_START (hex) with file offset MAP_FILE_OFFSET (hex).
"""
import bisect
import collections
import difflib
import re
import subprocess
import sys


def functions(shared_object):
    """{name: [(address, mnemonic)]} from objdump."""
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", shared_object], capture_output=True, text=True,
                          check=True).stdout
    out, current = {}, None
    for line in text.split("\n"):
        m = re.match(r"([0-9a-f]+) <(\S+)>:", line)
        if m:
            current = m.group(2)
            out[current] = []
            continue
        m = re.match(r"\s+([0-9a-f]+):\s+(\S+)", line)
        if m and current:
            out[current].append((int(m.group(1), 16), m.group(2)))
    return out


def alignment(workgroup, single):
    """{work-group address: one-work-item address} for the instructions that align."""
    matcher = difflib.SequenceMatcher(None, [m for _, m in workgroup], [m for _, m in single], autojunk=False)
    mapping = {}
    for a, b, n in matcher.get_matching_blocks():
        for k in range(n):
            mapping[workgroup[a + k][0]] = single[b + k][0]
    return mapping


def inline_chains(shared_object, addresses):
    """{address: [(function, file:line)]}, innermost first (addr2line -i)."""
    out = subprocess.run(["addr2line", "-f", "-i", "-a", "-e", shared_object] + [hex(a) for a in addresses],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    chains, current, i = {}, None, 0
    while i < len(out):
        line = out[i]
        if re.match(r"0x[0-9a-f]+$", line):
            current = int(line, 16)
            chains[current] = []
            i += 1
            continue
        if not line:
            i += 1
            continue
        location = re.sub(r".*/kernels/", "", out[i + 1] if i + 1 < len(out) else "?").split(" ")[0]
        chains[current].append((line, location))
        i += 2
    return chains


def main():
    shared_object, start, offset, ips_file = sys.argv[1], int(sys.argv[2], 16), int(sys.argv[3], 16), sys.argv[4]
    top = int(sys.argv[5]) if len(sys.argv) > 5 else 40
    funcs = functions(shared_object)
    single = funcs.get("_pocl_kernel_luz_render")
    workgroup = funcs.get("_pocl_kernel_luz_render_workgroup")
    if not single or not workgroup:
        sys.exit("kernel_profile.py: %s has no luz_render work-group function" % shared_object)
    mapping = alignment(workgroup, single)
    aligned = sorted(mapping)
    samples = [int(l.split()[0], 16) - start + offset for l in open(ips_file) if l.strip()]

    def to_single(address):
        i = bisect.bisect_right(aligned, address) - 1
        return mapping[aligned[i]] if i >= 0 else None

    targets = [to_single(a) if workgroup[0][0] <= a <= workgroup[-1][0] else None for a in samples]
    chains = inline_chains(shared_object, sorted({t for t in targets if t is not None}))
    inclusive, lines = collections.Counter(), collections.Counter()
    for t in targets:
        chain = chains.get(t, []) if t is not None else []
        if not chain:
            lines["(outside the work-group function, or not aligned)"] += 1
            continue
        lines[chain[0][1]] += 1
        for name in {f for f, _ in chain}:
            inclusive[name] += 1
    total = max(1, len(targets))
    print("%d samples; %d of %d work-group instructions aligned" % (len(targets), len(mapping), len(workgroup)))
    print("\n## inclusive, by kernel function (its inlined callees included)")
    for name, n in inclusive.most_common(top):
        print("%6.1f %%  %s" % (100.0 * n / total, name))
    print("\n## by source line (innermost)")
    for name, n in lines.most_common(top):
        print("%6.1f %%  %s" % (100.0 * n / total, name))


if __name__ == "__main__":
    main()
