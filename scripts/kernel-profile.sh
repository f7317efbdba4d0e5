#!/usr/bin/env bash
# Where the render kernel's time goes on a PoCL CPU device, per kernel function and source line
# (docs/bench.md, "Where the kernel's time goes"). Needs perf (Debian: linux-perf) and binutils.
#
#   scripts/kernel-profile.sh [--build-dir DIR] [--top N] SCENE [luz render options...]
#   e.g. scripts/kernel-profile.sh tests/scenes/spd/teapot_s12.nff --width 1024 --height 1024
#
# The kernels are built with -g (POCL_EXTRA_BUILD_FLAGS) into their own caches under
# DIR/kernel-profile/, the scene's own kernel is built first (LUZ_WAIT_FOR_KERNELS), and one
# render is sampled by `perf record -e cpu-clock`; scripts/kernel_profile.py maps the samples
# to the kernel's functions (inclusive of what they inline) and lines. -g does not change the
# code PoCL generates for the work-group function, only adds the line table to the one-work-
# item copy it is aligned with.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
top=40
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$(realpath -m "$2")"; shift 2 ;;
    --top) top="$2"; shift 2 ;;
    *) break ;;
  esac
done
[[ $# -ge 1 ]] || { sed -n 2,12p "$0"; exit 2; }
command -v perf > /dev/null || { echo "kernel-profile.sh: perf is missing (apt-get install linux-perf)" >&2; exit 1; }
work="$build/kernel-profile"
mkdir -p "$work"
export POCL_EXTRA_BUILD_FLAGS="-g" LUZ_CACHE_DIR="$work/luz-cache" POCL_CACHE_DIR="$work/pocl-cache" LUZ_WAIT_FOR_KERNELS=1
"$build/luz" render "$@" -o /dev/null --quiet > /dev/null  # builds (and caches) the scene's kernel
perf record -q -e cpu-clock -o "$work/perf.data" "$build/luz" render "$@" -o /dev/null --stats --quiet > "$work/stats.json"
# The mapping of the luz_render shared object PoCL loaded for the launch (the binary's 0-0-0 one:
# host/cl/driver_settings.cpp turns off its per-launch-shape variants).
map=$(perf script -i "$work/perf.data" --show-mmap-events 2> /dev/null |
      grep -E "MMAP.*r-xp .*luz_render/[^ /]+/luz_render.so" | tail -n 1)
[[ -n "$map" ]] || { echo "kernel-profile.sh: no luz_render kernel was sampled (not a PoCL CPU device?)" >&2; exit 1; }
so=$(grep -oE "/[^ ]*/luz_render\.so" <<< "$map")
start=$(grep -oE "\[0x[0-9a-f]+" <<< "$map" | tr -d '[')
offset=$(grep -oE "@ 0x[0-9a-f]+" <<< "$map" | cut -c3-)
perf script -i "$work/perf.data" -F ip,dso 2> /dev/null | grep -F "$so" | awk '{print $1}' > "$work/ips.txt"
all=$(perf script -i "$work/perf.data" -F ip 2> /dev/null | wc -l)
echo "# luz render $* ($(python3 -c "import json; d=json.load(open('$work/stats.json')); print('%.3f s, %d rays' % (d['seconds']['render'], d['rays']['total']))"))"
echo "# $(wc -l < "$work/ips.txt") of $all samples of the process in the render kernel"
python3 "$here/scripts/kernel_profile.py" "$so" "$start" "$offset" "$work/ips.txt" "$top"
