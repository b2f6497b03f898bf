# SPDX-License-Identifier: LGPL-3.0-or-later
foreach(program fidelity_benchmark intrinsic_floor ablation table1 path_benchmark slider_benchmark)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE ${shape_interpolation_library})
  # Command_line.h (the programs' main) is shared with the examples.
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  shape_interpolation_warnings(${program})
endforeach()
