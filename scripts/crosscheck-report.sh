#!/usr/bin/env bash
# The cross-check tables of docs/crosscheck.md: kernels (on the test device, PoCL's CPU device
# unless LUZ_TEST_DEVICE names another) against the double reference for every example and SPD
# scene, the precision split against ref::Renderer<float>, and the ray counts.
#   scripts/crosscheck-report.sh [BUILD_DIR] [xc_report options: --scene SUBSTRING... --save]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[[ $# -gt 0 ]] && shift
cmake --build "$build" -j2 --target xc_report >/dev/null
"$build/tests/crosscheck/xc_report" "$@"
