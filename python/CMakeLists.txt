# SPDX-License-Identifier: LGPL-3.0-or-later
# The Python module shape_interpolation (pybind11), built when pybind11 and a Python 3
# interpreter with its headers and numpy are found (Debian: pybind11-dev, python3-dev,
# python3-numpy). Python3_EXECUTABLE chooses the interpreter; the module is installed under
# the install prefix (SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR, install component "python"), and
# pip installs it through pyproject.toml and build_backend.py.

find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "Python module: not built (install python3-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_status
                OUTPUT_QUIET ERROR_QUIET)
if(NOT numpy_status EQUAL 0)
  message(STATUS "Python module: not built: ${Python3_EXECUTABLE} cannot import numpy "
                 "(install python3-numpy, or set Python3_EXECUTABLE to an interpreter that has it)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: not built (install pybind11-dev)")
  return()
endif()
message(STATUS "Python module: built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")

pybind11_add_module(shape_interpolation_python MODULE NO_EXTRAS shape_interpolation_module.cpp)
set_target_properties(shape_interpolation_python PROPERTIES OUTPUT_NAME shape_interpolation
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(shape_interpolation_python PRIVATE ${shape_interpolation_library})
shape_interpolation_compile_options(shape_interpolation_python)
if(NOT TARGET Shape_interpolation_compiled AND TARGET shape_interpolation_cholmod)
  target_link_libraries(shape_interpolation_python PRIVATE shape_interpolation_cholmod)
endif()
if(TARGET shape_interpolation_tinygltf)
  target_link_libraries(shape_interpolation_python PRIVATE shape_interpolation_tinygltf)
endif()

# Under the install prefix, like the rest (cmake --install build --prefix P): P/lib/pythonX.Y/
# site-packages, the site directory of a venv P and, for P = ~/.local, the user's. An
# absolute directory, such as the interpreter's own site directory, is used as it is. Build
# trees configured when the default was the interpreter's site directory move to the new one.
if(NOT SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR_UNDER_PREFIX AND SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR STREQUAL Python3_SITEARCH)
  unset(SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR CACHE)
endif()
set(SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR_UNDER_PREFIX ON CACHE INTERNAL "")
set(SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python module: relative to the install prefix, or absolute")
install(TARGETS shape_interpolation_python LIBRARY DESTINATION ${SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR}
        COMPONENT python)

# For the tests (test/CMakeLists.txt): the interpreter and the module's directory.
set(SHAPE_INTERPOLATION_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(SHAPE_INTERPOLATION_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
