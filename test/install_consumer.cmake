# SPDX-License-Identifier: LGPL-3.0-or-later
# A user's project finds the library with find_package(Shape_interpolation 0.2 REQUIRED) in
# two ways, and is built and run each time: installed into a fresh prefix (cmake --install),
# and in the build tree (-DShape_interpolation_DIR=BUILD_DIR), linked with
# Shape_interpolation::Compiled (COMPILED=ON: the library was built) and, from the prefix,
# header-only. A request for another 0.y version is refused (releases of different 0.y
# versions are not compatible). Every component goes into the prefix: with CLI (the program
# was built) it holds bin/shape_interpolate, and with PYTHON (the Python module was built) the
# module, in PYTHON_INSTALL_DIR under the prefix, imports from there (an absolute
# PYTHON_INSTALL_DIR is installed under a DESTDIR instead).
#   -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DVERSION=major.minor -DCOMPILED=ON|OFF
#   [-DCLI=ON|OFF] [-DPYTHON=interpreter -DPYTHON_INSTALL_DIR=...]
file(REMOVE_RECURSE ${WORK_DIR})
# Every component into the prefix, as a user without write access elsewhere would install.
if(PYTHON AND IS_ABSOLUTE "${PYTHON_INSTALL_DIR}")
  set(component --component Unspecified) # the module goes to its own directory, tested below
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix ${component}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install failed:\n${out}${err}")
endif()
if(CLI AND NOT EXISTS ${WORK_DIR}/prefix/bin/shape_interpolate)
  message(FATAL_ERROR "shape_interpolate is not in ${WORK_DIR}/prefix/bin:\n${out}")
endif()
if(PYTHON)
  if(component)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${WORK_DIR}/destdir
                            ${CMAKE_COMMAND} --install ${BUILD_DIR} --component python
                    RESULT_VARIABLE status OUTPUT_QUIET)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "installing the Python module failed")
    endif()
    set(module_dir ${WORK_DIR}/destdir${PYTHON_INSTALL_DIR})
  else()
    set(module_dir ${WORK_DIR}/prefix/${PYTHON_INSTALL_DIR})
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${module_dir}
                          ${PYTHON} -c "import shape_interpolation as si; print(si.__file__, si.__version__)"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "^${module_dir}/shape_interpolation.* ${VERSION}\\.")
    message(FATAL_ERROR "the installed Python module does not import from ${module_dir}:\n${out}${err}")
  endif()
  message("python: ${out}")
endif()

# Configures, builds and runs the consumer of test/consumer in WORK_DIR/NAME with ARGN.
function(consumer name)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${WORK_DIR}/${name}
                          -DCMAKE_BUILD_TYPE=Release -DCONSUMER_VERSION=${VERSION} ${ARGN}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: configuring the consumer failed:\n${out}${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/${name}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: building the consumer failed:\n${out}${err}")
  endif()
  execute_process(COMMAND ${WORK_DIR}/${name}/consumer RESULT_VARIABLE status OUTPUT_VARIABLE out)
  if(NOT status EQUAL 0 OR NOT out MATCHES "Shape_interpolation ${VERSION}\\.")
    message(FATAL_ERROR "${name}: the consumer failed:\n${out}")
  endif()
  message("${name}: ${out}")
endfunction()

if(COMPILED)
  set(target Compiled)
else()
  set(target Shape_interpolation)
endif()
consumer(from_prefix -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCONSUMER_TARGET=${target})
consumer(from_build_tree -DShape_interpolation_DIR=${BUILD_DIR} -DCONSUMER_TARGET=${target})
if(COMPILED)
  consumer(from_prefix_header_only -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCONSUMER_TARGET=Shape_interpolation)
endif()

# Another minor version is not compatible.
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)$" _ "${VERSION}")
set(major ${CMAKE_MATCH_1})
math(EXPR minor "${CMAKE_MATCH_2} + 1")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${WORK_DIR}/other_version
                        -DCONSUMER_VERSION=${major}.${minor} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "compatible with requested version \"${major}\\.${minor}\"")
  message(FATAL_ERROR "find_package(Shape_interpolation ${major}.${minor}) was not refused:\n${err}")
endif()
