# SPDX-License-Identifier: LGPL-3.0-or-later
# The test suite: one Boost.Test executable, one CTest test per Boost.Test suite.

find_package(Boost REQUIRED COMPONENTS unit_test_framework)

# One source a stage of the library (Intrinsic, Hierarchy, Registration, Solvers, Refinement,
# Pipeline, Shape_space, IO), and test_robustness.cpp for the fuzz regressions, the mesh
# readers, concurrency and hostile input. Under ThreadSanitizer only the suites that run
# threads are built (their three sources) and registered.
if(SHAPE_INTERPOLATION_SANITIZE_THREAD)
  set(test_sources test_main.cpp test_robustness.cpp test_refinement.cpp)
  set(test_suites concurrency gauss_newton_refinement wedge_refinement)
else()
  set(test_sources test_main.cpp test_intrinsic.cpp test_hierarchy.cpp test_registration.cpp test_solvers.cpp
    test_refinement.cpp test_pipeline.cpp test_shape_space.cpp test_io.cpp test_robustness.cpp)
  set(test_suites
    metrics                                                                    # test_intrinsic.cpp
    patch_hierarchy leaf_construction node_correspondences                     # test_hierarchy.cpp
    rigid_motion                                                               # test_registration.cpp
    three_column_solve                                                         # test_solvers.cpp
    gauss_newton_refinement localized_gauss_newton wedge_refinement vertex_sweep # test_refinement.cpp
    reproduction rigid_invariance identical_poses helix_fidelity small_meshes  # test_pipeline.cpp
    multiple_poses matrix_core determinism bad_input degenerate_geometry policies concept_archetypes
    parallel_execution genericity
    extrapolation edge_length_scale control_polygon key_frames coherent_paths  # test_shape_space.cpp
    cursor cancellation
    fuzz_regressions mesh_readers concurrency messages_and_parsing)            # test_robustness.cpp
  if(TARGET shape_interpolation_tinygltf)
    list(APPEND test_suites gltf_export gltf_streaming) # test_io.cpp
  endif()
  if(TARGET shape_interpolation_cholmod)
    list(APPEND test_suites cholmod_solver) # test_solvers.cpp
  endif()
  list(APPEND test_suites real_world_meshes) # test_io.cpp
endif()
add_executable(test_shape_interpolation ${test_sources})
target_link_libraries(test_shape_interpolation PRIVATE
  Shape_interpolation::Shape_interpolation Boost::unit_test_framework)
