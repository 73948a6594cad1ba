# Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
# This file is part of the LCT_mesh_optimization package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
"""pip installation of the Python module lct (python/lct and the extension lct._lct).

    /usr/bin/python3 -m pip install --no-build-isolation --break-system-packages .
    /usr/bin/python3 -m pip install --no-build-isolation --target /tmp/lct_pip .

The extension is built by the project's own CMake build (target _lct, python/CMakeLists.txt), so
that it gets exactly the flags, CGAL, Eigen and TetGen set-up of the C++ tools: CMake configures
the repository in build-py/pip-cmake (or in $LCT_CMAKE_BUILD_DIR, for instance an existing build
tree, where only _lct is rebuilt) with this interpreter, builds _lct (parallel jobs from
$CMAKE_BUILD_PARALLEL_LEVEL, default 1: a CGAL translation unit needs about 3.5 GB) and copies it
into the package. Needs Debian's cmake, g++, libcgal-dev, libeigen3-dev, libtet1.5-dev,
pybind11-dev; no network.
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
VERSION = (ROOT / "package_info" / "LCT_mesh_optimization" / "version").read_text().split()[0]
# setuptools' folders live in build-py/ (ignored by git through its own .gitignore)
(ROOT / "build-py" / "setuptools").mkdir(parents=True, exist_ok=True)
if not (ROOT / "build-py" / ".gitignore").exists():
    (ROOT / "build-py" / ".gitignore").write_text("*\n")


class CMakeBuild(build_ext):
    """builds lct._lct with CMake (the repository's CMakeLists.txt, target _lct)"""

    def build_extension(self, ext):
        build_dir = os.environ.get("LCT_CMAKE_BUILD_DIR")
        build_dir = pathlib.Path(build_dir).resolve() if build_dir else ROOT / "build-py" / "pip-cmake"
        build_dir.mkdir(parents=True, exist_ok=True)
        cache = build_dir / "CMakeCache.txt"
        if not cache.exists() or not os.environ.get("LCT_CMAKE_BUILD_DIR"):
            subprocess.check_call([
                "cmake", "-S", str(ROOT), "-B", str(build_dir),
                "-DCMAKE_BUILD_TYPE=Release",
                "-DLCT_BUILD_TESTS=OFF", "-DLCT_BUILD_BENCHMARKS=OFF", "-DLCT_BUILD_PYTHON=ON",
                f"-DPYTHON_EXECUTABLE={sys.executable}",
            ])
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "_lct"])
        built = sorted((build_dir / "python" / "lct").glob("_lct*.so"))
        if not built:
            raise RuntimeError(f"the CMake build left no _lct*.so in {build_dir / 'python' / 'lct'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)


setup(
    name="lct",
    version=VERSION,
    description="Anisotropic simplicial meshing by locally convex triangulation (Fu et al. 2014): "
                "the Python binding of the CGAL package LCT_mesh_optimization",
    long_description=(ROOT / "python" / "README.md").read_text(),
    long_description_content_type="text/markdown",
    license="GPL-3.0-or-later",
    python_requires=">=3.9",
    # numpy (and meshio, matplotlib) come from the system (Debian python3-numpy...): not declared
    # as requirements, so that `pip install --target DIR .` works offline
    packages=["lct"],
    package_dir={"lct": "python/lct"},
    ext_modules=[Extension("lct._lct", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    # setuptools' own build and metadata folders: not build/ (the C++ build tree)
    options={"build": {"build_base": "build-py/setuptools"},
             "egg_info": {"egg_base": "build-py/setuptools"}},
)
