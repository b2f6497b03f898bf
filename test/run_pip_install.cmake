# SPDX-License-Identifier: LGPL-3.0-or-later
# The Python module installed as a user would: `pip install --no-build-isolation .` into a
# fresh venv in WORK_DIR (with the system's site packages, for numpy), offline (--no-index),
# from the build tree BUILD_DIR (SHAPE_INTERPOLATION_BUILD_DIR: nothing is compiled again).
# The module then imports from the venv and interpolates two poses, run from outside the
# source tree; and `python -m build --no-isolation --wheel` makes a wheel, when the build
# package is installed.
#   -DPYTHON=interpreter -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed:\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
set(venv ${WORK_DIR}/venv)
run("making the venv" ${PYTHON} -m venv --system-site-packages ${venv})
run("pip install" ${CMAKE_COMMAND} -E env SHAPE_INTERPOLATION_BUILD_DIR=${BUILD_DIR} PYTHONDONTWRITEBYTECODE=1
    ${venv}/bin/python -m pip install --no-build-isolation --no-index --no-cache-dir --disable-pip-version-check ${SOURCE_DIR})
run("the installed module" ${venv}/bin/python -c "
import numpy as np, shape_interpolation as si
tetra = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
moved = tetra @ np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]], float).T
frame = si.Interpolation([tetra, moved], faces, refinement='none').interpolate([0.5, 0.5])
print(si.__file__, si.__version__, frame.shape)")
if(NOT out MATCHES "^${venv}/lib/python[0-9.]+/site-packages/shape_interpolation[^ ]* [0-9.]+ \\(4, 3\\)")
  message(FATAL_ERROR "the module does not import from the venv:\n${out}")
endif()
message("venv: ${out}")
execute_process(COMMAND ${PYTHON} -c "import build" RESULT_VARIABLE has_build OUTPUT_QUIET ERROR_QUIET)
if(has_build EQUAL 0)
  run("python -m build" ${CMAKE_COMMAND} -E chdir ${SOURCE_DIR} ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
      ${PYTHON} -m build --no-isolation --wheel --outdir ${WORK_DIR}/wheel -C build-dir=${BUILD_DIR} .)
  file(GLOB wheel ${WORK_DIR}/wheel/shape_interpolation-*.whl)
  if(NOT wheel)
    message(FATAL_ERROR "python -m build made no wheel:\n${out}")
  endif()
  message("wheel: ${wheel}")
endif()
