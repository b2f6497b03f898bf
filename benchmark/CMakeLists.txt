# SPDX-License-Identifier: LGPL-3.0-or-later
add_executable(fidelity_benchmark fidelity_benchmark.cpp)
target_link_libraries(fidelity_benchmark PRIVATE Shape_interpolation::Shape_interpolation)
shape_interpolation_warnings(fidelity_benchmark)
