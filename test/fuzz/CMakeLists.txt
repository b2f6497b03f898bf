# SPDX-License-Identifier: LGPL-3.0-or-later
# The libFuzzer harness (SHAPE_INTERPOLATION_BUILD_FUZZER; Clang only). scripts/run_fuzzer.sh
# configures, builds and runs it.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SHAPE_INTERPOLATION_BUILD_FUZZER needs Clang (libFuzzer); fuzz_interpolation is not built")
  return()
endif()

add_executable(fuzz_interpolation fuzz_interpolation.cpp)
target_link_libraries(fuzz_interpolation PRIVATE Shape_interpolation::Shape_interpolation)
shape_interpolation_warnings(fuzz_interpolation)
# Optimized but with assertions (Eigen's index checks, CGAL's preconditions) left on. UBSan
# aborts on every report: float-cast-overflow and signed-integer-overflow are recoverable
# only so that ubsan.supp can let CGAL's OFF reader through, and __ubsan_default_options
# sets halt_on_error for every report it does not suppress.
target_compile_options(fuzz_interpolation PRIVATE -O1 -g -UNDEBUG -fno-omit-frame-pointer
                                                  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                                  -fsanitize-recover=float-cast-overflow,signed-integer-overflow)
target_compile_definitions(fuzz_interpolation PRIVATE
  SHAPE_INTERPOLATION_UBSAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/ubsan.supp")
target_link_options(fuzz_interpolation PRIVATE -fsanitize=fuzzer,address,undefined)
