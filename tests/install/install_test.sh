#!/bin/sh
# install_test.sh BUILD_DIR EMBED_SOURCE CMAKE CXX (tests/install/CMakeLists.txt)
set -eu
build=$1 embed=$2 cmake=$3 cxx=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/luz-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
# Moved as a whole: nothing in it may point at where it was installed, nor at the build tree.
mv "$work/prefix" "$work/moved"
p=$work/moved
for f in bin/luz include/luz/luz.h lib/cmake/Luz/LuzConfig.cmake; do [ -f "$p/$f" ] || fail "$f not installed"; done
ls "$p"/lib*/libluz.so > /dev/null || fail "libluz.so not installed"
ls "$p"/lib*/luz/libluz_oiio.so > /dev/null || fail "the image module not installed"
if grep -l -F "$build" "$p/bin/luz" "$p"/lib*/libluz.so* > /dev/null 2>&1; then fail "an installed binary names the build folder $build"; fi

# The consumer: configured and built against the package, run.
"$cmake" -S "$embed" -B "$work/embed" -DCMAKE_PREFIX_PATH="$p" -DCMAKE_CXX_COMPILER="$cxx" > "$work/embed.log" 2>&1 \
    || { cat "$work/embed.log"; fail "configuring examples/embed against the package"; }
"$cmake" --build "$work/embed" > "$work/embed-build.log" 2>&1 || { cat "$work/embed-build.log"; fail "building examples/embed"; }
out=$("$work/embed/luz_embed") || fail "luz_embed exited $?: $out"
echo "$out"
echo "$out" | grep -q "<default> 64x48" || fail "luz_embed did not render the default scene at 64x48"
# The README's tour of the API (examples/embed/api_tour.cpp): every step, verify passing.
tour=$("$work/embed/luz_api_tour") || fail "luz_api_tour exited $?: $tour"
echo "$tour"
for step in "render: 64x48" "crop: 32x32" "prepared: " "verify: PASS" "info: 5 primitives" "bench: .*4 of 4 scenes validated"; do
    echo "$tour" | grep -q "$step" || fail "luz_api_tour printed no '$step'"
done

# The installed luz from another folder, writing a TIFF (the OpenImageIO module's; PNG and EXR
# are written without it), and reading nothing from the build tree.
mkdir "$work/elsewhere"
cd "$work/elsewhere"
LUZ_WAIT_FOR_KERNELS=1 "$p/bin/luz" render --width 16 --height 12 -o tiny.tif --quiet || fail "the installed luz could not render a TIFF"
[ -s tiny.tif ] || fail "the installed luz wrote no tiny.tif"
"$p/bin/luz" --version
echo PASS
