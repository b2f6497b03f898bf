# SPDX-License-Identifier: LGPL-3.0-or-later
# The Doxygen manual: `cmake --build BUILD --target doc` writes BUILD/doc/html/index.html
# and fails if Doxygen reports any warning (they are in BUILD/doc/doxygen_warnings.log).
# Needs Doxygen and Graphviz's dot (Debian: doxygen graphviz). Without them the rest of the
# project builds as usual, and the doc target only reports that they are missing, and fails.
find_package(Doxygen QUIET COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen and Graphviz dot: not found (install doxygen graphviz); the doc target fails")
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "doc: Doxygen and Graphviz dot were not found when configuring (install doxygen graphviz, then re-run CMake)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
  return()
endif()
message(STATUS "Doxygen ${DOXYGEN_VERSION}: target doc builds the manual in ${CMAKE_CURRENT_BINARY_DIR}/html")

set(SHAPE_INTERPOLATION_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
set(SHAPE_INTERPOLATION_DOC_WARNINGS ${CMAKE_CURRENT_BINARY_DIR}/doxygen_warnings.log)
get_filename_component(SHAPE_INTERPOLATION_DOT_DIR "${DOXYGEN_DOT_EXECUTABLE}" DIRECTORY)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

# The include graph by floor is generated from the headers at every build of the manual.
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -DDATA_FLOW=${CMAKE_CURRENT_SOURCE_DIR}/data_flow.dot
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/include_graph.dot
          -P ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.cmake
  COMMAND ${CMAKE_COMMAND} -DDOXYGEN_EXECUTABLE=${DOXYGEN_EXECUTABLE}
          -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
          -DWARN_LOGFILE=${SHAPE_INTERPOLATION_DOC_WARNINGS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen manual: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)
