// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_VERSION_H
#define SHAPE_INTERPOLATION_VERSION_H

/// \file Version.h
/// The version of the library, MAJOR.MINOR.PATCH. Before 1.0, releases of different MINOR
/// versions are not compatible with each other; a PATCH release is compatible with the
/// releases of its MINOR version (CMake: `find_package(Shape_interpolation 0.2)` accepts
/// 0.2.x only). CMakeLists.txt reads the version from this file.

/// The major version.
#define SHAPE_INTERPOLATION_VERSION_MAJOR 0
/// The minor version.
#define SHAPE_INTERPOLATION_VERSION_MINOR 2
/// The patch version.
#define SHAPE_INTERPOLATION_VERSION_PATCH 0
/// The version as a string literal, "MAJOR.MINOR.PATCH".
#define SHAPE_INTERPOLATION_VERSION_STRING "0.2.0"

#endif // SHAPE_INTERPOLATION_VERSION_H
