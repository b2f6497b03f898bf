// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The Boost.Test module of the Shape_interpolation test suite (defines main()).
// The suites are in test_interpolation.cpp, test_gauss_newton.cpp, test_wedge_refinement.cpp,
// test_policies.cpp and test_robustness.cpp.

#define BOOST_TEST_MODULE Shape_interpolation
#include <boost/test/unit_test.hpp>
