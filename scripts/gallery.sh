#!/usr/bin/env bash
# Renders the pictures of docs/gallery/ with the kernels: the default scene, every example scene
# of scenes/seed/, and the SPD standard scenes in the SPD profile; then the reference renderer's
# side-by-side strips (flat/Gouraud/Phong, the transparency modes, hard and soft shadows), which
# the reference tests write.
#   scripts/gallery.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
luz="$build/luz"
out="$root/docs/gallery"
mkdir -p "$out"

"$luz" render -q -o "$out/default.png"
for scene in "$root"/scenes/seed/*.json; do
  "$luz" render "$scene" -q -o "$out/$(basename "$scene" .json).png"
done
for scene in balls_s4 teapot_s12 tetra_s6; do
  "$luz" render "$root/tests/scenes/spd/$scene.nff" --spd -q -o "$out/spd-$scene.png"
done

"$build/tests/reference/test_reference" --gtest_filter='Gallery.*' >/dev/null
for strip in mesh-shading transparency shadows; do
  cp "$build/test-output/reference/gallery-$strip.png" "$out/gallery-$strip.png"
done
echo "gallery: $(ls "$out" | wc -l) pictures in $out"
