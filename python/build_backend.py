# SPDX-License-Identifier: LGPL-3.0-or-later
"""The PEP 517 build backend of the Python module shape_interpolation (pyproject.toml).

It drives the project's CMake build, so that `python3 -m pip install --no-build-isolation .`
and `python3 -m build --no-isolation --wheel` need nothing but CMake, a C++17 compiler and
the packages the CMake build itself needs (pybind11, the interpreter's headers, numpy, CGAL,
Eigen): no package from an index. The wheel holds the compiled module, for the interpreter
that runs the backend (its version, ABI and platform).

Settings, as config settings (`pip install --config-settings KEY=VALUE`, `python3 -m build
-C KEY=VALUE`) or environment variables:

- `build-dir` / `SHAPE_INTERPOLATION_BUILD_DIR`: a CMake build directory to use. A
  configured one (with a CMakeCache.txt, such as scripts/quickstart.sh's `build`) is used as
  it is: only its target shape_interpolation_python is brought up to date, and the module
  must have been built for an interpreter with this one's extension suffix. A missing one is
  configured for this interpreter and kept, so that the next build is incremental. Without
  it, the module is built in a temporary directory, removed afterwards.
- `cmake-args` / `SHAPE_INTERPOLATION_CMAKE_ARGS`: more arguments of the CMake configure
  step (shell syntax), for example `-DSHAPE_INTERPOLATION_WITH_CHOLMOD=OFF`.
"""

import base64
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME = "shape_interpolation"


def _version():
    """The version of include/Shape_interpolation/Version.h, as CMake reads it."""
    with open(os.path.join(SOURCE_DIR, "include", "Shape_interpolation", "Version.h")) as f:
        text = f.read()
    parts = [re.search(r"^#define SHAPE_INTERPOLATION_VERSION_%s ([0-9]+)$" % part, text, re.M).group(1)
             for part in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def _metadata():
    return ("Metadata-Version: 2.1\n"
            "Name: shape-interpolation\n"
            "Version: %s\n"
            "Summary: Multiscale interpolation of triangle-mesh poses (the Shape_interpolation library)\n"
            "License: LGPL-3.0-or-later\n"
            "Requires-Python: >=3.7\n"
            "Requires-Dist: numpy\n" % _version())


def _tag():
    """The wheel tag of this interpreter: cpXY-cpXY-platform."""
    if sys.implementation.name != "cpython":
        raise RuntimeError("the module is built for CPython only, not %s" % sys.implementation.name)
    python = "cp%d%d" % sys.version_info[:2]
    platform = re.sub(r"[-.]", "_", sysconfig.get_platform())
    return "%s-%s-%s" % (python, python, platform)


def _dist_info():
    return "%s-%s.dist-info" % (NAME, _version())


def _setting(config_settings, key, variable):
    value = (config_settings or {}).get(key)
    return value if value else os.environ.get(variable) or None


def _run(command, **kwargs):
    print("build_backend: " + " ".join(shlex.quote(c) for c in command), file=sys.stderr)
    subprocess.run(command, check=True, **kwargs)


def _configure(build_dir, config_settings):
    command = ["cmake", "-S", SOURCE_DIR, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
               "-DPython3_EXECUTABLE=" + sys.executable]
    command += ["-DSHAPE_INTERPOLATION_BUILD_%s=OFF" % part for part in ("TESTS", "EXAMPLES", "BENCHMARKS", "DOC")]
    try:  # pybind11's CMake files, when the interpreter has pybind11 (else CMake's search)
        import pybind11
        command.append("-Dpybind11_DIR=" + pybind11.get_cmake_dir())
    except ImportError:
        pass
    command += shlex.split(_setting(config_settings, "cmake-args", "SHAPE_INTERPOLATION_CMAKE_ARGS") or "")
    _run(command)


def _build_module(build_dir, stage_dir):
    """Builds the module in build_dir and installs it under stage_dir; returns its path."""
    if not os.path.isdir(os.path.join(build_dir, "python", "CMakeFiles", "shape_interpolation_python.dir")):
        raise RuntimeError("%s has no Python module: CMake's 'Python module:' line says what is missing "
                           "(pybind11-dev, python3-dev, numpy for %s)" % (build_dir, sys.executable))
    _run(["cmake", "--build", build_dir, "--target", "shape_interpolation_python",
          "--parallel", os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)])
    # DESTDIR keeps an absolute SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR inside stage_dir too.
    _run(["cmake", "--install", build_dir, "--component", "python", "--prefix", "/"],
         env=dict(os.environ, DESTDIR=stage_dir))
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    found = [os.path.join(d, f) for d, _, files in os.walk(stage_dir) for f in files if f.startswith(NAME)]
    matching = [path for path in found if path.endswith(suffix)]
    if len(matching) != 1:
        raise RuntimeError("%s built %s, not one module for this interpreter (%s, suffix %s): configure a build "
                           "directory with -DPython3_EXECUTABLE=%s" % (build_dir, found, sys.executable, suffix,
                                                                      sys.executable))
    return matching[0]


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d\n" % (name, digest, len(data))


def _write_wheel(wheel_directory, module_path):
    wheel_name = "%s-%s-%s.whl" % (NAME, _version(), _tag())
    with open(module_path, "rb") as f:
        module = f.read()
    files = {os.path.basename(module_path): module,
             _dist_info() + "/METADATA": _metadata().encode(),
             _dist_info() + "/WHEEL": ("Wheel-Version: 1.0\nGenerator: shape_interpolation build_backend\n"
                                       "Root-Is-Purelib: false\nTag: %s\n" % _tag()).encode()}
    record_name = _dist_info() + "/RECORD"
    record = "".join(_record_line(name, data) for name, data in files.items()) + record_name + ",,\n"
    with zipfile.ZipFile(os.path.join(wheel_directory, wheel_name), "w", zipfile.ZIP_DEFLATED) as wheel:
        for name, data in files.items():
            wheel.writestr(name, data)
        wheel.writestr(record_name, record)
    return wheel_name


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    directory = os.path.join(metadata_directory, _dist_info())
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "METADATA"), "w") as f:
        f.write(_metadata())
    return _dist_info()


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    build_dir = _setting(config_settings, "build-dir", "SHAPE_INTERPOLATION_BUILD_DIR")
    build_dir = os.path.abspath(build_dir) if build_dir else None
    work_dir = tempfile.mkdtemp(prefix="shape_interpolation_wheel_")
    try:
        if build_dir is None:
            build_dir = os.path.join(work_dir, "build")
        if not os.path.isfile(os.path.join(build_dir, "CMakeCache.txt")):
            _configure(build_dir, config_settings)
        module_path = _build_module(build_dir, os.path.join(work_dir, "stage"))
        return _write_wheel(wheel_directory, module_path)
    finally:
        shutil.rmtree(work_dir, ignore_errors=True)
