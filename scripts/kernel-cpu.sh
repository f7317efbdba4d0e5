#!/usr/bin/env bash
# Kernel CPU of two copies of kernels/, interleaved: perf cpu-clock samples (1 kHz, 1 ms each)
# inside PoCL's luz_render.so for one render per round, each copy in turn, so that a change in
# the machine's load hits both alike; prints the least and median per copy and their ratios
# (A and B may be the same folder: an A/A run, the noise to judge a ratio by).
#
#   scripts/kernel-cpu.sh [--build-dir DIR] SCENE SIZE ROUNDS KERNEL_DIR_A KERNEL_DIR_B [luz render options]
#
# Needs perf (Debian: linux-perf). The copies are picked by LUZ_KERNEL_DIR and built first.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
if [[ "${1:-}" == --build-dir ]]; then build="$(realpath -m "$2")"; shift 2; fi
[[ $# -ge 5 ]] || { sed -n 2,8p "$0"; exit 2; }
command -v perf > /dev/null || { echo "kernel-cpu.sh: perf is missing (apt-get install linux-perf)" >&2; exit 1; }
scene=$1 size=$2 rounds=$3 a="$(realpath "$4")" b="$(realpath "$5")"
shift 5
work="$build/kernel-cpu"
mkdir -p "$work"
export LUZ_CACHE_DIR="$work/cache" LUZ_WAIT_FOR_KERNELS=1
render=("$build/luz" render "$scene" --width "$size" --height "$size" -o /dev/null --quiet "$@")
LUZ_KERNEL_DIR="$a" "${render[@]}" && LUZ_KERNEL_DIR="$b" "${render[@]}"  # the builds, untimed
for _ in $(seq "$rounds"); do
  for ab in A B; do
    dir=$a; [[ $ab == B ]] && dir=$b
    LUZ_KERNEL_DIR="$dir" perf record -q -F 1000 -e cpu-clock -o "$work/perf.data" "${render[@]}" 2> /dev/null
    echo "$ab $(perf script -i "$work/perf.data" -F ip,dso 2> /dev/null | grep -c luz_render || true)"
  done
done | python3 -c "
import collections, statistics, sys
t = collections.defaultdict(list)
for line in sys.stdin:
    k, n = line.split()
    t[k].append(float(n))
for k, d in (('A', sys.argv[1]), ('B', sys.argv[2])):
    print(k, d, 'kernel CPU ms: least %.0f, median %.0f' % (min(t[k]), statistics.median(t[k])))
print('B/A: least %.3f, median %.3f' % (min(t['B']) / min(t['A']), statistics.median(t['B']) / statistics.median(t['A'])))
" "$a" "$b"
