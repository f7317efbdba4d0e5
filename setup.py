"""Builds the Python package `luz` with CMake: `pip install --no-build-isolation .`

The extension (python/luz_module.cpp) holds the engine itself; the package is python/luz/ with
the extension and the OpenImageIO module (libluz_oiio.so) copied beside it. CMake builds only
those two targets, without tests or benchmarks, in setuptools' temporary build folder; with
LUZ_BUILD_DIR=build it builds them in that already configured folder instead (no second build
of the engine).
"""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        existing = os.environ.get("LUZ_BUILD_DIR")
        build = os.path.abspath(existing or os.path.join(self.build_temp, "cmake"))
        configure = [
            "cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
            "-DLUZ_BUILD_TESTS=OFF", "-DLUZ_BUILD_BENCH=OFF", "-DLUZ_WARM_KERNEL_CACHE=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        if not existing:
            subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "--build", build, "--target", "luz_python", "-j", jobs], check=True)
        target = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))
        os.makedirs(target, exist_ok=True)
        built = os.path.join(build, "python", "luz")
        for name in os.listdir(built):
            if name.startswith("_luz") or name == "libluz_oiio.so":
                shutil.copy2(os.path.join(built, name), target)


setup(
    packages=["luz"],
    package_dir={"": "python"},
    ext_modules=[Extension("luz._luz", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
