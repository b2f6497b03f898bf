# SPDX-License-Identifier: LGPL-3.0-or-later
# The test suite: one Boost.Test executable, one CTest test per Boost.Test suite.

find_package(Boost REQUIRED COMPONENTS unit_test_framework)

add_executable(test_shape_interpolation test_main.cpp test_interpolation.cpp)
target_link_libraries(test_shape_interpolation PRIVATE
  Shape_interpolation::Shape_interpolation Boost::unit_test_framework)
target_compile_definitions(test_shape_interpolation PRIVATE BOOST_TEST_DYN_LINK)
shape_interpolation_warnings(test_shape_interpolation)

add_test(NAME reproduction COMMAND test_shape_interpolation --run_test=reproduction)
add_test(NAME rigid_invariance COMMAND test_shape_interpolation --run_test=rigid_invariance)
add_test(NAME identical_poses COMMAND test_shape_interpolation --run_test=identical_poses)
add_test(NAME helix_fidelity COMMAND test_shape_interpolation --run_test=helix_fidelity)
add_test(NAME small_meshes COMMAND test_shape_interpolation --run_test=small_meshes)
add_test(NAME multiple_poses COMMAND test_shape_interpolation --run_test=multiple_poses)
add_test(NAME determinism COMMAND test_shape_interpolation --run_test=determinism)
add_test(NAME bad_input COMMAND test_shape_interpolation --run_test=bad_input)

# CLI and install tests
