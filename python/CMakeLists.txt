# SPDX-License-Identifier: LGPL-3.0-or-later
# The Python module shape_interpolation (pybind11), built when pybind11 and a Python 3
# interpreter with its headers and numpy are found (Debian: pybind11-dev, python3-dev,
# python3-numpy). Python3_EXECUTABLE chooses the interpreter; the module is installed into
# its site directory (SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR, install component "python").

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

set(SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR "${Python3_SITEARCH}" CACHE PATH
    "Where cmake --install puts the Python module (default: the interpreter's site directory)")
install(TARGETS shape_interpolation_python LIBRARY DESTINATION ${SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR}
        COMPONENT python)

# For the tests (test/CMakeLists.txt): the interpreter and the module's directory.
set(SHAPE_INTERPOLATION_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(SHAPE_INTERPOLATION_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
