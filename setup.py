"""setuptools driving the project's CMake build: `pip install --no-build-isolation .`.

The build folder is $SUPPORTBENCH_BUILD_DIR, else build/ (the folder tools/run and tools/test
use): a configured one is reused as it is (an incremental build of the targets below), an
absent one is configured Release for this interpreter, without tests and benchmarks. The
wheel holds python/supportbench (the .py files, stubs and the extension modules as CMake
assembles them in BUILD/python/supportbench) and the command line's binaries in
supportbench/bin/, which the `supportbench` console script (supportbench/__main__.py) runs.
setuptools' own scratch files go under BUILD/setuptools, not into the source tree.
"""

import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
BUILD = os.path.abspath(os.environ.get("SUPPORTBENCH_BUILD_DIR", os.path.join(ROOT, "build")))
# The dispatcher and the three binaries it runs (tools/CMakeLists.txt).
CLI_BINARIES = ("supportbench", "supportbench-core", "supportbench-sim", "supportbench-full")


def project_version() -> str:
    """project(supportbench VERSION X.Y.Z) of the top-level CMakeLists.txt."""
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        match = re.search(r"project\(supportbench VERSION ([0-9.]+)", f.read())
    if not match:
        raise RuntimeError("CMakeLists.txt: no 'project(supportbench VERSION ...)'")
    return match.group(1)


def run(command):
    print("supportbench setup:", " ".join(command), flush=True)
    subprocess.run(command, check=True)


class CMakeBuild(build_ext):
    """Builds the CMake targets and copies the package and binaries into build_lib."""

    def run(self):
        if not os.path.exists(os.path.join(BUILD, "CMakeCache.txt")):
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            run(["cmake", "-S", ROOT, "-B", BUILD, *generator, "-DCMAKE_BUILD_TYPE=Release",
                 "-DSUPPORTBENCH_BUILD_TESTS=OFF", "-DSUPPORTBENCH_BUILD_BENCH=OFF",
                 "-DSUPPORTBENCH_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        run(["cmake", "--build", BUILD, "--target", "supportbench", "supportbench_python",
             "--parallel", jobs])
        self.copy_package(os.path.join(self.build_lib, "supportbench"))

    def copy_package(self, dest):
        package = os.path.join(BUILD, "python", "supportbench")
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        modules = [f for f in os.listdir(package) if f.endswith(".so")]
        if not any(f.endswith(suffix) for f in modules):
            raise RuntimeError(
                f"{package} holds {modules or 'no extension modules'}, none for this interpreter "
                f"({sys.executable}, {suffix}); configure {BUILD} with "
                f"-DPython3_EXECUTABLE={sys.executable} or set SUPPORTBENCH_BUILD_DIR"
            )
        os.makedirs(os.path.join(dest, "bin"), exist_ok=True)
        for name in os.listdir(package):
            if name.endswith((".py", ".pyi", ".so")) or name == "py.typed":
                shutil.copy2(os.path.join(package, name), os.path.join(dest, name))
        for name in CLI_BINARIES:
            shutil.copy2(os.path.join(BUILD, "tools", name), os.path.join(dest, "bin", name))


os.makedirs(os.path.join(BUILD, "setuptools"), exist_ok=True)
setup(
    version=project_version(),
    packages=["supportbench"],
    package_dir={"": "python"},
    package_data={"supportbench": ["*.pyi", "py.typed"]},
    # One placeholder extension: it makes the wheel platform-specific and runs CMakeBuild.
    ext_modules=[Extension("supportbench._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={
        "build": {"build_base": os.path.join(BUILD, "setuptools")},
        "egg_info": {"egg_base": os.path.join(BUILD, "setuptools")},
    },
    zip_safe=False,
)
