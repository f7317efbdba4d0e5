#!/usr/bin/env bash
# Installs every Debian package Luz needs to build, test and benchmark.
# Idempotent: when everything is present it only runs one dpkg query and exits quietly.
set -euo pipefail

packages=(
  # toolchain
  cmake g++ make pkg-config
  # clang with its runtime libraries: libFuzzer and the sanitizers of the fuzz targets
  clang libclang-rt-14-dev
  # scripts/format.sh --check (CI's first step): the clang-format the tree is formatted with
  clang-format-14
  # OpenCL: the PoCL CPU device, the ICD loader, headers and C++ bindings
  pocl-opencl-icd ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers clinfo
  # libraries
  libglm-dev libpng-dev libopenexr-dev libopenimageio-dev nlohmann-json3-dev libtinyobjloader-dev libcli11-dev libssl-dev
  # the Python module (pybind11) and its tests; pip install --no-build-isolation . uses setuptools
  pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-pip
  # MPI: one image across `mpirun -np N luz render` ranks (found by CMake when present)
  libopenmpi-dev openmpi-bin
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev libembree-dev gnuplot-nox hyperfine
  # scripts/speed-table.sh: the Embree anchor (../shared/tools/embree_anchor: TBB, stb_image_write)
  # and POV-Ray 3.7, the peer renderer of its table; Python for its scene and table tools
  libtbb-dev libstb-dev povray python3
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if ! $sudo apt-get install -y --no-install-recommends "${missing[@]}" >/tmp/luz-apt.log 2>&1; then
  $sudo apt-get update -q >>/tmp/luz-apt.log 2>&1
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" >>/tmp/luz-apt.log 2>&1 || {
    echo "install-deps: apt-get failed; see /tmp/luz-apt.log" >&2
    tail -n 20 /tmp/luz-apt.log >&2
    exit 1
  }
fi
