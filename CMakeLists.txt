cmake_minimum_required(VERSION 3.25)
project(luz VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LUZ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LUZ_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(LUZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUZ_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# -ffp-contract=off: the host compiles the kernels' pure headers too, and fused multiply-adds
# would make host results depend on the compiler's whims (and break watertight edge tests).
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(LUZ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Executables and tests built here find the OpenImageIO module (libluz_oiio.so, build/) through
# their run path; `cmake --install` replaces it with the installed layout's, relative to
# $ORIGIN (host/CMakeLists.txt), so an installed luz holds no build-tree path.
set(CMAKE_BUILD_RPATH "${PROJECT_BINARY_DIR}")
include(GNUInstallDirs)

find_package(OpenCL REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config for it insists on its command-line tools
# and on OpenCV's headers, neither of which Luz needs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# PNG and EXR are written (and PNG textures read) with libpng and OpenEXR themselves: OpenImageIO
# stays for the other formats only, loaded when one is used (host/image/oiio_codec.h).
find_package(PNG)
if(NOT PNG_FOUND)
  message(FATAL_ERROR "libpng not found: Luz writes PNG images with it (Debian: apt-get install libpng-dev, "
                      "or run scripts/install-deps.sh)")
endif()
find_package(OpenEXR CONFIG QUIET)
if(NOT OpenEXR_FOUND)
  message(FATAL_ERROR "OpenEXR (its CMake package) not found: Luz writes EXR images with it (Debian: apt-get install "
                      "libopenexr-dev, or run scripts/install-deps.sh)")
endif()
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

# MPI (OpenMPI: Debian's libopenmpi-dev): one image across `mpirun -np N luz render` ranks
# (docs/scale-out.md). Found automatically; -DLUZ_MPI=OFF builds without it even when present.
option(LUZ_MPI "Build luz render with MPI when an MPI is found" ON)
set(LUZ_WITH_MPI OFF)
if(LUZ_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(LUZ_WITH_MPI ON)
    message(STATUS "MPI found (${MPIEXEC_EXECUTABLE}): luz render runs across mpirun ranks")
  else()
    message(STATUS "MPI not found: luz is built without it (install libopenmpi-dev for mpirun -np N luz render)")
  endif()
endif()

add_subdirectory(kernels)
add_subdirectory(scenes)
add_subdirectory(host)
add_subdirectory(reference)
# libluz.so (host/CMakeLists.txt) links these static libraries into itself.
set_target_properties(luz_cl luz_scene luz_image luz_engine luz_verify luz_reference luz_embedded_kernels luz_embedded_scenes
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
include(cmake/Install.cmake)

# Python: Debian's interpreter, whose pybind11, NumPy and pytest install-deps.sh installs, unless
# another one is named (-DPython3_EXECUTABLE=..., as setup.py does for the pip that runs it).
option(LUZ_BUILD_PYTHON "Build the Python module (needs pybind11 and Python's headers)" ON)
if(LUZ_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    add_subdirectory(python)
  else()
    message(STATUS "Python 3 headers not found: no Python module (Debian: apt-get install python3-dev)")
  endif()
endif()

if(LUZ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(tests/install)
  if(TARGET luz_python)
    add_subdirectory(tests/python)
  endif()
endif()
if(LUZ_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(LUZ_FUZZ)
  add_subdirectory(fuzz)
endif()
