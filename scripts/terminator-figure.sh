#!/usr/bin/env bash
# docs/terminator-{before,after,reference}.png: the shadow terminator of a coarse smooth sphere
# mesh (scenes/figures/terminator.json) before and after Hanika's fix (kernels/geom/terminator.h):
#   before:    the kernels of commit BEFORE (through LUZ_KERNEL_DIR), without the fix;
#   after:     the kernels built here;  reference: the reference renderer, with the fix.
#   scripts/terminator-figure.sh [BUILD_DIR] [BEFORE]
# BEFORE defaults to the parent of the commit that added kernels/geom/terminator.h.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
if [ $# -ge 2 ]; then
  before=$2
else
  before=$(git -C "$root" log --diff-filter=A -n 1 --format=%H -- kernels/geom/terminator.h)~1
fi
scene="$root/scenes/figures/terminator.json"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git -C "$root" archive "$before" kernels | tar -x -C "$tmp"
LUZ_KERNEL_DIR="$tmp/kernels" "$build/luz" render "$scene" -q --wait-for-kernels -o "$root/docs/terminator-before.png"
"$build/luz" render "$scene" -q --wait-for-kernels -o "$root/docs/terminator-after.png"
"$build/luz" render "$scene" -q --engine reference -o "$root/docs/terminator-reference.png"
echo "docs/terminator-*.png: before ($before), after, reference"
