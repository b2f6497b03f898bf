# SPDX-License-Identifier: LGPL-3.0-or-later
add_executable(shape_interpolate shape_interpolate.cpp)
target_link_libraries(shape_interpolate PRIVATE Shape_interpolation::Shape_interpolation)
shape_interpolation_warnings(shape_interpolate)
set_target_properties(shape_interpolate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS shape_interpolate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
