#!/usr/bin/env bash
# Instructions the render kernel executes, per copy of kernels/: cachegrind's count (Ir) of
# PoCL's work-group function for one render on one PoCL thread. Robust to the machine's load,
# unlike seconds, so it is how kernel changes are compared on a shared machine (docs/bench.md);
# it overstates trades of instructions against latency, so confirm a gain with kernel CPU.
#
#   scripts/kernel-instructions.sh [--build-dir DIR] SCENE SIZE KERNEL_DIR...
#   e.g. cp -r kernels /tmp/kernels-before; (edit kernels/)
#        scripts/kernel-instructions.sh tests/scenes/spd/balls_s4.nff 384 /tmp/kernels-before kernels
#
# Each copy is picked by LUZ_KERNEL_DIR and built into a cache of its own first (the count is
# of the render alone). Needs valgrind.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
if [[ "${1:-}" == --build-dir ]]; then build="$(realpath -m "$2")"; shift 2; fi
[[ $# -ge 3 ]] || { sed -n 2,10p "$0"; exit 2; }
command -v valgrind > /dev/null || { echo "kernel-instructions.sh: valgrind is missing (apt-get install valgrind)" >&2; exit 1; }
scene=$1 size=$2
shift 2
work="$build/kernel-instructions"
mkdir -p "$work"
i=0
for dir in "$@"; do
  i=$((i + 1))
  dir="$(realpath "$dir")"
  export POCL_MAX_PTHREAD_COUNT=1 LUZ_CACHE_DIR="$work/cache-$i" LUZ_KERNEL_DIR="$dir"
  render=("$build/luz" render "$scene" --width "$size" --height "$size" --wait-for-kernels -o /dev/null --quiet)
  "${render[@]}"
  valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file="$work/cg-$i.out" "${render[@]}" 2> /dev/null
  ir=$(cg_annotate "$work/cg-$i.out" 2> /dev/null | grep _pocl_kernel_luz_render_workgroup | head -n 1 | awk '{print $1}')
  echo "$dir ${ir:-?}"
done
