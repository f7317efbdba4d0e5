#!/usr/bin/env bash
# The speed-against-error reports of docs/bench.md: the default scene and the area-light example
# (the one with a light-sample knob to sweep), written to docs/report-<name>.{csv,md,png}.
#
#   scripts/report.sh [--build-dir DIR] [--no-build] [extra luz_report options...]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-bench"
do_build=1
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) extra+=("$1"); shift ;;
  esac
done
if [[ $do_build -eq 1 ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLUZ_BUILD_BENCH=ON > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
  cmake --build "$build" --target luz_report -j"$(nproc)"
fi
"$build/luz_report" --out "$here/docs" "${extra[@]}"
# 160×120: its 1024-sample reference traces ~40 M shadow rays in the double reference.
"$build/luz_report" "$here/scenes/seed/06-area-light.json" --width 160 --height 120 --out "$here/docs" "${extra[@]}"
