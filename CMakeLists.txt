# SPDX-License-Identifier: LGPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
# The version is that of include/Shape_interpolation/Version.h.
file(STRINGS include/Shape_interpolation/Version.h version_lines
     REGEX "^#define SHAPE_INTERPOLATION_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(line IN LISTS version_lines)
  string(REGEX MATCH "(MAJOR|MINOR|PATCH) ([0-9]+)" _ "${line}")
  set(version_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(Shape_interpolation VERSION ${version_MAJOR}.${version_MINOR}.${version_PATCH} LANGUAGES CXX)

option(SHAPE_INTERPOLATION_BUILD_EXAMPLES "Build the examples and the shape_interpolate program" ON)
option(SHAPE_INTERPOLATION_BUILD_TESTS "Build the test suite" ON)
option(SHAPE_INTERPOLATION_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(SHAPE_INTERPOLATION_SANITIZE "Build our programs with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHAPE_INTERPOLATION_SANITIZE_THREAD "Build our programs with ThreadSanitizer" OFF)
option(SHAPE_INTERPOLATION_BUILD_FUZZER "Build the libFuzzer harness test/fuzz (Clang only)" OFF)
if(SHAPE_INTERPOLATION_SANITIZE AND SHAPE_INTERPOLATION_SANITIZE_THREAD)
  message(FATAL_ERROR "SHAPE_INTERPOLATION_SANITIZE and SHAPE_INTERPOLATION_SANITIZE_THREAD exclude each other")
endif()
if(SHAPE_INTERPOLATION_BUILD_FUZZER AND SHAPE_INTERPOLATION_SANITIZE_THREAD)
  message(FATAL_ERROR "the fuzzer runs under AddressSanitizer: turn SHAPE_INTERPOLATION_SANITIZE_THREAD off")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

# The header-only library.
add_library(Shape_interpolation INTERFACE)
add_library(Shape_interpolation::Shape_interpolation ALIAS Shape_interpolation)
target_include_directories(Shape_interpolation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Shape_interpolation INTERFACE cxx_std_17)
target_link_libraries(Shape_interpolation INTERFACE CGAL::CGAL CGAL::Eigen3_support)

# The compiled library, optional: programs that link Shape_interpolation::Compiled instead
# compile in a fraction of the time, because the non-template functions and the pipeline
# of the default policies are compiled once, here (include/Shape_interpolation/internal/
# Compiled_definitions.h). The library and its users must agree on Eigen's vectorization
# flags (-march): the layout of fixed-size Eigen members depends on them.
option(SHAPE_INTERPOLATION_BUILD_COMPILED_LIBRARY "Build the library Shape_interpolation::Compiled" ON)
if(SHAPE_INTERPOLATION_BUILD_COMPILED_LIBRARY)
  add_library(Shape_interpolation_compiled STATIC src/Shape_interpolation.cpp)
  add_library(Shape_interpolation::Compiled ALIAS Shape_interpolation_compiled)
  set_target_properties(Shape_interpolation_compiled PROPERTIES EXPORT_NAME Compiled
                        OUTPUT_NAME shape_interpolation POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(Shape_interpolation_compiled PUBLIC Shape_interpolation)
  target_compile_definitions(Shape_interpolation_compiled INTERFACE SHAPE_INTERPOLATION_COMPILED_LIBRARY)
  set(shape_interpolation_library Shape_interpolation::Compiled) # what our programs link
else()
  set(shape_interpolation_library Shape_interpolation::Shape_interpolation)
endif()

# CHOLMOD (SuiteSparse), optional: the supernodal factorization of Gauss_newton_refinement in
# the compiled library (Cholesky_factorization::Supernodal), and Cholmod_solver_traits.h in the
# tests and benchmarks.
option(SHAPE_INTERPOLATION_WITH_CHOLMOD "Use CHOLMOD in the compiled library, tests and benchmarks when SuiteSparse is found" ON)
if(SHAPE_INTERPOLATION_WITH_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY}")
    add_library(shape_interpolation_cholmod INTERFACE)
    target_include_directories(shape_interpolation_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(shape_interpolation_cholmod INTERFACE ${CHOLMOD_LIBRARY})
    target_compile_definitions(shape_interpolation_cholmod INTERFACE SHAPE_INTERPOLATION_HAS_CHOLMOD)
    if(TARGET Shape_interpolation_compiled)
      # Private: the library's users need no CHOLMOD header, only its library to link.
      target_include_directories(Shape_interpolation_compiled PRIVATE ${CHOLMOD_INCLUDE_DIR})
      target_compile_definitions(Shape_interpolation_compiled PRIVATE SHAPE_INTERPOLATION_HAS_CHOLMOD)
      target_link_libraries(Shape_interpolation_compiled PRIVATE ${CHOLMOD_LIBRARY})
    endif()
  else()
    message(STATUS "CHOLMOD: not found (install libsuitesparse-dev); Gauss-Newton factorizes with Eigen only")
  endif()
endif()

# TBB, optional: the tests, examples and benchmarks can then run in parallel
# (ConcurrencyTag = CGAL::Parallel_tag). Users enable it by linking CGAL::TBB_support.
option(SHAPE_INTERPOLATION_WITH_TBB "Link the project's programs with TBB when found" ON)
if(SHAPE_INTERPOLATION_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    message(STATUS "TBB: found, parallel execution is tested and benchmarked")
  else()
    message(STATUS "TBB: not found (install libtbb-dev); everything runs sequentially")
  endif()
endif()

# TinyGLTF, optional: IO/Write_gltf.h (animated .glb export) in shape_interpolate and the
# tests. Debian's libtinygltf-dev is a shared library holding the implementation.
option(SHAPE_INTERPOLATION_WITH_TINYGLTF "Build the glTF (.glb) export when TinyGLTF is found" ON)
if(SHAPE_INTERPOLATION_WITH_TINYGLTF)
  find_package(TinyGLTF QUIET)
  if(TARGET TinyGLTF::TinyGLTF)
    message(STATUS "TinyGLTF: found, .glb export is built and tested")
    add_library(shape_interpolation_tinygltf INTERFACE)
    target_link_libraries(shape_interpolation_tinygltf INTERFACE TinyGLTF::TinyGLTF)
    target_compile_definitions(shape_interpolation_tinygltf INTERFACE SHAPE_INTERPOLATION_HAS_TINYGLTF)
  else()
    message(STATUS "TinyGLTF: not found (install libtinygltf-dev); no .glb export")
  endif()
endif()

# Warnings for our own targets, and the sanitizers when SHAPE_INTERPOLATION_SANITIZE or
# SHAPE_INTERPOLATION_SANITIZE_THREAD is on; our programs also link CHOLMOD and TBB when found.
function(shape_interpolation_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SHAPE_INTERPOLATION_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(SHAPE_INTERPOLATION_SANITIZE_THREAD)
    # GCC 12 reports a spurious -Wfree-nonheap-object on a plain std::vector copy
    # (quantile(), Intrinsic/impl/Metrics_impl.h) in TSan-instrumented code only.
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer
                                             $<$<CXX_COMPILER_ID:GNU>:-Wno-free-nonheap-object>)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()
if(TARGET Shape_interpolation_compiled)
  shape_interpolation_compile_options(Shape_interpolation_compiled)
endif()
function(shape_interpolation_warnings target)
  shape_interpolation_compile_options(${target})
  if(TARGET shape_interpolation_cholmod)
    target_link_libraries(${target} PRIVATE shape_interpolation_cholmod)
  endif()
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${target} PRIVATE CGAL::TBB_support)
  endif()
endfunction()

# Installed (cmake --install build --prefix P), the package is found with
# find_package(Shape_interpolation 0.2) under P; the build tree itself is a package too
# (-DShape_interpolation_DIR=build). Releases of different 0.y versions are not compatible.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/Shape_interpolation DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Shape_interpolation EXPORT Shape_interpolationTargets)
if(TARGET Shape_interpolation_compiled)
  install(TARGETS Shape_interpolation_compiled EXPORT Shape_interpolationTargets)
endif()
install(EXPORT Shape_interpolationTargets NAMESPACE Shape_interpolation::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shape_interpolation)
export(EXPORT Shape_interpolationTargets NAMESPACE Shape_interpolation::
       FILE ${CMAKE_CURRENT_BINARY_DIR}/Shape_interpolationTargets.cmake)
configure_package_config_file(cmake/Shape_interpolationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Shape_interpolationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shape_interpolation)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Shape_interpolationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Shape_interpolationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Shape_interpolationConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shape_interpolation)

# The Python module (python/), not in the sanitized builds: their runtimes would have to be
# preloaded into the interpreter.
option(SHAPE_INTERPOLATION_BUILD_PYTHON "Build the Python module when pybind11, Python and numpy are found" ON)
if(SHAPE_INTERPOLATION_BUILD_PYTHON AND NOT SHAPE_INTERPOLATION_SANITIZE AND NOT SHAPE_INTERPOLATION_SANITIZE_THREAD)
  add_subdirectory(python)
endif()
if(SHAPE_INTERPOLATION_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SHAPE_INTERPOLATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(SHAPE_INTERPOLATION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SHAPE_INTERPOLATION_BUILD_FUZZER)
  add_subdirectory(test/fuzz)
endif()

# The Doxygen manual (target doc, not built by default; needs doxygen and graphviz).
option(SHAPE_INTERPOLATION_BUILD_DOC "Add the target doc, the Doxygen manual, when Doxygen is found" ON)
if(SHAPE_INTERPOLATION_BUILD_DOC)
  add_subdirectory(doc)
endif()
