"""The build of `pip install .` (pyproject.toml): build_ext runs CMake — configure for the
running interpreter, build the extension _drogue and the `drogue` program — and puts both in
the package next to the pure-Python modules of python/drogue.

DROGUE_CMAKE_BUILD_DIR=DIR reuses an existing CMake build directory (e.g. build/, whose
objects are then up to date) instead of configuring one under setuptools' build folder;
CMAKE_BUILD_PARALLEL_LEVEL sets the jobs (default 2). ccache is used when installed."""

import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    """project(drogue VERSION X.Y.Z) of CMakeLists.txt: the one source of the version."""
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(\s*drogue\s+VERSION\s+([0-9][0-9.]*)", f.read())
    if not m:
        sys.exit("setup.py: no 'project(drogue VERSION …)' in CMakeLists.txt")
    return m.group(1)


def read_build_info(path):
    info = {}
    with open(path, encoding="utf-8") as f:
        exec(compile(f.read(), path, "exec"), info)  # noqa: S102 (our own generated file)
    return info


class CMakeBuild(build_ext):
    """Builds the extension and the program with CMake instead of compiling sources."""

    def run(self):
        reused = os.environ.get("DROGUE_CMAKE_BUILD_DIR")
        build_dir = os.path.abspath(reused or os.path.join(self.build_temp, "cmake"))
        if not reused:
            configure = ["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                         f"-DPython3_EXECUTABLE={sys.executable}", "-DDROGUE_BUILD_PYTHON=ON",
                         "-DDROGUE_BUILD_TESTS=OFF", "-DDROGUE_BUILD_BENCHMARKS=OFF"]
            if shutil.which("ccache"):
                configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.check_call(configure)
        elif not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            sys.exit(f"setup.py: DROGUE_CMAKE_BUILD_DIR={reused}: not a CMake build directory")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", build_dir, "-j", jobs,
                               "--target", "drogue_python", "drogue"])
        package = os.path.join(build_dir, "python", "drogue")
        if not os.path.isdir(package):
            sys.exit(f"setup.py: {build_dir} has no python/drogue: configure it with "
                     "-DDROGUE_BUILD_PYTHON=ON (pybind11 and the Python headers)")
        info = read_build_info(os.path.join(package, "_build_info.py"))
        soabi = sysconfig.get_config_var("SOABI")
        if info["soabi"] != soabi:
            sys.exit(f"setup.py: {build_dir} builds the extension for {info['python_executable']} "
                     f"({info['soabi']}), not for {sys.executable} ({soabi}): unset "
                     "DROGUE_CMAKE_BUILD_DIR, or configure that directory with "
                     f"-DPython3_EXECUTABLE={sys.executable}")
        if info["version"] != self.distribution.get_version():
            sys.exit(f"setup.py: {build_dir} was configured for version {info['version']}, "
                     f"CMakeLists.txt says {self.distribution.get_version()}: reconfigure it")
        ext = self.extensions[0]
        target = self.get_ext_fullpath(ext.name)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(os.path.join(package, "_drogue" + suffix), target)
        shutil.copy2(os.path.join(package, "_build_info.py"), os.path.dirname(target))
        program = os.path.join(os.path.dirname(target), "_bin", "drogue")
        os.makedirs(os.path.dirname(program), exist_ok=True)
        shutil.copy2(os.path.join(build_dir, "tools", "drogue", "drogue"), program)


setup(
    version=project_version(),
    packages=["drogue"],
    package_dir={"": "python"},
    ext_modules=[Extension("drogue._drogue", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build folder beside, not inside, the usual CMake build/ folder.
    options={"build": {"build_base": "build-python"}},
    zip_safe=False,
)