target_compile_definitions(test_shape_interpolation PRIVATE BOOST_TEST_DYN_LINK
  SHAPE_INTERPOLATION_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
shape_interpolation_warnings(test_shape_interpolation)
if(TARGET shape_interpolation_tinygltf)
  target_link_libraries(test_shape_interpolation PRIVATE shape_interpolation_tinygltf) # suite gltf_export
endif()

# OpenMesh, optional: the genericity suite then also runs on OpenMesh's TriMesh.
option(SHAPE_INTERPOLATION_WITH_OPENMESH "Test on OpenMesh's TriMesh when OpenMesh is found" ON)
if(SHAPE_INTERPOLATION_WITH_OPENMESH)
  find_package(OpenMesh QUIET)
  if(TARGET OpenMeshCore)
    message(STATUS "OpenMesh: found, tested through CGAL's graph adapter")
    target_link_libraries(test_shape_interpolation PRIVATE OpenMeshCore)
    target_compile_definitions(test_shape_interpolation PRIVATE SHAPE_INTERPOLATION_HAS_OPENMESH)
  else()
    message(STATUS "OpenMesh: not found (install libopenmesh-dev); not tested")
  endif()
endif()

foreach(suite ${test_suites})
  add_test(NAME ${suite} COMMAND test_shape_interpolation --run_test=${suite})
endforeach()
if(SHAPE_INTERPOLATION_SANITIZE_THREAD)
  # CHOLMOD's OpenMP loops (see tsan.supp).
  set_tests_properties(${test_suites} PROPERTIES
                       ENVIRONMENT "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
endif()

# CLI and install tests
if(TARGET shape_interpolate)
  set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/cli_output)
  function(cli_test name)
    cmake_parse_arguments(T "FAIL;ABSENT" "ERROR;OUTPUT;STDOUT;STDERR;INPUT;OUTPUT_MATCHES" "ARGS;INPUT_LINES" ${ARGN})
    string(REPLACE ";" "|" args "${T_ARGS}") # a CMake list cannot cross the command line
    set(defs -DCLI=$<TARGET_FILE:shape_interpolate> "-DARGS=${args}" -DEXPECT_FAIL=${T_FAIL})
    if(T_INPUT)
      string(REPLACE ";" "|" lines "${T_INPUT_LINES}")
      list(APPEND defs -DINPUT=${T_INPUT} "-DINPUT_LINES=${lines}")
    endif()
    if(T_ERROR)
      list(APPEND defs "-DEXPECT_ERROR=${T_ERROR}")
    endif()
    if(T_OUTPUT)
      list(APPEND defs -DOUTPUT=${T_OUTPUT} -DOUTPUT_ABSENT=${T_ABSENT})
    endif()
    if(T_STDOUT)
      list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
    endif()
    if(T_STDERR)
      list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
    endif()
    if(T_OUTPUT_MATCHES)
      list(APPEND defs "-DOUTPUT_MATCHES=${T_OUTPUT_MATCHES}")
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  endfunction()
  cli_test(cli_demo ARGS --demo ${out}/demo OUTPUT ${out}/demo/frame_0004.obj)
  add_test(NAME cli_output_files
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DPOSE_A=${data}/strip_a.off
                   -DPOSE_B=${data}/strip_b.off -DOUT=${out}/output_files -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_outputs.cmake)
  add_test(NAME cli_path_follows_the_refinement
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DOUT=${out}/path_refinement
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_path_refinement.cmake)
  cli_test(cli_two_poses ARGS --t 0.3 -o ${out}/t03.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/t03.off STDERR "^wrote [^\n]*/t03\\.off\n$")
  cli_test(cli_frames ARGS --frames 3 -o ${out}/frame_%02d.obj --timings ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/frame_02.obj STDOUT "\"path\": {\"samples\": 41")
  cli_test(cli_independent_frames ARGS --frames 3 --independent-frames -o ${out}/indep_%d.obj --timings
           ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/indep_2.obj STDOUT "\"median\": {\"targets_and_leaves\"")
  cli_test(cli_independent_frames_keys ARGS --keys ${data}/strip.keys --frames 5 --independent-frames
           -o ${out}/indepk_%d.obj ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/indepk_4.obj)
  cli_test(cli_independent_frames_alone FAIL ERROR "--independent-frames needs --frames or --keys"
           ARGS --t 0.5 --independent-frames -o ${out}/indep.obj ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_weights ARGS --weights 0.2,0.3,0.5 -o ${out}/w.ply ${data}/strip_a.off ${data}/strip_b.off
           ${data}/strip_a.off OUTPUT ${out}/w.ply)
  cli_test(cli_missing_file FAIL ERROR "missing.off: no such file"
           ARGS --t 0.5 -o ${out}/missing.off ${data}/missing.off ${data}/strip_b.off
           OUTPUT ${out}/missing.off ABSENT)
  # Faces of more than 3 vertices and non-manifold vertices: the frames have the file's faces
  # and vertices.
  cli_test(cli_quad ARGS --t 0.5 -o ${out}/quad.off ${data}/quad.off ${data}/quad.off
           OUTPUT ${out}/quad.off OUTPUT_MATCHES "^OFF\n4 1 0\n.*\n4 +0 1 3 2\n")
  cli_test(cli_quad_grid ARGS --t 0.5 -o ${out}/quad_grid.obj ${data}/quad_grid_a.obj ${data}/quad_grid_b.obj
           OUTPUT ${out}/quad_grid.obj OUTPUT_MATCHES "# 12 vertices.*# 6 facets.*\nf +1 2 6 5\n.*\nf +7 8 12 11\n")
  cli_test(cli_polygons_ply ARGS --t 0.5 -o ${out}/quad_grid.ply ${data}/quad_grid_a.obj ${data}/quad_grid_b.obj
           OUTPUT ${out}/quad_grid.ply OUTPUT_MATCHES "element vertex 12\n.*element face 6\n")
  cli_test(cli_nonmanifold_vertex ARGS --t 0.5 -o ${out}/nonmanifold_vertex.off ${data}/nonmanifold_vertex.off
           ${data}/nonmanifold_vertex.off OUTPUT ${out}/nonmanifold_vertex.off OUTPUT_MATCHES "^OFF\n5 2 0\n")
  # A vertex in no face (the third of the file) is kept in its place, at the linear blend.
  cli_test(cli_stray_vertex ARGS --t 0.5 -o ${out}/stray_vertex.obj ${data}/stray_vertex_a.obj
           ${data}/stray_vertex_b.obj OUTPUT ${out}/stray_vertex.obj OUTPUT_MATCHES "# 5 vertices.*\nv [^\n]*\nv [^\n]*\nv 3 2 1\nv [^\n]*\nv [^\n]*\n")
  cli_test(cli_vertex_count FAIL ERROR "isolated_vertex.off"
           ARGS -o ${out}/iso.off ${data}/strip_a.off ${data}/isolated_vertex.off OUTPUT ${out}/iso.off ABSENT)
  cli_test(cli_nan FAIL ERROR "nan.off"
           ARGS -o ${out}/nan.off ${data}/strip_a.off ${data}/nan.off OUTPUT ${out}/nan.off ABSENT)
  cli_test(cli_huge_index FAIL ERROR "huge_index.obj"
           ARGS -o ${out}/huge.off ${data}/huge_index.obj ${data}/huge_index.obj OUTPUT ${out}/huge.off ABSENT)
  cli_test(cli_truncated FAIL ERROR "truncated.off"
           ARGS -o ${out}/trunc.off ${data}/truncated.off ${data}/strip_b.off OUTPUT ${out}/trunc.off ABSENT)
  cli_test(cli_combinatorics FAIL ERROR "other_faces.off: face 0 differs"
           ARGS -o ${out}/comb.off ${data}/strip_a.off ${data}/other_faces.off OUTPUT ${out}/comb.off ABSENT)
  cli_test(cli_bad_weights FAIL ERROR "sum to"
           ARGS --weights 0.5,0.6 -o ${out}/bw.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/bw.off ABSENT)
  cli_test(cli_huge_weights FAIL ERROR "--weights: weight 1 is 1e.200, outside the supported range"
           ARGS --weights 1e200,-1e200,1 --refinement none -o ${out}/hw.off ${data}/strip_a.off ${data}/strip_b.off
           ${data}/strip_a.off OUTPUT ${out}/hw.off ABSENT)
  cli_test(cli_trailing_comma FAIL ERROR "--weights expects a finite number"
           ARGS --weights 0.5,0.5, -o ${out}/tc.off ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_option_twice FAIL ERROR "--t is given twice \\(see --help\\)"
           ARGS --t 0.3 --t 0.5 -o ${out}/twice.off ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_demo_with_frames FAIL ERROR "--demo takes only"
           ARGS --demo ${out}/demo_frames --frames 3)
  cli_test(cli_directory_pose FAIL ERROR "data: is a directory"
           ARGS -o ${out}/dir.off ${data} ${data}/strip_b.off OUTPUT ${out}/dir.off ABSENT)
  cli_test(cli_bad_pattern FAIL ERROR "exactly one %d"
           ARGS --frames 3 -o ${out}/nopattern.off ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_bad_extension FAIL ERROR "must end in"
           ARGS -o ${out}/x.stl ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_one_pose FAIL ERROR "at least two pose files" ARGS -o ${out}/one.off ${data}/strip_a.off)
  cli_test(cli_version STDOUT "^shape_interpolate ${PROJECT_VERSION}" ARGS --version)
  # Hostile values: numbers in messages exact, strict decimal options, no spaces in frame
  # names, key-file separators.
  cli_test(cli_exact_weight FAIL ERROR "--t: weight 1 is 10000001, outside the supported range \\[-1e7, 1e7\\]"
           ARGS --t -1e7 -o ${out}/exact.off ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/exact.off ABSENT)
  foreach(bad "--frames|0x10" "--t|0x1p-1" "--seed|0x10" "--t|inf" "--t| 0.5" "--t|0.5 " "--frames|1e1")
    string(REPLACE "|" ";" bad_args "${bad}")
    list(GET bad_args 0 option)
    list(GET bad_args 1 value)
    string(MAKE_C_IDENTIFIER "${option}_${value}" name)
    cli_test(cli_strict_number${name} FAIL ERROR "${option} expects an? [a-z ]+.*, got '${value}'"
             ARGS ${option} "${value}" -o ${out}/strict_%d.off ${data}/strip_a.off ${data}/strip_b.off)
  endforeach()
  cli_test(cli_pattern_pads_with_spaces FAIL ERROR "sp_%5d.obj: a width in the -o pattern pads with spaces; write %05d"
           ARGS --frames 3 -o ${out}/sp_%5d.obj ${data}/strip_a.off ${data}/strip_b.off)
  cli_test(cli_pattern_zeros ARGS --frames 3 --independent-frames -o ${out}/zeros_%05d.obj ${data}/strip_a.off
           ${data}/strip_b.off OUTPUT ${out}/zeros_00002.obj)
  cli_test(cli_keys_empty_item FAIL ERROR "empty_item.keys: line 2: an empty item between two commas"
           INPUT ${out}/empty_item.keys INPUT_LINES "0 1 0" "1,,0 1"
           ARGS --keys ${out}/empty_item.keys -o ${out}/ei_%d.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/ei_0.off ABSENT)
  cli_test(cli_keys_trailing_comma FAIL ERROR "trailing_comma.keys: line 2: a comma after the last number"
           INPUT ${out}/trailing_comma.keys INPUT_LINES "0 1 0" "1 0 1,"
           ARGS --keys ${out}/trailing_comma.keys -o ${out}/tck_%d.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/tck_0.off ABSENT)
  cli_test(cli_keys_one_key INPUT ${out}/one.keys INPUT_LINES "0.5 0.25 0.75"
           ARGS --keys ${out}/one.keys --frames 3 -o ${out}/one_%d.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/one_2.off)
  # Key times spanning nearly the largest double: finite frame times.
  cli_test(cli_keys_huge_span INPUT ${out}/huge_span.keys INPUT_LINES "0 1 0" "1e308 0 1"
           ARGS --keys ${out}/huge_span.keys --frames 4 -o ${out}/hs_%d.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/hs_3.off)
  # The standard error on success: progress (--progress, --quiet) and the summary of the outputs.
  if(TARGET shape_interpolation_tinygltf)
    set(progress_glb ON)
  else()
    set(progress_glb OFF)
  endif()
  if(NOT SHAPE_INTERPOLATION_SANITIZE AND NOT SHAPE_INTERPOLATION_SANITIZE_THREAD) # they reserve all memory
    add_test(NAME cli_memory_limit
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DOUT=${out}/memory_limit
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_memory_limit.cmake)
  endif()
  add_test(NAME cli_progress
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DPOSE_A=${data}/strip_a.off
                   -DPOSE_B=${data}/strip_b.off -DOUT=${out}/progress -DGLB=${progress_glb}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_progress.cmake)
  cli_test(cli_quiet_and_progress FAIL ERROR "--quiet and --progress exclude each other \\(see --help\\)"
           ARGS --quiet --progress -o ${out}/qp.off ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/qp.off ABSENT)
  cli_test(cli_localized_refinement ARGS --refinement wedge+local-gauss-newton --refinement-iterations 4 --timings
           -o ${out}/local.off ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/local.off)
  cli_test(cli_bad_refinement FAIL ERROR "unknown refinement 'newton'"
           ARGS --refinement newton -o ${out}/badref.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/badref.off ABSENT)
  # Key-frame paths (--keys) and the animated glTF export (--glb).
  cli_test(cli_keys ARGS --keys ${data}/strip.keys --frames 5 -o ${out}/key_%d.obj ${data}/strip_a.off
           ${data}/strip_b.off OUTPUT ${out}/key_4.obj)
  cli_test(cli_keys_default_frames ARGS --keys ${data}/strip.keys --key-interpolation linear -o ${out}/keyd_%02d.off
           ${data}/strip_a.off ${data}/strip_b.off OUTPUT ${out}/keyd_29.off)
  cli_test(cli_bad_keys FAIL ERROR "bad_line.keys: line 4: 3 weights, but the key on line 2 has 2"
           ARGS --keys ${data}/bad_line.keys -o ${out}/badkeys_%d.off ${data}/strip_a.off ${data}/strip_b.off
           OUTPUT ${out}/badkeys_0.off ABSENT)
  cli_test(cli_keys_pose_count FAIL ERROR "strip.keys: the keys have 2 weights for 3 poses"
           ARGS --keys ${data}/strip.keys -o ${out}/kpc_%d.off ${data}/strip_a.off ${data}/strip_b.off
           ${data}/strip_a.off OUTPUT ${out}/kpc_0.off ABSENT)
  cli_test(cli_bad_key_interpolation FAIL ERROR "linear or catmull-rom"
           ARGS --keys ${data}/strip.keys --key-interpolation cubic -o ${out}/bki_%d.off ${data}/strip_a.off
           ${data}/strip_b.off)
  if(TARGET shape_interpolation_tinygltf)
    cli_test(cli_glb_keys ARGS --keys ${data}/strip.keys --glb ${out}/strip_keys.glb ${data}/strip_a.off
             ${data}/strip_b.off OUTPUT ${out}/strip_keys.glb)
    cli_test(cli_glb_frames ARGS --frames 4 --glb ${out}/strip_frames.glb -o ${out}/glbf_%d.off ${data}/strip_a.off
             ${data}/strip_b.off OUTPUT ${out}/strip_frames.glb
             STDERR "^wrote 4 frames to [^\n]*/glbf_0\\.off \\.\\. [^\n]*/glbf_3\\.off and [^\n]*/strip_frames\\.glb \\(4 frames\\)\n$")
    cli_test(cli_glb_extension FAIL ERROR "must end in .glb"
             ARGS --frames 4 --glb ${out}/strip.gltf ${data}/strip_a.off ${data}/strip_b.off)
    cli_test(cli_glb_bad_keys FAIL ERROR "bad_line.keys: line 4"
             ARGS --keys ${data}/bad_line.keys --glb ${out}/bad_keys.glb ${data}/strip_a.off ${data}/strip_b.off
             OUTPUT ${out}/bad_keys.glb ABSENT)
    cli_test(cli_demo_glb ARGS --demo ${out}/demo_glb OUTPUT ${out}/demo_glb/helix.glb)
    # The frames of --glb, written as they are made (run_cli_glb.cmake), and its size bound
    # checked before the preprocessing.
    add_test(NAME cli_glb_streamed
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DPOSE_A=${data}/strip_a.off
                     -DPOSE_B=${data}/strip_b.off -DOUT=${out}/glb_streamed -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_glb.cmake)
    cli_test(cli_glb_too_large FAIL ERROR "huge.glb: glTF export: 100000 frames of 4 vertices exceed the 4 GB of a .glb"
             ARGS --progress --frames 100000 --glb ${out}/huge.glb ${data}/strip_a.off ${data}/strip_b.off
             OUTPUT ${out}/huge.glb ABSENT)
    # The glTF preconditions are checked before the preprocessing (whose progress line would
    # come first), in the user's terms.
    cli_test(cli_glb_one_key FAIL ERROR "one_glb.keys: a single key gives every frame the same time"
             INPUT ${out}/one_glb.keys INPUT_LINES "0 1 0"
             ARGS --progress --keys ${out}/one_glb.keys --glb ${out}/one.glb ${data}/strip_a.off ${data}/strip_b.off
             OUTPUT ${out}/one.glb ABSENT)
    set(late "late.glb \\(frame times from [^)]*late.keys\\): glTF export: the time of frame 1, 100000000.25 s,")
    cli_test(cli_glb_float_times FAIL ERROR "${late} is not after that of frame 0, 1e.08 s, once both are rounded to float"
             INPUT ${out}/late.keys INPUT_LINES "100000000 1 0" "100000001 0 1"
             ARGS --progress --keys ${out}/late.keys --frames 5 --glb ${out}/late.glb ${data}/strip_a.off
             ${data}/strip_b.off OUTPUT ${out}/late.glb ABSENT)
  else()
    cli_test(cli_glb_unavailable FAIL ERROR "without TinyGLTF"
             ARGS --frames 4 --glb ${out}/strip.glb ${data}/strip_a.off ${data}/strip_b.off)
  endif()
  # Surfaces that are not oriented manifolds: a clear error, no output.
  foreach(bad nonmanifold_edge repeated_vertex moebius)
    cli_test(cli_${bad} FAIL ERROR "${bad}.off: not an oriented manifold surface"
             ARGS -o ${out}/${bad}.off ${data}/${bad}.off ${data}/${bad}.off OUTPUT ${out}/${bad}.off ABSENT)
  endforeach()
endif()

# render_filmstrip: a picture of two meshes (2 rows of 64 x 48 tiles, a 2-pixel separator), and
# errors without a picture.
if(TARGET render_filmstrip)
  set(render_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(render_out ${CMAKE_CURRENT_BINARY_DIR}/render_output)
  function(render_test name)
    cmake_parse_arguments(T "FAIL" "ERROR;SIZE;OUTPUT" "ARGS" ${ARGN})
    string(REPLACE ";" "|" args "${T_ARGS}")
    set(defs -DPROGRAM=$<TARGET_FILE:render_filmstrip> "-DARGS=${args}" -DOUTPUT=${T_OUTPUT} -DEXPECT_FAIL=${T_FAIL})
    if(T_ERROR)
      list(APPEND defs "-DEXPECT_ERROR=${T_ERROR}")
    endif()
    if(T_SIZE)
      list(APPEND defs -DEXPECT_SIZE=${T_SIZE})
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_render_filmstrip.cmake)
    # Mesa's own leaks (see lsan.supp); the environment is inherited by the program.
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  endfunction()
  render_test(render_filmstrip_strips SIZE 64x98 OUTPUT ${render_out}/strips.png
              ARGS --width 64 --height 48 --columns 1 --view 20,30 --labels a,b -o ${render_out}/strips.png
                   ${render_data}/strip_a.off ${render_data}/strip_b.off)
  render_test(render_filmstrip_missing_file FAIL ERROR "missing.off: no such file" OUTPUT ${render_out}/missing.png
              ARGS -o ${render_out}/missing.png ${render_data}/strip_a.off ${render_data}/missing.off)
  render_test(render_filmstrip_bad_view FAIL ERROR "--view expects" OUTPUT ${render_out}/bad_view.png
              ARGS --view 30 -o ${render_out}/bad_view.png ${render_data}/strip_a.off)
  render_test(render_filmstrip_coincident FAIL ERROR "all coincide" OUTPUT ${render_out}/coincident.png
              ARGS -o ${render_out}/coincident.png ${render_data}/coincident.off)
  render_test(render_filmstrip_quad SIZE 64x48 OUTPUT ${render_out}/quad.png
              ARGS --width 64 --height 48 --columns 1 -o ${render_out}/quad.png ${render_data}/quad.off)
endif()

# Examples: a smoke test each, on their generated default input.
if(TARGET custom_registration)
  add_test(NAME example_custom_registration COMMAND custom_registration)
  set_tests_properties(example_custom_registration PROPERTIES PASS_REGULAR_EXPRESSION "incremental \\(custom\\)")
endif()
if(TARGET shape_space)
  add_test(NAME example_shape_space COMMAND shape_space --grid 4 -o ${CMAKE_CURRENT_BINARY_DIR}/shape_space_output)
  set_tests_properties(example_shape_space PROPERTIES PASS_REGULAR_EXPRESSION
                      "shape space of 4 poses.*a cursor dragged around the polygon in 120 moves")
endif()
if(TARGET constrained_scaling)
  add_test(NAME example_constrained_scaling
           COMMAND constrained_scaling -o ${CMAKE_CURRENT_BINARY_DIR}/constrained_scaling_output)
  set_tests_properties(example_constrained_scaling PROPERTIES PASS_REGULAR_EXPRESSION "t = 1.00: factor 2.00")
endif()
# minimal and animation: run by run_example.cmake, which checks the files they write.
if(TARGET minimal)
  set(example_out ${CMAKE_CURRENT_BINARY_DIR}/minimal_output.off)
  add_test(NAME example_minimal
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:minimal> -DCLEAN=${example_out}
                   "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/data/strip_a.off|${CMAKE_CURRENT_SOURCE_DIR}/data/strip_b.off|${example_out}"
                   -DFILES=${example_out} -DVERTICES=4 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
endif()
if(TARGET animation)
  # On the generated tube (1200 vertices), and on the two-triangle strip read from files.
  foreach(example_input generated poses)
    set(example_out ${CMAKE_CURRENT_BINARY_DIR}/animation_${example_input}_output)
    set(example_files "${example_out}/frame_000.obj|${example_out}/frame_024.obj|${example_out}/extrapolated_a.obj")
    string(APPEND example_files "|${example_out}/extrapolated_b.obj|${example_out}/beyond_000.obj")
    string(APPEND example_files "|${example_out}/beyond_024.obj")
    if(TARGET shape_interpolation_tinygltf)
      string(APPEND example_files "|${example_out}/animation.glb")
    endif()
    set(example_args "-o|${example_out}")
    set(example_vertices 1200)
    if(example_input STREQUAL "poses")
      string(APPEND example_args "|${CMAKE_CURRENT_SOURCE_DIR}/data/strip_a.off|${CMAKE_CURRENT_SOURCE_DIR}/data/strip_b.off")
      set(example_vertices 4)
    endif()
    add_test(NAME example_animation_${example_input}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:animation> -DCLEAN=${example_out}
                     "-DARGS=${example_args}" "-DFILES=${example_files}" -DVERTICES=${example_vertices}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
  endforeach()
endif()

# The compiled library: it includes every header with definitions to compile, and its
# frames are the header-only ones.
add_test(NAME compiled_library_sources
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compiled_library_sources.cmake)
if(TARGET minimal_compiled AND TARGET shape_interpolate)
  add_test(NAME compiled_library_frames
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shape_interpolate> -DHEADER_ONLY=$<TARGET_FILE:minimal>
                   -DCOMPILED=$<TARGET_FILE:minimal_compiled> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compiled_mode
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compiled_mode.cmake)
endif()

# The code blocks of README.md and doc/*.md are the sources they announce
# (scripts/sync_doc_code.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_code_in_sync
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_code_check.cmake)
endif()

# A mesh type that is not a FaceGraph: the compiler's first error is the library's sentence
# (the program is built by the test only; not under the sanitizers, whose builds skip it).
if(NOT SHAPE_INTERPOLATION_SANITIZE AND NOT SHAPE_INTERPOLATION_SANITIZE_THREAD)
  add_executable(not_a_face_graph EXCLUDE_FROM_ALL compile_fail/not_a_face_graph.cpp)
  target_link_libraries(not_a_face_graph PRIVATE Shape_interpolation::Shape_interpolation)
  add_test(NAME concept_check_message
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=not_a_face_graph
                   "-DMESSAGE=the mesh type is not a model of CGAL's FaceGraph concept" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_fail.cmake)
  set_tests_properties(concept_check_message PROPERTIES RESOURCE_LOCK build_tree)
  # A named parameter's value of the wrong type: one static_assert naming the parameter and
  # its type, and nothing else (the build's whole output is short).
  foreach(case refinement_policy_from_string registration_policy_from_string)
    add_executable(${case} EXCLUDE_FROM_ALL compile_fail/${case}.cpp)
    target_link_libraries(${case} PRIVATE Shape_interpolation::Shape_interpolation)
  endforeach()
  add_test(NAME named_parameter_type_message
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=refinement_policy_from_string
                   "-DMESSAGE=Shape_interpolation::parameters::refinement_policy(value): the value must be a refinement policy object, such as Shape_interpolation::Selectable_refinement(Refinement_method::Wedge); a name converts with Selectable_refinement(Shape_interpolation::refinement_method_from_name("
                   -DMAX_LINES=30 -DMAX_BYTES=4000 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_fail.cmake)
  add_test(NAME named_parameter_chain_type_message
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=registration_policy_from_string
                   "-DMESSAGE=Shape_interpolation::parameters::registration_policy(value): the value must be a registration policy object"
                   -DMAX_LINES=30 -DMAX_BYTES=4000 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_fail.cmake)
  set_tests_properties(named_parameter_type_message named_parameter_chain_type_message PROPERTIES RESOURCE_LOCK build_tree)
endif()

# Benchmark programs: a smoke test each on tiny inputs (their figures come from real meshes,
# doc/benchmarks.md): the built-in tube -> helix, and a two-triangle strip subdivided once.
if(TARGET fidelity_benchmark)
  add_test(NAME benchmark_fidelity_smoke
           COMMAND fidelity_benchmark --frames 1 --patches 8 --leaf-faces 24 --refinement none --refinement wedge:2)
  set_tests_properties(benchmark_fidelity_smoke PROPERTIES PASS_REGULAR_EXPRESSION "tube-helix +\\| wedge:2 ")
endif()
if(TARGET table1)
  add_test(NAME benchmark_table1_smoke
           COMMAND table1 --frames 1 --subdivide 1 --patches 4 --leaf-faces 4
                   strip=${CMAKE_CURRENT_SOURCE_DIR}/data/strip_a.off,${CMAKE_CURRENT_SOURCE_DIR}/data/strip_b.off)
  set_tests_properties(benchmark_table1_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\\| strip x1 \\| 9 \\| 8 \\|")
endif()

if(TARGET path_benchmark)
  # --write creates the missing directory (a fresh build tree has none).
  add_test(NAME benchmark_path_smoke
           COMMAND path_benchmark --frames 5 --samples 9 --write ${CMAKE_CURRENT_BINARY_DIR}/path_benchmark_output/frames)
  set_tests_properties(benchmark_path_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"pair\": \"tube-helix\".*\"independent_frame_ms\"")
  add_test(NAME benchmark_slider_smoke COMMAND slider_benchmark --moves 12 --stops 2 --outside 0.25)
  set_tests_properties(benchmark_slider_smoke PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"set\": \"tube-helix-1-3\".*\"move_ms\".*\"max_step_ratio\"")
endif()

# The Python module (python/): its pytest suite (with the tests of benchmark/cut_poses.py),
# and the example script on the strip. pytest keeps no cache and Python writes no bytecode
# into the source tree.
if(SHAPE_INTERPOLATION_PYTHON_EXECUTABLE)
  execute_process(COMMAND ${SHAPE_INTERPOLATION_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_status
                  OUTPUT_QUIET ERROR_QUIET)
  set(python_environment PYTHONPATH=${SHAPE_INTERPOLATION_PYTHON_MODULE_DIR} PYTHONDONTWRITEBYTECODE=1)
  if(pytest_status EQUAL 0)
    set(python_test_environment ${python_environment})
    if(TARGET minimal)
      list(APPEND python_test_environment SHAPE_INTERPOLATION_MINIMAL=$<TARGET_FILE:minimal>)
    endif()
    add_test(NAME python_module
             COMMAND ${SHAPE_INTERPOLATION_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_test_environment}")
  else()
    message(STATUS "Python module: its tests need pytest (install python3-pytest)")
  endif()
  if(TARGET shape_interpolation_tinygltf)
    set(example_out ${CMAKE_CURRENT_BINARY_DIR}/python_example.glb)
    add_test(NAME example_python_interpolate
             COMMAND ${SHAPE_INTERPOLATION_PYTHON_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/interpolate.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/strip_a.off ${CMAKE_CURRENT_SOURCE_DIR}/data/strip_b.off
                     ${example_out} --frames 9)
    set_tests_properties(example_python_interpolate PROPERTIES ENVIRONMENT "${python_environment}"
                         PASS_REGULAR_EXPRESSION "9 frames of 4 vertices written to .*python_example.glb")
  endif()
  # pip install into a fresh venv, from this build tree (nothing compiled again), and a wheel.
  # It builds in the build tree, as the compile-fail tests do: not at once with them.
  add_test(NAME python_pip_install
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${SHAPE_INTERPOLATION_PYTHON_EXECUTABLE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pip_install
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_pip_install.cmake)
  set_tests_properties(python_pip_install PROPERTIES RESOURCE_LOCK build_tree)
  # The Blender add-on (blender/), headless in Blender's own Python (Debian's blender uses
  # the system's Python 3, the one of the module).
  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    add_test(NAME blender_addon
             COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                     --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_addon.py)
    set_tests_properties(blender_addon PROPERTIES
                         ENVIRONMENT "SHAPE_INTERPOLATION_PYTHONPATH=${SHAPE_INTERPOLATION_PYTHON_MODULE_DIR};SHAPE_INTERPOLATION_ADDON=${CMAKE_SOURCE_DIR}/blender;PYTHONDONTWRITEBYTECODE=1"
                         PASS_REGULAR_EXPRESSION "blender add-on: all tests passed")
    add_test(NAME example_blender_shape_keys
             COMMAND ${CMAKE_COMMAND} -DBLENDER=${BLENDER_EXECUTABLE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                     -DMODULE=$<TARGET_FILE:shape_interpolation_python>
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/blender_example
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_example.cmake)
  else()
    message(STATUS "Blender: not found (install blender); the add-on is not tested")
  endif()
endif()

add_test(NAME install_and_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DVERSION=${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                 -DCOMPILED=$<TARGET_EXISTS:Shape_interpolation_compiled>
                 -DCLI=$<TARGET_EXISTS:shape_interpolate>
                 -DPYTHON=${SHAPE_INTERPOLATION_PYTHON_EXECUTABLE} -DPYTHON_INSTALL_DIR=${SHAPE_INTERPOLATION_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)

# The benchmark poses data/*.tar.xz unpack (bash, xz, tar) and match data/SHA256SUMS.
if(UNIX)
  add_test(NAME data_unpack
           COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/../scripts/unpack_data.sh
                   -DDEST=${CMAKE_CURRENT_BINARY_DIR}/data_unpack
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_data_unpack.cmake)
  set_tests_properties(data_unpack PROPERTIES TIMEOUT 60)
endif()
