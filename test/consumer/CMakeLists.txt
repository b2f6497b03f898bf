# SPDX-License-Identifier: LGPL-3.0-or-later
# A user's project: finds the installed library and links its target.
cmake_minimum_required(VERSION 3.16)
project(Shape_interpolation_consumer LANGUAGES CXX)
find_package(Shape_interpolation REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Shape_interpolation::Shape_interpolation)
