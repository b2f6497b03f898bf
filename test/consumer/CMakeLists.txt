# SPDX-License-Identifier: LGPL-3.0-or-later
# A user's project: finds the library and links its target (the manual shows this file).
cmake_minimum_required(VERSION 3.16)
project(Shape_interpolation_consumer LANGUAGES CXX)
set(CONSUMER_VERSION 0.2 CACHE STRING "the version asked for")
# Shape_interpolation::Compiled: the library's definitions compiled once (programs build
# several times faster); Shape_interpolation::Shape_interpolation: header-only.
set(CONSUMER_TARGET Compiled CACHE STRING "Compiled or Shape_interpolation")
find_package(Shape_interpolation ${CONSUMER_VERSION} REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Shape_interpolation::${CONSUMER_TARGET})
