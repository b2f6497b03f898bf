# SPDX-License-Identifier: LGPL-3.0-or-later
# The libFuzzer harnesses (SHAPE_INTERPOLATION_BUILD_FUZZER; Clang only): fuzz_interpolation
# (two meshes through interpolate()) and fuzz_readers (the mesh file readers and the key
# file parser). scripts/run_fuzzer.sh configures, builds and runs them.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SHAPE_INTERPOLATION_BUILD_FUZZER needs Clang (libFuzzer); the fuzz harnesses are not built")
  return()
endif()

foreach(harness fuzz_interpolation fuzz_readers)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE Shape_interpolation::Shape_interpolation)
  shape_interpolation_warnings(${harness})
  # Optimized but with assertions (Eigen's index checks, CGAL's preconditions) left on;
  # every sanitizer report aborts.
  target_compile_options(${harness} PRIVATE -O1 -g -UNDEBUG -fno-omit-frame-pointer
                                            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
