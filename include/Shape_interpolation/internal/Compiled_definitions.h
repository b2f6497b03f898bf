// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_COMPILED_DEFINITIONS_H
#define SHAPE_INTERPOLATION_INTERNAL_COMPILED_DEFINITIONS_H

// Where the non-template functions of the library are defined. Header-only (the default):
// each header includes its `*_impl.h` file (in `impl/` or `internal/`) and every function
// is `inline`. With SHAPE_INTERPOLATION_COMPILED_LIBRARY (set for the users of the CMake
// target Shape_interpolation::Compiled), the headers only declare them, and the default pipeline
// is an explicit instantiation declaration: the definitions are compiled once, in the
// library (src/Shape_interpolation.cpp, which defines SHAPE_INTERPOLATION_BUILDING_LIBRARY).

#if defined(SHAPE_INTERPOLATION_BUILDING_LIBRARY)
#  define SHAPE_INTERPOLATION_INLINE
#  define SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS 1
#elif defined(SHAPE_INTERPOLATION_COMPILED_LIBRARY)
#  define SHAPE_INTERPOLATION_INLINE
#  define SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS 0
#else
#  define SHAPE_INTERPOLATION_INLINE inline
#  define SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS 1
#endif

#endif // SHAPE_INTERPOLATION_INTERNAL_COMPILED_DEFINITIONS_H
