// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The Boost.Test module of the Shape_interpolation test suite (defines main()).
// The suites follow the library's stages, a file each: test_intrinsic.cpp, test_hierarchy.cpp,
// test_registration.cpp, test_solvers.cpp, test_refinement.cpp, test_pipeline.cpp,
// test_shape_space.cpp and test_io.cpp; test_robustness.cpp holds the fuzz regressions,
// the mesh readers, concurrency and hostile input.

#define BOOST_TEST_MODULE Shape_interpolation
#include <boost/test/unit_test.hpp>
